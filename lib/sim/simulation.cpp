#include "sim/simulation.h"

#include <chrono>
#include <cstring>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "integrate/exact_sum.h"
#include "integrate/rigid_rotation.h"
#include "io/hash.h"
#include "math/error.h"
#include "model/reduced_pressure.h"
#include "model/sizes.h"
#include "parallel/thread_pool.h"
#include "sim/slot_order.h"

namespace fpk {

namespace {

constexpr size_t kPrefetchAhead = 16;  // slots or bodies ahead, in the passes that read through a permutation

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const Quat& q) { return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); }

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(what);
}

int pair_exponent(const Params& p, int a, int b) {
  for (const ExponentOverride& o : p.n_overrides)
    if ((o.type_a == a && o.type_b == b) || (o.type_a == b && o.type_b == a)) return o.n;
  return p.n;
}

}  // namespace

Simulation::Simulation(System system, Params params) : Simulation(std::move(system), std::move(params), nullptr) {}

Simulation::Simulation(System system, Params params, const BodyLoads* restored)
    : sys_(std::move(system)), par_(std::move(params)) {
  validate();
  count_bodies();
  configure_machinery();
  if (restored) loads_ = *restored;  // (the compact state carries the forces by id)
  configure_slots(/*allow_compact=*/true);  // before the list allocates: the bodies are gone by then
  update_spheres(sys_);
  rebuild_neighbours(sys_.box);
  const bool relax_due = !restored && sys_.step == 0 && examine_start();
  if (relax_due && compact_) expand();  // the start-up relaxation runs on the full form
  const bool deep_overlap = relax_due && relax_.force_before * scale_.force_unit >= scale_.max_pair_force &&
                            relax_.force_before * kRelaxMinScale <= kRelaxStartForce;
  if (restored) {
    // the forces came with the state
  } else if (deep_overlap) {
    // The start overlaps so deeply that its forces do not fit the fixed point, but a relaxation can
    // resolve it: relax_start() computes the forces after it. (Shallower overlaps get their forces here
    // as always and are relaxed at the first step; deeper ones throw the overflow error here.)
    loads_.force.assign(sys_.bodies.size(), Vec3());
    loads_.torque.assign(sys_.bodies.size(), Vec3());
  } else if (par_.integrator == Integrator::NoSquishVerlet) {
    compute_loads(sys_, loads_);
  } else if (!compact_) {  // the compact state reads no forces before the leapfrog computes them
    loads_.force.assign(sys_.bodies.size(), Vec3());
    loads_.torque.assign(sys_.bodies.size(), Vec3());
  }
  last_pressure_ = (kinetic_x2() + loads_.virial) / (3.0 * sys_.volume());
}

double Simulation::kinetic_x2() const {
  return compact_ ? compact_->kinetic_x2(sys_, par_.kT, nullptr) : translational_kinetic_x2(sys_, par_.kT);
}

Simulation::~Simulation() = default;

