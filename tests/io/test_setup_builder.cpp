// build_setup (model/setup_builder.h), the one builder behind scene files and the C ABI's setup calls: a
// description written out by hand gives the same System bits and Params as the scene text that says the same,
// and its starts and pressure conventions do what the header says.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/scene_file.h"
#include "math/error.h"
#include "model/cluster_file.h"
#include "model/setup_builder.h"
#include "sim/simulation.h"

namespace fpk {
namespace {

void expect_same(const Vec3& a, const Vec3& b, const std::string& what) {
  EXPECT_EQ(a.x, b.x) << what;
  EXPECT_EQ(a.y, b.y) << what;
  EXPECT_EQ(a.z, b.z) << what;
}

void expect_same(const Quat& a, const Quat& b, const std::string& what) {
  EXPECT_EQ(a.w, b.w) << what;
  EXPECT_EQ(a.x, b.x) << what;
  EXPECT_EQ(a.y, b.y) << what;
  EXPECT_EQ(a.z, b.z) << what;
}

// Every bit of the System that reaches the dynamics, and the Params and p* the scene reports.
void expect_same_setup(const Scene& sc, const BuiltSetup& b) {
  const System& s = sc.system;
  const System& t = b.system;
  ASSERT_EQ(s.types.size(), t.types.size());
  ASSERT_EQ(s.templates.size(), t.templates.size());
  for (size_t k = 0; k < s.templates.size(); ++k) {
    const BodyTemplate& x = s.templates[k];
    const BodyTemplate& y = t.templates[k];
    const std::string what = "template " + std::to_string(k);
    EXPECT_EQ(x.name, y.name) << what;
    EXPECT_EQ(x.sphere_types, y.sphere_types) << what;
    ASSERT_EQ(x.positions.size(), y.positions.size()) << what;
    for (size_t i = 0; i < x.positions.size(); ++i) expect_same(x.positions[i], y.positions[i], what + " sphere " + std::to_string(i));
    EXPECT_EQ(x.mass, y.mass) << what;
    expect_same(x.inertia, y.inertia, what + " inertia");
    EXPECT_EQ(x.particle_volume, y.particle_volume) << what;
    EXPECT_EQ(x.size_volume, y.size_volume) << what;
  }
  ASSERT_EQ(s.bodies.size(), t.bodies.size());
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    const std::string what = "body " + std::to_string(i);
    EXPECT_EQ(s.bodies[i].templ, t.bodies[i].templ) << what;
    expect_same(s.bodies[i].R, t.bodies[i].R, what + " R");
    expect_same(s.bodies[i].P, t.bodies[i].P, what + " P");
    expect_same(s.bodies[i].q, t.bodies[i].q, what + " q");
    expect_same(s.bodies[i].pi, t.bodies[i].pi, what + " pi");
  }
  EXPECT_EQ(s.box, t.box);
  const Params& p = sc.params;
  const Params& q = b.params;
  EXPECT_EQ(p.n, q.n);
  EXPECT_EQ(p.kT, q.kT);
  EXPECT_EQ(p.seed, q.seed);
  EXPECT_EQ(p.constant_pressure, q.constant_pressure);
  EXPECT_EQ(p.pressure, q.pressure);
  EXPECT_EQ(sc.p_star, b.p_star);
  EXPECT_EQ(sc.size_volume_mean, b.size_volume_mean);
  EXPECT_EQ(sc.lattice_spacing, b.lattice_spacing);
  EXPECT_EQ(sc.start_packing_fraction, b.start_packing_fraction);
  EXPECT_EQ(Simulation(sc.system, sc.params).state_hash(), Simulation(b.system, b.params).state_hash());
}

SphereType sphere_type(const std::string& name, double sigma, double epsilon, double mass) {
  SphereType t;
  t.name = name;
  t.sigma = sigma;
  t.epsilon = epsilon;
  t.mass = mass;
  return t;
}

TEST(SetupBuilder, RodsOnTheDefaultLatticeAtPStarAsTheScene) {
  const Scene sc = parse_scene("sphere_type = s 1 1 1\nbody = rod 5 s 27\norientations = random\np_star = 7\nseed = 21\n",
                               "rods.scene");
  SetupDescription d;
  d.types = {sphere_type("s", 1, 1, 1)};
  TemplateSpec rod;
  rod.kind = TemplateSpec::Kind::Shape;
  rod.shape = Shape::Rod;
  rod.k = 5;
  d.templates = {rod};
  d.params.seed = 21;
  d.pressure = GivenPressure{PressureKey::PStar, 7.0};
  d.start.counts = {27};
  d.start.random_orientations = true;
  const BuiltSetup b = build_setup(d);
  expect_same_setup(sc, b);
  EXPECT_TRUE(b.params.constant_pressure);
  EXPECT_EQ(b.p_star, 7.0);
  EXPECT_FALSE(b.sizes_are_d3);
}

TEST(SetupBuilder, CubeSphereMixInAGivenBoxAtBetaPAsTheScene) {
  const Scene sc = parse_scene(
      "sphere_type = c 1.3 1 1\nsphere_type = s 1 1 1\nn_pair = s s 18\nkT = 1.5\nbody = cube 3 hollow c 5 1.2\n"
      "body = sphere s 20\nbeta_p = 0.4\nbox = 12\nseed = 3\n",
      "mix.scene");
  SetupDescription d;
  d.types = {sphere_type("c", 1.3, 1, 1), sphere_type("s", 1, 1, 1)};
  TemplateSpec cube;
  cube.kind = TemplateSpec::Kind::Cube;
  cube.type = 0;
  cube.k = 3;
  cube.hollow = true;
  cube.spacing = 1.2;
  TemplateSpec sphere;
  sphere.type = 1;
  d.templates = {cube, sphere};
  d.params.kT = 1.5;
  d.params.seed = 3;
  d.params.n_overrides = {ExponentOverride{1, 1, 18}};
  d.pressure = GivenPressure{PressureKey::BetaP, 0.4};
  d.start.counts = {5, 20};
  d.start.box = 12.0;
  const BuiltSetup b = build_setup(d);
  expect_same_setup(sc, b);
  EXPECT_EQ(b.system.box, 12.0);
  EXPECT_EQ(b.lattice_spacing, 12.0 / 3);  // 25 bodies: 3 cells per side
  EXPECT_EQ(b.params.pressure, 0.4 * 1.5);
}

TEST(SetupBuilder, ClusterAndPlateletsRandomlyAtAPressureAsTheScene) {
  const std::string dir = FPK_TEST_DATA_DIR;
  const Scene sc = parse_scene(
      "sphere_type = big 1 1 1\nsphere_type = small 0.5 1 1\nbody = cluster water_like.cluster 10\n"
      "body = platelet hex 1 big 4\nstart = random\nstart_packing_fraction = 0.05\npressure = 1.3\nseed = 9\n",
      dir + "/random.scene");
  SetupDescription d;
  d.types = {sphere_type("big", 1, 1, 1), sphere_type("small", 0.5, 1, 1)};
  const Cluster c = load_cluster_file(dir + "/water_like.cluster", {"big", "small"});
  TemplateSpec cluster;
  cluster.kind = TemplateSpec::Kind::Cluster;
  cluster.name = "cluster water_like.cluster";
  cluster.sphere_types = c.types;
  cluster.positions = c.positions;
  TemplateSpec hex;
  hex.kind = TemplateSpec::Kind::Shape;
  hex.shape = Shape::PlateletHex;
  hex.k = 1;
  d.templates = {cluster, hex};
  d.params.seed = 9;
  d.pressure = GivenPressure{PressureKey::Pressure, 1.3};
  d.start.kind = StartSpec::Kind::Random;
  d.start.counts = {10, 4};
  d.start.packing_fraction = 0.05;
  const BuiltSetup b = build_setup(d);
  expect_same_setup(sc, b);
  EXPECT_EQ(b.params.pressure, 1.3);
  EXPECT_EQ(b.lattice_spacing, 0.0);
  EXPECT_NEAR(b.start_packing_fraction, 0.05, 1e-12);
}

TEST(SetupBuilder, GivenBodiesAreWrappedIntoTheBoxAndGetMomenta) {
  SetupDescription d;
  d.types = {sphere_type("s", 1, 1, 1)};
  d.templates = {TemplateSpec{}};
  d.start.kind = StartSpec::Kind::Given;
  d.start.box = 5.0;
  Body a, b;
  a.R = Vec3(-1.0, 6.0, 2.5);
  b.R = Vec3(1.0, 1.0, 1.0);
  d.start.bodies = {a, b};
  const BuiltSetup s = build_setup(d);
  ASSERT_EQ(s.system.bodies.size(), 2u);
  expect_same(s.system.bodies[0].R, Vec3(4.0, 1.0, 2.5), "wrapped centre");
  EXPECT_EQ(s.system.box, 5.0);
  EXPECT_NE(s.system.bodies[0].P.x, 0.0);
  EXPECT_NEAR(s.system.bodies[0].P.x + s.system.bodies[1].P.x, 0.0, 1e-12);  // total momentum removed
  EXPECT_FALSE(s.params.constant_pressure);
  EXPECT_EQ(s.p_star, 0.0);
  EXPECT_TRUE(s.sizes_are_d3);
  d.start.box = 0.0;
  EXPECT_THROW(build_setup(d), Error);
}

TEST(SetupBuilder, AClusterKeepsTheParticleVolumeItIsGiven) {
  SetupDescription d;
  d.types = {sphere_type("s", 1, 1, 1)};
  TemplateSpec cluster;
  cluster.kind = TemplateSpec::Kind::Cluster;
  cluster.name = "cluster";
  cluster.sphere_types = {0, 0};
  cluster.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  cluster.particle_volume_given = true;
  cluster.particle_volume = 0.0;  // unknown
  d.templates = {cluster};
  d.start.counts = {8};
  d.pressure = GivenPressure{PressureKey::BetaP, 1.0};
  const BuiltSetup b = build_setup(d);
  EXPECT_EQ(b.system.templates[0].particle_volume, 0.0);
  EXPECT_TRUE(std::isnan(b.size_volume_mean));
  EXPECT_TRUE(std::isnan(b.p_star));
  EXPECT_EQ(b.params.pressure, 1.0);
}

TEST(SetupBuilder, ARandomStartThatCannotPlaceTheBodiesSaysSoByItsOwnError) {
  SetupDescription d;
  d.types = {sphere_type("s", 1, 1, 1)};
  d.templates = {TemplateSpec{}};
  d.start.kind = StartSpec::Kind::Random;
  d.start.counts = {400};
  d.start.packing_fraction = 0.6;
  d.start.attempts_per_body = 50;
  EXPECT_THROW(build_setup(d), RandomStartError);
}

}  // namespace
}  // namespace fpk
