// Scene files: every key parsed and its effect on Scene / Params / System checked, and every kind of
// malformed file rejected with a one-line "FILE:LINE: key 'KEY': what" (or "FILE: what") message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "io/scene_file.h"
#include "math/error.h"
#include "model/sizes.h"
#include "sim/guards.h"
#include "sim/simulation.h"
#include "support/scene_errors.h"

namespace fpk {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kD = 1.0555465648134660;  // BH diameter of sigma = eps = kT = 1, n = 12: Gamma(11/12)

std::string error_of(const std::string& text) { return test::scene_error(text, "test.scene"); }

void expect_error(const std::string& text, const std::string& where, const std::string& what) {
  test::expect_scene_error(text, "test.scene", where, what);
}

const std::string kBase = "sphere_type = s 1 1 1\nbody = sphere s 8\n";  // lines 1-2
const std::string kReal = "units = real\ntemperature = 300\nsphere_type = s 3 0.6 12\nbody = sphere s 8\n";  // 1-4

Scene parse(const std::string& text) { return parse_scene(text, "test.scene"); }

// ---- defaults and every key ----

TEST(SceneFile, DefaultsAreTheDocumentedOnes) {
  const Scene s = parse(kBase);
  const Params& p = s.params;
  EXPECT_EQ(p.n, 12);
  EXPECT_EQ(p.kT, 1.0);
  EXPECT_EQ(p.kappa, 4.5);
  EXPECT_EQ(p.dt, 0.005);
  EXPECT_EQ(p.tau_p, 5.0);
  EXPECT_EQ(p.skin, 0.3);
  EXPECT_EQ(p.seed, 1u);
  EXPECT_EQ(p.threads, 1);
  EXPECT_FALSE(p.constant_pressure);
  EXPECT_EQ(p.cutoff_mode, CutoffMode::Global);
  EXPECT_EQ(p.r_cut, 0.0);
  EXPECT_EQ(p.integrator, Integrator::NoSquishVerlet);
  EXPECT_TRUE(p.n_overrides.empty());
  EXPECT_EQ(s.steps, 1000u);
  EXPECT_EQ(s.report_every, 100u);
  EXPECT_EQ(s.units.name, "reduced");
  EXPECT_EQ(s.units.length, 1.0);
  EXPECT_EQ(s.pressure_key, "");
  EXPECT_FALSE(s.random_orientations);
  // Default lattice: 2 x the largest particle (a sphere of diameter d), 2 cells per side for 8 bodies.
  EXPECT_NEAR(s.lattice_spacing, 2.0 * kD, 1e-12);
  EXPECT_NEAR(s.system.box, 4.0 * kD, 1e-12);
}

TEST(SceneFile, SphereTypesAreStoredInOrder) {
  const Scene s = parse("sphere_type = a 1 2 3\nsphere_type = b 0.5 1.5 7\nbody = sphere b 1\n");
  ASSERT_EQ(s.system.types.size(), 2u);
  EXPECT_EQ(s.system.types[1].name, "b");
  EXPECT_EQ(s.system.types[1].sigma, 0.5);
  EXPECT_EQ(s.system.types[1].epsilon, 1.5);
  EXPECT_EQ(s.system.types[1].mass, 7.0);
  EXPECT_EQ(s.system.templates[0].sphere_types[0], 1);
  EXPECT_EQ(s.system.templates[0].mass, 7.0);
}

TEST(SceneFile, BodiesMakeSphereAndCubeTemplates) {
  const Scene s = parse(
      "sphere_type = s 1 1 1\nbody = sphere s 3\nbody = cube 3 hollow s 2\nbody = cube 3 filled s 1\n"
      "body = cube 4 hollow s 1 1.5\n");
  ASSERT_EQ(s.system.templates.size(), 4u);
  EXPECT_EQ(s.system.templates[0].size(), 1);
  EXPECT_EQ(s.system.templates[1].size(), 26);
  EXPECT_EQ(s.system.templates[2].size(), 27);
  EXPECT_EQ(s.system.templates[3].size(), 56);  // 4^3 - 2^3
  EXPECT_EQ(s.system.bodies.size(), 7u);
  int per_template[4] = {0, 0, 0, 0};
  for (const Body& b : s.system.bodies) ++per_template[b.templ];
  EXPECT_EQ(per_template[0], 3);
  EXPECT_EQ(per_template[1], 2);
  EXPECT_EQ(per_template[3], 1);
  // Default cube spacing a = sigma (beta eps)^(1/n) = 1: l = 2 + d; explicit a = 1.5 with k = 4: l = 4.5 + d.
  EXPECT_NEAR(s.system.templates[1].particle_volume, std::pow(2.0 + kD, 3), 1e-9);
  EXPECT_NEAR(s.system.templates[3].particle_volume, std::pow(4.5 + kD, 3), 1e-9);
  EXPECT_NEAR(s.lattice_spacing, 2.0 * (4.5 + kD), 1e-12);
}

TEST(SceneFile, ExponentAndTemperatureSetTheDiameters) {
  const Scene s = parse(kBase + "n = 24\nkT = 2\n");
  EXPECT_EQ(s.params.n, 24);
  EXPECT_EQ(s.params.kT, 2.0);
  const double d = bh_diameter(1, 1, 24, 2.0);
  EXPECT_NEAR(s.system.templates[0].particle_volume, kPi * d * d * d / 6.0, 1e-12);
  EXPECT_LT(d, 1.0);  // hotter: beta eps = 1/2 shrinks the sphere
}

TEST(SceneFile, PairExponentOverrides) {
  const Scene s = parse("sphere_type = a 1 1 1\nsphere_type = b 2 1 1\nbody = sphere a 4\nbody = sphere b 4\n"
                        "n_pair = a b 48\nn_pair = b b 100\nlattice_spacing = 6\n");
  ASSERT_EQ(s.params.n_overrides.size(), 2u);
  EXPECT_EQ(s.params.n_overrides[0].type_a, 0);
  EXPECT_EQ(s.params.n_overrides[0].type_b, 1);
  EXPECT_EQ(s.params.n_overrides[0].n, 48);
  EXPECT_EQ(s.params.n_overrides[1].n, 100);
  // A self override sizes the type's spheres with its own exponent, as the simulation does.
  const double db = bh_diameter(2, 1, 100, 1.0), da = bh_diameter(1, 1, 12, 1.0);
  EXPECT_NEAR(s.system.templates[1].size_volume, db * db * db, 1e-12);
  EXPECT_NEAR(s.system.templates[0].size_volume, da * da * da, 1e-12);
  Simulation sim(s.system, s.params);
  EXPECT_NEAR(sim.bh_diameter_of(1), db, 1e-12);
  expect_error("sphere_type = a 1 1 1\nbody = sphere a 4\nn_pair = a a 20\nn_pair = a a 30\n", "test.scene:4: key 'n_pair'",
               "given twice");
  expect_error(kBase + "n_pair = s q 20\n", "test.scene:3: key 'n_pair'", "unknown sphere type 'q'");
  expect_error(kBase + "n_pair = s s 500\n", "test.scene:3: key 'n_pair'", "N must be in 6..400");
  expect_error(kBase + "n_pair = s s\n", "test.scene:3: key 'n_pair'", "expected 'TYPE_A TYPE_B N'");
}

// skin = auto: the simulation times its candidates (sim/skin_tuner.h); a real-units scene converts no sentinel.
TEST(SceneFile, AnAutoSkinIsKeptAsTheSentinelInAnyUnits) {
  EXPECT_EQ(parse(kBase + "skin = auto\n").params.skin, kAutoSkin);
  EXPECT_EQ(parse(kReal + "skin = auto\n").params.skin, kAutoSkin);
  EXPECT_EQ(parse(kBase).params.skin, 0.3);  // a scene of one size keeps the fixed default
  expect_error(kBase + "skin = automatic\n", "test.scene:3: key 'skin'", "must be 'auto' or a length, got 'automatic'");
}

TEST(SceneFile, ScalarRunParameters) {
  const Scene s = parse(kBase + "kappa = 0\ndt = 0.002\ntau_p = 3\nskin = 0.5\nseed = 18446744073709551615\nthreads = 7\n"
                        "integrator = fincham\nsteps = 5000\nreport_every = 250\n");
  EXPECT_EQ(s.params.kappa, 0.0);
  EXPECT_EQ(s.params.dt, 0.002);
  EXPECT_EQ(s.params.tau_p, 3.0);
  EXPECT_EQ(s.params.skin, 0.5);
  EXPECT_EQ(s.params.seed, 18446744073709551615ull);
  EXPECT_EQ(s.params.threads, 7);
  EXPECT_EQ(s.params.integrator, Integrator::FinchamLeapfrog);
  EXPECT_EQ(s.steps, 5000u);
  EXPECT_EQ(s.report_every, 250u);
  EXPECT_EQ(parse(kBase + "integrator = no_squish\n").params.integrator, Integrator::NoSquishVerlet);
  EXPECT_EQ(parse(kBase + "steps = 7\n").report_every, 1u);  // steps / 10, at least 1
  EXPECT_EQ(parse(kBase + "steps = 0\n").steps, 0u);
}

TEST(SceneFile, CutoffModes) {
  EXPECT_EQ(parse(kBase + "cutoff = auto\n").params.cutoff_mode, CutoffMode::Global);
  EXPECT_EQ(parse(kBase + "cutoff = per_pair\n").params.cutoff_mode, CutoffMode::PerPair);
  const Scene s = parse(kBase + "cutoff = 2.5\nlattice_spacing = 3\n");
  EXPECT_EQ(s.params.cutoff_mode, CutoffMode::Global);
  EXPECT_EQ(s.params.r_cut, 2.5);
  Simulation sim(s.system, s.params);
  EXPECT_EQ(sim.cutoff(0, 0), 2.5);
  expect_error(kBase + "cutoff = global\n", "test.scene:3: key 'cutoff'", "'auto', 'per_pair' or a length");
  expect_error(kBase + "cutoff = -1\n", "test.scene:3: key 'cutoff'", "must be > 0");
}

TEST(SceneFile, SeedChangesTheStart) {
  const Scene a = parse(kBase + "seed = 5\n"), b = parse(kBase + "seed = 6\n"), c = parse(kBase + "seed = 5\n");
  EXPECT_EQ(a.params.seed, 5u);
  EXPECT_NE(a.system.bodies[0].P.x, b.system.bodies[0].P.x);
  EXPECT_EQ(a.system.bodies[0].P.x, c.system.bodies[0].P.x);
}

TEST(SceneFile, EnsembleAndPressureKeys) {
  EXPECT_FALSE(parse(kBase).params.constant_pressure);
  EXPECT_TRUE(parse(kBase + "p_star = 1\n").params.constant_pressure);  // a pressure implies npt
  EXPECT_FALSE(parse(kBase + "ensemble = nvt\n").params.constant_pressure);
  const Scene b = parse(kBase + "ensemble = npt\nbeta_p = 0.25\nkT = 2\n");
  EXPECT_TRUE(b.params.constant_pressure);
  EXPECT_EQ(b.pressure_key, "beta_p");
  EXPECT_DOUBLE_EQ(b.params.pressure, 0.5);  // p = beta p kT
  const double d2 = bh_diameter(1, 1, 12, 2.0);
  EXPECT_NEAR(b.p_star, 0.25 * d2 * d2 * d2, 1e-12);
  const Scene p = parse(kBase + "pressure = 0.6\nkT = 2\n");
  EXPECT_EQ(p.pressure_key, "pressure");
  EXPECT_EQ(p.params.pressure, 0.6);
  EXPECT_NEAR(p.p_star, 0.3 * d2 * d2 * d2, 1e-12);
  EXPECT_EQ(parse(kBase + "p_star = 3\n").pressure_key, "p_star");
  expect_error(kBase + "ensemble = npt\n", "test.scene: ", "ensemble npt needs p_star, beta_p or pressure");
  expect_error(kBase + "ensemble = nvt\np_star = 1\n", "test.scene:4: key 'p_star'", "constant volume");
  expect_error(kBase + "p_star = 1\nbeta_p = 1\n", "test.scene:4: key 'beta_p'", "already given by 'p_star' on line 3");
  expect_error(kBase + "beta_p = 1\npressure = 1\n", "test.scene:4: key 'pressure'", "already given by 'beta_p'");
  expect_error(kBase + "ensemble = nve\n", "test.scene:3: key 'ensemble'", "'npt' (constant pressure) or 'nvt'");
  expect_error(kBase + "p_star = 0\n", "test.scene:3: key 'p_star'", "must be > 0");
}

TEST(SceneFile, ReducedPressureUsesTheSizeConventionOfSpec3) {
  // Sphere-only: s = d^3, so beta p = p* / d^3.
  Scene s = parse_scene(kBase + "p_star = 2\n", "spheres");
  EXPECT_EQ(s.size_convention, "d^3");
  EXPECT_NEAR(s.params.pressure, 2.0 / (kD * kD * kD), 1e-9);
  EXPECT_TRUE(s.params.constant_pressure);
  // With cubes: s = particle volume (l^3 for the cube, pi d^3 / 6 for the sphere), mole-fraction weighted.
  Scene m = parse_scene("sphere_type = s 1 1 1\nbody = cube 3 hollow s 4\nbody = sphere s 4\np_star = 20\n", "mix");
  const double l = 2.0 + kD, mean_s = 0.5 * (l * l * l) + 0.5 * (kPi * kD * kD * kD / 6.0);
  EXPECT_EQ(m.size_convention, "particle volume");
  EXPECT_NEAR(m.size_volume_mean, mean_s, 1e-9);
  EXPECT_NEAR(m.params.pressure, 20.0 / mean_s, 1e-9);
  EXPECT_EQ(m.system.bodies.size(), 8u);
}

TEST(SceneFile, InitialConfigurationKeys) {
  const Scene s = parse(kBase + "lattice_spacing = 3\n");
  EXPECT_EQ(s.lattice_spacing, 3.0);
  EXPECT_EQ(s.system.box, 6.0);  // 2 cells per side
  const Scene b = parse("sphere_type = s 1 1 1\nbody = sphere s 9\nensemble = nvt\nbox = 10\n");
  EXPECT_EQ(b.system.box, 10.0);  // 9 bodies need 3 cells per side
  EXPECT_DOUBLE_EQ(b.lattice_spacing, 10.0 / 3.0);
  for (const Body& body : b.system.bodies) {
    EXPECT_GT(body.R.x, 0.0);
    EXPECT_LT(body.R.x, 10.0);
  }
  expect_error(kBase + "box = 5\nlattice_spacing = 2\n", "test.scene:4: key 'lattice_spacing'",
               "already sized by 'box' on line 3");
  expect_error(kBase + "box = 0\n", "test.scene:3: key 'box'", "must be > 0");
  // Orientations: aligned keeps the identity, random draws them (cubes only; spheres do not rotate).
  const std::string cubes = "sphere_type = s 1 1 1\nbody = cube 3 hollow s 8\n";
  const Scene al = parse(cubes + "orientations = aligned\n"), rnd = parse(cubes + "orientations = random\n");
  EXPECT_FALSE(al.random_orientations);
  EXPECT_TRUE(rnd.random_orientations);
  EXPECT_EQ(al.system.bodies[3].q.w, 1.0);
  EXPECT_LT(std::fabs(rnd.system.bodies[3].q.w), 0.999);
  expect_error(cubes + "orientations = isotropic\n", "test.scene:3: key 'orientations'", "'aligned' or 'random'");
}

// ---- units ----

TEST(SceneFile, RealUnitsConvertOnceToKtLengthAndMassOfTheFirstType) {
  const Scene s = parse(kReal + "kappa = 0.6 amu/ps\ndt = 0.001 ps\ntau_p = 2 ps\nskin = 0.9 A\ncutoff = 12 Angstrom\n"
                        "beta_p = 0.001 A^-3\n");
  const UnitSystem& u = s.units;
  EXPECT_EQ(u.name, "real");
  EXPECT_TRUE(u.real());
  const double kT = 300 * kBoltzmannKcalPerMolK;  // kcal/mol
  EXPECT_NEAR(kBoltzmannKcalPerMolK, 0.0019872043, 1e-10);
  EXPECT_NEAR(u.energy, kT, 1e-15);
  const double L0 = 3.0 * std::pow(0.6 / kT, 1.0 / 12.0), t0 = L0 * std::sqrt(12.0 / (kT * 418.4));
  EXPECT_NEAR(u.length, L0, 1e-12);
  EXPECT_EQ(u.mass, 12.0);
  EXPECT_NEAR(u.time, t0, 1e-12);
  EXPECT_NEAR(u.pressure, kT / (L0 * L0 * L0), 1e-15);
  EXPECT_NEAR(u.friction(), 12.0 / t0, 1e-9);
  EXPECT_EQ(u.length_unit, "A");
  EXPECT_EQ(u.time_unit, "ps");
  EXPECT_NEAR(u.kelvin(s.params.kT), 300.0, 1e-9);
  // Internal values: kT = 1, the first type's contact length and mass are 1.
  const Params& p = s.params;
  EXPECT_EQ(p.kT, 1.0);
  const SphereType& t = s.system.types[0];
  EXPECT_NEAR(contact_length(t.sigma, t.epsilon, 12, 1.0), 1.0, 1e-14);
  EXPECT_NEAR(t.mass, 1.0, 1e-15);
  EXPECT_NEAR(t.epsilon, 0.6 / kT, 1e-12);
  EXPECT_NEAR(p.kappa, 0.6 * t0 / 12.0, 1e-12);
  EXPECT_NEAR(p.dt, 0.001 / t0, 1e-15);
  EXPECT_NEAR(p.tau_p, 2.0 / t0, 1e-12);
  EXPECT_NEAR(p.skin, 0.9 / L0, 1e-12);
  EXPECT_NEAR(p.r_cut, 12.0 / L0, 1e-12);
  EXPECT_NEAR(p.pressure, 0.001 * L0 * L0 * L0, 1e-12);  // beta p in internal length^-3, kT = 1
  EXPECT_NEAR(u.atm(p.pressure), 0.001 * kT * 68568.4229662509, 1e-6);
}

TEST(SceneFile, RealPressureUnits) {
  const Scene atm = parse(kReal + "pressure = 1000 atm\n"), mpa = parse(kReal + "pressure = 101.325 MPa\n");
  const Scene bar = parse(kReal + "pressure = 1013.25 bar\n"), kcal = parse(kReal + "pressure = 1 kcal/mol/A^3\n");
  EXPECT_NEAR(atm.units.atm(atm.params.pressure), 1000.0, 1e-9);
  EXPECT_NEAR(mpa.units.mpa(mpa.params.pressure), 101.325, 1e-11);
  EXPECT_NEAR(mpa.params.pressure / atm.params.pressure, 1.0, 1e-14);
  EXPECT_NEAR(bar.params.pressure / atm.params.pressure, 1.0, 1e-14);
  EXPECT_NEAR(kcal.params.pressure * kcal.units.pressure, 1.0, 1e-14);
  EXPECT_NEAR(atm.params.pressure, 1000.0 / 68568.4229662509 / atm.units.pressure, 1e-9);
  EXPECT_EQ(atm.pressure_key, "pressure");
  expect_error(kReal + "pressure = 1000\n", "test.scene:5: key 'pressure'", "needs a unit");
  expect_error(kReal + "pressure = 1000 psi\n", "test.scene:5: key 'pressure'", "unit 'psi' does not belong");
}

// A real-units scene whose internal values come out as a reduced scene's gives the same state.
TEST(SceneFile, RealUnitsMatchAnEquivalentReducedScene) {
  // T such that k_B T = 0.5 kcal/mol; epsilon = k_B T; sigma = 4 A; mass 20 amu.
  const double T = 0.5 / kBoltzmannKcalPerMolK;
  const Scene r = parse("units = real\ntemperature = " + std::to_string(T) +
                        " K\nsphere_type = c 4 0.5 20\nbody = cube 3 hollow c 8\norientations = random\n"
                        "p_star = 5\nlattice_spacing = 18 A\n");
  const Scene d = parse("sphere_type = c 1 1 1\nbody = cube 3 hollow c 8\norientations = random\np_star = 5\n"
                        "lattice_spacing = 4.5\n");
  EXPECT_NEAR(r.units.energy, 0.5, 1e-6);
  EXPECT_NEAR(r.units.length, 4.0 * std::pow(0.5 / r.units.energy, 1.0 / 12), 1e-12);
  EXPECT_NEAR(r.p_star, 5.0, 1e-15);
  EXPECT_NEAR(r.params.pressure / d.params.pressure, 1.0, 1e-6);  // std::to_string rounds T to 6 digits
  EXPECT_NEAR(r.system.box / d.system.box, 1.0, 1e-6);
  ASSERT_EQ(r.system.bodies.size(), d.system.bodies.size());
  for (size_t i = 0; i < r.system.bodies.size(); ++i) {
    EXPECT_EQ(r.system.bodies[i].templ, d.system.bodies[i].templ);
    EXPECT_NEAR(r.system.bodies[i].R.x, d.system.bodies[i].R.x, 1e-5);
    EXPECT_EQ(r.system.bodies[i].q.w, d.system.bodies[i].q.w);
  }
}

TEST(SceneFile, UnitMixUpsAreErrors) {
  expect_error(kReal + "kT = 1\n", "test.scene:5: key 'kT'", "a real-units scene gives 'temperature' in kelvin");
  expect_error(kBase + "temperature = 300\n", "test.scene:3: key 'temperature'", "needs 'units = real'");
  expect_error(kBase + "dt = 0.001 ps\n", "test.scene:3: key 'dt'", "unit 'ps' in a reduced-units scene");
  expect_error(kBase + "pressure = 1 atm\n", "test.scene:3: key 'pressure'", "unit 'atm' in a reduced-units scene");
  expect_error(kReal + "dt = 0.001 fs\n", "test.scene:5: key 'dt'", "unit 'fs' does not belong: in real units this key is in ps");
  expect_error(kReal + "skin = 1 nm\n", "test.scene:5: key 'skin'", "unit 'nm' does not belong");
  expect_error(kReal + "kappa = 1 ps\n", "test.scene:5: key 'kappa'", "in amu/ps");
  expect_error(kReal + "temperature2 = 1\n", "test.scene:5: key 'temperature2'", "unknown key (did you mean 'temperature'?)");
  expect_error(kReal + "beta_p = 1 A\n", "test.scene:5: key 'beta_p'", "in A^-3");
  expect_error(kReal + "p_star = 20 atm\n", "test.scene:5: key 'p_star'", "is dimensionless: unit 'atm' does not belong");
  expect_error("units = real\nsphere_type = s 1 1 1\nbody = sphere s 8\ntemperature = 300 C\n",
               "test.scene:4: key 'temperature'", "unit 'C' does not belong");
  expect_error("units = real\nsphere_type = s 1 1 1\nbody = sphere s 8\n", "test.scene: ", "units = real needs 'temperature'");
  expect_error(kBase + "units = SI\n", "test.scene:3: key 'units'", "must be 'reduced' or 'real'");
  // Units may stand anywhere; the reading of every other line follows them.
  EXPECT_EQ(parse("temperature = 300\n" + kBase + "units = real\n").units.name, "real");
  EXPECT_EQ(parse(kBase + "units = reduced\n").units.length, 1.0);
}

// ---- malformed files ----

TEST(SceneFile, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of(kBase + "kappa = 4.5\nbogus = 3\n"), "test.scene:4: key 'bogus': unknown key");
  EXPECT_EQ(error_of(kBase + "kapa = 4.5\n"), "test.scene:3: key 'kapa': unknown key (did you mean 'kappa'?)");
  expect_error(kBase + "dt = -1\n", "test.scene:3: key 'dt'", "must be > 0");
  expect_error(kBase + "n = 3\n", "test.scene:3: key 'n'", "must be in 6..400");
  expect_error(kBase + "dt = 0.1\ndt = 0.2\n", "test.scene:4: key 'dt'", "is given twice (first on line 3)");
  expect_error("body = sphere q 8\n", "test.scene:1: key 'body'", "unknown sphere type 'q'");
  expect_error(kBase + "just words\n", "test.scene:3: ", "expected 'key = value'");
  expect_error(kBase + " = 3\n", "test.scene:3: ", "expected 'key = value'");
  expect_error(kBase + "dt =\n", "test.scene:3: key 'dt'", "has no value");
  expect_error(kBase + "dt = # comment only\n", "test.scene:3: key 'dt'", "has no value");
  expect_error(kBase + "kappa = -0.1\n", "test.scene:3: key 'kappa'", "must be >= 0");
  expect_error(kBase + "skin = -1\n", "test.scene:3: key 'skin'", "must be >= 0");
  expect_error(kBase + "tau_p = 0\n", "test.scene:3: key 'tau_p'", "must be > 0");
  expect_error(kBase + "kT = 0\n", "test.scene:3: key 'kT'", "must be > 0");
  expect_error(kBase + "threads = 0\n", "test.scene:3: key 'threads'", "must be in 1..1024");
  expect_error(kBase + "report_every = 0\n", "test.scene:3: key 'report_every'", "must be in 1..");
  expect_error(kBase + "steps = -5\n", "test.scene:3: key 'steps'", "must be in 0..");
  expect_error(kBase + "integrator = rk4\n", "test.scene:3: key 'integrator'", "'no_squish' or 'fincham'");
  expect_error(kBase + "dt = 1 2 3\n", "test.scene:3: key 'dt'", "at most one unit");
}

