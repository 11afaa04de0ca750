// A simulation: the state, its parameters and the machinery that advances it
// (neighbour list, pair forces, integrator, threads). This is the one object the
// C ABI and the CLI drive.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "force/pair_forces.h"
#include "integrate/integrator.h"
#include "math/fixed_point.h"
#include "model/observables.h"
#include "model/params.h"
#include "model/system.h"
#include "neighbor/verlet_list.h"
#include "parallel/thread_pool.h"
#include "sim/compact_spheres.h"
#include "sim/compression.h"
#include "sim/guards.h"
#include "sim/relaxation.h"
#include "sim/skin_tuner.h"

namespace fpk {

// Wall time spent in each phase of the steps run so far (seconds, steady clock). "Loads" is the
// sphere update before the pair loop and the reduction to body forces and torques after it.
struct PhaseTimes {
  double neighbour = 0.0;  // rebuild checks and Verlet-list builds
  double pair = 0.0;       // the pair loop (conservative, dissipative and random forces, virial)
  double loads = 0.0;      // sphere positions and velocities from the bodies, forces and torques back
  double guards = 0.0;     // the periodic guard checks (sim/guards.h)
  double total = 0.0;      // whole steps; total - the others is the integrator
};

class Simulation {
 public:
  // Validates everything; throws fpk::Error naming the bad field.
  Simulation(System system, Params params);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Runs steps; the guards (sim/guards.h) run every kGuardEvery steps and after the last one.
  // progress(step) is called every progress_every steps and may return false to stop early.
  // Returns the number of steps done.
  uint64_t run(uint64_t steps, const std::function<bool(uint64_t)>& progress = {}, uint64_t progress_every = 0);
  // One step. The first step of a fresh start (step 0) first calls relax_start().
  void step();

  // Relaxes an overlapping start (sim/relaxation.h); only at step 0 and only once (later calls return the
  // report). A fresh Simulation examines its start when it is built; if it overlaps, the forces of step 0
  // (loads(), the pressure) are only computed after the relaxation. The CLI calls this before its first
  // output to print the report; step() calls it otherwise.
  const RelaxationReport& relax_start();
  const RelaxationReport& start_relaxation() const { return relax_; }
  bool start_relaxation_pending() const { return relax_pending_; }

  // The compression protocol (sim/compression.h): planned at the first step of a fresh run; this plans it
  // now (after the start-up relaxation) if it is not yet, so that the CLI can report it before running.
  const CompressionPlan& plan_compression_now();
  const CompressionPlan& compression() const { return compression_; }

  // The closest pair of each type pair in the current neighbour list (what the time-step guard uses).
  ContactScan contact_scan() const;
  // The same distances, forces and omegas from the minima the pair loop kept at the last force evaluation
  // (no pass over the list; no sphere ids).
  ContactScan contacts_at_last_forces() const;
  // fpk::recommended_dt for this simulation's system and parameters.
  double recommended_dt() const;

  // The state. A free-sphere scene keeps its bodies in a compact form (see compact_ below); then this builds
  // System::bodies, in id order, on each call after a step, and the next step drops them again: keep the
  // reference, not a copy of the bodies across steps. Not thread-safe (no Simulation call is).
  const System& system() const;
  size_t body_count() const { return body_count_; }
  size_t sphere_count() const { return slot_ids().size(); }
  // True while the bodies are held in the compact state of free spheres (see compact_ below).
  bool compact_state() const { return compact_.has_value(); }
  // Bytes the state arrays hold between steps: bodies, slot arrays, the forces (the first thread's sums) - not the
  // neighbour list, the other threads' force buffers, or the bodies system() builds for a compact state.
  size_t state_bytes() const;
  const Params& params() const { return par_; }
  Observables observables() const;
  uint64_t state_hash() const;

  double cutoff(int type_a, int type_b) const { return forces_.coeff(type_a, type_b).r_cut; }
  double bh_diameter_of(int type) const;
  const FixedPointScale& fixed_point_scale() const { return scale_; }
  const VerletList& neighbour_list() const { return list_; }
  // Forces and torques on the bodies at the last force evaluation, by body id (built on demand, like system()).
  const BodyLoads& loads() const;
  // Fixed-point forces on the sphere slots at the last force evaluation; slot_ids()[k] is the sphere in slot k.
  const PairOutputs& sphere_forces() const { return out_; }
  const std::vector<uint32_t>& slot_ids() const { return compact_ ? compact_->ids() : slot_id_; }