void Simulation::validate() const {
  const Params& p = par_;
  require(p.n >= 6 && p.n <= 400, "parameter n: repulsion exponent must be an integer in 6..400, got " + std::to_string(p.n));
  for (const ExponentOverride& o : p.n_overrides) {
    require(o.n >= 6 && o.n <= 400, "parameter n override: exponent must be in 6..400, got " + std::to_string(o.n));
    require(o.type_a >= 0 && o.type_b >= 0 && o.type_a < (int)sys_.types.size() && o.type_b < (int)sys_.types.size(),
            "parameter n override: unknown sphere type index");
  }
  require(std::isfinite(p.kT) && p.kT > 0.0, "parameter kT: must be finite and > 0");
  require(std::isfinite(p.kappa) && p.kappa >= 0.0, "parameter kappa: must be finite and >= 0");
  require(std::isfinite(p.dt) && p.dt > 0.0, "parameter dt: must be finite and > 0");
  require(p.skin == kAutoSkin || (std::isfinite(p.skin) && p.skin >= 0.0), "parameter skin: must be finite and >= 0, or auto");
  require(thread_count_problem(p.threads).empty(), "parameter threads: " + thread_count_problem(p.threads));
  require(std::isfinite(p.r_cut) && p.r_cut >= 0.0, "parameter r_cut: must be finite and >= 0 (0 = automatic)");
  require(p.compression == CompressionMode::Off || p.compression == CompressionMode::Auto ||
              p.compression == CompressionMode::Ramp, "parameter compression: unknown mode");
  if (p.constant_pressure) {
    require(std::isfinite(p.pressure) && p.pressure > 0.0, "parameter pressure: must be finite and > 0 at constant pressure");
    require(std::isfinite(p.tau_p) && p.tau_p > 0.0, "parameter tau_p: must be finite and > 0");
  }
  require(!sys_.types.empty(), "system: no sphere types");
  for (size_t t = 0; t < sys_.types.size(); ++t) {
    const SphereType& ty = sys_.types[t];
    const std::string where = "sphere type " + std::to_string(t) + " ('" + ty.name + "'): ";
    require(std::isfinite(ty.sigma) && ty.sigma > 0.0, where + "sigma must be finite and > 0");
    require(std::isfinite(ty.epsilon) && ty.epsilon > 0.0, where + "epsilon must be finite and > 0");
    require(std::isfinite(ty.mass) && ty.mass > 0.0, where + "mass must be finite and > 0");
  }
  require(!sys_.bodies.empty(), "system: no bodies");
  require(std::isfinite(sys_.box) && sys_.box > 0.0, "system: box side must be finite and > 0");
  require(std::isfinite(sys_.eta), "system: barostat eta must be finite");
  for (size_t i = 0; i < sys_.bodies.size(); ++i) {
    const Body& b = sys_.bodies[i];
    const std::string where = "body " + std::to_string(i) + ": ";
    require(b.templ >= 0 && b.templ < (int)sys_.templates.size(), where + "unknown template index " + std::to_string(b.templ));
    require(finite(b.R) && finite(b.P) && finite(b.q) && finite(b.pi), where + "position, momentum or orientation is not finite");
    require(std::fabs(norm(b.q) - 1.0) < 1e-6, where + "orientation quaternion is not normalised");
  }
  // The AVX-512 pair pass gathers by signed 32-bit slot index.
  require(sys_.sphere_count() < (1ull << 31), "system: more than 2^31 spheres");
}

double Simulation::bh_diameter_of(int type) const {
  const SphereType& t = sys_.types[type];
  return bh_diameter(t.sigma, t.epsilon, pair_exponent(par_, type, type), par_.kT);
}

void Simulation::count_bodies() {
  const int nt = static_cast<int>(sys_.types.size());
  used_types_.assign(nt, 0);
  template_count_.assign(sys_.templates.size(), 0);
  rot_dof_ = 0;
  point_bodies_ = true;
  rigid_offsets_ = false;
  for (const Body& b : sys_.bodies) {
    const BodyTemplate& t = sys_.templates[b.templ];
    ++template_count_[b.templ];
    for (int ty : t.sphere_types) used_types_[ty] = 1;
    if (t.rotates()) rot_dof_ += t.rotational_dof();
    point_bodies_ = point_bodies_ && !t.rotates() && t.positions.size() == 1;
    rigid_offsets_ = rigid_offsets_ || t.rotates();  // only a rotating body's spheres sit off its centre
  }
  body_count_ = sys_.bodies.size();
  inv_mass_.resize(sys_.templates.size());
  for (size_t k = 0; k < inv_mass_.size(); ++k) inv_mass_[k] = 1.0 / sys_.templates[k].mass;

  // The compact state keeps one q and pi for all bodies: it needs them all equal, to the bit.
  auto same_bits = [](const Quat& a, const Quat& b) { return std::memcmp(&a, &b, sizeof(Quat)) == 0; };
  compactable_ = point_bodies_;
  for (const Body& b : sys_.bodies)
    compactable_ = compactable_ && same_bits(b.q, sys_.bodies[0].q) && same_bits(b.pi, sys_.bodies[0].pi);
  velocity_is_momentum_ = compactable_;
  for (size_t k = 0; k < inv_mass_.size(); ++k)
    velocity_is_momentum_ = velocity_is_momentum_ && (template_count_[k] == 0 || inv_mass_[k] == 1.0);
}

