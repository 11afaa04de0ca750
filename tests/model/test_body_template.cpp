#include <gtest/gtest.h>

#include <cmath>

#include "math/error.h"
#include "math/sym_eigen.h"
#include "model/body_template.h"
#include "model/shapes.h"
#include "model/sizes.h"

namespace fpk {
namespace {

std::vector<SphereType> unit_types(double mass = 1.0) {
  SphereType t;
  t.name = "s";
  t.mass = mass;
  return {t};
}

TEST(BodyTemplate, Cube26PrincipalMomentsAreAnalytic) {
  // 26 point masses at a (i, j, k), i, j, k in {-1, 0, 1}, centre omitted:
  // I_xx = m sum (y^2 + z^2) = m a^2 (18 + 18) = 36 m a^2, the same on every axis.
  const double m = 1.7, a = 0.93, d = 1.05;
  const BodyTemplate t = make_cube26_template(0, a, d, unit_types(m));
  ASSERT_EQ(t.size(), 26);
  EXPECT_DOUBLE_EQ(t.mass, 26 * m);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(t.inertia[k], 36.0 * m * a * a, 1e-12);
  EXPECT_NEAR(t.particle_volume, std::pow(2 * a + d, 3), 1e-12);
  EXPECT_EQ(make_cube_template(0, 3, a, false, d, unit_types()).size(), 27);
  EXPECT_EQ(make_cube_template(0, 4, a, true, d, unit_types()).size(), 56);
}

TEST(BodyTemplate, RodHasOneFrozenAxis) {
  // Three masses on a line at -b, 0, b: moments (0, 2 m b^2, 2 m b^2).
  const double b = 1.3;
  const BodyTemplate t = make_body_template("rod", {0, 0, 0}, {Vec3(0, 0, -b), Vec3(0, 0, 0), Vec3(0, 0, b)}, unit_types());
  EXPECT_EQ(t.inertia.x, 0.0);
  EXPECT_NEAR(t.inertia.y, 2 * b * b, 1e-12);
  EXPECT_NEAR(t.inertia.z, 2 * b * b, 1e-12);
  EXPECT_EQ(t.rotational_dof(), 2);
  EXPECT_FALSE(make_sphere_template(0, 1.0, unit_types()).rotates());
}

TEST(BodyTemplate, AsymmetricClusterIsDiagonalInItsPrincipalFrame) {
  const std::vector<Vec3> pos = {Vec3(0.1, 0.2, 0.3), Vec3(1.4, -0.2, 0.5), Vec3(-0.3, 0.9, 1.7), Vec3(0.8, 1.1, -0.6),
                                 Vec3(2.0, 0.3, 0.1)};
  const BodyTemplate t = make_body_template("blob", {0, 0, 0, 0, 0}, pos, unit_types());
  Mat3 inertia;
  Vec3 com;
  for (const Vec3& p : t.positions) com += p;
  EXPECT_NEAR(norm(com), 0.0, 1e-13);
  for (const Vec3& r : t.positions)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) inertia.m[a][b] += (a == b ? norm2(r) : 0.0) - r[a] * r[b];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(inertia.m[a][b], a == b ? t.inertia[a] : 0.0, 1e-12) << a << b;
  EXPECT_LE(t.inertia.x, t.inertia.y);
  EXPECT_LE(t.inertia.y, t.inertia.z);
  EXPECT_NEAR(determinant(t.input_to_principal), 1.0, 1e-13);
}

TEST(BodyTemplate, BadInputIsRefusedWithItsName) {
  EXPECT_THROW(make_body_template("empty", {}, {}, unit_types()), Error);
  try {
    make_body_template("t1", {3}, {Vec3()}, unit_types());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("t1"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("type index 3"), std::string::npos);
  }
  EXPECT_THROW(make_body_template("nan", {0}, {Vec3(NAN, 0, 0)}, unit_types()), Error);
}

TEST(Sizes, BarkerHendersonDiameters) {
  // REFERENCES section 1: Gamma(1 - 1/12) = 1.0555465648, paper expansion 1 + gamma_E / 12 = 1.048101.
  EXPECT_NEAR(bh_diameter(1.0, 1.0, 12, 1.0), 1.0555465648, 1e-10);
  EXPECT_NEAR(bh_diameter_paper(1.0, 1.0, 12, 1.0), 1.0481013054, 1e-9);
  EXPECT_NEAR(bh_diameter(1.0, 1.0, 200, 1.0), 1.002911, 1e-6);
  // d scales as T^(-1/n): 1.11831 sigma at kT = eps/2 (REFERENCES section 1).
  EXPECT_NEAR(bh_diameter(1.0, 1.0, 12, 0.5), 1.11831, 1e-5);
}

}  // namespace
}  // namespace fpk
