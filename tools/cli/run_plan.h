// What a run will do, once the options meet the scene: total steps, every
// interval, and every output path. One place decides the defaults so that a
// resumed run, given the same options, makes the same decisions.
#pragma once

#include <cstdint>
#include <string>

#include "io/scene_file.h"
#include "options.h"

namespace cli {

struct RunPlan {
  uint64_t total_steps = 0;
  uint64_t report_every = 1, thermo_every = 1, trajectory_every = 1, checkpoint_every = 1;
  uint64_t sample_every = 1;  // summary samples, taken over the second half
  uint64_t order_every = 1;   // live <P2> of the cubes (scenes with cubes only)
  std::string thermo, trajectory, spheres, checkpoint, samples;  // empty: not written
  std::string results;  // the summary as CSV; empty: not written
};

RunPlan make_run_plan(const RunOptions& o, const fpk::Scene& scene);

// "dir/quick_cubes.scene" -> "quick_cubes": outputs land in the current directory.
std::string scene_base_name(const std::string& scene_path);

}  // namespace cli
