#include "integrate/integrator.h"

#include <cmath>

#include "integrate/rigid_rotation.h"
#include "math/det_math.h"

namespace fpk {

namespace {

void barostat_kick(System& s, const Params& p, double pressure, double h) {
  if (!p.constant_pressure) return;
  const double n = static_cast<double>(s.bodies.size());
  s.eta += h * s.volume() * (pressure - p.pressure) / (p.tau_p * p.tau_p * n * p.kT);
}

double wrap(double x, double box) { return x - box * std::floor(x / box); }

// The barostat flow over h with eta fixed, solved exactly: dR/dt = P/M + eta R, dP/dt = -eta P gives
// R <- e^(x) R + h sinh(x)/x P/M and P <- e^(-x) P with x = eta h; the box side grows by e^(x).
void drift(System& s, double h) {
  const double x = s.eta * h;
  const double grow = det_exp(x);
  const double shrink = det_exp(-x);
  const double flow = h * shrink * det_expm1_over_x(2.0 * x);  // h sinh(x) / x
  for (Body& b : s.bodies) {
    const double inv_m = 1.0 / s.templates[b.templ].mass;
    b.R = grow * b.R + (flow * inv_m) * b.P;
    b.P = shrink * b.P;
  }
  s.box *= grow;
  for (Body& b : s.bodies) b.R = Vec3(wrap(b.R.x, s.box), wrap(b.R.y, s.box), wrap(b.R.z, s.box));
}

void kick_linear(System& s, const BodyLoads& loads, double h) {
  for (size_t i = 0; i < s.bodies.size(); ++i) s.bodies[i].P += h * loads.force[i];
}

// pi += 2 h S(q) (0, tau_body): a kick of the body angular momentum by h tau.
void kick_angular_no_squish(System& s, const BodyLoads& loads, double h) {
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    Body& b = s.bodies[i];
    if (!s.templates[b.templ].rotates()) continue;
    const Vec3 tau_body = rotation(b.q).transposed() * loads.torque[i];
    b.pi = b.pi + (2.0 * h) * quat_times_vec(b.q, tau_body);
  }
}

double verlet_step(System& s, const Params& p, BodyLoads& loads, const LoadsFunction& compute_loads) {
  const double h = p.dt, half = 0.5 * p.dt;
  barostat_kick(s, p, instantaneous_pressure(s, loads.virial), half);
  kick_linear(s, loads, half);
  kick_angular_no_squish(s, loads, half);
  for (Body& b : s.bodies) {
    const BodyTemplate& t = s.templates[b.templ];
    if (t.rotates()) no_squish_free_rotor(b.q, b.pi, t.inertia, h);
  }
  drift(s, h);
  ++s.step;
  compute_loads(s, loads);
  kick_linear(s, loads, half);
  kick_angular_no_squish(s, loads, half);
  const double pressure = instantaneous_pressure(s, loads.virial);
  barostat_kick(s, p, pressure, half);
  return pressure;
}

double leapfrog_step(System& s, const Params& p, BodyLoads& loads, const LoadsFunction& compute_loads) {
  const double h = p.dt;
  compute_loads(s, loads);
  // Kinetic part of p(t) from the mean of the momenta on either side of t.
  const double k_before = translational_kinetic_x2(s);
  kick_linear(s, loads, h);
  const double k_after = translational_kinetic_x2(s);
  const double pressure = (0.5 * (k_before + k_after) + loads.virial) / (3.0 * s.volume());
  barostat_kick(s, p, pressure, h);
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    Body& b = s.bodies[i];
    const BodyTemplate& t = s.templates[b.templ];
    if (!t.rotates()) continue;
    const Mat3 a = rotation(b.q);
    const Vec3 j_before = a * body_angular_momentum(b);
    const Vec3 j_now = j_before + (0.5 * h) * loads.torque[i];
    const Vec3 j_half = j_before + h * loads.torque[i];
    b.q = fincham_quaternion_step(b.q, j_now, j_half, t.inertia, h);
    b.pi = conjugate_momentum(b.q, rotation(b.q).transposed() * j_half);
  }
  drift(s, h);
  ++s.step;
  return pressure;
}

}  // namespace

double translational_kinetic_x2(const System& s) {
  double k = 0.0;
  for (const Body& b : s.bodies) k += norm2(b.P) / s.templates[b.templ].mass;
  return k;
}

double instantaneous_pressure(const System& s, double virial) {
  return (translational_kinetic_x2(s) + virial) / (3.0 * s.volume());
}

double advance(System& s, const Params& p, BodyLoads& loads, const LoadsFunction& compute_loads) {
  return p.integrator == Integrator::FinchamLeapfrog ? leapfrog_step(s, p, loads, compute_loads)
                                                     : verlet_step(s, p, loads, compute_loads);
}

}  // namespace fpk
