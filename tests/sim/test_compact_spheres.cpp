#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "sim/compact_spheres.h"

namespace fpk {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }

// Seven free spheres of two templates (sphere types 1 and 0, masses 2 and 1), all with one q and pi.
System free_spheres() {
  System s;
  for (int k = 0; k < 2; ++k) {
    BodyTemplate t;
    t.sphere_types = {1 - k};
    t.positions = {Vec3()};
    t.mass = 2.0 - k;
    s.templates.push_back(t);
  }
  s.box = 10.0;
  for (int i = 0; i < 7; ++i) {
    Body b;
    b.templ = i % 2;
    b.R = Vec3(0.5 + i, 1.25 * i, 9.0 - 0.75 * i);
    b.P = Vec3(0.1 * i - 0.3, 0.2, -0.05 * i);
    b.q = Quat(0.0, 0.0, 0.0, 1.0);
    b.pi = Quat(0.0, 0.25, 0.0, 0.0);
    s.bodies.push_back(b);
  }
  return s;
}

const std::vector<uint32_t> kOrder = {4, 0, 6, 2, 5, 1, 3};  // slot k takes what slot kOrder[k] held

// Fixed-point forces by slot: slot j pushes with 3 j + c + 1 units along axis c.
std::vector<int64_t> forces_by_slot(size_t n) {
  std::vector<int64_t> f(3 * n);
  for (size_t k = 0; k < f.size(); ++k) f[k] = static_cast<int64_t>(k + 1);
  return f;
}

// Taking the bodies and giving them back, with the slots in another order in between, gives the same bodies to
// the bit, in id order; the coordinates name each slot's sphere as its own body, of its template's type.
TEST(CompactSpheres, GivesBackTheBodiesItTookInIdOrderAfterTheSlotsMove) {
  const System start = free_spheres();
  System s = start;
  CompactSpheres c(s, {}, false);
  EXPECT_TRUE(s.bodies.empty());
  ASSERT_EQ(c.count(), start.bodies.size());
  c.reorder(kOrder, nullptr);
  EXPECT_EQ(c.ids(), kOrder);  // slot j held body j before the reorder
  const SphereCoords coords = c.coords();
  ASSERT_EQ(coords.count, c.count());
  for (size_t j = 0; j < coords.count; ++j) {
    const Body& b = start.bodies[coords.id[j]];
    EXPECT_EQ(coords.body[j], static_cast<int32_t>(coords.id[j])) << "slot " << j;
    EXPECT_EQ(coords.type[j], start.templates[b.templ].sphere_types[0]) << "slot " << j;
    EXPECT_TRUE(same_bits(Vec3(coords.x[j], coords.y[j], coords.z[j]), b.R)) << "slot " << j;
  }
  std::vector<Body> back;
  c.write_bodies(back);
  ASSERT_EQ(back.size(), start.bodies.size());
  for (size_t i = 0; i < back.size(); ++i) {
    const Body &a = back[i], &b = start.bodies[i];
    EXPECT_EQ(a.templ, b.templ) << "body " << i;
    EXPECT_TRUE(same_bits(a.R, b.R) && same_bits(a.P, b.P)) << "body " << i;
    EXPECT_EQ(std::memcmp(&a.q, &b.q, sizeof(Quat)), 0) << "body " << i;
    EXPECT_EQ(std::memcmp(&a.pi, &b.pi, sizeof(Quat)), 0) << "body " << i;
  }
}

// Forces handed over by id are the forces until a force evaluation; then the pair loop's by slot are, and
// carrying them by id before the slots move keeps each body's force.
TEST(CompactSpheres, ForcesComeByIdUntilAnEvaluationThenBySlot) {
  System s = free_spheres();
  std::vector<Vec3> by_id(s.bodies.size());
  for (size_t i = 0; i < by_id.size(); ++i) by_id[i] = Vec3(1.0 * i, -2.0, 0.5);
  CompactSpheres c(s, by_id, false);
  const double to_force = 0.25;
  std::vector<int64_t> fixed = forces_by_slot(c.count());
  c.reorder(kOrder, nullptr);
  std::vector<Vec3> f = c.forces_by_id(fixed, to_force);
  for (size_t i = 0; i < f.size(); ++i) EXPECT_TRUE(same_bits(f[i], by_id[i])) << "body " << i;

  c.forces_evaluated();
  std::vector<Vec3> expected(c.count());
  for (size_t j = 0; j < c.count(); ++j)
    expected[c.ids()[j]] = Vec3(static_cast<double>(fixed[3 * j]) * to_force,
                                static_cast<double>(fixed[3 * j + 1]) * to_force,
                                static_cast<double>(fixed[3 * j + 2]) * to_force);
  f = c.forces_by_id(fixed, to_force);
  for (size_t i = 0; i < f.size(); ++i) EXPECT_TRUE(same_bits(f[i], expected[i])) << "body " << i;

  c.carry_forces_by_id(fixed, to_force);
  c.reorder(kOrder, nullptr);  // the slots move; the pair loop's array does not follow them
  size_t seen = 0;
  c.for_each_body([&](const Body&, const Vec3& force) {
    EXPECT_TRUE(same_bits(force, expected[seen])) << "body " << seen;
    ++seen;
  }, fixed, to_force);
  EXPECT_EQ(seen, c.count());
}

// The pair loop reads v = P / M by slot; when every 1 / M is 1 it reads the momenta themselves.
TEST(CompactSpheres, VelocitiesAreTheMomentaOverTheMassOrTheMomentaThemselves) {
  System s = free_spheres();
  const std::vector<double> inv_mass = {0.5, 1.0};
  CompactSpheres c(s, {}, false);
  c.reorder(kOrder, nullptr);
  c.update_velocities(inv_mass, nullptr);
  std::vector<int64_t> fixed;
  const PointBodies b = c.view(fixed, 1.0);
  const SlotVelocities v = c.velocities();
  for (size_t j = 0; j < b.count; ++j) {
    const double inv_m = inv_mass[b.templ[j]];
    EXPECT_TRUE(same_bits(v.x[j], inv_m * b.px[j]) && same_bits(v.y[j], inv_m * b.py[j]) &&
                same_bits(v.z[j], inv_m * b.pz[j])) << "slot " << j;
  }
  System unit = free_spheres();
  CompactSpheres u(unit, {}, true);
  const PointBodies ub = u.view(fixed, 1.0);
  EXPECT_EQ(u.velocities().x, ub.px);
  EXPECT_EQ(u.velocities().y, ub.py);
  EXPECT_EQ(u.velocities().z, ub.pz);
  EXPECT_EQ(u.bytes() + 3 * u.count() * sizeof(double), c.bytes());  // no velocity arrays of its own
}

}  // namespace
}  // namespace fpk