TEST(SceneFile, BadNumbersAreErrors) {
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "1.0x", "0x10", "1,5", "1e999", "--1", "."})
    expect_error(kBase + "dt = " + bad + "\n", "test.scene:3: key 'dt'", std::string("'") + bad + "' is not a finite number");
  for (const char* bad : {"1.5", "1e3", "12x", "abc", "99999999999999999999"})
    expect_error(kBase + "steps = " + bad + "\n", "test.scene:3: key 'steps'", std::string("'") + bad + "' is not an integer");
  expect_error(kBase + "seed = -1\n", "test.scene:3: key 'seed'", "is not an integer in 0..");
  expect_error(kBase + "seed = 18446744073709551616\n", "test.scene:3: key 'seed'", "is not an integer in 0..");
  expect_error("sphere_type = s 1 nan 1\nbody = sphere s 8\n", "test.scene:1: key 'sphere_type'", "epsilon 'nan' is not a finite number");
  expect_error("sphere_type = s 1 1 1x\nbody = sphere s 8\n", "test.scene:1: key 'sphere_type'", "mass '1x' is not a finite number");
  EXPECT_EQ(parse(kBase + "dt = 2.5e-3\n").params.dt, 0.0025);
  EXPECT_EQ(parse(kBase + "dt = +.5\n").params.dt, 0.5);
}

