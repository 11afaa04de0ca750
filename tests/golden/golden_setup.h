// The set-up quantities that reach the equations of motion, as bit patterns: for every shipped shape (and a
// user cluster, a mixture and a real-units scene) under both volume conventions, each template's particle
// and size volume, the mean size volume, beta p (the barostat's pressure over kT) and the hash of the state
// before the first step (start positions, orientations, momenta, box). Pinned in tests/golden/setup_bits.txt,
// which only `fpk_golden --regenerate` rewrites: a platform whose libm or compiler changes one bit of the
// set-up fails here by name, before any trajectory differs.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "io/hash.h"
#include "io/scene_file.h"
#include "sim/simulation.h"

namespace fpk::test {

struct SetupBit {
  std::string key;  // "SCENE QUANTITY"
  uint64_t bits;    // the double's bit pattern, or the state hash
  double value;     // for the reader of setup_bits.txt
  bool is_hash;
};

inline uint64_t bits_of(double v) {
  uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

inline std::vector<std::pair<std::string, std::string>> setup_scenes() {
  const std::string head = "n = 12\nsphere_type = s 1 1 1\norientations = random\nensemble = npt\np_star = 7\n"
                           "tau_p = 2\nseed = 21\n";
  const std::vector<std::pair<std::string, std::string>> bodies = {
      {"sphere", "body = sphere s 27\n"},
      {"cube3_hollow", "body = cube 3 hollow s 27\n"},
      {"cube4_filled", "body = cube 4 filled s 27 0.9\n"},
      {"rod5", "body = rod 5 s 27\n"},
      {"platelet_square3", "body = platelet square 3 s 27\n"},
      {"platelet_hex2", "body = platelet hex 2 s 27\n"},
      {"tetrahedron3", "body = tetrahedron 3 s 27\n"},
      {"octahedron3", "body = octahedron 3 s 27\n"},
      {"cluster", "sphere_type = big 1 1 1\nsphere_type = small 0.5 1 1\nbody = cluster water_like.cluster 27\n"},
      {"cube_sphere_mix", "sphere_type = c 1.3 1 1\nbody = cube 3 hollow c x=0.25\nbody = sphere s x=0.75\n"
                          "bodies = 32\n"},
  };
  std::vector<std::pair<std::string, std::string>> scenes;
  for (const char* volume : {"hull", "union"})
    for (const auto& b : bodies)
      scenes.push_back({b.first + "_" + volume, head + b.second + "volume = " + volume + "\n"});
  scenes.push_back({"real_units_cubes",
                    "units = real\nn = 12\ntemperature = 300 K\nkappa = 0.6 amu/ps\ndt = 0.001 ps\n"
                    "sphere_type = c 5 0.2 32.4\nbody = cube 3 hollow c 27\norientations = random\n"
                    "ensemble = npt\npressure = 250 atm\ntau_p = 4.86 ps\nseed = 804\n"});
  return scenes;
}

// data_dir: where the cluster scene's file is looked for (FPK_TEST_DATA_DIR).
inline std::vector<SetupBit> setup_bits(const std::string& data_dir) {
  std::vector<SetupBit> out;
  auto add = [&](const std::string& key, double v) { out.push_back({key, bits_of(v), v, false}); };
  for (const auto& [name, text] : setup_scenes()) {
    Scene sc = parse_scene(text, data_dir + "/" + name + ".scene");
    for (size_t k = 0; k < sc.system.templates.size(); ++k) {
      const BodyTemplate& t = sc.system.templates[k];
      add(name + " template" + std::to_string(k) + ".particle_volume", t.particle_volume);
      add(name + " template" + std::to_string(k) + ".size_volume", t.size_volume);
    }
    add(name + " size_volume_mean", sc.size_volume_mean);
    add(name + " beta_p", sc.params.pressure / sc.params.kT);
    add(name + " dt", sc.params.dt);
    out.push_back({name + " state_hash_step0", Simulation(sc.system, sc.params).state_hash(), 0.0, true});
  }
  return out;
}

inline std::string setup_bits_text(const std::vector<SetupBit>& bits) {
  std::string text = "# SCENE QUANTITY BITS VALUE (tests/golden/golden_setup.h; fpk_golden --regenerate rewrites it)\n";
  char line[256];
  for (const SetupBit& b : bits) {
    if (b.is_hash)
      std::snprintf(line, sizeof line, "%s %s -\n", b.key.c_str(), hex64(b.bits).c_str());
    else
      std::snprintf(line, sizeof line, "%s %s %.17g\n", b.key.c_str(), hex64(b.bits).c_str(), b.value);
    text += line;
  }
  return text;
}

}  // namespace fpk::test
