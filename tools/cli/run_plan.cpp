#include "run_plan.h"

#include <algorithm>

namespace cli {

std::string scene_base_name(const std::string& scene_path) {
  const size_t slash = scene_path.find_last_of('/');
  std::string base = slash == std::string::npos ? scene_path : scene_path.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  if (dot != std::string::npos && dot > 0) base.erase(dot);
  return base.empty() ? "fillerpack" : base;
}

RunPlan make_run_plan(const RunOptions& o, const fpk::Scene& sc) {
  RunPlan p;
  p.total_steps = o.steps >= 0 ? static_cast<uint64_t>(o.steps) : sc.steps;
  const uint64_t tenth = std::max<uint64_t>(1, p.total_steps / 10);
  // The scene's report_every was sized for its own step count; a shorter --steps still gets ten reports.
  const uint64_t scene_report = std::max<uint64_t>(1, sc.report_every);
  p.report_every = o.report_every ? o.report_every : (o.steps >= 0 ? std::min(scene_report, tenth) : scene_report);
  p.thermo_every = o.thermo_every ? o.thermo_every : p.report_every;
  p.trajectory_every = o.trajectory_every ? o.trajectory_every : std::max<uint64_t>(1, p.total_steps / 100);
  p.checkpoint_every = o.checkpoint_every ? o.checkpoint_every : p.report_every;
  p.sample_every = p.total_steps >= 1000 ? p.total_steps / 1000 : 1;
  p.order_every = o.order_every ? o.order_every : p.thermo_every;
  p.results = o.results;

  const std::string prefix = o.output.empty() ? scene_base_name(o.scene) : o.output;
  if (!o.no_thermo) p.thermo = o.thermo.empty() ? prefix + ".thermo.csv" : o.thermo;
  if (!o.no_trajectory) p.trajectory = o.trajectory.empty() ? prefix + ".xyz" : o.trajectory;
  if (o.write_spheres) p.spheres = o.spheres.empty() ? prefix + ".spheres.xyz" : o.spheres;
  if (!o.no_checkpoint) {
    p.checkpoint = o.checkpoint.empty() ? prefix + ".ckpt" : o.checkpoint;
    p.samples = p.checkpoint + ".samples";
  }
  return p;
}

}  // namespace cli