TEST(SceneFile, SphereTypeAndBodyLinesAreChecked) {
  expect_error("sphere_type = s 1 1\nbody = sphere s 8\n", "test.scene:1: key 'sphere_type'", "expected 'NAME SIGMA EPSILON MASS'");
  expect_error("sphere_type = s 1 1 1\nsphere_type = s 2 1 1\nbody = sphere s 8\n", "test.scene:2: key 'sphere_type'",
               "type 's' is defined twice");
  expect_error("sphere_type = s 1 0 1\nbody = sphere s 8\n", "test.scene:1: key 'sphere_type'", "must be > 0");
  expect_error("sphere_type = s 1 1 1\nbody = sphere s 0\n", "test.scene:2: key 'body'", "count must be in 1..");
  expect_error("sphere_type = s 1 1 1\nbody = sphere s\n", "test.scene:2: key 'body'", "expected 'sphere TYPE COUNT'");
  expect_error("sphere_type = s 1 1 1\nbody = rod s 8\n", "test.scene:2: key 'body'", "or 'cube K hollow|filled TYPE COUNT [A]'");
  expect_error("sphere_type = s 1 1 1\nbody = cube 3 solid s 8\n", "test.scene:2: key 'body'", "'hollow' or 'filled', got 'solid'");
  expect_error("sphere_type = s 1 1 1\nbody = cube 1 hollow s 8\n", "test.scene:2: key 'body'", "K (spheres per edge) must be in 2..100");
  expect_error("sphere_type = s 1 1 1\nbody = cube 3 hollow s 8 0\n", "test.scene:2: key 'body'", "cube spacing A must be > 0");
  expect_error("sphere_type = s 1 1 1\nbody = cube 3 hollow s 8 1 2\n", "test.scene:2: key 'body'", "expected 'sphere TYPE COUNT'");
  expect_error("body = sphere s 8\nsphere_type = s 1 1 1\n", "test.scene:1: key 'body'", "define it with sphere_type first");
}

