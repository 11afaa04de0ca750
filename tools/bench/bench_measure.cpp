#include "bench_measure.h"

#include <chrono>

namespace bench {

BenchResult measure(fpk::Simulation& sim, uint64_t warmup, uint64_t steps) {
  BenchResult r;
  r.spheres = sim.sphere_count();
  r.bodies = sim.body_count();
  r.threads = sim.params().threads;
  r.warmup = warmup;
  r.steps = steps;

  // An overlapping start relaxes once, before step 0: never inside the timing.
  sim.relax_start();
  if (warmup > 0) sim.run(warmup);

  // The phase times and build count are cumulative: the timed stretch is the difference.
  const fpk::PhaseTimes t0 = sim.phase_times();
  const uint64_t builds0 = sim.neighbour_list().build_count();
  const auto start = std::chrono::steady_clock::now();
  sim.run(steps);
  const auto stop = std::chrono::steady_clock::now();
  const fpk::PhaseTimes t1 = sim.phase_times();
  const uint64_t builds1 = sim.neighbour_list().build_count();

  r.wall_s = std::chrono::duration<double>(stop - start).count();
  const double per_step_us = 1e6 / static_cast<double>(steps);
  r.pair_us = (t1.pair - t0.pair) * per_step_us;
  r.neighbour_us = (t1.neighbour - t0.neighbour) * per_step_us;
  r.loads_us = (t1.loads - t0.loads) * per_step_us;
  r.guards_us = (t1.guards - t0.guards) * per_step_us;
  const double total_us = (t1.total - t0.total) * per_step_us;
  r.integrator_us = total_us - r.pair_us - r.neighbour_us - r.loads_us - r.guards_us;
  r.outside_us = r.wall_s * per_step_us - total_us;
  r.rebuilds_per_1000 = 1000.0 * static_cast<double>(builds1 - builds0) / static_cast<double>(steps);

  r.pairs_per_sphere = static_cast<double>(sim.neighbour_list().pair_count()) / static_cast<double>(r.spheres);
  r.skin = sim.neighbour_list().skin();
  r.skin_auto = sim.skin_tuner() != nullptr;
  const fpk::Observables o = sim.observables();
  r.packing_fraction = o.packing_fraction;
  r.temperature_trans = o.temperature_trans;
  return r;
}

}  // namespace bench
