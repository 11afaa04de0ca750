// What `run` prints on stdout: the scene and output overview before the run and
// the summary after it, every number with its unit.
#pragma once

#include <cstdint>
#include <string>

#include "analysis/block_average.h"
#include "analysis/cube_order.h"
#include "io/scene_file.h"
#include "live_order.h"
#include "run_plan.h"
#include "samples.h"
#include "sim/simulation.h"

namespace cli {

void print_run_header(const std::string& scene_path, const fpk::Scene& sc, const fpk::Simulation& sim,
                      const RunPlan& plan, bool resumed);

// The summary's numbers, internal units: averages over the second half of the run after an MSER-5 cut,
// each with its block-average error bar.
struct RunSummary {
  size_t samples = 0, discarded = 0;
  bool cut_at_limit = false;
  fpk::MeanError xi, pressure, t_trans, t_rot;
  double size_volume_mean = 0.0, kT = 0.0;  // p* of a pressure: p_star_of()
  double p_star_of(double pressure) const;
  bool has_order = false;      // the scene has cubes and <P2> was sampled
  size_t cubes = 0, order_samples = 0;
  fpk::MeanError p2;
  fpk::IsotropicBaseline iso;  // <P2> of random orientations of as many cubes
  uint64_t hash = 0, step = 0, steps_run = 0;
  double wall_seconds = 0.0;   // this process only (a resumed run's own share)
};

// Random samples behind the run summary's isotropic baseline (the analyze command uses 200 by default).
constexpr size_t kRunBaselineSamples = 50;

RunSummary summarise(const fpk::Simulation& sim, const fpk::Scene& sc, const SummarySamples& samples,
                     const LiveOrder& order, double wall_seconds, uint64_t steps_run);

void print_summary(const fpk::Scene& sc, const fpk::Simulation& sim, const RunPlan& plan, const RunSummary& r);

// The summary as CSV (quantity,value,error,unit; in the scene file's units), written to a temporary file and
// renamed: what `fillerpack sweep` reads from each point's run.
void write_results(const std::string& path, const fpk::Scene& sc, const fpk::Simulation& sim, const RunSummary& r);

}  // namespace cli