TEST(SceneFile, MissingSectionsAreWholeFileErrors) {
  EXPECT_EQ(error_of(""), "test.scene: no 'sphere_type = ...' line: the scene has no sphere types");
  EXPECT_EQ(error_of("# only a comment\n\n"), "test.scene: no 'sphere_type = ...' line: the scene has no sphere types");
  EXPECT_EQ(error_of("sphere_type = s 1 1 1\n"), "test.scene: no 'body = ...' or 'component = ...' line: the scene has no bodies");
  EXPECT_EQ(error_of(kBase + "ensemble = npt\n"), "test.scene: ensemble npt needs p_star, beta_p or pressure");
}

TEST(SceneFile, CommentsBlankLinesAndSpacing) {
  const Scene s = parse("# header\n\n  sphere_type=s 1 1 1   # trailing\n\tbody =  sphere   s   8\r\ndt=0.01\n");
  EXPECT_EQ(s.params.dt, 0.01);
  EXPECT_EQ(s.system.bodies.size(), 8u);
}

TEST(SceneFile, LoadNamesThePathAndReportsMissingFiles) {
  EXPECT_THROW(load_scene_file("no/such/file.scene"), IoError);
  const std::string data = std::string(FPK_GOLDEN_DIR) + "/../data/";
  try {
    load_scene_file(data + "bad_key.scene");
    ADD_FAILURE() << "bad_key.scene parsed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_key.scene:3: key 'kapa': unknown key"), std::string::npos) << e.what();
  }
}

