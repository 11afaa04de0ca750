// Scene files: a line-oriented "key = value" text format (see docs/scene-format.md).
// Every error names the file, the line and the key; unknown keys are errors.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "sim/simulation.h"

namespace fpk {

struct Scene {
  System system;
  Params params;
  uint64_t steps = 1000;         // steps to run
  uint64_t report_every = 0;     // 0 = steps / 10
  double p_star = 0.0;           // reduced pressure, if given
  double size_volume_mean = 0.0; // sum_k x_k s_k used to convert p* <-> beta p
  std::string size_convention;   // "d^3" (sphere-only mixtures) or "particle volume"
};

Scene parse_scene(const std::string& text, const std::string& name);
Scene load_scene_file(const std::string& path);

}  // namespace fpk