  const PhaseTimes& phase_times() const { return times_; }
  // With skin = auto, the tuner (its choice and trials); nullptr for a fixed skin.
  const SkinTuner* skin_tuner() const { return skin_tuner_.get(); }

  // Changing the thread count never changes results.
  void set_threads(int threads);

  // Versioned, checksummed binary checkpoint, written to path.tmp then renamed.
  void save_checkpoint(const std::string& path) const;
  // A restart continues bitwise-identically. threads > 0 overrides the saved thread count.
  static std::unique_ptr<Simulation> load_checkpoint(const std::string& path, int threads = 0);

 private:
  Simulation(System system, Params params, const BodyLoads* restored);
  void validate() const;
  void count_bodies();         // what the bodies are made of: the types in use, bodies per template
  void configure_machinery();  // cutoffs, fixed-point scale, pair forces, neighbour list, threads
  void configure_slots(bool allow_compact);  // the slot arrays from sys_.bodies, in id order
  void expand();               // compact -> sys_.bodies and the full slot arrays (for the start-up relaxation)
  PointBodies points();        // the compact state's view, with the pair loop's forces
  // Calls fn(body, force, torque) for every body in id order, in either form of the state.
  void for_each_body(const std::function<void(const Body&, const Vec3&, const Vec3&)>& fn) const;
  std::vector<Vec3> point_forces_by_id() const;
  void update_spheres(const System& s);
  void compute_loads(const System& s, BodyLoads& loads);
  void compute_loads_with(const System& s, BodyLoads& loads, PairForces& forces, uint64_t seed);
  void check_guards();
  bool examine_start();  // scans the start; true if a relaxation is due (then relax_pending_)
  SphereCoords coords() const;
  void rebuild_neighbours(double box);  // sorts the slots by cell, then builds the Verlet list

  mutable System sys_;  // mutable: system() materialises the compact state's bodies into it
  Params par_;
  FixedPointScale scale_;
  std::unique_ptr<ThreadPool> pool_;
  VerletList list_;
  PairForces forces_;
  PairOutputs out_;
  BodyLoads loads_;  // compact: only the virial and energy (the forces are out_'s, or carried by compact_)
  mutable BodyLoads loads_view_;  // loads() of the compact state
  double kinetic_x2() const;  // sum P^2 / M over the bodies, in either form of the state
  double last_pressure_ = 0.0;
  RelaxationReport relax_;
  CompressionPlan compression_;  // sim/compression.cpp; in the checkpoint
  Params step_par_;              // par_ with the ramped target pressure, while the ramp runs
  PhaseTimes times_;
  std::unique_ptr<SkinTuner> skin_tuner_;  // skin = auto: chooses the list's skin by timing steps
  KineticCache kinetic_cache_;
  bool relax_pending_ = false;  // the start overlaps: loads are computed after the relaxation

  // The full form: sys_.bodies and the sphere slot arrays (empty in the compact state, which has its own).
  // Sphere ids run in body order (body_first_); the id keys the pair noise and names spheres in messages.
  // The per-sphere arrays below are indexed by slot, kept in cell order (rebuild_neighbours()) so that
  // neighbours are near each other in memory: slot_id_[slot] is the id, slot_of_[id] the slot.
  std::vector<uint32_t> body_first_;
  std::vector<double> inv_mass_;  // 1 / M per template
  std::vector<uint32_t> slot_id_, slot_of_;
  std::vector<int32_t> sphere_body_, sphere_type_;
  std::vector<double> x_, y_, z_, ox_, oy_, oz_, vx_, vy_, vz_;
  bool point_bodies_ = false;  // every body is a single sphere at its centre (the offsets stay zero)

  // The compact state of a free-sphere scene (sim/compact_spheres.h), while the bodies are held in it: then
  // sys_.bodies is empty (but for system()) and so are the full form's arrays above; the integrator reads the
  // forces from out_ (advance_points).
  std::optional<CompactSpheres> compact_;
  bool compactable_ = false;          // the scene's bodies allow the compact state
  bool velocity_is_momentum_ = false; // compactable and every template's 1 / M is exactly 1 (CompactSpheres)

  std::vector<char> used_types_;          // some body has a sphere of this type
  std::vector<long long> template_count_; // bodies per template
  size_t body_count_ = 0;
  int rot_dof_ = 0;                       // rotational degrees of freedom of all bodies
  bool rigid_offsets_ = true;  // some body rotates, so some sphere may sit off its centre (the virial needs them)
};

}  // namespace fpk
