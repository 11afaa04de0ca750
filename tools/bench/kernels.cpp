// Google Benchmark kernels on the 4000-sphere fluid of scenes/spheres4000.scene (p* = 1, xi ~ 0.21):
//   BM_VerletListBuild  one Verlet-list build of spheres in cell order (fpk::VerletList::build, no thread pool)
//   BM_PairForces       the pair loop of a step, timed by Simulation::phase_times().pair
//   BM_Step             one whole Simulation::step
//   BM_OffsetHullRoundCluster  the offset-hull particle volume of a 3000-sphere round cluster (set-up cost)
// items/s is sphere-steps/s (for the list build: spheres listed per second). The pair loop is timed through
// the public Simulation API rather than by calling fpk::PairForces::compute directly, so the kernels keep
// compiling while the engine's internals change; the list build uses only VerletList's public interface.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include <cmath>

#include "io/scene_file.h"
#include "math/det_math.h"
#include "model/convex_hull.h"
#include "neighbor/verlet_list.h"
#include "sim/simulation.h"

namespace {

constexpr uint64_t kWarmupSteps = 500;  // from the lattice start to a fluid, so the list is a fluid's

// One equilibrated fluid, shared by all kernels (building and warming it takes about a second).
fpk::Simulation& fluid() {
  static std::unique_ptr<fpk::Simulation> sim = [] {
    fpk::Scene sc = fpk::load_scene_file(FPK_BENCH_SCENES_DIR "/spheres4000.scene");
    auto s = std::make_unique<fpk::Simulation>(sc.system, sc.params);
    s->run(kWarmupSteps);
    return s;
  }();
  return *sim;
}

// Sphere coordinates of a free-sphere system: each body is one sphere at its centre R.
struct FreeSphereCoords {
  std::vector<double> x, y, z;
  std::vector<int32_t> body, type;
  // Field by field from a zeroed struct, so fields the engine adds later (such as a slot -> id map) stay null.
  fpk::SphereCoords view() const {
    fpk::SphereCoords v{};
    v.x = x.data();
    v.y = y.data();
    v.z = z.data();
    v.body = body.data();
    v.type = type.data();
    v.count = x.size();
    return v;
  }
};

FreeSphereCoords coords_of(const fpk::System& s) {
  FreeSphereCoords c;
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    const fpk::Body& b = s.bodies[i];
    c.x.push_back(b.R.x);
    c.y.push_back(b.R.y);
    c.z.push_back(b.R.z);
    c.body.push_back(static_cast<int32_t>(i));
    c.type.push_back(s.templates[b.templ].sphere_types.at(0));
  }
  return c;
}

void BM_VerletListBuild(benchmark::State& state) {
  fpk::Simulation& sim = fluid();
  FreeSphereCoords c = coords_of(sim.system());
  const int ntypes = static_cast<int>(sim.system().types.size());
  std::vector<double> cut;
  for (int a = 0; a < ntypes; ++a)
    for (int b = 0; b < ntypes; ++b) cut.push_back(sim.cutoff(a, b));
  fpk::VerletList list;
  list.configure(cut, ntypes, sim.params().skin);
  // In cell order, as the simulation keeps its spheres at every rebuild.
  std::vector<uint32_t> order;
  list.spatial_order(c.view(), sim.system().box, order);
  FreeSphereCoords sorted;
  for (uint32_t k : order) {
    sorted.x.push_back(c.x[k]);
    sorted.y.push_back(c.y[k]);
    sorted.z.push_back(c.z[k]);
    sorted.body.push_back(c.body[k]);
    sorted.type.push_back(c.type[k]);
  }
  c = sorted;
  for (auto _ : state) {
    list.build(c.view(), sim.system().box);
    benchmark::DoNotOptimize(list.pair_count());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * c.x.size()));
  state.counters["pairs"] = static_cast<double>(list.pair_count());
  state.SetLabel("items/s = spheres listed/s");
}

void BM_PairForces(benchmark::State& state) {
  fpk::Simulation& sim = fluid();
  sim.set_threads(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const double before = sim.phase_times().pair;
    sim.step();
    state.SetIterationTime(sim.phase_times().pair - before);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * sim.system().sphere_count()));
  state.SetLabel("items/s = sphere-steps/s");
}

void BM_Step(benchmark::State& state) {
  fpk::Simulation& sim = fluid();
  sim.set_threads(static_cast<int>(state.range(0)));
  for (auto _ : state) sim.step();
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * sim.system().sphere_count()));
  state.SetLabel("items/s = sphere-steps/s");
}

// 3000 points on a sphere of radius 10 (6000 hull facets), spheres of radius 0.5: the pruned half-space
// intersection (model/convex_hull.h) against the O(F^2) reference's 6 s.
void BM_OffsetHullRoundCluster(benchmark::State& state) {
  std::vector<fpk::Vec3> p;
  const double ga = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < 3000; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / 3000, r = std::sqrt(1.0 - z * z);
    p.emplace_back(10 * r * fpk::det_cos(ga * i), 10 * r * fpk::det_sin(ga * i), 10 * z);
  }
  for (auto _ : state) benchmark::DoNotOptimize(fpk::offset_hull_volume(p, 0.5));
}

}  // namespace

BENCHMARK(BM_OffsetHullRoundCluster)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VerletListBuild)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PairForces)->ArgName("threads")->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Step)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
