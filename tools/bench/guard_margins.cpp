// guard_margins SCENE STEPS [--compression MODE[:STEPS]]: how close a run comes to the guard thresholds
// (sim/guards.h). Runs the scene with the guards off (so that it never stops early) and prints, before and
// after kGuardSettleSteps, the largest omega dt of the stiffest contact and the largest and smallest
// translational and rotational temperature in units of T_eq, sampled every kGuardEvery steps as the guards
// do. docs/hard-cases.md chose the thresholds from these numbers.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "io/scene_file.h"
#include "math/error.h"
#include "sim/compression.h"
#include "sim/simulation.h"

namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  uint64_t at_hi = 0;
  void add(double v, uint64_t step) {
    if (!(v == v)) return;  // NaN: no such temperature
    lo = std::min(lo, v);
    if (v > hi) hi = v, at_hi = step;
  }
  std::string text() const {
    if (hi < lo) return "-";
    char b[96];
    std::snprintf(b, sizeof b, "%.3g..%.3g (max at step %llu)", lo, hi, static_cast<unsigned long long>(at_hi));
    return b;
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: guard_margins SCENE STEPS [--compression off|auto|ramp[:STEPS]]\n");
    return 2;
  }
  try {
    fpk::Scene sc = fpk::load_scene_file(argv[1]);
    char* end = nullptr;
    const uint64_t steps = std::strtoull(argv[2], &end, 10);
    if (!(*argv[2] >= '1' && *argv[2] <= '9') || *end != '\0')
      throw fpk::Error(std::string("STEPS: expected a whole number >= 1, got '") + argv[2] + "'");
    for (int a = 3; a + 1 < argc; a += 2) {
      if (std::string(argv[a]) != "--compression") throw fpk::Error(std::string("unknown option ") + argv[a]);
      std::string v = argv[a + 1];
      const size_t colon = v.find(':');
      if (colon != std::string::npos) {
        sc.params.compression_steps = std::strtoull(v.c_str() + colon + 1, &end, 10);
        if (sc.params.compression_steps == 0 || *end != '\0') throw fpk::Error("--compression: bad ramp length in " + v);
      }
      if (!fpk::parse_compression_mode(v.substr(0, colon), sc.params.compression))
        throw fpk::Error("--compression: off, auto or ramp[:STEPS], got " + v);
    }
    sc.params.guards = false;
    fpk::Simulation sim(sc.system, sc.params);
    const double kT = sc.params.kT, dt = sc.params.dt;
    Range omega[2], tt[2], tr[2];
    uint64_t done = 0;
    std::string stop;
    try {
      for (; done < steps; ++done) {
        sim.step();
        const uint64_t s = sim.system().step;
        if (s % fpk::kGuardEvery != 0) continue;
        const int phase = s > fpk::kGuardSettleSteps ? 1 : 0;
        const fpk::ContactScan scan = sim.contact_scan();
        if (const fpk::ContactScan::Closest* c = scan.stiffest()) omega[phase].add(c->omega * dt, s);
        const fpk::Observables o = sim.observables();
        tt[phase].add(o.temperature_trans / kT, s);
        tr[phase].add(o.temperature_rot / kT, s);
      }
    } catch (const fpk::Error& e) {
      stop = e.what();
    }
    std::printf("%s: %llu steps, dt %g, compression %s (%s)\n", argv[1], static_cast<unsigned long long>(done), dt,
                fpk::compression_mode_name(sc.params.compression),
                sim.compression().ramp ? ("ramp of " + std::to_string(sim.compression().steps) + " steps").c_str()
                                       : "no ramp");
    for (int ph = 0; ph < 2; ++ph) {
      std::printf("  %s step %llu: omega dt %s; T_trans/T_eq %s; T_rot/T_eq %s\n", ph ? "after" : "up to",
                  static_cast<unsigned long long>(fpk::kGuardSettleSteps), omega[ph].text().c_str(),
                  tt[ph].text().c_str(), tr[ph].text().c_str());
    }
    if (!stop.empty()) std::printf("  stopped: %s\n", stop.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "guard_margins: %s\n", e.what());
    return 1;
  }
}
