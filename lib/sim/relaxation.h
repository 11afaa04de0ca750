// Start-up relaxation of overlapping starts.
//
// Before step 1 a Simulation looks at the largest conservative pair force of its start. Above
// kRelaxTriggerForce F0 (F0 = kT / l_min, the fixed-point force unit; 100 F0 at n = 12 is a pair closer than
// 0.8 d) it relaxes the start at constant volume with the DPD thermostat on: kRelaxSteps steps of the scene's
// integrator and dt in which every epsilon is scaled by s_k = s_0^(1 - k/M) (a geometric soft-to-hard ramp,
// s_M = 1), s_0 chosen so that the largest start force is kRelaxStartForce F0. Then the step counter is back
// at 0, eta as it was, the forces are recomputed with the full potential, and the run starts.
//
// Deterministic: the ramp is the library's det_pow of the start's largest force (a maximum, exact for any
// thread count), the forces are the fixed-point ones, and the relaxation's pair noise has its own Philox key
// (seed ^ kRelaxSeedKey, counter k = 1..M), so it never reuses a production step's noise.
// Checkpoint-safe: it runs only before step 1 (sys.step == 0); every checkpoint at step >= 1 holds the
// relaxed trajectory, and a Simulation restored at step >= 1 never relaxes. Golden and test scenes (lattice
// starts without overlaps, largest force below 3 F0) never trigger it. Params::start_relaxation = false
// switches it off.
#pragma once

#include <cstdint>
#include <string>

namespace fpk {

constexpr double kRelaxTriggerForce = 100.0;  // F0
constexpr double kRelaxStartForce = 10.0;     // F0, the largest pair force at the start of the ramp
constexpr uint64_t kRelaxSteps = 1000;
constexpr double kRelaxMinScale = 1e-14;      // deeper overlaps are refused (spheres almost coincide)
constexpr uint64_t kRelaxSeedKey = 0x52454c4158535452ull;  // "RELAXSTR"

struct RelaxationReport {
  bool examined = false;     // the start was looked at (first step, or Simulation::relax_start)
  bool ran = false;          // the relaxation ran
  uint64_t steps = 0;
  double scale_start = 1.0;  // s_0
  double force_before = 0.0, force_after = 0.0;  // largest conservative pair force, in F0
  double r_before = 0.0, r_after = 0.0;          // distance of that pair
  // "start-up relaxation: 1000 steps at constant volume, largest pair force 3.1e+04 -> 12 F0 (...)"
  std::string summary() const;
};

}  // namespace fpk
