// fillerpack_scaling: the cost per sphere-step of several scenes, timed in interleaved rounds in one process,
// and each scene's cost as a ratio to the first scene's, with an error bar.
//
// Why not fillerpack_bench once per scene: this machine's speed drifts by 15-30% over minutes, more than the
// margins being measured (for example, the 20% cost growth allowed from 4000 to 10^6 spheres). In one round
// every scene runs for about the same wall time, one after the other, so a drift slower than a round is
// common to all of them and cancels in that round's ratios; the spread of the ratios over rounds is the
// error bar. Only the public Simulation API is used.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench_options.h"
#include "io/scene_file.h"
#include "sim/simulation.h"
#include "parallel/memory_policy.h"

#include <sched.h>  // sched_setaffinity: the --cpu option (Linux)

namespace {

bool cpu_allowed(int cpu) {
  cpu_set_t set;
  return sched_getaffinity(0, sizeof set, &set) == 0 && CPU_ISSET(cpu, &set);
}

constexpr int kExitOk = 0, kExitRunFailed = 1, kExitBadInput = 2;

const char* const kUsage =
    "usage: fillerpack_scaling [--rounds R] [--round-seconds S] [--min-steps M]\n"
    "                          [--warmup STEPS] [--threads N] [--cpu C] SCENE [[...] SCENE ...]\n"
    "\n"
    "Times several scenes in interleaved rounds in one process and reports the cost per sphere-step of\n"
    "each (nanoseconds, in total and per phase) and its ratio to the first scene's. Each round runs every\n"
    "scene for about S seconds in turn, so that the machine's drifting speed is common to the scenes of a\n"
    "round and cancels in its ratios; the ratio is given as the median over rounds and as the mean with\n"
    "its standard error. A scene may be named more than once, with other threads or another CPU.\n"
    "\n"
    "  --rounds R         rounds, 2..1000 (default 8)\n"
    "  --round-seconds S  wall seconds per scene and round, 1..600 (default 3)\n"
    "  --min-steps M      at least M steps per scene and round, 1..10^6 (default 20: several list rebuilds,\n"
    "                     so that each round times the rebuilds at their mean rate)\n"
    "  --warmup STEPS     untimed steps of the scenes named after it, 0..10^9 (default 1000)\n"
    "  --threads N        worker threads of the scenes named after it, 1..1024 (default: each scene's own)\n"
    "  --cpu C            run the one-thread scenes named after it on CPU C only (Linux; 'any', the\n"
    "                     default, lets the system choose)\n"
    "  -h, --help         this text\n"
    "\n"
    "Thread scaling: name a scene first with N threads, then N times with one thread, each on its own CPU\n"
    "(--threads 2 s.scene --threads 1 --cpu 0 s.scene --cpu 1 s.scene). The ratios to the first are then the\n"
    "speed-ups over one thread on each CPU, and a last line gives the parallel efficiency: the N-thread speed\n"
    "over the sum of the one-thread speeds, per round (a machine whose CPUs differ in speed cannot reach N\n"
    "times its fastest one).\n"
    "\n"
    "Exit status: 0 done, 1 a simulation failed while running, 2 bad command line or bad scene.\n";

struct SceneRun {
  std::string file;
  uint64_t warmup = 1000;
  int threads = 0;  // 0: the scene's own
  int cpu = -1;     // -1: any
};

struct Options {
  bool help = false;
  uint64_t rounds = 8, round_seconds = 3, min_steps = 20;
  std::vector<SceneRun> scenes;
};

Options parse(const std::vector<std::string>& args) {
  Options o;
  SceneRun next;  // the settings of the scenes named from here on
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* what) -> const std::string& {
      if (i + 1 >= args.size()) throw bench::BenchUsageError("option " + a + " needs " + what);
      return args[++i];
    };
    if (a == "-h" || a == "--help") o.help = true;
    else if (a == "--threads") next.threads = static_cast<int>(bench::parse_count(a, value("a thread count"), 1, 1024));
    else if (a == "--cpu") {
      const std::string& c = value("a CPU number or 'any'");
      next.cpu = c == "any" ? -1 : static_cast<int>(bench::parse_count(a, c, 0, CPU_SETSIZE - 1));
      if (next.cpu >= 0 && !cpu_allowed(next.cpu))
        throw bench::BenchUsageError("option --cpu: this process may not run on CPU " + c);
    }
    else if (a == "--rounds") o.rounds = bench::parse_count(a, value("a count"), 2, 1000);
    else if (a == "--round-seconds") o.round_seconds = bench::parse_count(a, value("seconds"), 1, 600);
    else if (a == "--min-steps") o.min_steps = bench::parse_count(a, value("a step count"), 1, 1000000);
    else if (a == "--warmup") next.warmup = bench::parse_count(a, value("a step count"), 0, 1000000000);
    else if (a.size() > 1 && a[0] == '-') throw bench::BenchUsageError("unknown option '" + a + "'");
    else {
      next.file = a;
      o.scenes.push_back(next);
    }
  }
  if (!o.help && o.scenes.size() < 2) throw bench::BenchUsageError("give at least two scenes to compare");
  return o;
}

