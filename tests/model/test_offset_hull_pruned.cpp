// The pruned half-space volume (what offset_hull_volume uses) against the reference that clips every face by
// every plane: round, elongated, flat, random and multi-radius hulls, equal to rounding; and it is fast for
// the large round clusters it was written for.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "model/convex_hull.h"
#include "model/initial_config.h"

namespace fpk {
namespace {

std::vector<Vec3> fibonacci_sphere(int n, double rx, double ry, double rz) {
  std::vector<Vec3> p;
  const double ga = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
    p.emplace_back(rx * r * std::cos(ga * i), ry * r * std::sin(ga * i), rz * z);
  }
  return p;
}

std::vector<Vec3> random_box(int n, uint64_t seed, double sx, double sy, double sz) {
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i)
    p.emplace_back(sx * start_uniform(seed, 99, 3 * i), sy * start_uniform(seed, 99, 3 * i + 1),
                   sz * start_uniform(seed, 99, 3 * i + 2));
  return p;
}

// Both volumes of the hull of p with every facet pushed out by its largest radius (as offset_hull_volume does).
void expect_same(const std::vector<Vec3>& p, const std::vector<double>& radii, const char* what) {
  const ConvexHull hull = convex_hull(p);
  ASSERT_EQ(hull.dimension, 3) << what;
  std::vector<HullPlane> planes = hull.facets;
  Vec3 c;
  for (const Vec3& q : p) c += q;
  c = (1.0 / p.size()) * c;
  double extent = 0.0, r_max = 0.0;
  for (const Vec3& q : p) extent = std::max(extent, norm(q - c));
  for (double r : radii) r_max = std::max(r_max, r);
  for (HullPlane& f : planes) {
    double r_f = 0.0;
    for (size_t i = 0; i < p.size(); ++i)
      if (dot(f.normal, p[i]) >= f.offset - 10.0 * hull.tolerance) r_f = std::max(r_f, radii[i]);
    f.offset += r_f;
  }
  const double ref = halfspace_polytope_volume(planes, c, extent + r_max);
  const double fast = halfspace_polytope_volume_pruned(planes, c, extent + r_max);
  EXPECT_NEAR(fast, ref, 1e-12 * ref) << what << ": " << planes.size() << " planes";
  EXPECT_EQ(fast, halfspace_polytope_volume_pruned(planes, c, extent + r_max)) << what << ": not deterministic";
  EXPECT_NEAR(offset_hull_volume(p, radii), ref, 1e-12 * ref) << what;
}

TEST(OffsetHullPruned, EqualsTheReferenceOnManyShapes) {
  expect_same(fibonacci_sphere(600, 10, 10, 10), std::vector<double>(600, 0.5), "round");
  expect_same(fibonacci_sphere(400, 20, 1.5, 1.5), std::vector<double>(400, 0.5), "elongated (rod-like)");
  expect_same(fibonacci_sphere(400, 12, 12, 0.3), std::vector<double>(400, 0.5), "flat (platelet-like)");
  expect_same(random_box(300, 5, 4, 3, 2), std::vector<double>(300, 0.4), "random points in a box");
  std::vector<double> mixed(500);
  for (size_t i = 0; i < mixed.size(); ++i) mixed[i] = i % 3 == 0 ? 1.2 : 0.3;
  expect_same(fibonacci_sphere(500, 8, 6, 5), mixed, "two radii");
  expect_same(random_box(200, 11, 1, 1, 1), std::vector<double>(200, 3.0), "radius larger than the cluster");
  // A large radius on a few points changes which planes bound the offset polytope (redundant planes).
  std::vector<double> few(300, 0.2);
  few[7] = few[150] = 4.0;
  expect_same(random_box(300, 17, 5, 5, 5), few, "a few big spheres");
}

// Its time is a benchmark's question (tools/bench/kernels.cpp, BM_OffsetHullRoundCluster: 0.12 s pruned on a
// loaded AMD EPYC, 2026-12-22, against about 6 s by the reference), not a unit test's: a wall-clock bound
// fails on a loaded machine (32 s in a Debug build beside other jobs).
TEST(OffsetHullPruned, LargeRoundClusterHoldsTheSphereOfItsCentres) {
  const std::vector<Vec3> p = fibonacci_sphere(3000, 10, 10, 10);
  const double v = offset_hull_volume(p, 0.5);
  EXPECT_GT(v, 4.0 / 3.0 * 3.14159265 * 10.0 * 10.0 * 10.0);      // more than the sphere of the centres
  EXPECT_LT(v, 4.0 / 3.0 * 3.14159265 * 10.5 * 10.5 * 10.5);      // less than the sphere around the offset
}

}  // namespace
}  // namespace fpk
