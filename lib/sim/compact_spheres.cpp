#include "sim/compact_spheres.h"

#include <utility>

#include "parallel/thread_pool.h"
#include "sim/slot_order.h"

namespace fpk {

namespace {

template <class T>
void release(std::vector<T>& v) { std::vector<T>().swap(v); }

}  // namespace

CompactSpheres::CompactSpheres(System& s, std::vector<Vec3> forces_by_id, bool velocity_is_momentum)
    : velocity_is_momentum_(velocity_is_momentum), saved_force_(std::move(forces_by_id)) {
  const size_t n = s.bodies.size();
  id_.resize(n);
  type_.resize(n);
  templ_.resize(n);
  for (std::vector<double>* v : {&x_, &y_, &z_, &px_, &py_, &pz_}) v->resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Body& b = s.bodies[i];
    id_[i] = static_cast<uint32_t>(i);
    type_[i] = s.templates[b.templ].sphere_types[0];
    templ_[i] = b.templ;
    x_[i] = b.R.x; y_[i] = b.R.y; z_[i] = b.R.z;
    px_[i] = b.P.x; py_[i] = b.P.y; pz_[i] = b.P.z;
  }
  q_ = s.bodies[0].q;
  pi_ = s.bodies[0].pi;
  release(s.bodies);
  if (!velocity_is_momentum_)
    for (std::vector<double>* v : {&vx_, &vy_, &vz_}) v->assign(n, 0.0);
}

size_t CompactSpheres::bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  size_t total = bytes(saved_force_) + bytes(id_);
  for (const std::vector<double>* v : {&x_, &y_, &z_, &px_, &py_, &pz_, &vx_, &vy_, &vz_}) total += bytes(*v);
  for (const std::vector<int32_t>* v : {&type_, &templ_}) total += bytes(*v);
  return total;
}

void CompactSpheres::write_bodies(std::vector<Body>& bodies) const {
  bodies.resize(count());
  for (size_t j = 0; j < count(); ++j)
    bodies[id_[j]] = Body{templ_[j], Vec3(x_[j], y_[j], z_[j]), Vec3(px_[j], py_[j], pz_[j]), q_, pi_};
}

std::vector<Vec3> CompactSpheres::forces_by_id(const std::vector<int64_t>& fixed, double to_force) const {
  std::vector<Vec3> f(count());
  const PointBodies b = read_view(fixed, to_force);
  for (size_t j = 0; j < b.count; ++j) f[b.id[j]] = b.force(j);
  return f;
}

void CompactSpheres::for_each_body(const std::function<void(const Body&, const Vec3&)>& fn,
                                   const std::vector<int64_t>& fixed, double to_force) const {
  const size_t n = count();
  std::vector<uint32_t> slot_of(n);
  for (size_t j = 0; j < n; ++j) slot_of[id_[j]] = static_cast<uint32_t>(j);
  const PointBodies b = read_view(fixed, to_force);
  for (size_t id = 0; id < n; ++id) {
    const size_t j = slot_of[id];
    fn(Body{templ_[j], Vec3(x_[j], y_[j], z_[j]), Vec3(px_[j], py_[j], pz_[j]), q_, pi_}, b.force(j));
  }
}

PointBodies CompactSpheres::view(std::vector<int64_t>& fixed, double to_force) {
  return {x_.data(), y_.data(), z_.data(), px_.data(), py_.data(), pz_.data(), templ_.data(), id_.data(), count(),
          &fixed, to_force, &saved_force_, &drift_finite_, &forces_cleared_};
}

// PointBodies has no read-only form; what takes this view only reads through it.
PointBodies CompactSpheres::read_view(const std::vector<int64_t>& fixed, double to_force) const {
  return const_cast<CompactSpheres*>(this)->view(const_cast<std::vector<int64_t>&>(fixed), to_force);
}

double CompactSpheres::kinetic_x2(const System& s, double kT, ThreadPool* pool) const {
  const std::vector<int64_t> no_forces;  // the sum reads the momenta only
  return translational_kinetic_x2(read_view(no_forces, 0.0), s, kT, pool);
}

SphereCoords CompactSpheres::coords() const {
  // A free sphere is its own body and its id is the body's, so the ids serve as the body numbers: the same
  // array read as the signed type SphereCoords::body is (an access the aliasing rules allow; the ids are below
  // 2^31, Simulation validates the sphere count). A copy would cost 4 B per sphere and a permutation per rebuild.
  return {x_.data(), y_.data(), z_.data(), reinterpret_cast<const int32_t*>(id_.data()), type_.data(), count(),
          id_.data()};
}

SlotVelocities CompactSpheres::velocities() const {
  if (velocity_is_momentum_) return {px_.data(), py_.data(), pz_.data()};
  return {vx_.data(), vy_.data(), vz_.data()};
}

void CompactSpheres::update_velocities(const std::vector<double>& inv_mass, ThreadPool* pool) {
  if (velocity_is_momentum_) return;
  parallel_ranges(pool, count(), [&](size_t lo, size_t hi) {
    for (size_t j = lo; j < hi; ++j) {
      const double inv_m = inv_mass[templ_[j]];
      vx_[j] = inv_m * px_[j]; vy_[j] = inv_m * py_[j]; vz_[j] = inv_m * pz_[j];
    }
  });
}

void CompactSpheres::reorder(const std::vector<uint32_t>& order, ThreadPool* pool) {
  std::vector<double> tmp;
  for (std::vector<double>* v : {&x_, &y_, &z_, &px_, &py_, &pz_, &vx_, &vy_, &vz_})
    if (!v->empty()) reorder_slots(*v, order, tmp, pool);
  std::vector<int32_t> itmp;
  for (std::vector<int32_t>* v : {&type_, &templ_}) reorder_slots(*v, order, itmp, pool);
  std::vector<uint32_t> utmp;
  reorder_slots(id_, order, utmp, pool);
}

void CompactSpheres::carry_forces_by_id(const std::vector<int64_t>& fixed, double to_force) {
  if (saved_force_.empty() && !fixed.empty()) saved_force_ = forces_by_id(fixed, to_force);
}

void CompactSpheres::forces_evaluated() { release(saved_force_); }

bool CompactSpheres::take_drift_finite() { return std::exchange(drift_finite_, false); }
bool CompactSpheres::take_forces_cleared() { return std::exchange(forces_cleared_, false); }

}  // namespace fpk
