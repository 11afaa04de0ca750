#include <gtest/gtest.h>

#include <string>

#include "io/error.h"
#include "io/scene_file.h"

namespace fpk {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "test.scene");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const std::string kBase = "sphere_type = s 1 1 1\nbody = sphere s 8\n";

TEST(SceneFile, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of(kBase + "kappa = 4.5\nbogus = 3\n"), "test.scene:4: key 'bogus': unknown key");
  EXPECT_NE(error_of(kBase + "dt = -1\n").find("test.scene:3: key 'dt': must be > 0"), std::string::npos);
  EXPECT_NE(error_of(kBase + "n = 3\n").find("key 'n': must be in 6..400"), std::string::npos);
  EXPECT_NE(error_of(kBase + "kT = nan\n").find("key 'kT'"), std::string::npos);
  EXPECT_NE(error_of(kBase + "dt = 0.1\ndt = 0.2\n").find("test.scene:4: key 'dt': is given twice"), std::string::npos);
  EXPECT_NE(error_of("body = sphere q 8\n").find("unknown sphere type 'q'"), std::string::npos);
  EXPECT_NE(error_of("sphere_type = s 1 1 1\n").find("no bodies"), std::string::npos);
  EXPECT_NE(error_of(kBase + "just words\n").find("test.scene:3: expected 'key = value'"), std::string::npos);
  EXPECT_NE(error_of(kBase + "ensemble = npt\n").find("needs p_star or beta_p"), std::string::npos);
}

TEST(SceneFile, ReducedPressureUsesTheSizeConventionOfSpec3) {
  // Sphere-only: s = d^3, so beta p = p* / d^3.
  Scene s = parse_scene(kBase + "p_star = 2\n", "spheres");
  const double d = 1.0555465648;
  EXPECT_EQ(s.size_convention, "d^3");
  EXPECT_NEAR(s.params.pressure, 2.0 / (d * d * d), 1e-9);
  EXPECT_TRUE(s.params.constant_pressure);
  // With cubes: s = particle volume (l^3 for the cube, pi d^3 / 6 for the sphere), mole-fraction weighted.
  Scene m = parse_scene("sphere_type = s 1 1 1\nbody = cube 3 hollow s 4\nbody = sphere s 4\np_star = 20\n", "mix");
  const double l = 2.0 + d, mean_s = 0.5 * (l * l * l) + 0.5 * (3.14159265358979 * d * d * d / 6.0);
  EXPECT_EQ(m.size_convention, "particle volume");
  EXPECT_NEAR(m.params.pressure, 20.0 / mean_s, 1e-9);
  EXPECT_EQ(m.system.bodies.size(), 8u);
}

}  // namespace
}  // namespace fpk