void Simulation::configure_machinery() {
  const int nt = static_cast<int>(sys_.types.size());
  const std::vector<char>& used = used_types_;

  double d_max = 0.0, l_min = std::numeric_limits<double>::infinity();
  for (int t = 0; t < nt; ++t) {
    if (!used[t]) continue;
    d_max = std::max(d_max, bh_diameter_of(t));
    const SphereType& ty = sys_.types[t];
    l_min = std::min(l_min, contact_length(ty.sigma, ty.epsilon, pair_exponent(par_, t, t), par_.kT));
  }
  scale_ = FixedPointScale::make(par_.kT, l_min);

  std::vector<PairCoeff> coeff(nt * nt);
  std::vector<double> cut(nt * nt);
  for (int a = 0; a < nt; ++a)
    for (int b = 0; b < nt; ++b) {
      PairCoeff& c = coeff[a * nt + b];
      c.sigma = 0.5 * (sys_.types[a].sigma + sys_.types[b].sigma);
      c.epsilon = std::sqrt(sys_.types[a].epsilon * sys_.types[b].epsilon);
      c.n = pair_exponent(par_, a, b);
      if (par_.cutoff_mode == CutoffMode::PerPair)
        c.r_cut = 2.0 * bh_diameter(c.sigma, c.epsilon, c.n, par_.kT);
      else
        c.r_cut = par_.r_cut > 0.0 ? par_.r_cut : 2.0 * d_max;
      c.r_cut2 = c.r_cut * c.r_cut;
      c.inv_r_cut = 1.0 / c.r_cut;
      // A type no body uses has no pairs: its cutoff must not size the list's cells or the box's bound.
      cut[a * nt + b] = used[a] && used[b] ? c.r_cut : 0.0;
    }
  if (par_.skin == kAutoSkin) {  // candidates in units of the smallest contact length (the force unit's)
    std::vector<double> candidates;
    for (double c : skin_candidates_in_contact_lengths()) candidates.push_back(c * l_min);
    skin_tuner_ = std::make_unique<SkinTuner>(candidates, kSkinTrialSteps, sys_.box * sys_.box * sys_.box);
  }
  list_.configure(cut, nt, skin_tuner_ ? skin_tuner_->skin() : par_.skin);
  require(sys_.box > 2.0 * list_.max_cut(),
          "system: box side " + std::to_string(sys_.box) + " must exceed twice the largest cutoff " +
              std::to_string(list_.max_cut()) + " (minimum image)");
  pool_ = std::make_unique<ThreadPool>(par_.threads);
  // The pair loop's shares are the pool's threads: one count, read once.
  forces_.configure(coeff, nt, par_.kappa, par_.kT, par_.dt, scale_, par_.compute_energy, pool_->size());
}

namespace {

template <class T>
void release(std::vector<T>& v) { std::vector<T>().swap(v); }

}  // namespace

