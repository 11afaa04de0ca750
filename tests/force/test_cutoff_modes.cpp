#include <gtest/gtest.h>

#include "io/scene_file.h"
#include "model/sizes.h"
#include "sim/simulation.h"

namespace fpk {
namespace {

const char* kBinary = R"(
sphere_type = small 1 1 1
sphere_type = big 3 1 1
body = sphere small 20
body = sphere big 7
lattice_spacing = 7
ensemble = nvt
)";

TEST(CutoffModes, GlobalIsTwiceTheLargestDiameterAndPerPairIsTwiceDij) {
  Scene sc = parse_scene(kBinary, "binary");
  const double d_small = bh_diameter(1.0, 1.0, 12, 1.0), d_big = bh_diameter(3.0, 1.0, 12, 1.0);
  {
    Simulation sim(sc.system, sc.params);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) EXPECT_DOUBLE_EQ(sim.cutoff(a, b), 2.0 * d_big);
  }
  sc.params.cutoff_mode = CutoffMode::PerPair;
  Simulation sim(sc.system, sc.params);
  EXPECT_NEAR(sim.cutoff(0, 0), 2.0 * d_small, 1e-14);
  EXPECT_NEAR(sim.cutoff(1, 1), 2.0 * d_big, 1e-14);
  // Additive sigma with a common eps and n: d_ij = (d_i + d_j) / 2 (REFERENCES section 1).
  EXPECT_NEAR(sim.cutoff(0, 1), d_small + d_big, 1e-13);
  sc.params.cutoff_mode = CutoffMode::Global;
  sc.params.r_cut = 7.5;
  Simulation fixed(sc.system, sc.params);
  EXPECT_EQ(fixed.cutoff(0, 1), 7.5);
}

TEST(CutoffModes, BoxSmallerThanTwiceTheCutoffIsRefused) {
  Scene sc = parse_scene(kBinary, "binary");
  sc.system.box = 2.0 * 2.0 * bh_diameter(3.0, 1.0, 12, 1.0) * 0.99;
  try {
    Simulation sim(sc.system, sc.params);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("twice the largest cutoff"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fpk
