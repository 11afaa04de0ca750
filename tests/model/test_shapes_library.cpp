// The shape library (docs/shapes.md): sphere counts, principal moments, offset-hull volumes against the
// analytic values, union volumes against exact cases, cluster files.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "math/error.h"
#include "model/cluster_file.h"
#include "model/convex_hull.h"
#include "model/shapes.h"
#include "model/union_volume.h"

namespace fpk {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kD = 1.0555465648134660;  // Gamma(11/12)
const std::vector<SphereType> kTypes(1);

double sphere_v(double r) { return 4.0 / 3.0 * kPi * r * r * r; }
// Volume of the lens shared by spheres of radii r1, r2 at distance D (r1 + r2 > D > |r1 - r2|).
double lens(double r1, double r2, double D) {
  const double s = r1 + r2 - D;
  return kPi * s * s * (D * D + 2 * D * r2 - 3 * r2 * r2 + 2 * D * r1 + 6 * r1 * r2 - 3 * r1 * r1) / (12 * D);
}

TEST(ShapesLibrary, SphereCounts) {
  EXPECT_EQ(make_shape_template(Shape::Rod, 0, 7, 1.0, kD, kTypes).size(), 7);
  EXPECT_EQ(make_shape_template(Shape::PlateletSquare, 0, 4, 1.0, kD, kTypes).size(), 16);
  for (int rings = 1; rings <= 4; ++rings)
    EXPECT_EQ(make_shape_template(Shape::PlateletHex, 0, rings, 1.0, kD, kTypes).size(), 1 + 3 * rings * (rings + 1));
  for (int k = 2; k <= 6; ++k) {
    EXPECT_EQ(make_shape_template(Shape::Tetrahedron, 0, k, 1.0, kD, kTypes).size(), 2 * k * k - 4 * k + 4) << k;
    EXPECT_EQ(make_shape_template(Shape::Octahedron, 0, k, 1.0, kD, kTypes).size(), 4 * k * k - 8 * k + 6) << k;
  }
  EXPECT_EQ(make_cube_template(0, 3, 1.0, true, kD, kTypes).size(), 26);
  EXPECT_EQ(make_shape_template(Shape::Rod, 0, 7, 1.0, kD, kTypes).name, "rod7");
  EXPECT_THROW(make_shape_template(Shape::Rod, 0, 1, 1.0, kD, kTypes), Error);
  EXPECT_THROW(make_shape_template(Shape::PlateletHex, 0, 0, 1.0, kD, kTypes), Error);
  EXPECT_THROW(make_shape_template(Shape::Tetrahedron, 0, 3, 0.0, kD, kTypes), Error);
  Shape s;
  EXPECT_TRUE(shape_from_name("platelet_hex", &s));
  EXPECT_EQ(s, Shape::PlateletHex);
  EXPECT_FALSE(shape_from_name("cube", &s));
}

TEST(ShapesLibrary, NeighbouringSitesAreAtSpacingA) {
  const double a = 0.9;
  for (Shape s : {Shape::Rod, Shape::PlateletSquare, Shape::PlateletHex, Shape::Tetrahedron, Shape::Octahedron}) {
    const std::vector<Vec3> p = shape_sites(s, 3, a);
    double nearest = 1e9;
    for (size_t i = 0; i < p.size(); ++i)
      for (size_t j = 0; j < i; ++j) nearest = std::min(nearest, norm(p[i] - p[j]));
    EXPECT_NEAR(nearest, a, 1e-14) << shape_name(s);
  }
}

TEST(ShapesLibrary, PrincipalMoments) {
  const double a = 1.1, m = 2.0;
  std::vector<SphereType> types(1);
  types[0].mass = m;
  for (int k : {2, 5, 10}) {
    const BodyTemplate rod = make_shape_template(Shape::Rod, 0, k, a, kD, types);
    const double perp = m * a * a * k * (k * k - 1) / 12.0;
    EXPECT_EQ(rod.inertia.x, 0.0);  // no rotation about the rod's axis
    EXPECT_NEAR(rod.inertia.y, perp, 1e-12 * perp);
    EXPECT_NEAR(rod.inertia.z, perp, 1e-12 * perp);
    EXPECT_EQ(rod.rotational_dof(), 2);
  }
  // Square platelet: in-plane moments m a^2 k^2 (k^2 - 1) / 12 each, the normal one twice that.
  const int k = 4;
  const BodyTemplate sq = make_shape_template(Shape::PlateletSquare, 0, k, a, kD, types);
  const double in_plane = m * a * a * k * k * (k * k - 1) / 12.0;
  EXPECT_NEAR(sq.inertia.x, in_plane, 1e-12 * in_plane);
  EXPECT_NEAR(sq.inertia.y, in_plane, 1e-12 * in_plane);
  EXPECT_NEAR(sq.inertia.z, 2 * in_plane, 1e-12 * in_plane);
  // Regular polyhedra are isotropic: three equal moments.
  for (Shape s : {Shape::Tetrahedron, Shape::Octahedron, Shape::PlateletHex}) {
    const BodyTemplate t = make_shape_template(s, 0, 3, a, kD, types);
    EXPECT_NEAR(t.inertia.x, t.inertia.y, 1e-12 * t.inertia.z) << shape_name(s);
    if (s != Shape::PlateletHex) EXPECT_NEAR(t.inertia.y, t.inertia.z, 1e-12 * t.inertia.z) << shape_name(s);
    else EXPECT_NEAR(t.inertia.z, 2 * t.inertia.x, 1e-12 * t.inertia.z);
  }
}

TEST(ShapesLibrary, OffsetHullVolumes) {
  const double a = 1.0, d = kD;
  // Cubes: l^3, whether from the formula (the shipped template) or from the hull.
  for (int k : {2, 3, 5})
    for (bool hollow : {true, false}) {
      const BodyTemplate c = make_cube_template(0, k, a, hollow, d, kTypes);
      const double l = cube_side(k, a, d);
      EXPECT_EQ(c.particle_volume, l * l * l);
      std::vector<Vec3> pos = c.positions;  // principal frame: a rotated cube
      EXPECT_NEAR(offset_hull_volume(pos, d / 2), l * l * l, 1e-12 * l * l * l) << k << hollow;
    }
  // Rod: a square prism d^2 (L + d); square platelet: d ((k-1) a + d)^2.
  EXPECT_NEAR(make_shape_template(Shape::Rod, 0, 6, a, d, kTypes).particle_volume, d * d * (5 * a + d), 1e-13);
  const double side = 3 * a + d;
  EXPECT_NEAR(make_shape_template(Shape::PlateletSquare, 0, 4, a, d, kTypes).particle_volume, d * side * side, 1e-12);
  // Hexagonal platelet: thickness d over a hexagon of inradius rings a sqrt(3)/2 + d/2 (area 2 sqrt(3) rho^2).
  const double rho = 2 * a * std::sqrt(3.0) / 2 + d / 2;
  EXPECT_NEAR(make_shape_template(Shape::PlateletHex, 0, 2, a, d, kTypes).particle_volume,
              d * 2 * std::sqrt(3.0) * rho * rho, 1e-12);
  // Tetrahedron / octahedron: similar polytopes with the inradius grown by d/2, edge E + sqrt(6) d and
  // E + sqrt(6) d / 2; volumes E'^3 / (6 sqrt 2) and sqrt(2) E'^3 / 3.
  for (int k : {2, 3, 4, 7}) {
    const double E = (k - 1) * a;
    const double et = E + std::sqrt(6.0) * d, eo = E + std::sqrt(6.0) * d / 2;
    const double vt = et * et * et / (6 * std::sqrt(2.0)), vo = std::sqrt(2.0) * eo * eo * eo / 3;
    EXPECT_NEAR(make_shape_template(Shape::Tetrahedron, 0, k, a, d, kTypes).particle_volume, vt, 1e-12 * vt) << k;
    EXPECT_NEAR(make_shape_template(Shape::Octahedron, 0, k, a, d, kTypes).particle_volume, vo, 1e-12 * vo) << k;
    EXPECT_NEAR(shape_size(Shape::Tetrahedron, k, a, d), et, 1e-14);
  }
  // One sphere: pi d^3 / 6.
  EXPECT_NEAR(offset_hull_volume({Vec3(1, 2, 3)}, d / 2), kPi * d * d * d / 6, 1e-15);
}

TEST(ShapesLibrary, HullOfDegenerateAndMixedInputs) {
  // Duplicate points, interior points and points on faces do not change the hull.
  std::vector<Vec3> p;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int l = 0; l < 3; ++l) p.emplace_back(i, j, l);
  p.push_back(Vec3(1, 1, 1));
  p.push_back(Vec3(0, 0, 0));
  const ConvexHull h = convex_hull(p);
  EXPECT_EQ(h.dimension, 3);
  EXPECT_EQ(h.facets.size(), 6u);
  EXPECT_EQ(h.vertices.size(), 8u);
  EXPECT_EQ(convex_hull({Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)}).dimension, 1);
  EXPECT_EQ(convex_hull({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(0.5, 0.5, 0)}).dimension, 2);
  EXPECT_EQ(convex_hull({Vec3(1, 1, 1), Vec3(1, 1, 1)}).dimension, 0);
  EXPECT_THROW(convex_hull({}), Error);
  // Mixed radii: each face pushed out by the largest radius on it. A 2x2x2 unit cube of centres with
  // radius 0.5 except one corner of radius 1: the three faces at that corner move out by 1.
  std::vector<Vec3> c;
  std::vector<double> r;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int l = 0; l < 2; ++l) c.emplace_back(i, j, l), r.push_back(i + j + l == 3 ? 1.0 : 0.5);
  EXPECT_NEAR(offset_hull_volume(c, r), 2.5 * 2.5 * 2.5, 1e-12);
}

