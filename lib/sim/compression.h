// Compression protocol: a ramp of the barostat's target pressure for starts far below it.
//
// A lattice start (the paper's simple cubic 2l superlattice, xi = 0.125 for cubes) sits at about the ideal-gas
// pressure, two orders of magnitude below p* = 20. Given p_eq at once, the barostat collapses the box within a
// few tau_p and releases roughly p_eq dV of work into the bodies faster than the DPD thermostat removes it
// (measured: 10-50 T_eq; docs/hard-cases.md). With the ramp, the barostat's target rises geometrically from
// the start's own pressure p_0 to p_eq over M steps,
//   p_eq(k) = p_0 (p_eq / p_0)^(k / M)   for the step from k to k + 1, k < M;   p_eq afterwards,
// so the box follows the equation of state slowly and the work is released at a rate the thermostat keeps up
// with. The equations of motion are those of SPEC section 4 with a time-dependent p_eq; nothing else changes.
//
// Modes (Params::compression, scene key `compression`, C ABI fpk_sim_set_compression):
//   Off:  p_eq from step 1 (no ramp);
//   Auto: the default: ramp when p_0 < kCompressionAutoBelow x p_eq (lattice starts), else as Off;
//   Ramp: ramp whenever p_0 < p_eq.
// M is Params::compression_steps, or kCompressionDefaultTaus barostat times (tau_p / dt steps each) when 0.
//
// The plan is made once, at the first step of a fresh run (after the start-up relaxation), from the pressure
// the first barostat kick sees; it is part of the checkpoint, so a resumed run follows the same ramp bit for
// bit. Deterministic: det_pow (no libm), evaluated from the step number alone.
#pragma once

#include <cstdint>
#include <string>

#include "model/params.h"

namespace fpk {

constexpr double kCompressionAutoBelow = 0.1;     // Auto ramps when the start pressure is below this x p_eq
constexpr double kCompressionFloor = 1e-3;        // the ramp starts at no less than this x p_eq
constexpr double kCompressionDefaultTaus = 20.0;  // default ramp length in barostat times tau_p

struct CompressionPlan {
  bool planned = false;   // decided (at the first step of a fresh run)
  bool ramp = false;      // the target pressure is ramped
  uint64_t steps = 0;     // M: the ramp ends at step M
  double p_start = 0.0;   // the start's pressure p_0 (what the decision used)
  double p_from = 0.0;    // the ramp's first target, max(p_0, kCompressionFloor p_eq)
  double p_to = 0.0;      // p_eq

  // The target pressure of the step from `step` to step + 1.
  double target(uint64_t step) const;
  // "compression: pressure ramp p* 0.12 -> 20 over 20000 steps (geometric; start pressure ...)" etc.
  // p_star_per_p converts a pressure into p* for the message.
  std::string summary(double p_star_per_p) const;
};

// The plan for a run whose first barostat kick sees the pressure p_start.
CompressionPlan plan_compression(const Params& p, double p_start);

// The parameters one step uses: `base` itself, or a copy with the ramped target pressure. The copy lives in
// `scratch` (no allocation per step once it holds base's vectors).
const Params& step_params(const Params& base, const CompressionPlan& plan, uint64_t step, Params& scratch);

}  // namespace fpk