void Simulation::configure_slots(bool allow_compact) {
  if (allow_compact && compactable_) {
    compact_.emplace(sys_, std::move(loads_.force), velocity_is_momentum_);  // it takes the bodies
    release(loads_.force);
    release(loads_.torque);
    for (std::vector<double>* v : {&x_, &y_, &z_, &ox_, &oy_, &oz_, &vx_, &vy_, &vz_}) release(*v);
    for (std::vector<int32_t>* v : {&sphere_body_, &sphere_type_}) release(*v);
    for (std::vector<uint32_t>* v : {&slot_id_, &slot_of_, &body_first_}) release(*v);
    return;
  }
  compact_.reset();
  sphere_body_.clear();
  sphere_type_.clear();
  body_first_.clear();
  for (size_t i = 0; i < sys_.bodies.size(); ++i) {
    body_first_.push_back(static_cast<uint32_t>(sphere_body_.size()));
    for (int ty : sys_.templates[sys_.bodies[i].templ].sphere_types) {
      sphere_body_.push_back(static_cast<int32_t>(i));
      sphere_type_.push_back(ty);
    }
  }
  body_first_.push_back(static_cast<uint32_t>(sphere_body_.size()));
  const size_t n = sphere_body_.size();
  slot_id_.resize(n);
  slot_of_.resize(n);
  for (size_t i = 0; i < n; ++i) slot_id_[i] = slot_of_[i] = static_cast<uint32_t>(i);
  for (std::vector<double>* v : {&x_, &y_, &z_, &vx_, &vy_, &vz_}) v->assign(n, 0.0);
  for (std::vector<double>* v : {&ox_, &oy_, &oz_}) {  // all zero unless some body rotates: not stored then
    v->assign(rigid_offsets_ ? n : 0, 0.0);
    v->shrink_to_fit();
  }
}

void Simulation::set_threads(int threads) {
  require(thread_count_problem(threads).empty(), "threads: " + thread_count_problem(threads));
  par_.threads = threads;
  // The compact state's forces are by slot, and the rebuild below moves the slots: carry them by id.
  if (compact_) compact_->carry_forces_by_id(out_.f, scale_.fixed_to_force);
  configure_machinery();
  update_spheres(sys_);
  rebuild_neighbours(sys_.box);
}

void Simulation::expand() {
  std::vector<Vec3> force = point_forces_by_id();
  system();  // materialises sys_.bodies
  configure_slots(/*allow_compact=*/false);
  loads_.force = std::move(force);
  loads_.torque.clear();
  update_spheres(sys_);
  rebuild_neighbours(sys_.box);
}

PointBodies Simulation::points() { return compact_->view(out_.f, scale_.fixed_to_force); }

void Simulation::for_each_body(const std::function<void(const Body&, const Vec3&, const Vec3&)>& fn) const {
  if (compact_) {
    compact_->for_each_body([&](const Body& b, const Vec3& force) { fn(b, force, Vec3()); }, out_.f,
                            scale_.fixed_to_force);
    return;
  }
  for (size_t i = 0; i < sys_.bodies.size(); ++i)
    fn(sys_.bodies[i], i < loads_.force.size() ? loads_.force[i] : Vec3(), loads_.torque_of(i));
}

std::vector<Vec3> Simulation::point_forces_by_id() const {
  return compact_->forces_by_id(out_.f, scale_.fixed_to_force);
}

const System& Simulation::system() const {
  if (compact_ && sys_.bodies.size() != body_count_) compact_->write_bodies(sys_.bodies);
  return sys_;
}

size_t Simulation::state_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  // (not the bodies system() builds for a compact state: they go at the next step)
  size_t total = (compact_ ? compact_->bytes() : bytes(sys_.bodies)) + bytes(loads_.force) + bytes(loads_.torque) +
                 bytes(out_.f);
  for (const std::vector<double>* v : {&x_, &y_, &z_, &vx_, &vy_, &vz_, &ox_, &oy_, &oz_}) total += bytes(*v);
  for (const std::vector<int32_t>* v : {&sphere_body_, &sphere_type_}) total += bytes(*v);
  for (const std::vector<uint32_t>* v : {&slot_id_, &slot_of_, &body_first_}) total += bytes(*v);
  return total;
}

const BodyLoads& Simulation::loads() const {
  if (!compact_) return loads_;
  loads_view_.force = point_forces_by_id();
  loads_view_.torque.clear();
  loads_view_.virial = loads_.virial;
  loads_view_.energy = loads_.energy;
  return loads_view_;
}

