// Run parameters of a simulation: thermostat, barostat, time step, cutoffs,
// integrator, threads. All quantities are in the scene's units (k_B T, length, mass).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fpk {

enum class Integrator : int32_t {
  NoSquishVerlet = 0,   // velocity Verlet with NO_SQUISH rotation (default)
  FinchamLeapfrog = 1,  // the paper's leapfrog with Fincham's implicit quaternion step
};

enum class CutoffMode : int32_t {
  Global = 0,   // one r_c for all pairs: r_cut if > 0, else 2 x the largest BH diameter
  PerPair = 1,  // r_c,ij = 2 d_ij
};

// Compression protocol of constant-pressure runs (sim/compression.h): how the barostat's target pressure
// starts. Auto ramps it for starts far below p_eq (lattice starts).
enum class CompressionMode : int32_t {
  Off = 0,   // p_eq from step 1
  Auto = 1,  // ramp when the start pressure is below kCompressionAutoBelow x p_eq (default)
  Ramp = 2,  // ramp whenever the start pressure is below p_eq
};

// A per-pair override of the repulsion exponent n.
struct ExponentOverride {
  int type_a = 0, type_b = 0, n = 12;
};

// The thread counts a run accepts: more than this is a typo, not a machine.
constexpr int kMaxThreads = 1024;
// Empty if 1 <= threads <= kMaxThreads, else what is wrong ("must be in 1..1024, got 0"), for the caller to
// prefix with what it was reading.
std::string thread_count_problem(long long threads);

// Params::skin for a skin the simulation chooses itself by timing trials (sim/skin_tuner.h).
constexpr double kAutoSkin = -1.0;

struct Params {
  int n = 12;             // repulsion exponent, integer 6..400
  std::vector<ExponentOverride> n_overrides;
  double kT = 1.0;        // k_B T_eq, energy
  double kappa = 4.5;     // DPD friction, mass / time; lambda^2 = 2 kappa kT
  double dt = 0.005;      // time step
  bool constant_pressure = false;
  double pressure = 0.0;  // p_eq, energy / length^3 (SPEC section 3 gives p* <-> beta p)
  double tau_p = 5.0;     // barostat time
  uint64_t seed = 1;
  int threads = 1;
  double skin = 0.3;      // Verlet-list skin, length; kAutoSkin: chosen by timing (sim/skin_tuner.h)
  CutoffMode cutoff_mode = CutoffMode::Global;
  double r_cut = 0.0;     // explicit global cutoff; 0 = automatic
  Integrator integrator = Integrator::NoSquishVerlet;
  bool compute_energy = false;  // potential energy is only summed when asked for
  CompressionMode compression = CompressionMode::Auto;  // in the checkpoint
  uint64_t compression_steps = 0;  // ramp length in steps; 0 = kCompressionDefaultTaus x tau_p / dt
  // The start-up relaxation and the guard rails. Neither is in the checkpoint: a restored Simulation has both on
  // (they never change the trajectory of a run that finishes; the relaxation only ever runs before step 1).
  bool start_relaxation = true;  // relax an overlapping start before step 1 (sim/relaxation.h)
  bool guards = true;            // guard rails of the run (sim/guards.h); off: only the box check stays
};

// "off", "auto", "ramp"; parse_compression_mode returns false for anything else.
const char* compression_mode_name(CompressionMode m);
bool parse_compression_mode(const std::string& word, CompressionMode& out);

// The repulsion exponent of sphere types a and b: their n_overrides entry if any, else n.
int exponent_of(const Params& p, int a, int b);

}  // namespace fpk
