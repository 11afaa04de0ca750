// Scenes shared between tests (the determinism and golden tests, the golden tool, the compression and guard tests).
#pragma once

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "io/scene_file.h"
#include "sim/simulation.h"

namespace fpk::test {

// Monodisperse soft spheres at constant pressure.
inline const char* kSoftSpheresNpt = R"(
n = 12
sphere_type = s 1 1 1
body = sphere s 512
lattice_spacing = 1.45
ensemble = npt
p_star = 1
tau_p = 2
seed = 11
)";

// 125 of the paper's 26-sphere cubes at constant pressure.
inline const char* kCubesNpt = R"(
n = 12
sphere_type = s 1 1 1
body = cube 3 hollow s 125
orientations = random
lattice_spacing = 4.6
ensemble = npt
p_star = 10
tau_p = 2
seed = 12
)";

// A cube-sphere mixture at constant pressure.
inline const char* kCubeSphereNpt = R"(
n = 12
sphere_type = c 1 1 1
sphere_type = s 1 1 1
body = cube 3 hollow c 27
body = sphere s 100
orientations = random
lattice_spacing = 4.6
ensemble = npt
p_star = 5
tau_p = 2
seed = 13
)";

// A 3:1 binary sphere mixture with per-pair cutoffs: the list is built by size class (verlet_list.h), where a
// pair of unlike spheres sits under the big one, whatever its slot. A dilute start, so no relaxation is due.
inline const char* kBinaryPerPairNpt = R"(
n = 12
sphere_type = small 1 1 1
sphere_type = big 3 1 1
body = sphere small 729
body = sphere big 27
cutoff = per_pair
lattice_spacing = 3.3
ensemble = npt
p_star = 1
tau_p = 2
seed = 14
)";

// A blend of 18 size classes: a log-normal (sigma_ln 0.3) of spheres beside a narrower one of rods, 1500 bodies
// at p* = 1 with per-pair cutoffs (the blend defaults: random start, recommended dt), so that every class pair
// has its own cutoff and the list is built by size class.
inline const char* kBlend18Classes = R"(
n = 12
sphere_type = glass 1 1 1
sphere_type = fibre 1 1 1
psd = beads lognormal 2 1.35
psd = rods lognormal 2.5 1.1
component = beads sphere glass psd=beads volume=0.8
component = fibres rod 3 fibre psd=rods volume=0.2
size_classes = 18
bodies = 1500
p_star = 1
tau_p = 2
seed = 1618
)";

// 27 of the paper's cubes on the 2l superlattice (start p* about 0.1) at p* = 20: the hard case of the
// compression protocol and the guards (no compression key: each test adds the one it needs).
inline const char* kCubesLatticeToPStar20 = R"(
n = 12
sphere_type = s 1 1 1
body = cube 3 hollow s 27
orientations = random
ensemble = npt
p_star = 20
tau_p = 5
seed = 712
)";

// skin: NaN keeps the scene's own; a length, or kAutoSkin.
inline std::unique_ptr<Simulation> make_sim(const char* scene_text, const std::string& name, int threads = 1,
                                            double skin = std::numeric_limits<double>::quiet_NaN()) {
  Scene sc = parse_scene(scene_text, name);
  sc.params.threads = threads;
  if (!std::isnan(skin)) sc.params.skin = skin;
  return std::make_unique<Simulation>(std::move(sc.system), std::move(sc.params));
}

}  // namespace fpk::test
