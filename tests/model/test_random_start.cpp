// The random start (model/random_start.h) and its scene keys: no two spheres of different bodies closer
// than (d_i + d_j) / 2, the packing fraction asked for, counts per component (also from mole fractions by
// the largest-remainder rule), the same bits for the same seed, and a clear error when it cannot fill.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/scene_file.h"
#include "math/error.h"
#include "model/random_start.h"
#include "model/shapes.h"
#include "model/sizes.h"
#include "support/scene_errors.h"

namespace fpk {
namespace {

const double kD = 1.0555465648134660;  // Gamma(11/12): BH diameter of sigma = eps = kT = 1, n = 12

// Types: 0 small (d = kD), 1 big (d = 3 kD); templates: cube of small, sphere of small, sphere of big.
System mixture() {
  System s;
  s.types.resize(2);
  s.types[1].sigma = 3.0;
  s.templates.push_back(make_cube_template(0, 3, 1.0, true, kD, s.types));
  s.templates.push_back(make_sphere_template(0, kD, s.types));
  s.templates.push_back(make_sphere_template(1, 3.0 * kD, s.types));
  return s;
}

RandomStart start_for(const System& s, std::vector<int> counts, double packing_fraction, uint64_t seed = 7) {
  RandomStart r;
  r.counts = counts;
  r.type_diameters = {kD, 3.0 * kD};
  double v = 0.0;
  for (size_t t = 0; t < counts.size(); ++t) v += counts[t] * s.templates[t].particle_volume;
  r.box = std::cbrt(v / packing_fraction);
  r.random_orientations = true;
  r.seed = seed;
  return r;
}

std::vector<int> counts_of(const System& s) {
  std::vector<int> c(s.templates.size(), 0);
  for (const Body& b : s.bodies) ++c[b.templ];
  return c;
}

TEST(RandomStart, ClearanceIsMeasuredAsStated) {
  // Two free spheres of d = 1 and d = 3 at 1.8 apart (by the minimum image across the box): 1.8 / 2 = 0.9.
  System s;
  s.types.resize(2);
  s.templates.push_back(make_sphere_template(0, 1.0, s.types));
  s.templates.push_back(make_sphere_template(1, 3.0, s.types));
  s.box = 10.0;
  Body a, b;
  a.R = Vec3(0.4, 5.0, 5.0);
  b.templ = 1;
  b.R = Vec3(8.6, 5.0, 5.0);
  s.bodies = {a, b};
  EXPECT_NEAR(min_clearance_ratio(s, {1.0, 3.0}), 0.9, 1e-12);
}

TEST(RandomStart, NoSpheresCloserThanTheClearanceAndTheDensityAsked) {
  System s = mixture();
  const RandomStartReport r = place_randomly(s, start_for(s, {40, 60, 20}, 0.2));
  EXPECT_EQ(r.placed, 120u);
  EXPECT_EQ(counts_of(s), (std::vector<int>{40, 60, 20}));
  EXPECT_NEAR(r.packing_fraction, 0.2, 1e-12);
  EXPECT_GE(min_clearance_ratio(s, {kD, 3.0 * kD}), 1.0);
  for (const Body& b : s.bodies)
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(b.R[k], 0.0);
      EXPECT_LT(b.R[k], s.box);
    }
  // Largest first, by bounding radius: cubes (sqrt(3) + d/2 = 2.26), big spheres (1.58), small spheres (0.53).
  EXPECT_EQ(s.bodies[0].templ, 0);
  EXPECT_EQ(s.bodies[40].templ, 2);
  EXPECT_EQ(s.bodies.back().templ, 1);
}

TEST(RandomStart, OrientationsAlignedOrRandom) {
  System s = mixture();
  RandomStart st = start_for(s, {30, 0, 0}, 0.1);
  st.random_orientations = false;
  place_randomly(s, st);
  for (const Body& b : s.bodies) EXPECT_EQ(b.q, Quat());
  st.random_orientations = true;
  place_randomly(s, st);
  int turned = 0;
  for (const Body& b : s.bodies) turned += !(b.q == Quat());
  EXPECT_EQ(turned, 30);
}

TEST(RandomStart, SameSeedSameBitsOtherSeedOtherStart) {
  System a = mixture(), b = mixture(), c = mixture();
  place_randomly(a, start_for(a, {10, 30, 5}, 0.15, 3));
  place_randomly(b, start_for(b, {10, 30, 5}, 0.15, 3));
  place_randomly(c, start_for(c, {10, 30, 5}, 0.15, 4));
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  bool differs = false;
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_EQ(a.bodies[i].R, b.bodies[i].R);
    EXPECT_EQ(a.bodies[i].q, b.bodies[i].q);
    EXPECT_EQ(a.bodies[i].P, b.bodies[i].P);
    differs = differs || !(a.bodies[i].R == c.bodies[i].R);
  }
  EXPECT_TRUE(differs);
}

