#include "integrate/integrator.h"

#include <atomic>
#include <cmath>

#include "integrate/exact_sum.h"
#include "integrate/point_kernels.h"
#include "integrate/rigid_rotation.h"
#include "math/det_math.h"
#include "parallel/thread_pool.h"

namespace fpk {

namespace {

void barostat_kick(System& s, size_t bodies, const Params& p, double pressure, double h) {  // one number: serial
  if (!p.constant_pressure) return;
  const double n = static_cast<double>(bodies);
  s.eta += h * s.volume() * (pressure - p.pressure) / (p.tau_p * p.tau_p * n * p.kT);
}

// The barostat flow over h with eta fixed, solved exactly: dR/dt = P/M + eta R, dP/dt = -eta P gives
// R <- e^(x) R + h sinh(x)/x P/M and P <- e^(-x) P with x = eta h; the box side grows by e^(x).
struct Drift {
  double grow, shrink, flow, box;
  Wrap wrap;
  Drift(const System& s, double h)
      : grow(det_exp(s.eta * h)),
        shrink(det_exp(-(s.eta * h))),
        flow(h * shrink * det_expm1_over_x(2.0 * (s.eta * h))),  // h sinh(x) / x
        box(s.box * grow),
        wrap(box) {}
  void apply(Vec3& R, Vec3& P, double inv_m) const {
    const Vec3 r = grow * R + (flow * inv_m) * P;
    P = shrink * P;
    R = Vec3(wrap(r.x), wrap(r.y), wrap(r.z));
  }
  void apply(Body& b, double inv_m) const { apply(b.R, b.P, inv_m); }
};

// 1 / M per template, computed once per pass (the same bits as dividing for every body).
std::vector<double> inverse_masses(const System& s) {
  std::vector<double> inv(s.templates.size());
  for (size_t k = 0; k < inv.size(); ++k) inv[k] = 1.0 / s.templates[k].mass;
  return inv;
}

// pi += 2 h S(q) (0, tau_body): a kick of the body angular momentum by h tau.
void kick_angular_no_squish(Body& b, const Vec3& torque, double h) {
  const Vec3 tau_body = rotation(b.q).transposed() * torque;
  b.pi = b.pi + (2.0 * h) * quat_times_vec(b.q, tau_body);
}

// The bodies are independent within each of these passes, so a pass does all of one body's updates
// (in the scheme's order) before the next body: the same numbers as one loop per update, one sweep of memory.
void kick_rotate_drift(System& s, const BodyLoads& loads, double half, double h, ThreadPool* pool) {
  const Drift d(s, h);
  const std::vector<double> inv_mass = inverse_masses(s);
  parallel_ranges(pool, s.bodies.size(), [&](size_t lo, size_t hi) {
    for (size_t i = lo; i < hi; ++i) {
      Body& b = s.bodies[i];
      const BodyTemplate& t = s.templates[b.templ];
      b.P += half * loads.force[i];
      if (t.rotates()) {
        kick_angular_no_squish(b, loads.torque[i], half);
        no_squish_free_rotor(b.q, b.pi, t.inertia, h);
      }
      d.apply(b, inv_mass[b.templ]);
    }
  });
  s.box = d.box;
}

// A sum over bodies in fixed point (exact_sum.h), add_range(lo, hi, sum) adding the terms of bodies [lo, hi) on
// the pool's threads: the same bits for any thread count and any order of the bodies.
template <class AddRange>
double sum_over_ranges(size_t nb, double unit, ThreadPool* pool, const AddRange& add_range) {
  ExactSum total(unit);
  std::vector<OnOwnLine<ExactSum>> partial(pool ? pool->size() : 1, {ExactSum(unit)});
  parallel_chunks(pool, nb, [&](size_t lo, size_t hi, int t) { add_range(lo, hi, partial[t].value); });
  for (const OnOwnLine<ExactSum>& p : partial) total.add(p.value);
  return total.value();
}

// Sum over bodies of term(i) >= 0, each term computed on the pool's threads (term may also update body i).
template <class Term>
double sum_over_bodies(size_t nb, double unit, ThreadPool* pool, const Term& term) {
  return sum_over_ranges(nb, unit, pool, [&](size_t lo, size_t hi, ExactSum& sum) {
    for (size_t i = lo; i < hi; ++i) sum.add(term(i));
  });
}

// The closing half kicks; returns sum P^2 / M of the kicked momenta.
double kick_and_sum_kinetic(System& s, const BodyLoads& loads, double half, double kT, ThreadPool* pool) {
  return sum_over_bodies(s.bodies.size(), kT, pool, [&](size_t i) {
    Body& b = s.bodies[i];
    const BodyTemplate& t = s.templates[b.templ];
    b.P += half * loads.force[i];
    if (t.rotates()) kick_angular_no_squish(b, loads.torque[i], half);
    return norm2(b.P) / t.mass;
  });
}

void kick_linear(System& s, const BodyLoads& loads, double h, ThreadPool* pool) {
  parallel_ranges(pool, s.bodies.size(), [&](size_t lo, size_t hi) {
    for (size_t i = lo; i < hi; ++i) s.bodies[i].P += h * loads.force[i];
  });
}

// Fincham's implicit quaternion step for every rotating body, its space-frame angular momentum kicked by h tau.
void rotate_leapfrog(System& s, const BodyLoads& loads, double h) {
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
}

void drift(System& s, double h, ThreadPool* pool) {
  const Drift d(s, h);
  const std::vector<double> inv_mass = inverse_masses(s);
  parallel_ranges(pool, s.bodies.size(), [&](size_t lo, size_t hi) {
    for (size_t i = lo; i < hi; ++i) d.apply(s.bodies[i], inv_mass[s.bodies[i].templ]);
  });
  s.box = d.box;
}

// The point-body passes: each is the body loop above with the body's R and P read from and written back to the
// slot arrays, in the same order of operations.
struct PointSlot {
  const PointBodies& b;
  size_t j;
  Vec3 R() const { return Vec3(b.x[j], b.y[j], b.z[j]); }
  Vec3 P() const { return Vec3(b.px[j], b.py[j], b.pz[j]); }
  void set_R(const Vec3& r) const { b.x[j] = r.x; b.y[j] = r.y; b.z[j] = r.z; }
  void set_P(const Vec3& p) const { b.px[j] = p.x; b.py[j] = p.y; b.pz[j] = p.z; }
};

// Spheres [lo, hi) of b for the vectorised passes (point_kernels.h), with the fixed-point forces if with_force.
PointArrays point_arrays(const System& s, const PointBodies& b, bool with_force, size_t lo, size_t hi) {
  const bool one_template = s.templates.size() == 1;
  return {b.x + lo, b.y + lo, b.z + lo, b.px + lo, b.py + lo, b.pz + lo,
          with_force ? b.fixed_force->data() + 3 * lo : nullptr, b.fixed_to_force,
          one_template ? nullptr : b.templ + lo, hi - lo};
}

// Whether the forces are the fixed-point array the vectorised passes read (not forces saved by id, not none).
bool fixed_forces(const PointBodies& b) { return b.saved_force->empty() && !b.fixed_force->empty(); }

// The drift over h, after a kick of `kick` x the force if with_kick (velocity Verlet's opening half kick).
void points_kick_drift(System& s, const PointBodies& b, bool with_kick, double kick, double h, ThreadPool* pool) {
  const Drift d(s, h);
  const std::vector<double> inv_mass = inverse_masses(s);
  if (!with_kick || fixed_forces(b)) {
    std::vector<double> flow_over_mass(inv_mass.size());
    for (size_t k = 0; k < inv_mass.size(); ++k) flow_over_mass[k] = d.flow * inv_mass[k];
    std::atomic<bool> nonfinite{false};
    const bool clear = with_kick && b.forces_cleared;
    parallel_chunks(pool, b.count, [&](size_t lo, size_t hi, int) {
      if (!kick_drift_points(point_arrays(s, b, with_kick, lo, hi), kick, d.grow, d.shrink, flow_over_mass.data(),
                             d.wrap, clear))
        nonfinite.store(true);
    });
    if (b.drift_finite) *b.drift_finite = !nonfinite.load();
    if (b.forces_cleared) *b.forces_cleared = clear;
    s.box = d.box;
    return;
  }
  parallel_ranges(pool, b.count, [&](size_t lo, size_t hi) {
    for (size_t j = lo; j < hi; ++j) {
      const PointSlot slot{b, j};
      Vec3 R = slot.R(), P = slot.P();
      if (with_kick) P += kick * b.force(j);
      d.apply(R, P, inv_mass[b.templ[j]]);
      slot.set_R(R);
      slot.set_P(P);
    }
  });
  s.box = d.box;
}

double points_kick_and_sum_kinetic(const System& s, const PointBodies& b, double half, double kT, ThreadPool* pool) {
  if (fixed_forces(b)) {
    std::vector<double> mass(s.templates.size());
    for (size_t k = 0; k < mass.size(); ++k) mass[k] = s.templates[k].mass;
    return sum_over_ranges(b.count, kT, pool, [&](size_t lo, size_t hi, ExactSum& sum) {
      kick_sum_points(point_arrays(s, b, true, lo, hi), half, mass.data(), sum);
    });
  }
  return sum_over_bodies(b.count, kT, pool, [&](size_t j) {
    const PointSlot slot{b, j};
    Vec3 P = slot.P();
    P += half * b.force(j);
    slot.set_P(P);
    return norm2(P) / s.templates[b.templ[j]].mass;
  });
}

void points_kick(const PointBodies& b, double h, ThreadPool* pool) {
  parallel_ranges(pool, b.count, [&](size_t lo, size_t hi) {
    for (size_t j = lo; j < hi; ++j) {
      const PointSlot slot{b, j};
      Vec3 P = slot.P();
      P += h * b.force(j);
      slot.set_P(P);
    }
  });
}

// The two kinds of state the schedules below advance, each with the passes a schedule asks of it. A pass covers
// all bodies (on the pool's threads, or vectorised over ranges of slots), so the schedule is written once and no
// call per body goes through it.

// Rigid bodies in System::bodies, with their forces and torques in the loads.
struct RigidBodies {
  System& s;
  size_t count() const { return s.bodies.size(); }
  double kinetic_x2(double kT, ThreadPool* pool) const { return translational_kinetic_x2(s, kT, pool); }
  void kick_rotate_drift(const BodyLoads& loads, double half, double h, ThreadPool* pool) const {
    fpk::kick_rotate_drift(s, loads, half, h, pool);
  }
  double kick_and_sum_kinetic(const BodyLoads& loads, double half, double kT, ThreadPool* pool) const {
    return fpk::kick_and_sum_kinetic(s, loads, half, kT, pool);
  }
  void kick(const BodyLoads& loads, double h, ThreadPool* pool) const { kick_linear(s, loads, h, pool); }
  void rotate_leapfrog(const BodyLoads& loads, double h) const { fpk::rotate_leapfrog(s, loads, h); }
  void drift(double h, ThreadPool* pool) const { fpk::drift(s, h, pool); }
};

// Free spheres in their slot arrays, their forces read through the view (the loads carry none). points() is
// asked again for every pass: a force evaluation (a neighbour-list rebuild) moves the slot arrays.
struct FreeSpheres {
  System& s;
  const PointView& points;
  size_t count() const { return points().count; }
  double kinetic_x2(double kT, ThreadPool* pool) const { return translational_kinetic_x2(points(), s, kT, pool); }
  void kick_rotate_drift(const BodyLoads&, double half, double h, ThreadPool* pool) const {
    points_kick_drift(s, points(), true, half, h, pool);  // free spheres never rotate
  }
  double kick_and_sum_kinetic(const BodyLoads&, double half, double kT, ThreadPool* pool) const {
    return points_kick_and_sum_kinetic(s, points(), half, kT, pool);
  }
  void kick(const BodyLoads&, double h, ThreadPool* pool) const { points_kick(points(), h, pool); }
  void rotate_leapfrog(const BodyLoads&, double) const {}
  void drift(double h, ThreadPool* pool) const { points_kick_drift(s, points(), false, 0.0, h, pool); }
};

// NO_SQUISH velocity Verlet (see integrator.h), for either kind of state.
template <class Bodies>
double verlet_step(const Bodies& bodies, System& s, const Params& p, BodyLoads& loads,
                   const LoadsFunction& compute_loads, ThreadPool* pool, KineticCache* cache) {
  const double h = p.dt, half = 0.5 * p.dt;
  const size_t n = bodies.count();
  if (p.constant_pressure) {
    const double k = cache && cache->step == s.step ? cache->kinetic_x2 : bodies.kinetic_x2(p.kT, pool);
    barostat_kick(s, n, p, (k + loads.virial) / (3.0 * s.volume()), half);
  }
  bodies.kick_rotate_drift(loads, half, h, pool);
  ++s.step;
  compute_loads(s, loads);
  const double kinetic_x2 = bodies.kick_and_sum_kinetic(loads, half, p.kT, pool);
  if (cache) *cache = KineticCache{s.step, kinetic_x2};
  const double pressure = (kinetic_x2 + loads.virial) / (3.0 * s.volume());
  barostat_kick(s, n, p, pressure, half);
  return pressure;
}

// Fincham's leapfrog (see integrator.h), for either kind of state.
template <class Bodies>
double leapfrog_step(const Bodies& bodies, System& s, const Params& p, BodyLoads& loads,
                     const LoadsFunction& compute_loads, ThreadPool* pool) {
  const double h = p.dt;
  compute_loads(s, loads);
  // Kinetic part of p(t) from the mean of the momenta on either side of t.
  const double k_before = bodies.kinetic_x2(p.kT, pool);
  bodies.kick(loads, h, pool);
  const double k_after = bodies.kinetic_x2(p.kT, pool);
  const double pressure = (0.5 * (k_before + k_after) + loads.virial) / (3.0 * s.volume());
  barostat_kick(s, bodies.count(), p, pressure, h);
  bodies.rotate_leapfrog(loads, h);
  bodies.drift(h, pool);
  ++s.step;
  return pressure;
}

template <class Bodies>
double step_with(const Bodies& bodies, System& s, const Params& p, BodyLoads& loads,
                 const LoadsFunction& compute_loads, ThreadPool* pool, KineticCache* cache) {
  return p.integrator == Integrator::FinchamLeapfrog ? leapfrog_step(bodies, s, p, loads, compute_loads, pool)
                                                     : verlet_step(bodies, s, p, loads, compute_loads, pool, cache);
}

}  // namespace

double translational_kinetic_x2(const PointBodies& b, const System& s, double kT, ThreadPool* pool) {
  return sum_over_bodies(b.count, kT, pool, [&](size_t j) {
    return norm2(PointSlot{b, j}.P()) / s.templates[b.templ[j]].mass;
  });
}

double advance_points(System& s, const PointView& points, const Params& p, BodyLoads& loads,
                      const LoadsFunction& compute_loads, ThreadPool* pool, KineticCache* cache) {
  return step_with(FreeSpheres{s, points}, s, p, loads, compute_loads, pool, cache);
}

double translational_kinetic_x2(const System& s, double kT, ThreadPool* pool) {
  return sum_over_bodies(s.bodies.size(), kT, pool,
                         [&](size_t i) { return norm2(s.bodies[i].P) / s.templates[s.bodies[i].templ].mass; });
}

double instantaneous_pressure(const System& s, double virial, double kT, ThreadPool* pool) {
  return (translational_kinetic_x2(s, kT, pool) + virial) / (3.0 * s.volume());
}

double advance(System& s, const Params& p, BodyLoads& loads, const LoadsFunction& compute_loads, ThreadPool* pool,
               KineticCache* cache) {
  return step_with(RigidBodies{s}, s, p, loads, compute_loads, pool, cache);
}

}  // namespace fpk
