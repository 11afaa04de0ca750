// Carnahan-Starling and BMCSL (lib/theory/hard_sphere_eos.h) against the worked values of REFERENCES.md
// section 2, the limits, and round trips.
#include "theory/hard_sphere_eos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "math/error.h"
#include "theory/mansoori_form.h"

namespace fpk {
namespace theory {
namespace {

constexpr double kPi = 3.14159265358979323846;

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

TEST(CarnahanStarling, ReferenceTable) {
  struct Row {
    double p, eta, rho, z;
  };
  const Row rows[] = {{0.1, 0.043782, 0.083618, 1.195918},  {0.5, 0.142387, 0.271939, 1.838650},
                      {1.0, 0.208693, 0.398574, 2.508943},  {2.0, 0.285000, 0.544311, 3.674373},
                      {5.0, 0.393249, 0.751049, 6.657352},  {10.0, 0.475119, 0.907410, 11.020382},
                      {11.5712, 0.491957, 0.939570, 12.315427}};
  for (const Row& r : rows) {
    const double eta = cs_packing_fraction(r.p);
    EXPECT_NEAR(eta, r.eta, 5e-7) << r.p;
    EXPECT_NEAR(6.0 * eta / kPi, r.rho, 5e-7) << r.p;
    EXPECT_NEAR(cs_compressibility(eta), r.z, 5e-7) << r.p;
    EXPECT_LT(rel(cs_reduced_pressure(eta), r.p), 1e-14) << r.p;
  }
  EXPECT_EQ(cs_packing_fraction(0.0), 0.0);
  EXPECT_EQ(cs_compressibility(0.0), 1.0);
  // Virial expansion of CS: Z = 1 + 4 eta + 10 eta^2 + 18 eta^3 + 28 eta^4 + 40 eta^5 + ... (the hard-sphere B2
  // and B3 exactly; 18 against the exact 18.36 for B4).
  const double e = 1e-3;
  EXPECT_NEAR((cs_compressibility(e) - 1.0 - 4.0 * e - 10.0 * e * e) / (e * e * e), 18.0 + 28.0 * e + 40.0 * e * e, 1e-5);
  EXPECT_THROW(cs_compressibility(1.0), Error);
  EXPECT_THROW(cs_packing_fraction(-1.0), Error);
}

TEST(Bmcsl, ReferenceTable) {
  // x1 = x2 = 0.5, d1 = 1: d2, p*, rho d1^3, xi3, Z, (xi0, xi1, xi2).
  struct Row {
    double d2, p, rho, xi3, z, xi0, xi1, xi2;
  };
  const Row rows[] = {
      {1.0, 1.0, 0.398574, 0.208693, 2.508943, 0.208693, 0.208693, 0.208693},
      {0.5, 0.5, 0.503839, 0.148393, 1.764233, 0.263809, 0.197857, 0.164881},
      {0.5, 1.0, 0.743073, 0.218853, 2.392467, 0.389072, 0.291804, 0.243170},
      {0.5, 2.0, 1.016811, 0.299476, 3.496772, 0.532401, 0.399301, 0.332751},
      {0.5, 5.0, 1.399343, 0.412141, 6.352187, 0.732694, 0.549521, 0.457934},
      {0.2, 0.5, 0.596357, 0.157375, 1.663540, 0.312252, 0.187351, 0.162371},
      {0.2, 1.0, 0.887729, 0.234266, 2.235059, 0.464814, 0.278888, 0.241703},
      {0.2, 2.0, 1.217661, 0.321333, 3.258915, 0.637566, 0.382539, 0.331534},
      {0.2, 5.0, 1.667047, 0.439923, 5.951024, 0.872864, 0.523718, 0.453889},
  };
  for (const Row& r : rows) {
    const std::vector<double> x{0.5, 0.5}, d{1.0, r.d2};
    const double eta = bmcsl_packing_fraction(r.p, x, d);
    const double rho = density_from_packing_fraction(eta, x, d);
    EXPECT_NEAR(eta, r.xi3, 5e-7) << r.d2 << " " << r.p;
    EXPECT_NEAR(rho, r.rho, 5e-7) << r.d2 << " " << r.p;
    EXPECT_NEAR(bmcsl_compressibility(rho, x, d), r.z, 5e-7) << r.d2 << " " << r.p;
    const std::array<double, 4> xi = bmcsl_moments(rho, x, d);
    EXPECT_NEAR(xi[0], r.xi0, 5e-7);
    EXPECT_NEAR(xi[1], r.xi1, 5e-7);
    EXPECT_NEAR(xi[2], r.xi2, 5e-7);
    EXPECT_NEAR(xi[3], eta, 1e-15);
    EXPECT_LT(rel(bmcsl_beta_p(rho, x, d) * mean_d3(x, d), r.p), 1e-13);
  }
}

TEST(Bmcsl, ReducesToCarnahanStarling) {
  for (double eta : {0.01, 0.2, 0.45, 0.6, 0.9}) {
    const double cs = cs_reduced_pressure(eta);
    EXPECT_LT(rel(bmcsl_reduced_pressure(eta, {1.0}, {1.0}), cs), 1e-15) << eta;  // one component
    EXPECT_LT(rel(bmcsl_reduced_pressure(eta, {0.3, 0.7}, {1.0, 1.0}), cs), 1e-14) << eta;  // equal diameters
    EXPECT_LT(rel(bmcsl_reduced_pressure(eta, {0.2, 0.5, 0.3}, {1.0, 1.0, 1.0}), cs), 1e-14) << eta;
    // Scale invariance: p* at fixed eta depends on the diameters only through their ratios.
    EXPECT_LT(rel(bmcsl_reduced_pressure(eta, {0.5, 0.5}, {2.0, 1.0}), bmcsl_reduced_pressure(eta, {0.5, 0.5}, {1.0, 0.5})),
              1e-14);
    const double rho = 6.0 * eta / kPi;
    EXPECT_LT(rel(bmcsl_compressibility(rho, {1.0}, {1.0}), cs_compressibility(eta)), 1e-14);
  }
  // A component with zero mole fraction drops out; unnormalised mole fractions are normalised.
  EXPECT_LT(rel(bmcsl_reduced_pressure(0.3, {1.0, 0.0}, {1.0, 5.0}), cs_reduced_pressure(0.3)), 1e-15);
  EXPECT_LT(rel(bmcsl_reduced_pressure(0.3, {2.0, 2.0}, {1.0, 0.3}), bmcsl_reduced_pressure(0.3, {0.5, 0.5}, {1.0, 0.3})),
            1e-15);
}

TEST(Bmcsl, AgreesWithMansooriForm) {
  const std::vector<std::vector<double>> xs{{0.5, 0.5}, {0.1, 0.9}, {0.2, 0.5, 0.3}, {0.25, 0.25, 0.25, 0.25}};
  const std::vector<std::vector<double>> ds{{1.0, 0.2}, {1.0, 1.0 / 6.0}, {1.0, 0.7, 0.3}, {1.0, 2.0, 3.0, 4.0}};
  for (size_t c = 0; c < xs.size(); ++c)
    for (double eta : {0.05, 0.3, 0.55}) {
      const double rho = density_from_packing_fraction(eta, xs[c], ds[c]);
      EXPECT_LT(rel(bmcsl_compressibility(rho, xs[c], ds[c]), theory_test::mansoori_compressibility(rho, xs[c], ds[c])),
                1e-13)
          << c << " " << eta;
    }
}

TEST(Bmcsl, RoundTrips) {
  const std::vector<std::vector<double>> xs{{1.0}, {0.5, 0.5}, {0.5, 0.5}, {0.9, 0.1}, {0.2, 0.5, 0.3}};
  const std::vector<std::vector<double>> ds{{1.0}, {1.0, 0.5}, {1.0, 1.0 / 6.0}, {6.0, 1.0}, {1.0, 0.7, 0.3}};
  for (size_t c = 0; c < xs.size(); ++c) {
    for (double p : {1e-6, 0.01, 0.1, 1.0, 5.0, 20.0, 100.0, 1e4, 1e8}) {
      const double eta = bmcsl_packing_fraction(p, xs[c], ds[c]);
      EXPECT_GT(eta, 0.0);
      EXPECT_LT(eta, 1.0);
      EXPECT_LT(rel(bmcsl_reduced_pressure(eta, xs[c], ds[c]), p), 1e-12) << c << " " << p;
      // The beta p routes agree with the p* route.
      const double bp = p / mean_d3(xs[c], ds[c]);
      EXPECT_LT(rel(bmcsl_packing_fraction_from_beta_p(bp, xs[c], ds[c]), eta), 1e-15);
      const double rho = bmcsl_number_density(bp, xs[c], ds[c]);
      EXPECT_LT(rel(bmcsl_beta_p(rho, xs[c], ds[c]), bp), 1e-12) << c << " " << p;
      EXPECT_LT(rel(packing_fraction_from_density(rho, xs[c], ds[c]), eta), 1e-15);
    }
    for (double eta : {1e-5, 0.1, 0.3, 0.5, 0.64, 0.74, 0.95}) {
      EXPECT_LT(rel(bmcsl_packing_fraction(bmcsl_reduced_pressure(eta, xs[c], ds[c]), xs[c], ds[c]), eta), 1e-13)
          << c << " " << eta;
    }
  }
}

TEST(Bmcsl, SizeAsymmetryRaisesPackingAtFixedPressure) {
  // REFERENCES key numbers at p* = 1: 0.2087 (equal), 0.2189 (d2/d1 = 0.5), 0.2343 (0.2); up to 6:1 (SPEC 7).
  double last = 0.0;
  for (double ratio : {1.0, 0.5, 0.2, 1.0 / 6.0}) {
    const double eta = bmcsl_packing_fraction(1.0, {0.5, 0.5}, {1.0, ratio});
    EXPECT_GT(eta, last);
    last = eta;
  }
}

TEST(Bmcsl, RejectsBadInput) {
  EXPECT_THROW(bmcsl_packing_fraction(1.0, {}, {}), Error);
  EXPECT_THROW(bmcsl_packing_fraction(1.0, {0.5, 0.5}, {1.0}), Error);
  EXPECT_THROW(bmcsl_packing_fraction(1.0, {0.5, -0.5}, {1.0, 1.0}), Error);
  EXPECT_THROW(bmcsl_packing_fraction(1.0, {0.0, 0.0}, {1.0, 1.0}), Error);
  EXPECT_THROW(bmcsl_packing_fraction(1.0, {1.0}, {0.0}), Error);
  EXPECT_THROW(bmcsl_beta_p(10.0, {1.0}, {1.0}), Error);  // eta = 5.2 > 1
  EXPECT_THROW(bmcsl_packing_fraction(NAN, {1.0}, {1.0}), Error);
}

}  // namespace
}  // namespace theory
}  // namespace fpk