TEST(ShapesLibrary, UnionVolumesAgainstExactResults) {
  const double r = kD / 2;
  EXPECT_NEAR(sphere_union_volume({Vec3(0.3, -0.2, 0.1)}, r), sphere_v(r), 1e-14);
  // Two overlapping spheres along a generic direction, equal and unequal radii: the lens formula.
  const Vec3 e = (1.0 / std::sqrt(1.0 + 0.25 + 0.0625)) * Vec3(1.0, 0.5, 0.25);
  const double D = 0.7;
  const double two = sphere_union_volume({Vec3(), D * e}, r);
  const double two_exact = 2 * sphere_v(r) - lens(r, r, D);
  EXPECT_NEAR(two, two_exact, 1e-10 * two_exact);
  const double uneq = sphere_union_volume({Vec3(), D * e}, {0.6, 0.4});
  const double uneq_exact = sphere_v(0.6) + sphere_v(0.4) - lens(0.6, 0.4, D);
  EXPECT_NEAR(uneq, uneq_exact, 1e-10 * uneq_exact);
  // Disjoint, nested and identical spheres.
  EXPECT_NEAR(sphere_union_volume({Vec3(), Vec3(0, 3, 0)}, {1.0, 0.5}), sphere_v(1.0) + sphere_v(0.5), 1e-12);
  EXPECT_NEAR(sphere_union_volume({Vec3(), Vec3(0.1, 0, 0.1)}, {1.0, 0.5}), sphere_v(1.0), 1e-12);
  EXPECT_NEAR(sphere_union_volume({Vec3(), Vec3()}, 1.0), sphere_v(1.0), 1e-12);
  // A line of k spheres at spacing a with d/2 <= a < d: only neighbours overlap.
  for (int k : {2, 5, 9}) {
    const BodyTemplate rod = make_shape_template(Shape::Rod, 0, k, 1.0, kD, kTypes, VolumeConvention::Union);
    const double exact = k * sphere_v(r) - (k - 1) * lens(r, r, 1.0);
    EXPECT_NEAR(rod.particle_volume, exact, 1e-10 * exact) << k;
  }
  // The answer does not depend on the frame: the 26-sphere cube as built and in its principal frame.
  const BodyTemplate c = make_cube_template(0, 3, 1.0, true, kD, kTypes, VolumeConvention::Union);
  std::vector<Vec3> turned;
  for (const Vec3& p : c.positions) turned.push_back(Vec3(0.6 * p.x - 0.8 * p.y, 0.8 * p.x + 0.6 * p.y, p.z));
  EXPECT_NEAR(sphere_union_volume(turned, r), c.particle_volume, 1e-9 * c.particle_volume);
  EXPECT_LT(c.particle_volume, 26 * sphere_v(r));
  EXPECT_GT(c.particle_volume, 0.5 * std::pow(cube_side(3, 1.0, kD), 3));
  // The hull convention of the cube is unchanged by a union cube existing.
  const double l = cube_side(3, 1.0, kD);
  EXPECT_EQ(make_cube_template(0, 3, 1.0, true, kD, kTypes).particle_volume, l * l * l);
}

