// The compact state of a free-sphere scene: every body is one sphere at its centre and all bodies have the same
// q and pi (a free sphere never rotates, so they never change). A body's R and P then live in the slot arrays
// of its sphere, by slot, and a body's id is its sphere's id: no System::bodies, no body-to-sphere tables. At
// 10^6 spheres this halves the memory of the full form, and no pass reads through a permutation; the results
// are the same bits as the full form's (tests/sim/test_compact_state.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "integrate/integrator.h"
#include "math/vec3.h"
#include "model/system.h"
#include "neighbor/verlet_list.h"

namespace fpk {

class ThreadPool;

// The sphere velocities the pair loop reads, by slot.
struct SlotVelocities {
  const double *x, *y, *z;
};

class CompactSpheres {
 public:
  // Takes the bodies of s (which must allow the compact state), leaving s.bodies empty; slot j holds body j.
  // forces_by_id: the forces on the bodies, carried by id until the next force evaluation (empty: none yet).
  // velocity_is_momentum: every template's 1 / M is exactly 1, so v = 1 * P has P's bits and the pair loop
  // reads the momenta as the velocities (no velocity arrays).
  CompactSpheres(System& s, std::vector<Vec3> forces_by_id, bool velocity_is_momentum);

  size_t count() const { return id_.size(); }
  const std::vector<uint32_t>& ids() const { return id_; }  // ids()[j]: the sphere (and body) in slot j
  // Bytes its arrays hold (the forces it carries by id included).
  size_t bytes() const;

  // The full form, by id: the bodies into `bodies` (resized to count()); the forces, from the pair loop's
  // fixed-point forces by slot (fixed, times to_force) unless carried by id.
  void write_bodies(std::vector<Body>& bodies) const;
  std::vector<Vec3> forces_by_id(const std::vector<int64_t>& fixed, double to_force) const;
  // fn(body, force) for every body in id order.
  void for_each_body(const std::function<void(const Body&, const Vec3&)>& fn, const std::vector<int64_t>& fixed,
                     double to_force) const;

  // The integrator's and the guards' view; fixed is the pair loop's force array (it may be resized between views).
  PointBodies view(std::vector<int64_t>& fixed, double to_force);
  // sum P^2 / M over the bodies (integrator.h: the same bits as over the full form's bodies).
  double kinetic_x2(const System& s, double kT, ThreadPool* pool) const;
  // The sphere positions, types, body numbers and ids for the neighbour list and the pair loop.
  SphereCoords coords() const;
  SlotVelocities velocities() const;
  // v = P / M for every slot, before a force evaluation (nothing to do when v is P).
  void update_velocities(const std::vector<double>& inv_mass, ThreadPool* pool);
  // The slots in a new order (slot_order.h).
  void reorder(const std::vector<uint32_t>& order, ThreadPool* pool);

  // The slots are about to move (a thread change rebuilds the list): from here on the forces are carried by id,
  // if they are not already and the pair loop has computed some.
  void carry_forces_by_id(const std::vector<int64_t>& fixed, double to_force);
  // The pair loop has just filled `fixed`: the forces carried by id are out of date.
  void forces_evaluated();

  // What the velocity Verlet passes of one step found (PointBodies::drift_finite, PointBodies::forces_cleared):
  // valid for that step's force evaluation only, so each is read once (take_) and forgotten at the step's end.
  bool take_drift_finite();
  bool take_forces_cleared();
  void forget_step_findings() { drift_finite_ = forces_cleared_ = false; }

 private:
  PointBodies read_view(const std::vector<int64_t>& fixed, double to_force) const;

  std::vector<double> x_, y_, z_, px_, py_, pz_;
  std::vector<double> vx_, vy_, vz_;  // empty when v is P
  std::vector<int32_t> type_, templ_;
  std::vector<uint32_t> id_;  // also each slot's body number (coords())
  Quat q_, pi_;
  bool velocity_is_momentum_;
  std::vector<Vec3> saved_force_;  // forces by id while the pair loop's do not hold them (PointBodies)
  bool drift_finite_ = false;
  bool forces_cleared_ = false;
};

}  // namespace fpk
