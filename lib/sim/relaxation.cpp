#include "sim/relaxation.h"

#include <cmath>
#include <cstdio>

#include "math/det_math.h"
#include "sim/simulation.h"

namespace fpk {

std::string RelaxationReport::summary() const {
  char buf[320];
  if (!ran) {
    std::snprintf(buf, sizeof buf, "start-up relaxation: not needed (largest pair force %.3g F0 <= %g F0)",
                  force_before, kRelaxTriggerForce);
  } else {
    std::snprintf(buf, sizeof buf,
                  "start-up relaxation: %llu steps at constant volume (epsilon ramped from %.3g x to 1 x), largest "
                  "pair force %.3g -> %.3g F0 (closest pair r = %.4g -> %.4g)",
                  static_cast<unsigned long long>(steps), scale_start, force_before, force_after, r_before, r_after);
  }
  return buf;
}

bool Simulation::examine_start() {
  relax_.examined = true;
  const ContactScan scan = contact_scan();
  const ContactScan::Closest* c = scan.largest_force();
  relax_.force_before = relax_.force_after = c ? c->force / scale_.force_unit : 0.0;
  relax_.r_before = relax_.r_after = c ? c->r : 0.0;
  relax_pending_ = par_.start_relaxation && relax_.force_before > kRelaxTriggerForce;
  return relax_pending_;
}

const RelaxationReport& Simulation::relax_start() {
  if (sys_.step != 0) {
    relax_.examined = true;
    return relax_;
  }
  if (!relax_.examined) examine_start();
  if (!relax_pending_) return relax_;
  relax_pending_ = false;
  if (compact_) expand();  // the relaxation runs on the full form of the state

  const double f0 = scale_.force_unit;
  ContactScan scan = contact_scan();
  const ContactScan::Closest* c = scan.largest_force();
  const double s0 = kRelaxStartForce / relax_.force_before;
  if (!(s0 >= kRelaxMinScale))
    throw GuardError("step 0: start-up relaxation: spheres " + std::to_string(c->i) + " and " + std::to_string(c->j) +
                     " (bodies " + std::to_string(sphere_body_[slot_of_[c->i]]) + " and " + std::to_string(sphere_body_[slot_of_[c->j]]) +
                     ") are at r = " + std::to_string(c->r) + " with a pair force of " +
                     std::to_string(relax_.force_before) + " F0: they almost coincide; use a larger lattice_spacing or box");

  // Constant volume, the scene's integrator, dt and DPD thermostat; every epsilon scaled by s_k.
  Params rp = par_;
  rp.constant_pressure = false;
  const int nt = static_cast<int>(sys_.types.size());
  std::vector<PairCoeff> base(nt * nt);
  for (int a = 0; a < nt; ++a)
    for (int b = 0; b < nt; ++b) base[a * nt + b] = forces_.coeff(a, b);
  PairForces ramp;
  ramp.configure(base, nt, par_.kappa, par_.kT, par_.dt, scale_, false, par_.threads);
  auto set_scale = [&](double s) {
    std::vector<PairCoeff> cf = base;
    for (PairCoeff& x : cf) x.epsilon *= s;
    ramp.set_coefficients(std::move(cf));
  };
  const uint64_t seed = par_.seed ^ kRelaxSeedKey;
  auto loads_fn = [&](const System& s, BodyLoads& l) { compute_loads_with(s, l, ramp, seed); };

  const double eta0 = sys_.eta;
  sys_.eta = 0.0;
  BodyLoads rl;
  set_scale(s0);
  if (par_.integrator == Integrator::NoSquishVerlet) {
    loads_fn(sys_, rl);
  } else {
    rl.force.assign(sys_.bodies.size(), Vec3());
    rl.torque.assign(sys_.bodies.size(), Vec3());
  }
  const double m = static_cast<double>(kRelaxSteps);
  for (uint64_t k = 1; k <= kRelaxSteps; ++k) {
    set_scale(k == kRelaxSteps ? 1.0 : det_pow(s0, 1.0 - static_cast<double>(k) / m));
    try {
      advance(sys_, rp, rl, loads_fn, pool_.get());
    } catch (const Error& e) {  // the step numbers inside are the relaxation's own
      throw GuardError("start-up relaxation (before step 1), ramp step " + std::to_string(k) + " of " +
                       std::to_string(kRelaxSteps) + ": " + e.what() +
                       "; the start overlaps too much: use a larger lattice_spacing or box");
    }
  }
  sys_.step = 0;
  sys_.eta = eta0;

  // The full potential from here on: forces of the relaxed start, as the constructor computes them.
  update_spheres(sys_);
  if (par_.integrator == Integrator::NoSquishVerlet) {
    compute_loads(sys_, loads_);
  } else {
    loads_.force.assign(sys_.bodies.size(), Vec3());
    loads_.torque.assign(sys_.bodies.size(), Vec3());
    loads_.virial = 0.0;
  }
  last_pressure_ = instantaneous_pressure(sys_, loads_.virial, par_.kT);
  if (compactable_) {  // back to the compact state, the forces carried by id
    configure_slots(/*allow_compact=*/true);
    update_spheres(sys_);
    rebuild_neighbours(sys_.box);
  }

  relax_.ran = true;
  relax_.steps = kRelaxSteps;
  relax_.scale_start = s0;
  scan = contact_scan();
  c = scan.largest_force();
  relax_.force_after = c ? c->force / f0 : 0.0;
  relax_.r_after = c ? c->r : 0.0;
  return relax_;
}

}  // namespace fpk