TEST(ShapesLibrary, DiscUnionArea) {
  EXPECT_NEAR(disc_union_area({0}, {0}, {2}), 4 * kPi, 1e-14);
  // Two unit discs at distance 1: 2 pi - (2 pi/3 - sqrt(3)/2).
  EXPECT_NEAR(disc_union_area({0, 1}, {0, 0}, {1, 1}), 2 * kPi - (2 * kPi / 3 - std::sqrt(3.0) / 2), 1e-13);
  // Four discs meeting at one point (a lattice coincidence), each pair of neighbours tangent.
  EXPECT_NEAR(disc_union_area({1, -1, 1, -1}, {1, 1, -1, -1}, {1, 1, 1, 1}), 4 * kPi, 1e-13);
  EXPECT_EQ(disc_union_area({}, {}, {}), 0.0);
}

TEST(ShapesLibrary, ClusterFiles) {
  const std::vector<std::string> names = {"big", "small"};
  const Cluster c = load_cluster_file(std::string(FPK_TEST_DATA_DIR) + "/water_like.cluster", names);
  ASSERT_EQ(c.types.size(), 3u);
  EXPECT_EQ(c.types[0], 0);
  EXPECT_EQ(c.types[2], 1);
  EXPECT_EQ(c.positions[1].x, 0.8);
  std::vector<SphereType> types(2);
  const BodyTemplate t = make_cluster_template("water_like", c.types, c.positions, {1.0, 0.5, 0.5}, types);
  EXPECT_EQ(t.size(), 3);
  EXPECT_GT(t.particle_volume, 0.0);
  EXPECT_GT(cluster_size(t, {1.0, 0.5, 0.5}), 1.0);
  auto error_of = [&](const std::string& text) {
    try {
      parse_cluster(text, "x.cluster", names);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("big 0 0 0\nsmall 1 2\n"), "x.cluster:2: expected 'TYPE X Y Z', got 'small 1 2'");
  EXPECT_EQ(error_of("# c\n\nbig 0 0 nan\n"), "x.cluster:3: z 'nan' is not a finite number");
  EXPECT_EQ(error_of("big 0 0 0\nq 1 0 0\n"), "x.cluster:2: unknown sphere type 'q'");
  EXPECT_EQ(error_of("# nothing\n"), "x.cluster: no spheres (expected lines 'TYPE X Y Z')");
  EXPECT_EQ(error_of("big 0 0 0 # trailing comment\nsmall 1e-1 +2 -.5\n"), "");
  EXPECT_THROW(load_cluster_file("no/such.cluster", names), IoError);
  try {
    load_cluster_file(std::string(FPK_TEST_DATA_DIR) + "/bad_type.cluster", {"s"});
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_type.cluster:4: unknown sphere type 'q'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fpk
