// Guard rails of a run: cheap checks that stop a run which has gone wrong with a one-line
// message naming the quantity, its value, the step and a remedy, before it produces garbage or crashes.
// The thresholds and why they never trigger in a healthy run are in docs/hard-cases.md.
//
//   every step (O(bodies), before the neighbour list sees the positions):
//     box side, eta, and every body's R, P, q, pi finite; box side > 2 x the largest cutoff;
//   every kGuardEvery steps and after the last step of Simulation::run, once the step is past
//   kGuardSettleSteps:
//     translational / rotational temperature in [kTemperatureLow, kTemperatureHigh] x T_eq, for a
//       temperature with at least kTemperatureMinDof degrees of freedom;
//     omega dt <= kOmegaDtMax for the stiffest pair in the neighbour list (see ContactScan).
//
// The guards only read the state: they never change a bit of the trajectory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "force/pair_forces.h"
#include "integrate/integrator.h"
#include "math/error.h"
#include "model/params.h"
#include "model/recommended_dt.h"
#include "model/system.h"
#include "neighbor/verlet_list.h"
#include "parallel/thread_pool.h"

namespace fpk {

constexpr uint64_t kGuardEvery = 10;
// No temperature or time-step guard before this step: the start-up relaxation of an overlapping start and a
// dense start's first expansion swing the temperature (measured 0.13 to 2.7 T_eq before step 1000).
constexpr uint64_t kGuardSettleSteps = 1000;
// A runaway detector. With the compression protocol (sim/compression.h, on for lattice starts) every hard case
// and test scene stays within 0.27 to 2.1 T_eq after step 1000 (docs/hard-cases.md), while an unstable
// integration heats by orders of magnitude within a few hundred steps, and a lattice start compressed without
// the ramp ('compression = off') runs at 10-90 T_eq and is stopped with the remedy. With 30 degrees of
// freedom, an equilibrium sample lies outside 0.1 to 5 T_eq with probability below 1e-10 per check.
constexpr double kTemperatureHigh = 5.0;      // x T_eq
constexpr double kTemperatureLow = 0.1;       // x T_eq
constexpr int kTemperatureMinDof = 30;        // fewer degrees of freedom: fluctuations too large to judge
// Velocity Verlet's linear stability limit: beyond it the integration of the stiffest contact is unstable.
// Not lowered with the compression protocol: at dt = 0.005 runs peak at 0.56 (hard cases), but the dt sweep
// (docs/performance.md) has NO_SQUISH accurate at dt = 0.02-0.03 with peaks of 1.0-1.4 and more, and its first
// unstable run at omega dt = 2.23; a lower limit would stop runs that are right.
constexpr double kOmegaDtMax = 2.0;

// The closest pair of each pair of sphere types among the neighbour-list pairs inside their cutoff.
// Because phi = eps (sigma/r)^n is convex and steepening, the largest conservative force and the largest
// stiffness k = d2phi/dr2 = n (n+1) eps sigma^n / r^(n+2) of a type pair are both at its closest pair,
// so one pass over the list that keeps the smallest r^2 per type pair is all the guard needs.
struct ContactScan {
  struct Closest {
    double r = 0.0;        // distance; 0 if the type pair has no pair inside its cutoff
    uint32_t i = 0, j = 0;  // sphere ids (i < j)
    double force = 0.0;    // |F^C| at r
    double omega = 0.0;    // sqrt(k / mu), mu the reduced mass of the two spheres
  };
  int ntypes = 0;
  std::vector<Closest> pair;  // ntypes x ntypes, symmetric; only [a][b] with a <= b filled
  size_t pairs_inside = 0;    // only from scan_contacts
  bool ids_known = true;      // false from contacts_from_minima: Closest::i, j are not known
  // The type pairs with the largest force and the largest omega (index into pair), -1 if none.
  int max_force = -1, max_omega = -1;

  const Closest* largest_force() const { return max_force < 0 ? nullptr : &pair[max_force]; }
  const Closest* stiffest() const { return max_omega < 0 ? nullptr : &pair[max_omega]; }
};

// Scans the list over the thread pool; the result is the same for any thread count (minima are exact;
// ties go to the smallest (i, j)). epsilon_scale multiplies every epsilon (the start-up relaxation's ramp).
ContactScan scan_contacts(const SphereCoords& coords, double box, const VerletList& list, const PairForces& forces,
                          const std::vector<SphereType>& types, ThreadPool& pool, double epsilon_scale = 1.0);

// The same closest distances, force and omega from the per-type-pair minima of r^2 that the pair loop keeps
// (PairOutputs::min_r2): no pass over the list, but no sphere ids either (ids_known false).
ContactScan contacts_from_minima(const std::vector<double>& min_r2, const PairForces& forces,
                                 const std::vector<SphereType>& types, double epsilon_scale = 1.0);
// True if the stiffest contact of scan is beyond the time-step guard's limit for p.dt.
bool time_step_too_large(const ContactScan& scan, const Params& p);

// Every-step guard: throws GuardError if the box side, eta or a body's position, momentum, orientation or
// angular momentum is not finite, or if the box side is not above 2 x max_cut.
void guard_state(const System& s, const Params& p, double max_cut, ThreadPool* pool = nullptr);

// guard_state for free spheres in their compact state (integrate/integrator.h), with the same message.
// known_finite: the drift that wrote the arrays found every value finite (PointBodies::drift_finite), so only
// the box and eta are checked.
void guard_point_state(const PointBodies& b, const System& s, const Params& p, double max_cut,
                       ThreadPool* pool = nullptr, bool known_finite = false);

// Periodic guards (see the top of this file). coords must be the sphere positions of s.
void guard_periodic(const System& s, const Params& p, const ContactScan& scan, const SphereCoords& coords,
                    double temperature_trans, int dof_trans, double temperature_rot, int dof_rot);

}  // namespace fpk
