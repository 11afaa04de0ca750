// One constant-pressure run of a soft-sphere fluid (one or more components), measured the way the
// validation of SPEC section 7 needs it: the packing fraction and number density with an automatic
// equilibration cut (MSER) and block-average error bars, plus the cost of the run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/equilibration.h"
#include "model/params.h"

namespace fpk {
namespace validation {

struct FluidComponent {
  double sigma = 1.0;  // epsilon = kT = mass = 1
  int count = 0;
};

struct FluidSpec {
  std::vector<FluidComponent> components;
  double p_star = 1.0;  // van der Waals one-fluid p* = beta p <d^3> (REFERENCES section 2), BH diameters
  int n = 12;
  double kappa = 4.5, dt = 0.005, tau_p = 5.0;
  CutoffMode cutoff_mode = CutoffMode::Global;
  double r_cut = 0.0;       // global cutoff; 0 = 2 x the largest BH diameter
  double start_xi = 0.1;    // packing fraction of the simple cubic start (lowered if spheres would overlap)
  bool random_start = false;  // start at start_xi by random placement instead (broad size distributions, whose
                              // lattice would be spaced by the largest sphere)
  uint64_t seed = 1;
  int threads = 1;
  uint64_t steps = 20000;   // all of them sampled; MSER decides what was equilibration
  uint64_t sample_every = 10;
};

struct FluidResult {
  int spheres = 0;
  std::vector<double> d;        // BH diameter per component
  double beta_p = 0.0;          // the imposed beta p
  EquilibratedMean xi;          // packing fraction sum_k N_k pi d_k^3 / 6 / V
  EquilibratedMean rho;         // number density N / V
  MeanError t_trans;            // over the kept samples
  size_t samples = 0;
  uint64_t steps = 0;           // FluidSpec::steps, or more where the run was extended (run_fluid)
  double wall_seconds = 0.0;
  double sphere_steps_per_second = 0.0;
};

// The scene-file text of the run (docs/scene-format.md), so any point can be rerun with `fillerpack run`.
std::string fluid_scene_text(const FluidSpec& spec);

// Runs spec.steps steps, and again as many (at most kMaxExtensions times) while the MSER cut of xi is at its
// limit; FluidResult::steps says how many were run.
constexpr int kMaxExtensions = 2;
FluidResult run_fluid(const FluidSpec& spec);

}  // namespace validation
}  // namespace fpk
