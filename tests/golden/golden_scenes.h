// The golden scenes and how their pinned hash is computed: 500 steps, one thread
// (any thread count gives the same hash; the determinism tests check that).
#pragma once

#include <string>
#include <vector>

#include "io/hash.h"
#include "support/test_scenes.h"

namespace fpk::test {

struct GoldenScene {
  const char* name;
  const char* text;
};

inline std::vector<GoldenScene> golden_scenes() {
  return {{"soft_spheres_npt", kSoftSpheresNpt}, {"cubes125_npt", kCubesNpt}, {"cube_sphere_npt", kCubeSphereNpt}};
}

constexpr int kGoldenSteps = 500;

inline std::string golden_hash(const GoldenScene& g) {
  auto sim = make_sim(g.text, g.name, 2);
  sim->run(kGoldenSteps);
  return hex64(sim->state_hash());
}

}  // namespace fpk::test