// ---- the shape library (docs/shapes.md) ----

TEST(SceneFile, ShapeBodies) {
  const Scene s = parse("sphere_type = s 1 1 1\nbody = rod 5 s 2\nbody = platelet square 3 s 2 0.9\n"
                        "body = platelet hex 2 s 2\nbody = tetrahedron 3 s 2\nbody = octahedron 3 s 2 1.2\n");
  const auto& t = s.system.templates;
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0].size(), 5);
  EXPECT_EQ(t[1].size(), 9);
  EXPECT_EQ(t[2].size(), 19);
  EXPECT_EQ(t[3].size(), 10);
  EXPECT_EQ(t[4].size(), 18);
  EXPECT_EQ(s.system.bodies.size(), 10u);
  EXPECT_NEAR(t[0].particle_volume, kD * kD * (4.0 + kD), 1e-12);                 // rod: d^2 (L + d)
  EXPECT_NEAR(t[1].particle_volume, kD * (1.8 + kD) * (1.8 + kD), 1e-12);         // platelet: d (side)^2
  const double e = 2 * 1.2 + std::sqrt(6.0) / 2 * kD;                              // octahedron edge
  EXPECT_NEAR(t[4].particle_volume, std::sqrt(2.0) / 3 * e * e * e, 1e-11);
  EXPECT_EQ(s.size_convention, "particle volume");
  // The default start is 2 x the largest size: here the octahedron's offset-hull edge... or the rod.
  EXPECT_NEAR(s.lattice_spacing, 2 * std::max(e, 4.0 + kD), 1e-12);
}