// Nanoseconds per sphere-step of one timed stretch, by phase (as in fillerpack_bench).
struct Cost {
  double total = 0.0, pair = 0.0, neighbour = 0.0, rest = 0.0;
};

struct Timed {
  std::string name, file;
  int cpu = -1;
  std::unique_ptr<fpk::Simulation> sim;
  double steps_per_s = 0.0;  // from the last stretch: sizes the next round
  std::vector<Cost> rounds;
};

// While alive, the calling thread runs on one CPU only; then on the CPUs it had before. The pool's workers
// are started before any pinning (Simulation's constructor) and keep the process's whole set.
class PinnedToCpu {
 public:
  explicit PinnedToCpu(int cpu) : pinned_(cpu >= 0) {
    if (!pinned_) return;
    sched_getaffinity(0, sizeof saved_, &saved_);
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    if (sched_setaffinity(0, sizeof one, &one) != 0) throw std::runtime_error("cannot run on CPU " + std::to_string(cpu));
  }
  ~PinnedToCpu() {
    if (pinned_) sched_setaffinity(0, sizeof saved_, &saved_);
  }
  PinnedToCpu(const PinnedToCpu&) = delete;
  PinnedToCpu& operator=(const PinnedToCpu&) = delete;

 private:
  bool pinned_;
  cpu_set_t saved_;
};

Cost run_timed(Timed& t, uint64_t steps) {
  const PinnedToCpu pin(t.cpu);
  const fpk::PhaseTimes a = t.sim->phase_times();
  const auto t0 = std::chrono::steady_clock::now();
  t.sim->run(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const fpk::PhaseTimes b = t.sim->phase_times();
  t.steps_per_s = wall > 0.0 ? steps / wall : 1e9;
  const double per = 1e9 / (static_cast<double>(t.sim->sphere_count()) * static_cast<double>(steps));
  Cost c;
  c.total = (b.total - a.total) * per;
  c.pair = (b.pair - a.pair) * per;
  c.neighbour = (b.neighbour - a.neighbour) * per;
  c.rest = c.total - c.pair - c.neighbour;
  return c;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

template <class F>
std::vector<double> column(const std::vector<Cost>& rounds, F f) {
  std::vector<double> v;
  for (const Cost& c : rounds) v.push_back(f(c));
  return v;
}

// "median, mean +- s.e. (range lo..hi)" of per-round values.
std::string spread(const std::vector<double>& v) {
  double mean = 0.0, var = 0.0;
  for (double x : v) mean += x / v.size();
  for (double x : v) var += (x - mean) * (x - mean) / (v.size() - 1);
  char text[160];
  std::snprintf(text, sizeof text, "%.3f, %.3f +- %.3f (range %.3f..%.3f)", median(v), mean, std::sqrt(var / v.size()),
                *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()));
  return text;
}

// The parallel efficiency when the first scene runs on T > 1 threads and is named again T times with one
// thread, each pinned to its own CPU: per round, the first's speed over the sum of the one-thread speeds.
void report_efficiency(const std::vector<Timed>& timed) {
  const Timed& many = timed.front();
  const int threads = many.sim->params().threads;
  std::vector<const Timed*> ones;
  std::vector<int> cpus;
  for (const Timed& t : timed)
    if (t.file == many.file && t.sim->params().threads == 1 && t.cpu >= 0 &&
        std::find(cpus.begin(), cpus.end(), t.cpu) == cpus.end()) {
      ones.push_back(&t);
      cpus.push_back(t.cpu);
    }
  if (threads < 2 || many.cpu >= 0 || static_cast<int>(ones.size()) != threads) return;
  std::vector<double> efficiency, speedup;
  for (size_t r = 0; r < many.rounds.size(); ++r) {
    double one_speeds = 0.0;  // sphere-steps per ns
    for (const Timed* t : ones) one_speeds += 1.0 / t->rounds[r].total;
    efficiency.push_back(1.0 / many.rounds[r].total / one_speeds);
    speedup.push_back(threads * efficiency.back());
  }
  std::printf("\n%s on %d threads against one thread on each of CPUs", many.name.c_str(), threads);
  for (int c : cpus) std::printf(" %d", c);
  std::printf(", per round:\n  parallel efficiency (speed / sum of the one-thread speeds): %s\n", spread(efficiency).c_str());
  std::printf("  speed-up over the mean one-thread speed (%d x efficiency):     %s\n", threads, spread(speedup).c_str());
}

void report(const std::vector<Timed>& timed, const Options& o) {
  std::printf("%zu rounds of about %llu s per scene; medians over rounds, ns per sphere-step\n", timed.front().rounds.size(),
              static_cast<unsigned long long>(o.round_seconds));
  std::printf("%-24s %9s %7s %4s %8s %8s %9s %8s   %s\n", "scene", "spheres", "threads", "cpu", "total", "pair",
              "neighbour", "rest", "ratio to first: median, mean +- s.e. (range)");
  const std::vector<Cost>& first = timed.front().rounds;
  for (const Timed& t : timed) {
    std::vector<double> ratio;
    for (size_t r = 0; r < t.rounds.size(); ++r) ratio.push_back(t.rounds[r].total / first[r].total);
    const std::string cpu = t.cpu < 0 ? "any" : std::to_string(t.cpu);
    std::printf("%-24s %9zu %7d %4s %8.1f %8.1f %9.1f %8.1f   %s\n", t.name.c_str(), t.sim->sphere_count(),
                t.sim->params().threads, cpu.c_str(), median(column(t.rounds, [](const Cost& c) { return c.total; })),
                median(column(t.rounds, [](const Cost& c) { return c.pair; })),
                median(column(t.rounds, [](const Cost& c) { return c.neighbour; })),
                median(column(t.rounds, [](const Cost& c) { return c.rest; })), spread(ratio).c_str());
  }
  report_efficiency(timed);
}

}  // namespace

