// fillerpack_bench: times one scene (see bench_options.cpp for the usage text).
// One scene per process, so the peak resident memory it reports is that scene's.
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench_measure.h"
#include "bench_options.h"
#include "bench_report.h"
#include "io/scene_file.h"
#include "math/error.h"
#include "parallel/memory_policy.h"
#include "peak_memory.h"

namespace {

constexpr int kExitOk = 0, kExitRunFailed = 1, kExitBadInput = 2;

}  // namespace

int main(int argc, char** argv) {
  fpk::keep_large_blocks_mapped();  // parallel/memory_policy.h: the peak at 10^6 spheres
  bench::BenchOptions opt;
  std::unique_ptr<fpk::Simulation> sim;
  try {
    opt = bench::parse_bench_options(std::vector<std::string>(argv + 1, argv + argc));
    if (opt.help) {
      std::printf("%s", bench::kBenchUsage);
      return kExitOk;
    }
    if (opt.csv_header) bench::print_csv_header(stdout);
    if (opt.scene.empty()) return kExitOk;
    fpk::Scene scene = fpk::load_scene_file(opt.scene);
    if (opt.threads > 0) scene.params.threads = opt.threads;
    sim = std::make_unique<fpk::Simulation>(std::move(scene.system), scene.params);  // one copy of the bodies
  } catch (const bench::BenchUsageError& e) {
    std::fprintf(stderr, "fillerpack_bench: %s (see 'fillerpack_bench --help')\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fillerpack_bench: bad scene: %s\n", e.what());
    return kExitBadInput;
  }

  try {
    bench::BenchResult r = bench::measure(*sim, opt.warmup, opt.steps);
    r.label = opt.label;
    r.scene = bench::file_name(opt.scene);
    r.peak_rss_bytes = bench::peak_resident_bytes();
    if (opt.csv) bench::print_csv_row(stdout, r);
    else bench::print_report(stdout, r);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fillerpack_bench: error while running %s: %s\n", opt.scene.c_str(), e.what());
    return kExitRunFailed;
  }
  return kExitOk;
}