TEST(SceneFile, VolumeConvention) {
  const std::string body = "sphere_type = s 1 1 1\nbody = cube 3 hollow s 8\nbody = rod 2 s 8\n";
  const Scene hull = parse(body);
  const Scene hull2 = parse(body + "volume = hull\n");
  const Scene uni = parse("volume = union\n" + body);
  const double l = 2 + kD;
  EXPECT_NEAR(hull.system.templates[0].particle_volume, l * l * l, 1e-12);
  EXPECT_EQ(hull2.system.templates[0].particle_volume, hull.system.templates[0].particle_volume);
  EXPECT_LT(uni.system.templates[0].particle_volume, 0.6 * l * l * l);
  const double r = kD / 2, cap = 2 * r - 1;
  const double two = 2 * 4.0 / 3 * kPi * r * r * r - kPi * cap * cap * (1 + 4 * r) / 12;  // lens at D = 1
  EXPECT_NEAR(uni.system.templates[1].particle_volume, two, 1e-10 * two);
  EXPECT_EQ(uni.system.templates[1].size_volume, uni.system.templates[1].particle_volume);
  expect_error(body + "volume = minkowski\n", "test.scene:4: key 'volume'", "must be 'hull' or 'union'");
  expect_error(body + "volume = hull\nvolume = union\n", "test.scene:5: key 'volume'", "is given twice");
}

