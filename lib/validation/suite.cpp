#include "validation/suite.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "math/det_math.h"
#include "model/size_classes.h"
#include "model/sizes.h"
#include "theory/hard_sphere_eos.h"
#include "theory/virial.h"
#include "theory/virial_b4.h"
#include "validation/lammps_reference.h"

namespace fpk {
namespace validation {

namespace {

bool wanted(const SuiteOptions& o, const std::string& s) {
  return o.sections.empty() || std::find(o.sections.begin(), o.sections.end(), s) != o.sections.end();
}

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

void report(const SuiteOptions& o, const std::string& line) {
  if (o.progress) o.progress(line);
}

// Run lengths: quick for CI, full for docs/validation.md.
struct Sizes {
  int mono_n, binary_n;
  uint64_t mono_steps, binary_steps, lammps_steps;
  int poly_bodies;  // the log-normal's sample; the 10:1 binary has 19 + 19000 spheres either way (below)
  uint64_t poly_steps;
};

Sizes sizes(bool full) {
  if (full) return {4000, 1000, 40000, 30000, 40000, 4000, 30000};
  return {500, 500, 20000, 20000, 0, 2000, 12000};
}

// The 10:1 binary at equal volume fractions: 1000 small spheres per large one, and enough of both that the box
// stays above twice the large pair's cutoff (2 x 2 d_large = 42.2 d_small) at p* = 1 (xi about 0.3).
constexpr int kBinaryLarge = 19, kBinarySmall = 19000;

FluidSpec base(const SuiteOptions& o, uint64_t steps) {
  FluidSpec s;
  s.threads = o.threads;
  s.seed = o.seed;
  s.steps = steps;
  s.sample_every = 10;
  return s;
}

// Start a little below the theory's packing fraction, so the barostat has little to do.
void start_near(FluidSpec& s, double xi_theory) { s.start_xi = std::max(0.02, 0.9 * xi_theory); }

}  // namespace

double VirialPoint::dev_sigma() const { return (z - z_b4) / std::sqrt(z_error * z_error + z_b4_error * z_b4_error); }

double LammpsPoint::dev_sigma() const {
  const double e = std::sqrt(run.xi.stat.error * run.xi.stat.error + xi_lammps_error * xi_lammps_error);
  return (run.xi.stat.mean - xi_lammps) / e;
}

SuiteResult run_suite(const SuiteOptions& o) {
  SuiteResult r;
  const Sizes z = sizes(o.full);
  const int n = 12;
  const double d = bh_diameter(1.0, 1.0, n, 1.0), d_paper = bh_diameter_paper(1.0, 1.0, n, 1.0);

  if (wanted(o, "eos") || wanted(o, "virial")) {
    const std::vector<double> p_list = o.full ? std::vector<double>{0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10}
                                              : std::vector<double>{0.05, 0.1, 0.2, 0.5, 1};
    const double r_c = 2.0 * d;  // the global cutoff the runs use
    theory::VirialOptions vo;
    vo.breakpoints = {r_c};
    const double b2 = theory::b2_integral(theory::truncated_potential(theory::power_law_potential(1, 1, n), r_c, false), 1.0, vo).value;
    const double b3 = theory::b3_power_law(1.0, 1.0, n, 1.0);
    // B4 rho^3 is about 5 error bars of Z at p* = 0.2 with 4,000 spheres: it has to be in the comparison.
    const theory::MonteCarloResult b4 = theory::b4_mayer_sampling(
        theory::truncated_potential(theory::power_law_potential(1, 1, n), r_c, false), 1.0, r_c, o.full ? 10000000 : 1000000, o.seed);
    for (double p : p_list) {
      if (!wanted(o, "eos") && p > 0.2) continue;
      FluidSpec s = base(o, z.mono_steps);
      s.components = {{1.0, z.mono_n}};
      s.p_star = p;
      const double xi_cs = theory::cs_packing_fraction(p);
      start_near(s, xi_cs);
      EosPoint e;
      e.p_star = p;
      e.run = run_fluid(s);
      e.xi_cs = xi_cs;
      const double f = pow_int(d_paper / d, 3);
      e.p_star_paper = p * f;
      e.xi_paper = e.run.xi.stat.mean * f;
      e.xi_cs_paper = theory::cs_packing_fraction(e.p_star_paper);
      report(o, fmt("eos     p* = %5.2f: xi = %.5f +- %.5f, Carnahan-Starling %.5f", p, e.run.xi.stat.mean,
                    e.run.xi.stat.error, xi_cs));
      if (p <= 0.2 + 1e-12) {
        VirialPoint v;
        v.p_star = p;
        v.run = e.run;
        v.b2 = b2;
        v.b3 = b3;
        const double rho = e.run.rho.stat.mean, beta_p = e.run.beta_p;
        v.z = beta_p / rho;
        v.z_error = v.z * e.run.rho.stat.error / rho;
        v.z_b2 = 1.0 + b2 * rho;
        v.z_b3 = v.z_b2 + b3 * rho * rho;
        v.b4 = b4.value;
        v.b4_error = b4.error;
        v.z_b4 = v.z_b3 + b4.value * rho * rho * rho;
        v.z_b4_error = b4.error * rho * rho * rho;
        r.virial.push_back(v);
      }
      if (wanted(o, "eos")) r.eos.push_back(e);
    }
  }

  if (o.full && wanted(o, "lammps")) {
    for (const LammpsReference& ref : kLammpsSpheres4000) {
      FluidSpec s = base(o, z.lammps_steps);
      s.components = {{1.0, 4000}};
      s.p_star = ref.p_star;
      s.r_cut = kLammpsCutoff;
      start_near(s, ref.xi);
      LammpsPoint l;
      l.p_star = ref.p_star;
      l.run = run_fluid(s);
      l.xi_lammps = ref.xi;
      l.xi_lammps_error = ref.error;
      report(o, fmt("lammps  p* = %5.2f: xi = %.5f +- %.5f, LAMMPS %.5f", ref.p_star, l.run.xi.stat.mean,
                    l.run.xi.stat.error, ref.xi));
      r.lammps.push_back(l);
    }
  }

  if (wanted(o, "binary")) {
    const std::vector<double> ratios = o.full ? std::vector<double>{1, 2, 4, 6} : std::vector<double>{3, 6};
    for (char section : {'x', 'v'}) {
      for (double ratio : ratios) {
        if (ratio == 1 && section == 'v') continue;  // the same monodisperse fluid as section x
        // 'v' keeps <d^3> = d^3 of the monodisperse fluid: sigma scales d at fixed n, eps, kT.
        const double s1 = section == 'x' ? 1.0 : det_root(2.0 / (1.0 + ratio * ratio * ratio), 3);
        for (CutoffMode mode : {CutoffMode::PerPair, CutoffMode::Global}) {
          const bool both_modes = o.full ? ratio > 1 : (section == 'x' && ratio == 6);
          if (mode == CutoffMode::Global && !both_modes) continue;
          FluidSpec s = base(o, z.binary_steps);
          // Built, then moved in: assigning the braced list itself trips GCC 12's -Wnonnull on s390x (a false
          // positive in vector::_M_assign_aux's memmove).
          s.components = std::vector<FluidComponent>{{s1, z.binary_n / 2}, {s1 * ratio, z.binary_n / 2}};
          s.p_star = 1.0;
          s.cutoff_mode = mode;
          const std::vector<double> ds = {bh_diameter(s1, 1, n, 1), bh_diameter(s1 * ratio, 1, n, 1)};
          const double xi_th = theory::bmcsl_packing_fraction(1.0, {0.5, 0.5}, ds);
          start_near(s, xi_th);
          BinaryPoint b;
          b.section = section;
          b.ratio = ratio;
          b.mode = mode;
          b.run = run_fluid(s);
          b.xi_bmcsl = xi_th;
          report(o, std::string("binary  ") + (section == 'x' ? "fixed d1   " : "fixed <d3> ") +
                        fmt("%g:1", ratio) + (mode == CutoffMode::PerPair ? " per-pair" : " global  ") +
                        fmt(": xi = %.5f +- %.5f, BMCSL %.5f, %.3g sphere-steps/s", b.run.xi.stat.mean,
                            b.run.xi.stat.error, xi_th, b.run.sphere_steps_per_second));
          r.binary.push_back(b);
        }
      }
    }
  }
  if (wanted(o, "polydisperse")) {
    const std::vector<double> p_list = o.full ? std::vector<double>{0.2, 0.5, 1.0} : std::vector<double>{1.0};
    // The log-normal's finest class is about the unit sphere (sigma 1), so dt = 0.005 holds for all of it (every
    // sphere has mass 1: masses change no equilibrium average, and the coarse classes then move no slower).
    const double sigma_ln = 0.3, median = 2.0 * d;
    const SizeSample sample = sample_size_classes(SizeDistribution::log_normal(median, det_exp(sigma_ln)),
                                                  static_cast<size_t>(z.poly_bodies));
    std::vector<FluidComponent> log_normal;
    for (const SizeClass& c : sample.classes)
      if (c.count > 0) log_normal.push_back({c.diameter / d, static_cast<int>(c.count)});
    const std::vector<FluidComponent> binary = {{1.0, kBinarySmall}, {10.0, kBinaryLarge}};
    const uint64_t binary_steps = o.full ? 30000 : 0;
    for (const bool is_binary : {false, true}) {
      if (is_binary && binary_steps == 0) continue;  // 19019 spheres: the full set only
      const std::vector<FluidComponent>& comps = is_binary ? binary : log_normal;
      std::vector<double> x, ds;
      for (const FluidComponent& c : comps) {
        x.push_back(c.count);
        ds.push_back(bh_diameter(c.sigma, 1, n, 1));
      }
      for (double p_star : p_list) {
        FluidSpec s = base(o, is_binary ? binary_steps : z.poly_steps);
        s.components = comps;
        s.p_star = p_star;
        s.cutoff_mode = CutoffMode::PerPair;
        s.random_start = true;
        PolydispersePoint pt;
        pt.mixture = is_binary ? "binary 10:1" : "log-normal sigma_ln 0.3";
        pt.p_star = p_star;
        pt.classes = static_cast<int>(comps.size());
        pt.xi_bmcsl = theory::bmcsl_packing_fraction(p_star, x, ds);
        pt.xi_bmcsl_psd = is_binary ? std::numeric_limits<double>::quiet_NaN()
                                    : theory::bmcsl_packing_fraction_from_moments(
                                          p_star, theory::log_normal_number_moments(median, sigma_ln));
        start_near(s, pt.xi_bmcsl);
        pt.run = run_fluid(s);
        report(o, "poly    " + pt.mixture + fmt(" p* = %4.2f: xi = %.5f +- %.5f, BMCSL %.5f", p_star,
                                                 pt.run.xi.stat.mean, pt.run.xi.stat.error, pt.xi_bmcsl) +
                      fmt(", %.3g sphere-steps/s", pt.run.sphere_steps_per_second));
        r.polydisperse.push_back(pt);
      }
    }
  }
  return r;
}

std::vector<std::string> suite_failures(const SuiteResult& r) {
  std::vector<std::string> f;
  auto equilibrated = [&](const FluidResult& run, const std::string& what) {
    if (run.xi.cut.at_limit) f.push_back(what + ": not equilibrated (the MSER cut is at its limit): run longer");
    if (!(run.xi.stat.error > 0)) f.push_back(what + ": no error bar");
  };
  for (const EosPoint& e : r.eos) {
    const std::string what = fmt("monodisperse p* = %g", e.p_star);
    equilibrated(e.run, what);
    if (e.p_star <= 1.0 && !(std::fabs(e.run.xi.stat.mean - e.xi_cs) < 0.01))
      f.push_back(what + fmt(": xi %.5f differs from Carnahan-Starling %.5f by more than 0.01", e.run.xi.stat.mean, e.xi_cs));
  }
  for (const VirialPoint& v : r.virial)
    if (!(std::fabs(v.dev_sigma()) < 3.0))
      f.push_back(fmt("virial p* = %g: Z = %.5f +- %.5f vs 1 + B2 rho + B3 rho^2 + B4 rho^3 = %.5f (beyond 3 error bars)",
                      v.p_star, v.z, v.z_error, v.z_b4));
  for (const LammpsPoint& l : r.lammps)
    if (!(std::fabs(l.dev_sigma()) < 3.0))
      f.push_back(fmt("LAMMPS p* = %g: xi %.5f vs %.5f is %.1f combined error bars apart", l.p_star, l.run.xi.stat.mean,
                      l.xi_lammps, l.dev_sigma()));
  for (const BinaryPoint& b : r.binary) {
    const std::string what = std::string("binary ") + b.section + fmt(" %g:1", b.ratio) +
                             (b.mode == CutoffMode::PerPair ? " per-pair" : " global");
    equilibrated(b.run, what);
    if (!(std::fabs(b.run.xi.stat.mean - b.xi_bmcsl) < 0.01))
      f.push_back(what + fmt(": xi %.5f differs from BMCSL %.5f by more than 0.01", b.run.xi.stat.mean, b.xi_bmcsl));
    if (b.mode != CutoffMode::Global) continue;
    for (const BinaryPoint& pp : r.binary) {
      if (pp.section != b.section || pp.ratio != b.ratio || pp.mode != CutoffMode::PerPair) continue;
      const double e = std::sqrt(pp.run.xi.stat.error * pp.run.xi.stat.error + b.run.xi.stat.error * b.run.xi.stat.error);
      if (!(std::fabs(pp.run.xi.stat.mean - b.run.xi.stat.mean) < 3.0 * e))
        f.push_back(what + fmt(": the cutoff modes disagree, xi %.5f vs %.5f (more than 3 combined error bars)",
                               pp.run.xi.stat.mean, b.run.xi.stat.mean));
      // (Which mode is faster is a benchmark's question, tools/bench/scenes/binary6to1*.scene, not a
      // validation criterion: a wall-clock comparison on a shared machine can fail for no physical reason.)
    }
  }
  for (const PolydispersePoint& p : r.polydisperse) {
    const std::string what = p.mixture + fmt(" p* = %g", p.p_star);
    equilibrated(p.run, what);
    if (!(std::fabs(p.dev()) < 0.01))
      f.push_back(what + fmt(": xi %.5f differs from BMCSL %.5f by more than 0.01", p.run.xi.stat.mean, p.xi_bmcsl));
  }
  return f;
}

}  // namespace validation
}  // namespace fpk
