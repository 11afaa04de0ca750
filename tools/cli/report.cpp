#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "analysis/block_average.h"
#include "analysis/equilibration.h"
#include "io/binary_file.h"
#include "model/reduced_pressure.h"
#include "units_display.h"

namespace cli {

namespace {

std::string every(const std::string& path, uint64_t n) {
  return path.empty() ? std::string("off") : path + " (every " + std::to_string(n) + " steps)";
}

}  // namespace

double RunSummary::p_star_of(double pressure) const {
  return fpk::convert_pressure(fpk::PressureKey::Pressure, pressure, size_volume_mean, kT).p_star;
}

void print_run_header(const std::string& scene_path, const fpk::Scene& sc, const fpk::Simulation& sim,
                      const RunPlan& plan, bool resumed) {
  const fpk::Params& p = sim.params();
  const fpk::System& s = sim.system();
  const Shown u(sc.units);
  std::printf("fillerpack %s: scene %s (%s units)\n", FPK_VERSION_STRING, scene_path.c_str(), sc.units.name.c_str());
  print_internal_units(sc.units);
  std::printf("  %zu bodies, %zu spheres, box side %.4f %s, n = %d, T = %g %s, dt = %g %s, %d thread(s)\n",
              s.bodies.size(), s.sphere_count(), u.length(s.box), u.L.c_str(), p.n, u.temperature(p.kT), u.T.c_str(),
              u.time(p.dt), u.t.c_str(), p.threads);
  std::printf("  cutoff r_c = %.4f %s (%s), BH diameter (exact) of type 0: d = %.6f %s\n", u.length(sim.cutoff(0, 0)),
              u.L.c_str(), p.cutoff_mode == fpk::CutoffMode::PerPair ? "per pair, 2 d_ij" : "global",
              u.length(sim.bh_diameter_of(0)), u.L.c_str());
  if (p.constant_pressure)
    std::printf("  constant pressure: p* = %.4f (s_k = %s), beta p = %.6g %s, p = %.6g %s, tau_p = %g %s\n", sc.p_star,
                sc.size_convention.c_str(), u.per_volume(p.pressure / p.kT), u.invL3.c_str(), u.pressure(p.pressure),
                u.P.c_str(), u.time(p.tau_p), u.t.c_str());
  else
    std::printf("  constant volume\n");
  if (resumed)
    std::printf("  resuming from %s at step %llu of %llu\n", plan.checkpoint.c_str(),
                static_cast<unsigned long long>(s.step), static_cast<unsigned long long>(plan.total_steps));
  std::printf("  thermo: %s\n  trajectory: %s\n", every(plan.thermo, plan.thermo_every).c_str(),
              every(plan.trajectory, plan.trajectory_every).c_str());
  if (!plan.spheres.empty()) std::printf("  sphere trajectory: %s\n", every(plan.spheres, plan.trajectory_every).c_str());
  std::printf("  checkpoint: %s\n", every(plan.checkpoint, plan.checkpoint_every).c_str());
  std::fflush(stdout);
}

RunSummary summarise(const fpk::Simulation& sim, const fpk::Scene& sc, const SummarySamples& samples,
                     const LiveOrder& order, double wall_seconds, uint64_t steps_run) {
  RunSummary r;
  std::vector<double> xi, pressure, t_trans, t_rot;
  for (const Sample& s : samples.samples()) {
    xi.push_back(s.packing_fraction);
    pressure.push_back(s.pressure);
    t_trans.push_back(s.t_trans);
    t_rot.push_back(s.t_rot);
  }
  // The first half of the run is discarded as equilibration; MSER-5 on the packing fraction then cuts whatever
  // transient is left in the second half, and the same cut applies to every series.
  const fpk::EquilibratedMean cut = fpk::equilibrated_average(xi);
  auto kept = [&](const std::vector<double>& v) {
    return fpk::block_average(std::vector<double>(v.begin() + std::min(cut.cut.discarded, v.size()), v.end()));
  };
  r.samples = xi.size();
  r.discarded = cut.cut.discarded;
  r.cut_at_limit = cut.cut.at_limit;
  r.xi = kept(xi);
  r.pressure = kept(pressure);
  r.t_trans = kept(t_trans);
  r.t_rot = kept(t_rot);
  r.size_volume_mean = sc.size_volume_mean;
  r.kT = sim.params().kT;
  // <P2> is on its own schedule: the same cut, by step (the first kept packing-fraction sample's).
  r.cubes = order.cubes();
  if (order.active() && !samples.order_samples().empty()) {
    const uint64_t from = r.discarded < samples.samples().size() ? samples.samples()[r.discarded].step : 0;
    std::vector<double> p2;
    for (const OrderSample& o : samples.order_samples())
      if (o.step >= from) p2.push_back(o.p2);
    r.has_order = !p2.empty();
    r.order_samples = p2.size();
    // Few samples on the default schedule (the thermo interval): then each sample is its own block.
    r.p2 = fpk::block_average(p2, std::min<size_t>(10, p2.size()));
    if (r.cubes > 0) r.iso = fpk::isotropic_baseline(r.cubes, kRunBaselineSamples, 2024);
  }
  r.hash = sim.state_hash();
  r.step = sim.system().step;
  r.steps_run = steps_run;
  r.wall_seconds = wall_seconds;
  return r;
}

void print_summary(const fpk::Scene& sc, const fpk::Simulation& sim, const RunPlan& plan, const RunSummary& r) {
  const fpk::Params& p = sim.params();
  const Shown u(sc.units);
  const fpk::MeanError &x = r.xi, &pr = r.pressure, &tt = r.t_trans, &tr = r.t_rot;
  const double secs = r.wall_seconds;
  const double rate = secs > 0 ? static_cast<double>(r.steps_run) / secs : 0.0;
  std::printf("summary over the second half of %llu steps (%zu samples, block averages of 10 blocks):\n",
              static_cast<unsigned long long>(plan.total_steps), r.samples);
  std::printf("  equilibration: the first half of the run, then an MSER-5 cut of %zu more sample(s)%s\n",
              r.discarded, r.cut_at_limit ? " (at its limit: not equilibrated, run longer)" : "");
  std::printf("  packing fraction xi = %.4f +- %.4f (dimensionless; particle volume from the exact BH diameter / box volume)\n",
              x.mean, x.error);
  std::printf("  pressure p = %.4g +- %.2g %s", u.pressure(pr.mean), u.pressure(pr.error), u.P.c_str());
  if (u.real()) std::printf(" = %.4g +- %.2g atm", sc.units.atm(pr.mean), sc.units.atm(pr.error));
  if (p.constant_pressure) std::printf(" (target %.4g %s)", u.pressure(p.pressure), u.P.c_str());
  else std::printf(" (constant volume)");
  std::printf(", beta p = %.4g +- %.2g %s\n", u.per_volume(pr.mean / p.kT), u.per_volume(pr.error / p.kT),
              u.invL3.c_str());
  std::printf("  p* = beta p <s> = %.4f +- %.4f (dimensionless; s_k = %s, <s> = %.6g %s)\n",
              r.p_star_of(pr.mean), r.p_star_of(pr.error), sc.size_convention.c_str(),
              u.volume(sc.size_volume_mean), u.L3.c_str());
  std::printf("  temperature: translational %.4f +- %.4f %s, rotational %.4f +- %.4f %s (target %.4f %s)\n",
              u.temperature(tt.mean), u.temperature(tt.error), u.T.c_str(), u.temperature(tr.mean),
              u.temperature(tr.error), u.T.c_str(), u.temperature(p.kT), u.T.c_str());
  if (r.has_order)
    std::printf("  cube order <P2> = %.4f +- %.4f (dimensionless; %zu samples, every %llu steps) against %.4f +- %.4f "
                "for %zu randomly oriented cubes (mean +- sd of %zu samples)\n",
                r.p2.mean, r.p2.error, r.order_samples, static_cast<unsigned long long>(plan.order_every),
                r.iso.p2_mean, r.iso.p2_sd, r.cubes, r.iso.samples);
  std::printf("  state hash %016llx at step %llu\n", static_cast<unsigned long long>(r.hash),
              static_cast<unsigned long long>(r.step));
  std::printf("  wall time %.2f s for %llu steps: %.0f steps/s, %.3g sphere-steps/s\n", secs,
              static_cast<unsigned long long>(r.steps_run), rate, rate * static_cast<double>(sim.sphere_count()));
  if (const fpk::SkinTuner* tuner = sim.skin_tuner())
    std::printf("  neighbour-list skin (auto): %s\n", tuner->summary(1.0 / u.length(1.0), u.L).c_str());
}

void write_results(const std::string& path, const fpk::Scene& sc, const fpk::Simulation& sim, const RunSummary& r) {
  const fpk::Params& p = sim.params();
  const Shown u(sc.units);
  std::string text = "quantity,value,error,unit\n";
  auto row = [&](const char* name, double v, double e, const std::string& unit) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s,%.10g,%.10g,%s\n", name, v, e, unit.c_str());
    text += buf;
  };
  row("packing_fraction", r.xi.mean, r.xi.error, "1");
  row("p_star", r.p_star_of(r.pressure.mean), r.p_star_of(r.pressure.error), "1");
  row("p_star_target", p.constant_pressure ? sc.p_star : std::nan(""), 0.0, "1");
  row("beta_p", u.per_volume(r.pressure.mean / p.kT), u.per_volume(r.pressure.error / p.kT), u.invL3);
  row("pressure", u.pressure(r.pressure.mean), u.pressure(r.pressure.error), u.P);
  row("T_trans", u.temperature(r.t_trans.mean), u.temperature(r.t_trans.error), u.T);
  row("T_rot", u.temperature(r.t_rot.mean), u.temperature(r.t_rot.error), u.T);
  if (r.has_order) {
    row("P2_cubes", r.p2.mean, r.p2.error, "1");
    row("P2_isotropic", r.iso.p2_mean, r.iso.p2_sd, "1");
  }
  row("samples", static_cast<double>(r.samples), 0.0, "");
  row("step", static_cast<double>(r.step), 0.0, "");
  row("wall_time", r.wall_seconds, 0.0, "s");
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.hash));
  text += std::string("state_hash,") + hash + ",,\n";
  fpk::write_text_atomically(path, text);
}

}  // namespace cli