TEST(SceneFile, ShapeBodyErrors) {
  const std::string t = "sphere_type = s 1 1 1\n";
  expect_error(t + "body = rod 1 s 8\n", "test.scene:2: key 'body'", "K (spheres per edge) must be in 2..1000");
  expect_error(t + "body = platelet hex 0 s 8\n", "test.scene:2: key 'body'", "RINGS must be in 1..100");
  expect_error(t + "body = platelet round 3 s 8\n", "test.scene:2: key 'body'", "'square' or 'hex', got 'round'");
  expect_error(t + "body = tetrahedron 3 q 8\n", "test.scene:2: key 'body'", "unknown sphere type 'q'");
  expect_error(t + "body = octahedron 3 s 8 -1\n", "test.scene:2: key 'body'", "spacing A must be > 0");
  expect_error(t + "body = octahedron 3 s 8 1 2\n", "test.scene:2: key 'body'", "'cluster FILE COUNT'");
  expect_error(t + "body = cluster\n", "test.scene:2: key 'body'", "'cluster FILE COUNT'");
  expect_error(t + "body = cluster no_such.cluster 3\n", "test.scene:2: key 'body'", "no_such.cluster': cannot open");
}

TEST(SceneFile, ClusterBodies) {
  const std::string data = FPK_TEST_DATA_DIR;
  const Scene s = load_scene_file(data + "/cluster.scene");
  ASSERT_EQ(s.system.templates.size(), 2u);
  const BodyTemplate& c = s.system.templates[0];
  EXPECT_EQ(c.size(), 3);
  EXPECT_EQ(c.name, "cluster water_like.cluster");
  EXPECT_EQ(c.sphere_types[1], 1);
  EXPECT_GT(c.particle_volume, 0.0);
  EXPECT_EQ(s.system.bodies.size(), 16u);
  // The file is found next to the scene whatever the working directory; errors inside it name it.
  const std::string scene = data + "/x.scene";
  try {
    parse_scene("sphere_type = s 1 1 1\nbody = cluster bad_type.cluster 2\n", scene);
    ADD_FAILURE();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(scene + ":2: key 'body': ", 0), 0u) << m;
    EXPECT_NE(m.find("bad_type.cluster:4: unknown sphere type 'q'"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
  // Real units: cluster positions are in Angstrom like every length.
  const std::string real = "units = real\ntemperature = 300\nsphere_type = big 3 0.6 12\nsphere_type = small 3 0.6 12\n"
                           "body = cluster water_like.cluster 2\n";
  const Scene r = parse_scene(real, scene);
  const auto& p = r.system.templates[0].positions;
  EXPECT_NEAR(norm(p[1] - p[2]), 0.8 * std::sqrt(2.0) / r.units.length, 1e-12);
}

}  // namespace
}  // namespace fpk

namespace fpk {
namespace {

// dt = auto takes the recommended step of the hardest pair (sim/guards.h): smaller for a harder exponent.
TEST(SceneFile, DtAutoIsTheRecommendedStep) {
  const char* text = "n = %d\ndt = auto\nsphere_type = s 1 1 1\nbody = sphere s 8\nensemble = nvt\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, text, 12);
  const Scene soft = parse_scene(buf, "auto12");
  std::snprintf(buf, sizeof buf, text, 48);
  const Scene hard = parse_scene(buf, "auto48");
  EXPECT_DOUBLE_EQ(soft.params.dt, recommended_dt(soft.system, soft.params));
  EXPECT_DOUBLE_EQ(hard.params.dt, recommended_dt(hard.system, hard.params));
  EXPECT_GT(soft.params.dt, 0.0);
  EXPECT_LT(hard.params.dt, soft.params.dt);
  EXPECT_THROW(parse_scene("dt = fast\nsphere_type = s 1 1 1\nbody = sphere s 8\n", "bad"), Error);
}

}  // namespace
}  // namespace fpk
