// Every shipped scene (examples/*.scene, tests/data/*.scene) parses, and the study scenes of SPEC
// sections 7 and 8 set up what their comments promise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "io/scene_file.h"
#include "math/error.h"
#include "model/sizes.h"
#include "sim/simulation.h"

namespace fpk {
namespace {

namespace fs = std::filesystem;

// The tests know the golden directory (<src>/tests/golden); the source root is two levels up.
fs::path source_root() { return fs::path(FPK_GOLDEN_DIR).parent_path().parent_path(); }

std::vector<fs::path> scenes_in(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".scene") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

Scene example(const std::string& name) { return load_scene_file((source_root() / "examples" / name).string()); }

int count_of(const Scene& s, int templ) {
  return static_cast<int>(std::count_if(s.system.bodies.begin(), s.system.bodies.end(),
                                        [&](const Body& b) { return b.templ == templ; }));
}

TEST(SceneExamples, EveryExampleParses) {
  const std::vector<fs::path> files = scenes_in(source_root() / "examples");
  EXPECT_GE(files.size(), 7u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.filename().string());
    Scene s;
    EXPECT_NO_THROW(s = load_scene_file(f.string()));
    EXPECT_FALSE(s.system.bodies.empty());
    EXPECT_TRUE(s.params.constant_pressure);
    EXPECT_GT(s.p_star, 0.0);
    EXPECT_NO_THROW(Simulation(s.system, s.params));
  }
}

// Files in tests/data named bad_* must fail with a file:line message; the others must parse.
TEST(SceneExamples, TestDataScenesParseOrFailAsNamed) {
  for (const fs::path& f : scenes_in(source_root() / "tests" / "data")) {
    SCOPED_TRACE(f.filename().string());
    const bool bad = f.filename().string().rfind("bad_", 0) == 0;
    std::string error;
    try {
      load_scene_file(f.string());
    } catch (const Error& e) {
      error = e.what();
    }
    if (!bad) {
      EXPECT_EQ(error, "");
      continue;
    }
    EXPECT_EQ(error.rfind(f.string() + ":", 0), 0u) << error;
  }
  const std::string data = (source_root() / "tests" / "data").string();
  try {
    load_scene_file(data + "/bad_units.scene");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_units.scene:3: key 'kT': kT is for reduced units"), std::string::npos) << e.what();
  }
  try {
    load_scene_file(data + "/bad_number.scene");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_number.scene:3: key 'dt': '1.0x' is not a finite number"), std::string::npos)
        << e.what();
  }
}

TEST(SceneExamples, MonodisperseValidation) {
  const Scene s = example("validation_monodisperse.scene");
  EXPECT_EQ(s.system.bodies.size(), 4000u);
  EXPECT_EQ(s.p_star, 1.0);
  EXPECT_EQ(s.size_convention, "d^3");
}

// The van der Waals one-fluid p* of REFERENCES section 2 (Elliott & Windle's choice): beta p <d^3>.
TEST(SceneExamples, BinaryValidationIsAtVanDerWaalsOneFluidPStarOne) {
  const Scene s = example("validation_binary.scene");
  const double d1 = bh_diameter(1, 1, 12, 1), d2 = bh_diameter(3, 1, 12, 1);
  const double mean_d3 = 0.5 * d1 * d1 * d1 + 0.5 * d2 * d2 * d2;
  EXPECT_NEAR(s.params.pressure / s.params.kT * mean_d3, 1.0, 1e-12);
  EXPECT_EQ(s.size_convention, "d^3");
  EXPECT_EQ(count_of(s, 0), 500);
  EXPECT_EQ(count_of(s, 1), 500);
  EXPECT_EQ(s.params.cutoff_mode, CutoffMode::PerPair);
}

TEST(SceneExamples, Cubes125OnTheSuperlatticeOfSpacing2l) {
  const Scene s = example("cubes125.scene");
  const double l = 2.0 + bh_diameter(1, 1, 12, 1);
  EXPECT_EQ(s.system.bodies.size(), 125u);
  EXPECT_EQ(s.system.sphere_count(), 3250u);
  EXPECT_EQ(s.p_star, 20.0);
  EXPECT_NEAR(s.lattice_spacing, 2.0 * l, 1e-12);
  EXPECT_NEAR(s.system.box, 10.0 * l, 1e-12);
}

// d/l: the free sphere's BH diameter over the cube side, l = 2a + d_cube.
double d_over_l(const Scene& s) {
  const double l = std::cbrt(s.system.templates[0].particle_volume);
  const double d = std::cbrt(6.0 * s.system.templates[1].particle_volume / 3.14159265358979323846);
  return d / l;
}

TEST(SceneExamples, CubeSphereMixturesAtTheirSizeRatio) {
  const Scene mix = example("cube_sphere_mix.scene"), demix = example("demixing.scene");
  EXPECT_NEAR(d_over_l(mix), 0.5, 1e-6);
  EXPECT_NEAR(d_over_l(demix), 1.25, 1e-6);
  for (const Scene* s : {&mix, &demix}) {
    EXPECT_EQ(s->p_star, 20.0);
    EXPECT_EQ(s->size_convention, "particle volume");
    EXPECT_EQ(count_of(*s, 0), count_of(*s, 1));
    EXPECT_EQ(s->system.templates[0].size(), 26);
  }
}

// The real-units cubes are the reduced 125 cubes with the paper's parameter set: same shapes, same p*.
TEST(SceneExamples, RealUnitCubesAreThePapersParameterSet) {
  const Scene r = example("real_units_cubes.scene"), c = example("cubes125.scene");
  EXPECT_EQ(r.units.name, "real");
  EXPECT_NEAR(r.units.kelvin(r.params.kT), 1.0022696, 1e-9);
  EXPECT_NEAR(r.units.energy * kKcalPerMolInAmuA2PerPs2, 1.0 / 1.2, 1e-6);  // lambda^2 / (2 kappa)
  EXPECT_NEAR(r.units.length, 1.2322564, 1e-6);
  EXPECT_NEAR(r.units.mass, 0.0324, 1e-15);
  EXPECT_NEAR(r.units.time, 0.2429765, 1e-6);
  EXPECT_NEAR(r.params.kappa, 4.4996, 1e-4);  // the reduced default 4.5, by the choice of mass
  EXPECT_NEAR(r.params.tau_p, 20.0, 0.01);
  EXPECT_NEAR(r.units.atm(r.params.pressure), 51.2, 0.05);  // the worked example of docs/scene-format.md
  EXPECT_NEAR(r.params.dt * r.units.time, 0.001, 1e-15);
  EXPECT_NEAR(r.params.kappa * r.units.friction(), 0.6, 1e-14);
  EXPECT_NEAR(r.p_star, c.p_star, 1e-12);
  EXPECT_NEAR(r.params.pressure / c.params.pressure, 1.0, 1e-12);
  EXPECT_NEAR(r.system.templates[0].particle_volume / c.system.templates[0].particle_volume, 1.0, 1e-12);
  EXPECT_NEAR(r.system.box / c.system.box, 1.0, 1e-12);
}

}  // namespace
}  // namespace fpk
