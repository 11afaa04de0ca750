// The golden scenes and how their pinned hash is computed: a fixed number of steps on two threads
// (any thread count gives the same hash; the determinism tests check that). hosts_100steps is the
// scene file every host program (C, Fortran, Python) also runs through the C ABI.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/hash.h"
#include "support/test_scenes.h"

namespace fpk::test {

struct GoldenScene {
  std::string name;
  std::string text;
  int steps;
};

inline std::string read_text_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::vector<GoldenScene> golden_scenes() {
  return {{"soft_spheres_npt", kSoftSpheresNpt, 500},
          {"cubes125_npt", kCubesNpt, 500},
          {"cube_sphere_npt", kCubeSphereNpt, 500},
          {"hosts_100steps", read_text_file(std::string(FPK_TEST_DATA_DIR) + "/hosts.scene"), 100}};
}

// The hash pinned for scene `name` in `dir` (tests/golden/NAME.hash); "" if the file is missing.
inline std::string pinned_hash(const std::string& dir, const std::string& name) {
  std::ifstream in(dir + "/" + name + ".hash");
  std::string h;
  in >> h;
  return h;
}

inline std::string golden_hash(const GoldenScene& g) {
  auto sim = make_sim(g.text.c_str(), g.name.c_str(), 2);
  sim->run(g.steps);
  return hex64(sim->state_hash());
}

// The checkpoint that crosses platforms: hosts_100steps stopped halfway, on two threads, as written on
// x86-64 (tests/golden/hosts_step50.ckpt). Every platform must write these bytes and resume them to the
// golden hash (tests/portability/test_checkpoint_portability.cpp).
inline const char* kPortableCheckpoint = "hosts_step50.ckpt";
constexpr int kPortableCheckpointStep = 50;

inline void save_portable_checkpoint(const std::string& path) {
  const GoldenScene g = golden_scenes().back();
  auto sim = make_sim(g.text.c_str(), g.name.c_str(), 2);
  sim->run(kPortableCheckpointStep);
  sim->save_checkpoint(path);
}

}  // namespace fpk::test
