// Command-line options of the subcommands, all parsed here by one argument walker (an option's value may
// follow it or be attached with '='). -h and --help are answered before any of this (main.cpp). Parsing only: the values are resolved against the scene (defaults that depend on its step count, file
// names from its base name) in run_plan.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "math/error.h"

namespace cli {

// A bad command line: reported with the subcommand's name and exit status 2.
struct UsageError : fpk::Error {
  using fpk::Error::Error;
};

struct RunOptions {
  std::string scene;
  int threads = 0;             // 0: the scene's (or the checkpoint's, on resume)
  long long steps = -1;        // -1: the scene's
  std::string output;          // file prefix; empty: the scene's base name
  std::string thermo, trajectory, spheres, checkpoint;  // explicit paths; empty: from the prefix
  bool no_thermo = false, no_trajectory = false, no_checkpoint = false, write_spheres = false;
  uint64_t thermo_every = 0, trajectory_every = 0, checkpoint_every = 0, report_every = 0;  // 0: default
  uint64_t order_every = 0;    // live cube <P2> interval; 0: the thermo interval
  std::string results;         // the summary as CSV (report.h write_results); empty: none
  // A checkpoint whose bodies, box and eta start the run; everything else (dt, integrator, seed, ...)
  // comes from the scene. Empty: the scene's own start.
  std::string initial_state;
  bool resume = false;
  uint64_t stop_after = 0;     // 0: never
  bool quiet = false;
  // The arguments as given, minus --resume and --stop-after: the resume hint repeats them.
  std::vector<std::string> resume_args;
};

struct CheckOptions {
  std::string scene;
  int threads = 0;
  std::string plan_csv;  // a blend's plan as CSV (blend_plan.h); empty: none
};

struct SweepOptions {
  std::string scene;
  std::string param;               // sweep_param.h
  std::vector<std::string> values; // as given, in order
  unsigned jobs = 1;               // points run at once, each a process of its own
  int threads = 0;                 // threads per point; 0: the scene's
  long long steps = -1;            // -1: the scene's
  std::string dir;                 // output directory; empty: SCENEBASE_sweep_PARAM
  bool resume = false;
  bool quiet = false;
};

struct AnalyzeOptions {
  std::string scene, trajectory, out;  // out: the output prefix; default the trajectory's base name
  double r_max = 0.0;                  // 0: half the smallest box of the kept frames
  int bins = 100;
  long long skip = -1;                 // -1: MSER
  long long stride = 1;
  double contact = 0.0;                // 0: the RDFs' first minima
  long long baseline_samples = 200;
};

struct ValidateOptions {
  bool full = false;
  int threads = 1;
  uint64_t seed = 2026;
  std::vector<std::string> sections;  // eos, virial, lammps, binary; empty: all
  std::string csv = "validation.csv";
};

// An unsigned decimal in [min, max] for option; what says what was expected. Throws UsageError.
unsigned long long parse_number(const std::string& option, const std::string& text, unsigned long long min,
                                unsigned long long max, const char* what);

// Both throw UsageError naming the offending option.
RunOptions parse_run_options(const std::vector<std::string>& args);
CheckOptions parse_check_options(const std::vector<std::string>& args);
SweepOptions parse_sweep_options(const std::vector<std::string>& args);
AnalyzeOptions parse_analyze_options(const std::vector<std::string>& args);
ValidateOptions parse_validate_options(const std::vector<std::string>& args);

}  // namespace cli
