// Command line of fillerpack_bench. Parsing only; every bad argument throws
// BenchUsageError with a one-line message that names the option and the problem.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "math/error.h"

namespace bench {

struct BenchUsageError : fpk::Error {
  using fpk::Error::Error;
};

struct BenchOptions {
  bool help = false;
  std::string scene;
  int threads = 0;          // 0: the scene's own thread count
  uint64_t warmup = 1000;   // untimed steps first, so the timed state is the equilibrated one
  uint64_t steps = 1000;    // timed steps
  std::string label;        // row name; empty: the scene's file name without .scene
  bool csv = false;         // one CSV row instead of the human-readable report
  bool csv_header = false;  // the CSV header line first (alone when no scene is given)
};

BenchOptions parse_bench_options(const std::vector<std::string>& args);

// A whole number in min..max given to an option; throws BenchUsageError naming the option otherwise.
uint64_t parse_count(const std::string& option, const std::string& text, uint64_t min, uint64_t max);

// The file name without its directories: "a/b/cubes125.scene" -> "cubes125.scene".
std::string file_name(const std::string& path);
// The file name without its extension: "a/b/cubes125.scene" -> "cubes125".
std::string scene_label(const std::string& path);

extern const char* const kBenchUsage;

}  // namespace bench
