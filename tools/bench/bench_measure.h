// One timed stretch of a simulation: the counters before and after, turned into
// per-step figures. Only the public Simulation API is used, so the engine's
// internals can change without touching the benchmark.
#pragma once

#include <cstdint>
#include <string>

#include "sim/simulation.h"

namespace bench {

struct BenchResult {
  std::string label, scene;  // scene: the file name only, never a directory of the machine that ran it
  uint64_t spheres = 0, bodies = 0;
  int threads = 0;
  uint64_t warmup = 0, steps = 0;
  double wall_s = 0.0;
  // Microseconds per timed step, from Simulation::phase_times(); integrator = total minus the others.
  double pair_us = 0.0, neighbour_us = 0.0, loads_us = 0.0, guards_us = 0.0, integrator_us = 0.0;
  double outside_us = 0.0;  // wall time per step outside Simulation::step (the run loop itself)
  double rebuilds_per_1000 = 0.0;
  double pairs_per_sphere = 0.0;  // in the neighbour list at the end (within r_c + skin)
  double skin = 0.0;              // the list's skin at the end (scene length units)
  bool skin_auto = false;         // chosen by timing (skin = auto)
  double packing_fraction = 0.0, temperature_trans = 0.0;
  uint64_t peak_rss_bytes = 0;

  double steps_per_s() const { return wall_s > 0.0 ? steps / wall_s : 0.0; }
  double sphere_steps_per_s() const { return steps_per_s() * static_cast<double>(spheres); }
  double peak_rss_mib() const { return peak_rss_bytes / (1024.0 * 1024.0); }
  double peak_rss_bytes_per_sphere() const { return spheres ? static_cast<double>(peak_rss_bytes) / spheres : 0.0; }
};

// Runs warmup steps untimed, then steps timed, on sim; fills everything but label, scene and peak memory.
BenchResult measure(fpk::Simulation& sim, uint64_t warmup, uint64_t steps);

}  // namespace bench
