#include "sim/compression.h"

#include <cmath>
#include <cstdio>

#include "math/det_math.h"
#include "sim/simulation.h"

namespace fpk {

double CompressionPlan::target(uint64_t step) const {
  if (!ramp || step >= steps) return p_to;
  // det_pow: the same bits on every platform; k / M is exact for the integers involved (below 2^53).
  return p_from * det_pow(p_to / p_from, static_cast<double>(step) / static_cast<double>(steps));
}

std::string CompressionPlan::summary(double p_star_per_p) const {
  char buf[320];
  if (!ramp) {
    std::snprintf(buf, sizeof buf, "compression: none (target p* %.4g from step 1; start p* %.3g)",
                  p_to * p_star_per_p, p_start * p_star_per_p);
  } else {
    std::snprintf(buf, sizeof buf,
                  "compression: target pressure ramped geometrically from p* %.4g to %.4g over %llu steps "
                  "(start p* %.3g)",
                  p_from * p_star_per_p, p_to * p_star_per_p, static_cast<unsigned long long>(steps),
                  p_start * p_star_per_p);
  }
  return buf;
}

CompressionPlan plan_compression(const Params& p, double p_start) {
  CompressionPlan plan;
  plan.planned = true;
  plan.p_start = p_start;
  plan.p_to = p.pressure;
  if (!p.constant_pressure || p.compression == CompressionMode::Off) return plan;
  const double below = p.compression == CompressionMode::Auto ? kCompressionAutoBelow : 1.0;
  // A NaN start pressure fails this test: no ramp (the guards report the state).
  if (!(p_start < below * p.pressure)) return plan;
  uint64_t m = p.compression_steps;
  if (m == 0) {
    const double taus = kCompressionDefaultTaus * p.tau_p / p.dt;
    m = taus < 1.0 ? 1 : taus > 1e15 ? static_cast<uint64_t>(1e15) : static_cast<uint64_t>(taus + 0.5);
  }
  plan.ramp = true;
  plan.steps = m;
  plan.p_from = p_start > kCompressionFloor * p.pressure ? p_start : kCompressionFloor * p.pressure;
  return plan;
}

const Params& step_params(const Params& base, const CompressionPlan& plan, uint64_t step, Params& scratch) {
  if (!plan.ramp || step >= plan.steps) return base;
  scratch = base;
  scratch.pressure = plan.target(step);
  return scratch;
}

const CompressionPlan& Simulation::plan_compression_now() {
  if (compression_.planned) return compression_;
  if (sys_.step == 0) relax_start();  // the plan uses the relaxed start's pressure
  compression_ = plan_compression(par_, last_pressure_);
  return compression_;
}

}  // namespace fpk