void Simulation::update_spheres(const System& s) {
  if (compact_) {  // the positions are the slot arrays themselves
    compact_->update_velocities(inv_mass_, pool_.get());
    return;
  }
  if (point_bodies_) {
    // Every body is one sphere at its centre: walk the slots (each thread writes its own contiguous range;
    // the offsets stay zero), reading the bodies where they are.
    parallel_ranges(pool_.get(), x_.size(), [&](size_t lo, size_t hi) {
      for (size_t j = lo; j < hi; ++j) {
        // The slots are in cell order, the bodies in id order: the reads jump. Asking for the body a few slots
        // ahead keeps several misses in flight (10^6 spheres: the bodies are far beyond the caches).
        if (j + kPrefetchAhead < hi) __builtin_prefetch(&s.bodies[sphere_body_[j + kPrefetchAhead]]);
        const Body& b = s.bodies[sphere_body_[j]];
        const double inv_m = inv_mass_[b.templ];
        x_[j] = b.R.x; y_[j] = b.R.y; z_[j] = b.R.z;
        vx_[j] = inv_m * b.P.x; vy_[j] = inv_m * b.P.y; vz_[j] = inv_m * b.P.z;
      }
    });
    return;
  }
  pool_->run([&](int t) {
    const size_t nb = s.bodies.size();
    const size_t lo = nb * t / pool_->size(), hi = nb * (t + 1) / pool_->size();
    for (size_t i = lo; i < hi; ++i) {
      const Body& b = s.bodies[i];
      const BodyTemplate& tp = s.templates[b.templ];
      const Vec3 v = (1.0 / tp.mass) * b.P;
      const size_t first = body_first_[i];
      if (!tp.rotates()) {
        for (size_t k = 0; k < tp.positions.size(); ++k) {
          const size_t j = slot_of_[first + k];
          x_[j] = b.R.x; y_[j] = b.R.y; z_[j] = b.R.z;
          if (rigid_offsets_) ox_[j] = oy_[j] = oz_[j] = 0.0;
          vx_[j] = v.x; vy_[j] = v.y; vz_[j] = v.z;
        }
        continue;
      }
      const Mat3 a = rotation(b.q);
      const Vec3 omega = a * angular_velocity(body_angular_momentum(b), tp.inertia);
      for (size_t k = 0; k < tp.positions.size(); ++k) {
        const size_t j = slot_of_[first + k];
        const Vec3 d = a * tp.positions[k];
        const Vec3 vj = v + cross(omega, d);
        ox_[j] = d.x; oy_[j] = d.y; oz_[j] = d.z;
        x_[j] = b.R.x + d.x; y_[j] = b.R.y + d.y; z_[j] = b.R.z + d.z;
        vx_[j] = vj.x; vy_[j] = vj.y; vz_[j] = vj.z;
      }
    }
  });
}

void Simulation::compute_loads(const System& s, BodyLoads& loads) { compute_loads_with(s, loads, forces_, par_.seed); }

SphereCoords Simulation::coords() const {
  if (compact_) return compact_->coords();
  return {x_.data(), y_.data(), z_.data(), sphere_body_.data(), sphere_type_.data(), x_.size(), slot_id_.data()};
}

void Simulation::rebuild_neighbours(double box) {
  // Sorting never changes a result (integer force sums, noise keyed by sphere id); it only puts the spheres
  // a pair loop visits together next to each other in memory.
  {  // the sort's scratch arrays are gone before the list build allocates its own
    std::vector<uint32_t> order;
    list_.spatial_order(coords(), box, order, pool_.get());
    if (compact_) {
      compact_->reorder(order, pool_.get());
    } else {
      const size_t n = order.size();
      std::vector<double> tmp;
      for (std::vector<double>* v : {&x_, &y_, &z_, &vx_, &vy_, &vz_, &ox_, &oy_, &oz_})
        if (v->size() == n) reorder_slots(*v, order, tmp, pool_.get());  // (no offsets when no body rotates)
      std::vector<int32_t> itmp;
      for (std::vector<int32_t>* v : {&sphere_body_, &sphere_type_}) reorder_slots(*v, order, itmp, pool_.get());
      std::vector<uint32_t> ids;
      reorder_slots(slot_id_, order, ids, pool_.get());
      parallel_ranges(pool_.get(), n, [&](size_t lo, size_t hi) {
        for (size_t k = lo; k < hi; ++k) slot_of_[slot_id_[k]] = static_cast<uint32_t>(k);
      });
    }
  }
  list_.build(coords(), box, pool_.get());
}

