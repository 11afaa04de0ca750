// Scene files with components: every size-distribution form parses into a sample whose volume distribution
// follows it, amounts by volume or mass share the bodies right, a shaped component's classes are the shape
// scaled to their equivalent-volume sizes, and bad input is named with its file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/scene_file.h"
#include "math/error.h"
#include "sim/simulation.h"
#include "support/scene_errors.h"

namespace fpk {
namespace {

constexpr double kPi = 3.14159265358979323846;

Scene parse(const std::string& text) { return parse_scene(text, "blend.scene"); }

void expect_error(const std::string& text, const std::string& where, const std::string& what) {
  test::expect_scene_error(text, "blend.scene", where, what);
}

const std::string kHead = "sphere_type = A 1 1 1\nbodies = 2000\np_star = 1\n";  // lines 1-3

// The sample's volume distribution at the class edges, against the distribution it came from.
double ks_against(const ComponentPlan& c, const SizeDistribution& psd) {
  double total = 0.0, below = 0.0, worst = 0.0;
  for (const SizeClass& k : c.sample.classes) total += k.count * k.diameter * k.diameter * k.diameter;
  const double base = psd.cdf(c.sample.classes.front().d_lo);
  const double top = psd.cdf(c.sample.classes.back().d_hi);
  for (const SizeClass& k : c.sample.classes) {
    below += k.count * k.diameter * k.diameter * k.diameter;
    worst = std::max(worst, std::fabs(below / total - (psd.cdf(k.d_hi) - base) / (top - base)));
  }
  return worst;
}

TEST(SceneBlend, EveryDistributionFormIsSampledWithinItsReportedDistance) {
  struct Case {
    std::string lines;
    SizeDistribution psd;
  };
  const std::vector<Case> cases = {
      {"psd = p lognormal 1 1.35\n", SizeDistribution::log_normal(1, 1.35)},
      {"psd = p rosin_rammler 1 3\n", SizeDistribution::rosin_rammler(1, 3)},
      {"psd = p power_law 0.5 2 1.5\n", SizeDistribution::power_law(0.5, 2, 1.5)},
      {"psd = p quantiles 0.7 1 1.45 lognormal\n", fit_quantiles(0.7, 1, 1.45, SizeDistribution::Form::LogNormal).psd},
      {"psd = p table\npsd_bin = p 0.5 0.8 20\npsd_bin = p 0.8 1.2 50\npsd_bin = p 1.2 2 30\n",
       SizeDistribution::table({0.5, 0.8, 1.2, 2}, {20, 50, 30})},
  };
  for (const Case& c : cases) {
    const Scene s = parse(kHead + c.lines + "component = glass sphere A psd=p\n");
    ASSERT_EQ(s.components.size(), 1u) << c.lines;
    const ComponentPlan& plan = s.components[0];
    EXPECT_EQ(plan.sample.bodies(), 2000u) << c.lines;
    EXPECT_EQ(s.system.bodies.size(), 2000u) << c.lines;
    EXPECT_GE(plan.sample.classes.size(), 4u) << c.lines;
    // The reported distance is the sample's own, and it is small for 2000 bodies.
    EXPECT_NEAR(ks_against(plan, c.psd), plan.sample.ks_distance, 0.02) << c.lines;
    EXPECT_LT(plan.sample.ks_distance, 0.05) << c.lines;
    // Each class's bodies are spheres of the class's size.
    for (size_t k = 0; k < plan.sample.classes.size(); ++k) {
      if (plan.class_template[k] < 0) continue;
      const BodyTemplate& t = s.system.templates[plan.class_template[k]];
      EXPECT_NEAR(t.particle_volume, kPi / 6 * std::pow(plan.sample.classes[k].diameter, 3),
                  1e-12 * t.particle_volume) << c.lines;
    }
  }
}

TEST(SceneBlend, ADatasheetFitIsReported) {
  const Scene s = parse(kHead + "psd = q quantiles 2.1 8.5 24 rosin_rammler\ncomponent = quartz sphere A psd=q\n");
  EXPECT_NE(s.components[0].psd_origin.find("fitted to d10 2.1, d50 8.5, d90 24 l"), std::string::npos)
      << s.components[0].psd_origin;
  EXPECT_NE(s.components[0].psd_origin.find("residual"), std::string::npos);
}

TEST(SceneBlend, MassFractionsBecomeVolumeSharesByTheDensities) {
  // Equal masses of densities 1 and 3: volume shares 3/4 and 1/4.
  const Scene s = parse(kHead + "sphere_type = B 1 1 1\npsd = p lognormal 1 1.2\n"
                        "component = light sphere A psd=p mass=0.5 density=1\n"
                        "component = heavy sphere B psd=p mass=0.5 density=3\n");
  ASSERT_EQ(s.components.size(), 2u);
  EXPECT_NEAR(s.components[0].volume_share_asked, 0.75, 1e-15);
  EXPECT_NEAR(s.components[1].volume_share_asked, 0.25, 1e-15);
  EXPECT_NEAR(s.components[0].volume_share_given, 0.75, 0.01);
  EXPECT_EQ(s.components[0].sample.bodies() + s.components[1].sample.bodies(), 2000u);
}

TEST(SceneBlend, AShapedComponentIsTheShapeScaledToEachClassSize) {
  const Scene s = parse(kHead + "n_pair = A A 18\npsd = p lognormal 3 1.3\ncomponent = cubes cube 3 hollow A psd=p\n");
  const ComponentPlan& plan = s.components[0];
  size_t first_used = plan.sample.classes.size();
  for (size_t k = plan.sample.classes.size(); k-- > 0;)
    if (plan.class_template[k] >= 0) first_used = k;
  ASSERT_LT(first_used, plan.sample.classes.size());
  const double finest = plan.sample.classes[first_used].diameter;
  int checked = 0;
  for (size_t k = 0; k < plan.sample.classes.size(); ++k) {
    if (plan.class_template[k] < 0) continue;
    const BodyTemplate& t = s.system.templates[plan.class_template[k]];
    EXPECT_EQ(t.size(), 26);
    // The equivalent-volume diameter of every class's cube is the class's size.
    EXPECT_NEAR(std::cbrt(6.0 / kPi * t.particle_volume), plan.sample.classes[k].diameter,
                1e-12 * plan.sample.classes[k].diameter);
    const SphereType& ty = s.system.types[t.sphere_types[0]];
    const double f = plan.sample.classes[k].diameter / plan.reference_diameter;
    EXPECT_NEAR(ty.sigma, f, 1e-14 * f);
    // Masses scale as d^3 from the finest class (components.h), whose spheres keep the reference's.
    const double heavier = plan.sample.classes[k].diameter / finest;
    EXPECT_NEAR(ty.mass, heavier * heavier * heavier, 1e-12 * heavier * heavier * heavier);
    EXPECT_EQ(k == first_used, ty.mass == 1.0) << "class " << k;
    // The derived type keeps its reference type's exponent.
    bool has_18 = false;
    for (const ExponentOverride& o : s.params.n_overrides)
      has_18 |= o.type_a == t.sphere_types[0] && o.type_b == t.sphere_types[0] && o.n == 18;
    EXPECT_TRUE(has_18);
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(SceneBlend, BlendDefaultsArePerPairCutoffsARandomStartTheRecommendedStepAndATimedSkin) {
  const Scene s = parse(kHead + "psd = p lognormal 1 1.35\ncomponent = glass sphere A psd=p\n");
  EXPECT_EQ(s.params.cutoff_mode, CutoffMode::PerPair);
  EXPECT_EQ(s.start, "random");
  EXPECT_EQ(s.params.skin, kAutoSkin);
  const Simulation sim(s.system, s.params);
  EXPECT_EQ(s.params.dt, sim.recommended_dt());
  ASSERT_NE(sim.skin_tuner(), nullptr);
  // The first candidate is 0.3 of the smallest contact length (the finest class's sigma here: eps = kT).
  double finest_sigma = 1e300;
  for (const SphereType& t : s.system.types) finest_sigma = std::min(finest_sigma, t.sigma);
  EXPECT_NEAR(sim.neighbour_list().skin(), 0.3 * finest_sigma, 1e-12);
  const Scene given = parse(kHead + "psd = p lognormal 1 1.35\ncomponent = glass sphere A psd=p\ncutoff = auto\n"
                            "dt = 0.001\nstart = lattice\nskin = 0.4\n");
  EXPECT_EQ(given.params.cutoff_mode, CutoffMode::Global);
  EXPECT_EQ(given.params.dt, 0.001);
  EXPECT_EQ(given.start, "lattice");
  EXPECT_EQ(given.params.skin, 0.4);
  EXPECT_EQ(Simulation(given.system, given.params).skin_tuner(), nullptr);
}

TEST(SceneBlend, TheSameSceneGivesTheSameBodiesAndAnotherSeedOtherPositionsOfTheSameClasses) {
  const std::string text = kHead + "psd = p lognormal 1 1.35\ncomponent = glass sphere A psd=p\n";
  const Scene a = parse(text), b = parse(text), c = parse(text + "seed = 2\n");
  ASSERT_EQ(a.system.bodies.size(), b.system.bodies.size());
  for (size_t i = 0; i < a.system.bodies.size(); ++i) {
    EXPECT_EQ(a.system.bodies[i].templ, b.system.bodies[i].templ);
    EXPECT_EQ(a.system.bodies[i].R.x, b.system.bodies[i].R.x);
    EXPECT_EQ(a.system.bodies[i].templ, c.system.bodies[i].templ);
  }
  EXPECT_NE(a.system.bodies[0].R.x, c.system.bodies[0].R.x);
}

TEST(SceneBlend, RealUnitsTakeMicrometres) {
  const Scene s = parse("units = real\ntemperature = 300\nsphere_type = A 20000 1 1000\nbodies = 500\np_star = 1\n"
                        "psd = p lognormal 5 1.3 um\ncomponent = beads sphere A psd=p\n");
  // The median, 5 um = 5e4 A in the internal unit (the first type's contact length), splits the PSD's volume in
  // halves: the class holding it has half the volume asked below or in it.
  const double median = 5.0e4 / s.units.length;
  const SizeSample& sample = s.components[0].sample;
  double below = sample.fine_tail;
  bool found = false;
  for (const SizeClass& k : sample.classes) {
    if (k.d_lo <= median && median <= k.d_hi) {
      EXPECT_LE(below, 0.5);
      EXPECT_GE(below + k.share_asked, 0.5);
      found = true;
    }
    below += k.share_asked;
  }
  EXPECT_TRUE(found) << "no class holds the median " << median;
}

TEST(SceneBlend, BadInputIsNamedWithItsLine) {
  const std::string comp = "component = glass sphere A psd=p\n";  // after kHead and the psd line(s)
  expect_error(kHead + "psd = p table\npsd_bin = p 1 2 60\npsd_bin = p 2 3 -5\n" + comp, "blend.scene:6: key 'psd_bin'",
               "percent must be >= 0");
  expect_error(kHead + "psd = p table\npsd_bin = p 1 2 60\npsd_bin = p 1.5 3 40\n" + comp,
               "blend.scene:6: key 'psd_bin'", "contiguous and in increasing size");
  expect_error(kHead + "psd = p table\npsd_bin = p 2 1 60\n" + comp, "blend.scene:5: key 'psd_bin'", "D_LO must be < D_HI");
  expect_error(kHead + "psd = p table\npsd_bin = p 1 2 60\npsd_bin = p 2 3 39\n" + comp, "blend.scene:6: key 'psd_bin'",
               "sum to 99");
  expect_error(kHead + "psd = p quantiles 8 5 24 lognormal\n" + comp, "blend.scene:4: key 'psd'", "d10 must be < d50");
  expect_error(kHead + "psd = p lognormal 1 0.9\n" + comp, "blend.scene:4: key 'psd'", "must be > 1");
  expect_error(kHead + "psd = p gaussian 1 0.9\n" + comp, "blend.scene:4: key 'psd'", "unknown distribution form");
  expect_error(kHead + "psd = p lognormal 1 1.3 um\n" + comp, "blend.scene:4: key 'psd'", "reduced-units scene");
  expect_error(kHead + "psd = p lognormal 1 1.3\ncomponent = glass sphere A psd=p volume=0\n", "blend.scene:5: key 'component'",
               "volume= must be > 0");
  expect_error(kHead + "psd = p lognormal 1 1.3\ncomponent = glass sphere A psd=q\n", "blend.scene:5: key 'component'",
               "unknown size distribution 'q'");
  expect_error(kHead + "psd = p lognormal 1 1.3\ncomponent = glass sphere A psd=p mass=0.5\n",
               "blend.scene:5: key 'component'", "needs the component's density");
  expect_error(kHead + "psd = p lognormal 1 1.3\ncomponent = a sphere A psd=p volume=0.5\ncomponent = b sphere A psd=p "
               "mass=0.5 density=2\n", "blend.scene:6: key 'component'", "same way");
  expect_error(kHead + "psd = p lognormal 1 1.3\ncomponent = a sphere A psd=p volume=0.5\ncomponent = b sphere A psd=p "
               "volume=0.4\n", "blend.scene: ", "sum to 0.9");
  expect_error(kHead + "psd = p lognormal 1 1.3\ncomponent = a sphere A psd=p\ncomponent = b sphere A psd=p\n",
               "blend.scene:5: key 'component'", "needs each one's amount");
  expect_error(kHead + "psd = p lognormal 1 1.3\ncomponent = glass cube 3 A psd=p\n", "blend.scene:5: key 'component'",
               "expected 'NAME SHAPE psd=PSD");
  expect_error("sphere_type = A 1 1 1\np_star = 1\npsd = p lognormal 1 1.3\n" + comp, "blend.scene: ",
               "components need 'bodies = N'");
  // Four spheres of a 10:1 power law cannot keep a box above twice the coarse pair's cutoff.
  expect_error("sphere_type = A 1 1 1\nbodies = 4\np_star = 1\npsd = p power_law 1 10 3\n" + comp,
               "blend.scene:2: key 'bodies'", "cannot hold its coarsest particles");
  expect_error("sphere_type = A 1 1 1\nbody = sphere A 10\nsize_classes = 8\n", "blend.scene:3: key 'size_classes'",
               "for scenes with components");
}

}  // namespace
}  // namespace fpk
