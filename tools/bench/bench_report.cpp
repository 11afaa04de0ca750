#include "bench_report.h"

namespace bench {

void print_report(std::FILE* out, const BenchResult& r) {
  std::fprintf(out, "benchmark %s (%s), fillerpack %s\n", r.label.c_str(), r.scene.c_str(), FPK_VERSION_STRING);
  std::fprintf(out, "  spheres          %llu in %llu bodies\n", static_cast<unsigned long long>(r.spheres),
               static_cast<unsigned long long>(r.bodies));
  std::fprintf(out, "  threads          %d\n", r.threads);
  std::fprintf(out, "  steps            %llu timed after %llu untimed\n", static_cast<unsigned long long>(r.steps),
               static_cast<unsigned long long>(r.warmup));
  std::fprintf(out, "  wall time        %.3f s\n", r.wall_s);
  std::fprintf(out, "  speed            %.1f steps/s, %.4g sphere-steps/s\n", r.steps_per_s(), r.sphere_steps_per_s());
  const double total = r.pair_us + r.neighbour_us + r.loads_us + r.guards_us + r.integrator_us + r.outside_us;
  auto row = [&](const char* name, double us) {
    std::fprintf(out, "    %-14s %10.2f us/step  %5.1f %%\n", name, us, total > 0.0 ? 100.0 * us / total : 0.0);
  };
  std::fprintf(out, "  time per step    %.2f us/step\n", total);
  row("pair", r.pair_us);
  row("neighbour", r.neighbour_us);
  row("loads", r.loads_us);
  row("guards", r.guards_us);
  row("integrator", r.integrator_us);
  row("run loop", r.outside_us);
  std::fprintf(out, "  rebuilds         %.2f per 1000 steps\n", r.rebuilds_per_1000);
  std::fprintf(out, "  skin             %g l%s\n", r.skin, r.skin_auto ? " (skin = auto: the fastest of its trials)" : "");
  std::fprintf(out, "  neighbour list   %.2f pairs/sphere\n", r.pairs_per_sphere);
  std::fprintf(out, "  final state      packing fraction %.4f, T_trans %.4f kT\n", r.packing_fraction,
               r.temperature_trans);
  if (r.peak_rss_bytes)
    std::fprintf(out, "  peak memory      %.1f MiB (VmHWM), %.0f B/sphere\n", r.peak_rss_mib(),
                 r.peak_rss_bytes_per_sphere());
  else
    std::fprintf(out, "  peak memory      n/a (no VmHWM in /proc/self/status)\n");
}

void print_csv_header(std::FILE* out) {
  std::fprintf(out,
               "label,scene,spheres,bodies,threads,warmup_steps,steps,wall_s,steps_per_s,sphere_steps_per_s,"
               "pair_us_per_step,neighbour_us_per_step,loads_us_per_step,guards_us_per_step,"
               "integrator_us_per_step,run_loop_us_per_step,rebuilds_per_1000_steps,packing_fraction,"
               "temperature_trans_kT,peak_rss_MiB,peak_rss_B_per_sphere\n");
}

void print_csv_row(std::FILE* out, const BenchResult& r) {
  std::fprintf(out, "%s,%s,%llu,%llu,%d,%llu,%llu,%.4f,%.2f,%.5g,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.5f,%.4f,%.2f,%.1f\n",
               r.label.c_str(), r.scene.c_str(), static_cast<unsigned long long>(r.spheres),
               static_cast<unsigned long long>(r.bodies), r.threads, static_cast<unsigned long long>(r.warmup),
               static_cast<unsigned long long>(r.steps), r.wall_s, r.steps_per_s(), r.sphere_steps_per_s(),
               r.pair_us, r.neighbour_us, r.loads_us, r.guards_us, r.integrator_us, r.outside_us,
               r.rebuilds_per_1000, r.packing_fraction, r.temperature_trans, r.peak_rss_mib(),
               r.peak_rss_bytes_per_sphere());
}

}  // namespace bench