TEST(RandomStart, TooDenseFailsNamingTheNumbers) {
  System s = mixture();
  RandomStart st = start_for(s, {0, 500, 0}, 0.6);  // far beyond random sequential addition's ~0.38
  st.attempts_per_body = 200;
  try {
    place_randomly(s, st);
    FAIL() << "a packing fraction of 0.6 cannot be reached by random insertion";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("found no free place in 200 attempts"), std::string::npos) << m;
    EXPECT_NE(m.find("of 500"), std::string::npos) << m;
    EXPECT_NE(m.find("of the 0.6000 asked for"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(RandomStart, BadInputIsRejected) {
  System s = mixture();
  RandomStart st = start_for(s, {1, 1, 1}, 0.1);
  st.counts = {1, 1};
  EXPECT_THROW(place_randomly(s, st), Error);
  st = start_for(s, {0, 0, 0}, 0.1);
  st.box = 10.0;
  EXPECT_THROW(place_randomly(s, st), Error);
  st = start_for(s, {1, 1, 1}, 0.1);
  st.type_diameters = {kD};
  EXPECT_THROW(place_randomly(s, st), Error);
}

// ---- scene keys ----

Scene parse(const std::string& text) { return parse_scene(text, "r.scene"); }

std::string error_of(const std::string& text) { return test::scene_error(text, "r.scene"); }

TEST(RandomStartScene, DefaultPackingFractionAndCounts) {
  const Scene sc = parse("sphere_type = s 1 1 1\nbody = cube 3 hollow s 20\nbody = sphere s 30\nstart = random\n"
                         "orientations = random\n");
  EXPECT_EQ(sc.start, "random");
  EXPECT_EQ(sc.lattice_spacing, 0.0);
  EXPECT_NEAR(sc.start_packing_fraction, 0.1, 1e-12);
  EXPECT_EQ(counts_of(sc.system), (std::vector<int>{20, 30}));
  EXPECT_GE(min_clearance_ratio(sc.system, {kD}), 1.0);
}

TEST(RandomStartScene, BoxOrPackingFractionAndAttempts) {
  const Scene a = parse("sphere_type = s 1 1 1\nbody = sphere s 50\nstart = random\nbox = 12\nstart_attempts = 5\n");
  EXPECT_EQ(a.system.box, 12.0);
  const Scene b = parse("sphere_type = s 1 1 1\nbody = sphere s 50\nstart = random\nstart_packing_fraction = 0.3\n");
  EXPECT_NEAR(b.start_packing_fraction, 0.3, 1e-12);
  EXPECT_GE(min_clearance_ratio(b.system, {kD}), 1.0);
}

TEST(RandomStartScene, MoleFractionsByLargestRemainder) {
  // 7 bodies at 0.5 / 0.3 / 0.2: 3.5, 2.1, 1.4 -> floors 3, 2, 1; the one left goes to the largest remainder.
  const Scene a = parse("sphere_type = s 1 1 1\nsphere_type = t 2 1 1\nsphere_type = u 3 1 1\nbodies = 7\n"
                        "body = sphere s x=0.5\nbody = sphere t x=0.3\nbody = sphere u x=0.2\n");
  EXPECT_EQ(counts_of(a.system), (std::vector<int>{4, 2, 1}));
  // Thirds of 10 given to 6 digits (sum 1): floors 3, 3, 3; the one left goes to the largest remainder, the third.
  const Scene b = parse("sphere_type = s 1 1 1\nsphere_type = t 2 1 1\nsphere_type = u 3 1 1\nbodies = 10\n"
                        "body = sphere s x=0.333333\nbody = sphere t x=0.333333\nbody = sphere u x=0.333334\n"
                        "start = random\n");
  EXPECT_EQ(counts_of(b.system), (std::vector<int>{3, 3, 4}));
  // 13.5 each: a tie, which goes to the earlier line.
  const Scene c = parse("sphere_type = s 1 1 1\nbodies = 27\nbody = cube 3 hollow s x=0.5\nbody = sphere s x=0.5\n");
  EXPECT_EQ(counts_of(c.system), (std::vector<int>{14, 13}));
}

TEST(RandomStartScene, ErrorsNameLineAndKey) {
  const std::string base = "sphere_type = s 1 1 1\nbody = sphere s 50\n";  // lines 1-2
  EXPECT_NE(error_of(base + "start = random\nlattice_spacing = 3\n").find("r.scene:4: key 'lattice_spacing': start = random (line 3) has no lattice"),
            std::string::npos);
  EXPECT_NE(error_of(base + "start_packing_fraction = 0.2\n").find("r.scene:3: key 'start_packing_fraction': is for 'start = random'"),
            std::string::npos);
  EXPECT_NE(error_of(base + "start = random\nbox = 10\nstart_packing_fraction = 0.2\n")
                .find("r.scene:5: key 'start_packing_fraction': the start is already sized by 'box' on line 4"),
            std::string::npos);
  EXPECT_NE(error_of(base + "start_packing_fraction = 1.2\nstart = random\n").find("r.scene:3: key 'start_packing_fraction': must be < 1"),
            std::string::npos);
  EXPECT_NE(error_of(base + "start = spiral\n").find("r.scene:3: key 'start': must be 'lattice' or 'random'"), std::string::npos);
  EXPECT_NE(error_of(base + "bodies = 10\n").find("r.scene:3: key 'bodies': is the total shared by body lines"), std::string::npos);
  EXPECT_NE(error_of("sphere_type = s 1 1 1\nbodies = 10\nbody = sphere s x=0.5\nbody = sphere s 5\n")
                .find("r.scene:4: key 'body': gives a count while line 3 gives a mole fraction"),
            std::string::npos);
  EXPECT_NE(error_of("sphere_type = s 1 1 1\nbody = sphere s x=1\n").find("r.scene: body lines give mole fractions (x=F) but no 'bodies = N'"),
            std::string::npos);
  EXPECT_NE(error_of("sphere_type = s 1 1 1\nbodies = 10\nbody = sphere s x=0.5\nbody = sphere s x=0.4\n")
                .find("r.scene: the mole fractions of the body lines sum to 0.9"),
            std::string::npos);
  EXPECT_NE(error_of("sphere_type = s 1 1 1\nbodies = 10\nbody = sphere s x=0.99\nbody = sphere s x=0.01\n")
                .find("r.scene:4: key 'body': mole fraction 0.01"),
            std::string::npos);
  EXPECT_NE(error_of("sphere_type = s 1 1 1\nbodies = 10\nbody = sphere s x=1.5\n").find("r.scene:3: key 'body': mole fraction must be in (0, 1]"),
            std::string::npos);
  // Too dense: the message says where, what was reached and what to change.
  const std::string dense = error_of(base.substr(0, 22) + "body = sphere s 400\nstart = random\nstart_packing_fraction = 0.6\nstart_attempts = 50\n");
  EXPECT_EQ(dense.rfind("r.scene:3: key 'start': random start: body ", 0), 0u) << dense;
  EXPECT_NE(dense.find("found no free place in 50 attempts"), std::string::npos) << dense;
  EXPECT_NE(dense.find("lower start_packing_fraction"), std::string::npos) << dense;
}

}  // namespace
}  // namespace fpk
