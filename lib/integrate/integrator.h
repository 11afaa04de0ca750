// The equations of motion (SPEC section 4) and their two time-stepping schemes.
//
//   dR/dt = P/M + eta R          dP/dt = F_body - eta P   rigid rotation from the torque
//   d eta/dt = V (p(t) - p_eq) / (tau_p^2 N k_B T)        dV/dt = 3 V eta
//   p(t) = (sum_bodies P^2/M + W) / (3 V),   W the molecular virial
//
// The DPD pair forces are the only thermostat. The -eta P term (Hoover; Melchionna,
// Ciccotti & Holian 1993) is not in SPEC section 4 as written, but without it
// H = K + U + p_eq V + (3N/2) kT tau_p^2 eta^2 is not conserved (dH/dt = eta sum P^2/M)
// and the bodies run hot at constant pressure (measured: T = 1.09 T_eq for 64 cubes at
// p* = 5); with it H is conserved at kappa = 0 (tests/sim/test_energy_conservation.cpp).
// With eta fixed over a drift the flow is solved exactly (see drift()); bodies keep their shape.
//
// NoSquishVerlet (default): eta half kick, P and pi half kicks, NO_SQUISH free
// rotation, exact drift, new forces (DPD uses the half-step velocities), half kicks.
// FinchamLeapfrog: forces at step start from the half-step velocities; leapfrog kicks
// of P and the space-frame angular momentum; Fincham's implicit quaternion step.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "math/vec3.h"
#include "model/params.h"
#include "model/system.h"

namespace fpk {

class ThreadPool;

// What the force field returns for the current state: per-body force and space-frame
// torque, the molecular virial W and (optionally) the potential energy U.
struct BodyLoads {
  std::vector<Vec3> force;
  std::vector<Vec3> torque;  // may be empty when no body rotates (every torque is zero): read it by torque_of()
  Vec3 torque_of(size_t body) const { return torque.empty() ? Vec3() : torque[body]; }
  double virial = 0.0;
  double energy = 0.0;
};

using LoadsFunction = std::function<void(const System&, BodyLoads&)>;

// sum P^2 / M as a velocity Verlet step left it (the closing half kicks compute it): the next step's opening
// barostat kick needs the same sum of the same momenta, valid while the state is at `step`.
struct KineticCache {
  uint64_t step = ~uint64_t{0};
  double kinetic_x2 = 0.0;
};

// sum P^2 / M, an exact fixed-point sum of resolution kT 2^-64 per body (integrate/exact_sum.h): the same bits
// for any order of the bodies and any thread count
double translational_kinetic_x2(const System& s, double kT, ThreadPool* pool = nullptr);
double instantaneous_pressure(const System& s, double virial, double kT, ThreadPool* pool = nullptr);

// Free spheres stored by slot: the compact state of a scene whose every body is one sphere at its centre
// (sim/compact_spheres.h). Slot j holds a body at (x, y, z)[j] with momentum (px, py, pz)[j] and template templ[j];
// the force on it is fixed_force[3 j + c] * fixed_to_force, or saved_force[id[j]] while saved_force is not empty
// (forces carried over by body id: a restart, a relaxation, a thread change). Free spheres never rotate.
struct PointBodies {
  double *x, *y, *z, *px, *py, *pz;
  const int32_t* templ;
  const uint32_t* id;
  size_t count;
  std::vector<int64_t>* fixed_force;
  double fixed_to_force;
  const std::vector<Vec3>* saved_force;
  // Where the vectorised drift records that every position and momentum it wrote is finite (set to true only
  // then; null: not recorded). The caller's per-step guard may then skip its own scan of the same arrays.
  bool* drift_finite = nullptr;
  // Not null: the vectorised opening kick zeroes each fixed-point force as it reads it and records here whether
  // it did, so that the force evaluation that follows need not clear the array again (PairInputs::forces_zero).
  // At 10^6 spheres that clearing was a 24 MB pass of its own, 2% of a step.
  bool* forces_cleared = nullptr;

  Vec3 force(size_t j) const {
    if (!saved_force->empty()) return (*saved_force)[id[j]];
    if (fixed_force->empty()) return Vec3();  // no forces computed yet (leapfrog computes them first)
    const int64_t* f = fixed_force->data() + 3 * j;
    return Vec3(static_cast<double>(f[0]) * fixed_to_force, static_cast<double>(f[1]) * fixed_to_force,
                static_cast<double>(f[2]) * fixed_to_force);
  }
};

// One step of either scheme. For NoSquishVerlet, loads must hold the forces of the
// current state on entry and hold those of the new state on return. For FinchamLeapfrog
// they are recomputed at the start. Returns the pressure p(t) the barostat used last.
// The per-body updates run on the pool's threads (over fixed body ranges); the sums over bodies are exact, so the
// result does not depend on the thread count or on the order of the bodies. Each scheme's schedule is written once
// (integrator.cpp), over the passes of either state: the bodies here, the free spheres of advance_points().
// cache (optional) carries sum P^2 / M from one velocity Verlet step to the next; pass the same one to every
// step of a run, and only to steps of one run.
double advance(System& s, const Params& p, BodyLoads& loads, const LoadsFunction& compute_loads,
               ThreadPool* pool = nullptr, KineticCache* cache = nullptr);

// The same two schemes for free spheres in their compact state: the same operations in the same order on each
// body, so the same bits as advance() on the same bodies. s holds the box, eta, step and templates (its bodies
// empty); loads receives the virial and energy (its forces stay empty: they are read through b).
double translational_kinetic_x2(const PointBodies& b, const System& s, double kT, ThreadPool* pool = nullptr);
// points() gives the current view of the bodies (asked again after each force evaluation, which may move them).
using PointView = std::function<PointBodies()>;
double advance_points(System& s, const PointView& points, const Params& p, BodyLoads& loads,
                      const LoadsFunction& compute_loads, ThreadPool* pool = nullptr, KineticCache* cache = nullptr);

}  // namespace fpk