void Simulation::compute_loads_with(const System& s, BodyLoads& loads, PairForces& forces, uint64_t seed) {
  if (par_.guards) {  // before the neighbour list sees a non-finite position
    if (compact_) guard_point_state(points(), s, par_, list_.max_cut(), pool_.get(), compact_->take_drift_finite());
    else guard_state(s, par_, list_.max_cut(), pool_.get());
  } else if (!(s.box > 2.0 * list_.max_cut())) {  // the message is only built when it is needed
    throw GuardError("step " + std::to_string(s.step) + ": the box (side " + std::to_string(s.box) +
                     ") has shrunk below twice the largest cutoff " + std::to_string(list_.max_cut()) +
                     "; use a larger tau_p or more bodies");
  }
  auto t0 = std::chrono::steady_clock::now();
  update_spheres(s);
  times_.loads += seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  if (list_.needs_rebuild(coords(), s.box, pool_.get())) rebuild_neighbours(s.box);
  const SphereCoords coords = this->coords();
  times_.neighbour += seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const SlotVelocities v = compact_ ? compact_->velocities() : SlotVelocities{vx_.data(), vy_.data(), vz_.data()};
  PairInputs in{coords, ox_.data(), oy_.data(), oz_.data(), v.x, v.y, v.z, rigid_offsets_,
                s.box, s.step, seed, compact_ && compact_->take_forces_cleared()};
  forces.compute(in, list_, *pool_, out_);
  pool_->prefer_split(forces.thread_bounds());  // the passes over the spheres follow the pair loop's threads
  times_.pair += seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  loads.virial = static_cast<double>(out_.virial) * scale_.fixed_to_energy;
  loads.energy = par_.compute_energy ? static_cast<double>(out_.energy) * scale_.fixed_to_energy
                                     : std::numeric_limits<double>::quiet_NaN();
  if (compact_) {  // the integrator reads the forces from out_ (PointBodies)
    compact_->forces_evaluated();
    return;
  }

  const size_t nb = s.bodies.size();
  loads.force.resize(nb);
  loads.torque.resize(rigid_offsets_ ? nb : 0);  // no body rotates: every torque is zero, none is stored
  const double to_force = scale_.fixed_to_force;
  if (point_bodies_) {  // body i is sphere i, at its centre: the force is its sphere's, the torque zero
    parallel_ranges(pool_.get(), nb, [&](size_t lo, size_t hi) {
      for (size_t i = lo; i < hi; ++i) {
        if (i + kPrefetchAhead < hi) __builtin_prefetch(&out_.f[3 * size_t{slot_of_[i + kPrefetchAhead]}]);
        const uint32_t j = slot_of_[i];
        loads.force[i] = Vec3(static_cast<double>(out_.fx(j)) * to_force, static_cast<double>(out_.fy(j)) * to_force,
                              static_cast<double>(out_.fz(j)) * to_force);
      }
    });
  } else {
    pool_->run([&](int t) {
      const size_t lo = nb * t / pool_->size(), hi = nb * (t + 1) / pool_->size();
      for (size_t i = lo; i < hi; ++i) {
        int128 sx = 0, sy = 0, sz = 0;
        Vec3 torque;  // zero for a body that does not rotate (its spheres sit at its centre)
        const bool rotates = s.templates[s.bodies[i].templ].rotates();
        for (uint32_t id = body_first_[i]; id < body_first_[i + 1]; ++id) {
          const uint32_t j = slot_of_[id];
          sx += out_.fx(j);
          sy += out_.fy(j);
          sz += out_.fz(j);
          if (!rotates) continue;
          const Vec3 f(static_cast<double>(out_.fx(j)) * to_force, static_cast<double>(out_.fy(j)) * to_force,
                       static_cast<double>(out_.fz(j)) * to_force);
          torque += cross(Vec3(ox_[j], oy_[j], oz_[j]), f);
        }
        loads.force[i] = Vec3(static_cast<double>(sx) * to_force, static_cast<double>(sy) * to_force,
                              static_cast<double>(sz) * to_force);
        if (rigid_offsets_) loads.torque[i] = torque;
      }
    });
  }
  times_.loads += seconds_since(t0);
}

