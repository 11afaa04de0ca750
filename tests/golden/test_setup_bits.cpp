// Every set-up quantity that feeds the dynamics has the bits pinned in tests/golden/setup_bits.txt, on every
// compiler and CPU (golden_setup.h says which quantities and why).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "golden/golden_setup.h"

namespace fpk {
namespace {

std::map<std::string, std::string> pinned_setup_bits() {
  std::map<std::string, std::string> pinned;
  std::ifstream in(std::string(FPK_GOLDEN_DIR) + "/setup_bits.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string scene, quantity, bits;
    words >> scene >> quantity >> bits;
    pinned[scene + " " + quantity] = bits;
  }
  return pinned;
}

TEST(GoldenSetup, EveryShapeAndConventionGivesThePinnedBits) {
  const std::map<std::string, std::string> pinned = pinned_setup_bits();
  ASSERT_FALSE(pinned.empty()) << "no pinned values in " << FPK_GOLDEN_DIR << "/setup_bits.txt";
  size_t checked = 0;
  std::map<std::string, double> v;
  for (const test::SetupBit& b : test::setup_bits(FPK_TEST_DATA_DIR)) {
    v[b.key] = b.value;
    const auto it = pinned.find(b.key);
    if (it == pinned.end()) {
      ADD_FAILURE() << b.key << " is not pinned (fpk_golden --regenerate tests/golden)";
      continue;
    }
    EXPECT_EQ(hex64(b.bits), it->second) << b.key << " = " << b.value;
    ++checked;
  }
  EXPECT_EQ(checked, pinned.size()) << "setup_bits.txt pins quantities that are no longer computed";

  // The pins cover what they claim: both conventions give different volumes for a shaped body, and the
  // mixture's beta p is p* over the mole-fraction mean of the size volumes. (One test: the union volumes'
  // quadrature takes seconds, minutes under an emulator.)
  EXPECT_NE(v.at("rod5_hull template0.particle_volume"), v.at("rod5_union template0.particle_volume"));
  EXPECT_EQ(v.at("sphere_hull template0.size_volume"), v.at("sphere_hull size_volume_mean"));
  const double s_mean = 0.25 * v.at("cube_sphere_mix_hull template0.size_volume") +
                        0.75 * v.at("cube_sphere_mix_hull template1.size_volume");
  EXPECT_NEAR(v.at("cube_sphere_mix_hull beta_p"), 7.0 / s_mean, 1e-12 * 7.0 / s_mean);
}

}  // namespace
}  // namespace fpk
