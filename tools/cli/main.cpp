// fillerpack command-line tool: runs a scene file and prints what a user needs.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "analysis/block_average.h"
#include "io/error.h"
#include "io/scene_file.h"
#include "model/sizes.h"
#include "sim/simulation.h"

namespace {

const char* kUsage =
    "usage: fillerpack <command> [options]\n"
    "\n"
    "commands:\n"
    "  run SCENE [--threads N] [--steps N] [--checkpoint FILE]\n"
    "        run a scene file; progress goes to stderr, the summary to stdout\n"
    "  --version   print the version\n"
    "  --help      this text\n"
    "\n"
    "Units: the scene's own (reduced: k_B T, sigma, sphere mass). The summary gives the packing\n"
    "fraction (dimensionless) with a block-average error over the second half of the run.\n";

long long parse_count(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < 0) throw fpk::Error("option " + option + ": '" + text + "' is not a count >= 0");
  return v;
}

int run_scene(int argc, char** argv) {
  if (argc < 1) {
    std::fprintf(stderr, "fillerpack run: missing SCENE\n%s", kUsage);
    return 2;
  }
  std::string scene_path, checkpoint;
  long long threads = 0, steps = -1;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    auto need = [&](const char* what) -> std::string {
      if (i + 1 >= argc) throw fpk::Error(std::string("option ") + a + " needs " + what);
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::printf("%s", kUsage);
      return 0;
    } else if (a == "--threads") threads = parse_count(a, need("a thread count"));
    else if (a == "--steps") steps = parse_count(a, need("a step count"));
    else if (a == "--checkpoint") checkpoint = need("a file name");
    else if (!a.empty() && a[0] == '-') throw fpk::Error("unknown option '" + a + "'");
    else if (scene_path.empty()) scene_path = a;
    else throw fpk::Error("more than one scene given ('" + scene_path + "' and '" + a + "')");
  }
  fpk::Scene sc = fpk::load_scene_file(scene_path);
  if (threads > 0) sc.params.threads = static_cast<int>(threads);
  if (steps >= 0) sc.steps = static_cast<uint64_t>(steps);
  fpk::Simulation sim(sc.system, sc.params);
  const fpk::Params& p = sim.params();
  std::printf("fillerpack %s: scene %s\n", FPK_VERSION_STRING, scene_path.c_str());
  std::printf("  %zu bodies, %zu spheres, box side %.4f sigma, n = %d, kT = %g, dt = %g, %d thread(s)\n",
              sc.system.bodies.size(), sc.system.sphere_count(), sc.system.box, p.n, p.kT, p.dt, p.threads);
  std::printf("  cutoff r_c = %.4f sigma (%s), BH diameter (exact) of type 0: d = %.6f sigma\n", sim.cutoff(0, 0),
              p.cutoff_mode == fpk::CutoffMode::PerPair ? "per pair, 2 d_ij" : "global", sim.bh_diameter_of(0));
  if (p.constant_pressure)
    std::printf("  constant pressure: p* = %.4f (s_k = %s), beta p = %.6g sigma^-3, tau_p = %g\n", sc.p_star,
                sc.size_convention.c_str(), p.pressure / p.kT, p.tau_p);
  else
    std::printf("  constant volume\n");
  std::fflush(stdout);

  std::vector<double> xi, pressure, t_trans, t_rot;
  const auto start = std::chrono::steady_clock::now();
  const uint64_t sample_every = sc.steps >= 1000 ? sc.steps / 1000 : 1;
  uint64_t done = 0;
  while (done < sc.steps) {
    const uint64_t chunk = std::min<uint64_t>(sample_every, sc.steps - done);
    sim.run(chunk);
    done += chunk;
    const fpk::Observables o = sim.observables();
    if (done > sc.steps / 2) {
      xi.push_back(o.packing_fraction);
      pressure.push_back(o.pressure);
      t_trans.push_back(o.temperature_trans);
      t_rot.push_back(o.temperature_rot);
    }
    if (done % sc.report_every == 0 || done == sc.steps) {
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double rate = done / (secs > 0 ? secs : 1e-9);
      std::fprintf(stderr, "step %llu/%llu  %.0f steps/s  ETA %.0f s  xi = %.4f  p = %.4g kT/sigma^3  T = %.4f kT\n",
                   (unsigned long long)o.step, (unsigned long long)sc.steps, rate, (sc.steps - done) / rate,
                   o.packing_fraction, o.pressure, o.temperature_trans);
    }
  }
  if (!checkpoint.empty()) sim.save_checkpoint(checkpoint);
  const fpk::MeanError x = fpk::block_average(xi), pr = fpk::block_average(pressure),
                       tt = fpk::block_average(t_trans), tr = fpk::block_average(t_rot);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("summary over the second half of %llu steps (%.1f s wall, %.3g sphere-steps/s):\n",
              (unsigned long long)sc.steps, secs, sc.steps * (double)sc.system.sphere_count() / secs);
  std::printf("  packing fraction xi = %.4f +- %.4f (dimensionless; particle volume / box volume)\n", x.mean, x.error);
  std::printf("  pressure p = %.4f +- %.4f kT/sigma^3 (target %.4f), beta p = %.4f sigma^-3\n", pr.mean, pr.error,
              p.constant_pressure ? p.pressure : NAN, pr.mean / p.kT);
  if (p.constant_pressure) std::printf("  p* = beta p <s> = %.4f +- %.4f\n", pr.mean / p.kT * sc.size_volume_mean,
                                        pr.error / p.kT * sc.size_volume_mean);
  std::printf("  temperature: translational %.4f +- %.4f kT, rotational %.4f +- %.4f kT (target %.4f)\n", tt.mean,
              tt.error, tr.mean, tr.error, p.kT);
  std::printf("  state hash %016llx\n", (unsigned long long)sim.state_hash());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
      std::printf("%s", kUsage);
      return argc < 2 ? 2 : 0;
    }
    if (!std::strcmp(argv[1], "--version")) {
      std::printf("fillerpack %s\n", FPK_VERSION_STRING);
      return 0;
    }
    if (!std::strcmp(argv[1], "run")) return run_scene(argc - 2, argv + 2);
    std::fprintf(stderr, "fillerpack: unknown command '%s'\n%s", argv[1], kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fillerpack: error: %s\n", e.what());
    return 1;
  }
}