void Simulation::step() {
  if (sys_.step == 0 && (!relax_.examined || relax_pending_)) relax_start();
  if (!compression_.planned) plan_compression_now();
  if (compact_) {  // the bodies system() or loads() built are out of date after this step
    release(sys_.bodies);
    release(loads_view_.force);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Params& p = step_params(par_, compression_, sys_.step, step_par_);
  const LoadsFunction loads_fn = [this](const System& s, BodyLoads& l) { compute_loads(s, l); };
  struct ForgetFindings {  // the passes' findings are for this step's force evaluation only, also if it throws
    CompactSpheres* compact;
    ~ForgetFindings() {
      if (compact) compact->forget_step_findings();
    }
  } forget{compact_ ? &*compact_ : nullptr};
  if (compact_) compact_->forget_step_findings();
  last_pressure_ = compact_ ? advance_points(sys_, [this] { return points(); }, p, loads_, loads_fn, pool_.get(), &kinetic_cache_)
                            : advance(sys_, p, loads_, loads_fn, pool_.get(), &kinetic_cache_);
  if (par_.guards && sys_.step % kGuardEvery == 0 && sys_.step > kGuardSettleSteps) {
    const auto tg = std::chrono::steady_clock::now();
    check_guards();
    times_.guards += seconds_since(tg);
  }
  const double seconds = seconds_since(t0);
  times_.total += seconds;
  if (skin_tuner_) list_.set_skin(skin_tuner_->after_step(seconds, sys_.box * sys_.box * sys_.box));
}

uint64_t Simulation::run(uint64_t steps, const std::function<bool(uint64_t)>& progress, uint64_t progress_every) {
  uint64_t done = steps;
  for (uint64_t k = 0; k < steps; ++k) {
    step();
    if (progress && progress_every > 0 && (k + 1) % progress_every == 0 && !progress(sys_.step)) {
      done = k + 1;
      break;
    }
  }
  if (done > 0 && par_.guards && sys_.step % kGuardEvery != 0 && sys_.step > kGuardSettleSteps)
    check_guards();  // the last step
  return done;
}

ContactScan Simulation::contact_scan() const {
  return scan_contacts(coords(), sys_.box, list_, forces_, sys_.types, *pool_);
}

ContactScan Simulation::contacts_at_last_forces() const {
  return contacts_from_minima(out_.min_r2, forces_, sys_.types);
}

double Simulation::recommended_dt() const { return fpk::recommended_dt(sys_, par_); }

void Simulation::check_guards() {
  // The pair loop's minima are enough to judge; only a failing check walks the list to name the spheres.
  ContactScan scan = contacts_at_last_forces();
  if (out_.min_r2.empty() || time_step_too_large(scan, par_)) scan = contact_scan();
  const Observables o = observables();
  const int nb = static_cast<int>(body_count_);
  guard_periodic(sys_, par_, scan, coords(), o.temperature_trans, 3 * nb - 3, o.temperature_rot, rot_dof_);
}

Observables Simulation::observables() const {
  Observables o;
  o.step = sys_.step;
  o.time = static_cast<double>(sys_.step) * par_.dt;
  o.box = sys_.box;
  o.volume = sys_.volume();
  // Sums that do not depend on the order of the bodies: exact kinetic sums (integrate/exact_sum.h), on the
  // pool's threads (the guards ask every 10 steps; one thread's pass was 0.5% of a two-thread step at 32000
  // spheres), and the particle volume as count x volume per template.
  double k_trans2 = 0.0, k_rot2 = 0.0;  // (free spheres do not rotate)
  if (compact_) {
    k_trans2 = compact_->kinetic_x2(sys_, par_.kT, pool_.get());
  } else {
    const size_t parts = pool_ ? pool_->size() : 1;
    std::vector<OnOwnLine<ExactSum>> trans_part(parts, {ExactSum(par_.kT)}), rot_part(parts, {ExactSum(par_.kT)});
    parallel_chunks(pool_.get(), sys_.bodies.size(), [&](size_t lo, size_t hi, int t) {
      for (size_t i = lo; i < hi; ++i) {
        const Body& b = sys_.bodies[i];
        const BodyTemplate& tb = sys_.templates[b.templ];
        trans_part[t].value.add(norm2(b.P) / tb.mass);
        if (tb.rotates()) {
          const Vec3 L = body_angular_momentum(b);
          rot_part[t].value.add(dot(L, angular_velocity(L, tb.inertia)));
        }
      }
    });
    ExactSum trans(par_.kT), rot(par_.kT);
    for (size_t t = 0; t < parts; ++t) {
      trans.add(trans_part[t].value);
      rot.add(rot_part[t].value);
    }
    k_trans2 = trans.value();
    k_rot2 = rot.value();
  }
  const int rot_dof = rot_dof_;
  const std::vector<long long>& count = template_count_;
  double vp = 0.0;
  bool volumes_known = true;
  for (size_t k = 0; k < count.size(); ++k) {
    if (count[k] == 0) continue;
    vp += static_cast<double>(count[k]) * sys_.templates[k].particle_volume;
    volumes_known = volumes_known && sys_.templates[k].particle_volume > 0.0;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double nb = static_cast<double>(body_count_);
  o.packing_fraction = volumes_known ? vp / o.volume : nan;
  o.temperature_trans = nb > 1 ? k_trans2 / (3.0 * nb - 3.0) : nan;
  o.temperature_rot = rot_dof > 0 ? k_rot2 / rot_dof : nan;
  o.pressure = last_pressure_;
  o.p_star = convert_pressure(PressureKey::Pressure, last_pressure_, mean_size_volume(sys_.templates, template_count_),
                              par_.kT).p_star;
  o.kinetic = 0.5 * (k_trans2 + k_rot2);
  o.potential = par_.compute_energy ? loads_.energy : nan;
  o.virial = loads_.virial;
  o.eta = sys_.eta;
  o.extended_energy = o.kinetic + (par_.compute_energy ? loads_.energy : 0.0);
  if (par_.constant_pressure)
    o.extended_energy += par_.pressure * o.volume + 1.5 * nb * par_.kT * par_.tau_p * par_.tau_p * sys_.eta * sys_.eta;
  return o;
}

uint64_t Simulation::state_hash() const {
  StateHasher h;
  h.add_u64(sys_.step);
  h.add_double(sys_.box);
  h.add_double(sys_.eta);
  for_each_body([&](const Body& b, const Vec3&, const Vec3&) {
    for (double v : {b.R.x, b.R.y, b.R.z, b.P.x, b.P.y, b.P.z, b.q.w, b.q.x, b.q.y, b.q.z, b.pi.w, b.pi.x, b.pi.y, b.pi.z})
      h.add_double(v);
  });
  for_each_body([&](const Body&, const Vec3& force, const Vec3& torque) {
    for (double v : {force.x, force.y, force.z, torque.x, torque.y, torque.z}) h.add_double(v);
  });
  h.add_double(loads_.virial);
  return h.value();
}

}  // namespace fpk
