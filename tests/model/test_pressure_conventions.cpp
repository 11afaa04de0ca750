// The three ways to give a pressure (p*, beta p, p) convert as reduced_pressure.h documents: the given value
// is kept exactly and the other two follow by the documented operations, in the documented order.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "model/reduced_pressure.h"

namespace fpk {
namespace {

// Values whose conversions are not exact in binary, so an operation done in another order shows in the bits.
const double kS = 1.1757;   // <s>
const double kKT = 0.7313;  // kT

void expect_values(const PressureValues& got, const PressureValues& want, const char* what) {
  EXPECT_EQ(got.p_star, want.p_star) << what;
  EXPECT_EQ(got.beta_p, want.beta_p) << what;
  EXPECT_EQ(got.pressure, want.pressure) << what;
}

TEST(PressureConventions, EachKeyKeepsItsValueAndDerivesTheOthersInTheDocumentedOrder) {
  // p* -> beta p = p* / <s> -> p = beta p kT.
  expect_values(convert_pressure(PressureKey::PStar, 7.0, kS, kKT), {7.0, 7.0 / kS, (7.0 / kS) * kKT}, "p_star");
  // beta p -> p* = beta p <s>, p = beta p kT.
  expect_values(convert_pressure(PressureKey::BetaP, 2.5, kS, kKT), {2.5 * kS, 2.5, 2.5 * kKT}, "beta_p");
  // p -> beta p = p / kT -> p* = beta p <s>.
  expect_values(convert_pressure(PressureKey::Pressure, 0.9, kS, kKT), {(0.9 / kKT) * kS, 0.9 / kKT, 0.9}, "pressure");
}

TEST(PressureConventions, ExactCaseAndRoundTrip) {
  // <s> = 2, kT = 1/2: every step is exact, so the three conventions describe the same state to the bit.
  const PressureValues from_p_star = convert_pressure(PressureKey::PStar, 3.0, 2.0, 0.5);
  EXPECT_EQ(from_p_star.beta_p, 1.5);
  EXPECT_EQ(from_p_star.pressure, 0.75);
  const PressureValues from_beta_p = convert_pressure(PressureKey::BetaP, 1.5, 2.0, 0.5);
  const PressureValues from_p = convert_pressure(PressureKey::Pressure, 0.75, 2.0, 0.5);
  expect_values(from_beta_p, {3.0, 1.5, 0.75}, "from beta_p");
  expect_values(from_p, {3.0, 1.5, 0.75}, "from pressure");
  // In general a round trip p* -> p -> p* comes back to within rounding.
  const PressureValues there = convert_pressure(PressureKey::PStar, 7.0, kS, kKT);
  const PressureValues back = convert_pressure(PressureKey::Pressure, there.pressure, kS, kKT);
  EXPECT_NEAR(back.p_star, 7.0, 7.0 * 4e-16);
}

TEST(PressureConventions, UnknownSizeVolumeGivesNaNPStar) {
  // A template without a size volume makes <s> NaN (mean_size_volume); beta p and p stay usable.
  const double nan_s = std::numeric_limits<double>::quiet_NaN();
  const PressureValues v = convert_pressure(PressureKey::BetaP, 2.0, nan_s, 1.0);
  EXPECT_TRUE(std::isnan(v.p_star));
  EXPECT_EQ(v.beta_p, 2.0);
  EXPECT_EQ(v.pressure, 2.0);
}

TEST(PressureConventions, OnlyFreeSpheresDecidesTheSizeConvention) {
  BodyTemplate sphere;
  sphere.sphere_types = {0};
  BodyTemplate rod = sphere;
  rod.sphere_types = {0, 0};
  rod.inertia = Vec3(0.0, 1.0, 1.0);
  EXPECT_TRUE(only_free_spheres({sphere, sphere}));
  EXPECT_FALSE(only_free_spheres({sphere, rod}));
  EXPECT_TRUE(only_free_spheres({}));
}

}  // namespace
}  // namespace fpk