int main(int argc, char** argv) {
  fpk::keep_large_blocks_mapped();  // parallel/memory_policy.h: the peak at 10^6 spheres
  Options o;
  std::vector<Timed> timed;
  try {
    o = parse(std::vector<std::string>(argv + 1, argv + argc));
    if (o.help) {
      std::printf("%s", kUsage);
      return kExitOk;
    }
    for (const SceneRun& run : o.scenes) {
      fpk::Scene scene = fpk::load_scene_file(run.file);
      if (run.threads > 0) scene.params.threads = run.threads;
      if (run.cpu >= 0 && scene.params.threads != 1)
        throw bench::BenchUsageError("option --cpu pins one-thread runs only, and " + run.file + " runs on " +
                                     std::to_string(scene.params.threads) + " threads (give --threads 1 before it)");
      Timed t;
      t.name = bench::scene_label(run.file);
      t.file = run.file;
      t.cpu = run.cpu;
      t.sim = std::make_unique<fpk::Simulation>(std::move(scene.system), scene.params);
      timed.push_back(std::move(t));
    }
  } catch (const bench::BenchUsageError& e) {
    std::fprintf(stderr, "fillerpack_scaling: %s (see 'fillerpack_scaling --help')\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fillerpack_scaling: bad scene: %s\n", e.what());
    return kExitBadInput;
  }

  try {
    for (size_t k = 0; k < timed.size(); ++k) {
      std::fprintf(stderr, "%s: %llu warmup steps\n", timed[k].name.c_str(), static_cast<unsigned long long>(o.scenes[k].warmup));
      timed[k].sim->run(o.scenes[k].warmup);
      run_timed(timed[k], o.min_steps);  // a first speed to size the rounds
    }
    for (uint64_t r = 0; r < o.rounds; ++r) {
      for (Timed& t : timed) {
        const auto steps = static_cast<uint64_t>(std::max<double>(o.min_steps, t.steps_per_s * o.round_seconds));
        t.rounds.push_back(run_timed(t, steps));
      }
      std::fprintf(stderr, "round %llu of %llu: %s %.3f\n", static_cast<unsigned long long>(r + 1),
                   static_cast<unsigned long long>(o.rounds), timed.back().name.c_str(),
                   timed.back().rounds.back().total / timed.front().rounds.back().total);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fillerpack_scaling: error while running: %s\n", e.what());
    return kExitRunFailed;
  }
  report(timed, o);
  return kExitOk;
}
