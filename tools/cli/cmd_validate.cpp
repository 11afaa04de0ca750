// `fillerpack validate`: the validation of SPEC section 7 (lib/validation/suite.h) as tables of simulation
// against theory, each point with its error bar and its deviation in error bars, a CSV for the plots
// (tools/plot/plot_validation.py), and a nonzero exit status when a criterion of the validation fails.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "commands.h"
#include "exit_codes.h"
#include "io/binary_file.h"
#include "model/sizes.h"
#include "options.h"
#include "validation/suite.h"

namespace cli {

namespace {

const char* mode_name(fpk::CutoffMode m) { return m == fpk::CutoffMode::PerPair ? "per-pair" : "global"; }

void print_tables(const fpk::validation::SuiteResult& r) {
  using namespace fpk::validation;
  if (!r.eos.empty()) {
    const double d = fpk::bh_diameter(1, 1, 12, 1), dp = fpk::bh_diameter_paper(1, 1, 12, 1);
    std::printf("\nmonodisperse soft spheres (n = 12), against Carnahan-Starling with the exact BH diameter d = %.7f\n"
                "(and, last three columns, the same runs with the paper's d' = %.7f):\n", d, dp);
    std::printf("  %6s %6s %7s %18s %9s %9s %8s %6s | %7s %9s %9s\n", "p*", "N", "steps", "xi +- err", "CS", "xi-CS",
                "/err", "cut%", "p*'", "xi'", "CS(p*')");
    for (const EosPoint& e : r.eos) {
      const auto& s = e.run.xi;
      std::printf("  %6.2f %6d %7llu %9.5f +- %6.5f %9.5f %+9.5f %+8.1f %5.0f%% | %7.3f %9.5f %9.5f\n", e.p_star,
                  e.run.spheres, static_cast<unsigned long long>(e.run.steps), s.stat.mean, s.stat.error,
                  e.xi_cs, s.stat.mean - e.xi_cs, e.dev_sigma(), 100.0 * s.cut.discarded / e.run.samples,
                  e.p_star_paper, e.xi_paper, e.xi_cs_paper);
    }
  }
  if (!r.virial.empty()) {
    std::printf("\nlow density, no mapping: Z = beta p / rho against the virial series at the measured rho (B2 by quadrature\n"
                "of the truncated potential, B3 of the power law, B4 by Mayer sampling of the truncated potential):\n");
    std::printf("  %6s %10s %18s %9s %7s %9s %7s %9s %7s\n", "p*", "rho", "Z +- err", "1+B2rho", "/err", "+B3rho^2",
                "/err", "+B4rho^3", "/err");
    for (const VirialPoint& v : r.virial)
      std::printf("  %6.2f %10.6f %9.5f +- %6.5f %9.5f %+7.1f %9.5f %+7.1f %9.5f %+7.1f\n", v.p_star, v.run.rho.stat.mean,
                  v.z, v.z_error, v.z_b2, (v.z - v.z_b2) / v.z_error, v.z_b3, (v.z - v.z_b3) / v.z_error, v.z_b4,
                  v.dev_sigma());
    std::printf("  B2 = %.8f, B3 = %.8f, B4 = %.5f +- %.5f (units of sigma^3, ^6, ^9)\n", r.virial[0].b2, r.virial[0].b3,
                r.virial[0].b4, r.virial[0].b4_error);
  }
  if (!r.lammps.empty()) {
    std::printf("\nsame model in LAMMPS (4000 spheres, r_c = 2.0; lib/validation/lammps_reference.h):\n");
    std::printf("  %6s %18s %18s %8s\n", "p*", "fillerpack", "LAMMPS", "/err");
    for (const LammpsPoint& l : r.lammps)
      std::printf("  %6.2f %9.5f +- %6.5f %9.5f +- %6.5f %+8.1f\n", l.p_star, l.run.xi.stat.mean, l.run.xi.stat.error,
                  l.xi_lammps, l.xi_lammps_error, l.dev_sigma());
  }
  if (!r.binary.empty()) {
    std::printf("\nbinary mixtures at p* = beta p <d^3> = 1, x1 = x2 = 0.5, against BMCSL (x: d1 fixed; v: <d^3> fixed):\n");
    std::printf("  %3s %5s %9s %18s %9s %9s %11s %8s\n", "", "d2/d1", "cutoff", "xi +- err", "BMCSL", "xi-BMCSL",
                "sph-steps/s", "wall s");
    for (const BinaryPoint& b : r.binary)
      std::printf("  %3c %5.1f %9s %9.5f +- %6.5f %9.5f %+9.5f %11.3g %8.1f\n", b.section, b.ratio, mode_name(b.mode),
                  b.run.xi.stat.mean, b.run.xi.stat.error, b.xi_bmcsl, b.run.xi.stat.mean - b.xi_bmcsl,
                  b.run.sphere_steps_per_second, b.run.wall_seconds);
  }
  if (!r.polydisperse.empty()) {
    std::printf("\npolydisperse mixtures, per-pair cutoffs, against BMCSL from the moments of the simulated classes' BH\n"
                "diameters (BMCSL(psd): from the untruncated log-normal's moments):\n");
    std::printf("  %-24s %6s %7s %6s %18s %9s %9s %10s %6s %11s\n", "mixture", "p*", "classes", "N", "xi +- err",
                "BMCSL", "xi-BMCSL", "BMCSL(psd)", "cut%", "sph-steps/s");
    for (const PolydispersePoint& p : r.polydisperse)
      std::printf("  %-24s %6.2f %7d %6d %9.5f +- %6.5f %9.5f %+9.5f %10.5f %5.0f%% %11.3g\n", p.mixture.c_str(), p.p_star,
                  p.classes, p.run.spheres, p.run.xi.stat.mean, p.run.xi.stat.error, p.xi_bmcsl, p.dev(), p.xi_bmcsl_psd,
                  100.0 * p.run.xi.cut.discarded / p.run.samples, p.run.sphere_steps_per_second);
  }
}

std::string csv_text(const fpk::validation::SuiteResult& r) {
  using namespace fpk::validation;
  std::string t = "set,section,p_star,ratio,cutoff,xi,xi_error,theory,cut_fraction,z,z_error,z_b2,z_b3,z_b4,wall_s\n";
  char line[512];
  for (const EosPoint& e : r.eos) {
    std::snprintf(line, sizeof line, "eos,,%.6g,1,global,%.8f,%.8f,%.8f,%.4f,,,,,,%.3f\n", e.p_star, e.run.xi.stat.mean,
                  e.run.xi.stat.error, e.xi_cs, double(e.run.xi.cut.discarded) / e.run.samples, e.run.wall_seconds);
    t += line;
  }
  for (const VirialPoint& v : r.virial) {
    std::snprintf(line, sizeof line, "virial,,%.6g,1,global,,,,,%.8f,%.8f,%.8f,%.8f,%.8f,%.3f\n", v.p_star, v.z,
                  v.z_error, v.z_b2, v.z_b3, v.z_b4, v.run.wall_seconds);
    t += line;
  }
  for (const LammpsPoint& l : r.lammps) {
    std::snprintf(line, sizeof line, "lammps,,%.6g,1,global,%.8f,%.8f,%.8f,,,,,,,%.3f\n", l.p_star, l.run.xi.stat.mean,
                  l.run.xi.stat.error, l.xi_lammps, l.run.wall_seconds);
    t += line;
  }
  for (const BinaryPoint& b : r.binary) {
    std::snprintf(line, sizeof line, "binary,%c,1,%.6g,%s,%.8f,%.8f,%.8f,%.4f,,,,,,%.3f\n", b.section, b.ratio,
                  mode_name(b.mode), b.run.xi.stat.mean, b.run.xi.stat.error, b.xi_bmcsl,
                  double(b.run.xi.cut.discarded) / b.run.samples, b.run.wall_seconds);
    t += line;
  }
  for (const PolydispersePoint& p : r.polydisperse) {
    std::snprintf(line, sizeof line, "polydisperse,%s,%.6g,,per-pair,%.8f,%.8f,%.8f,%.4f,,,,,,%.3f\n",
                  p.mixture.c_str(), p.p_star, p.run.xi.stat.mean, p.run.xi.stat.error, p.xi_bmcsl,
                  double(p.run.xi.cut.discarded) / p.run.samples, p.run.wall_seconds);
    t += line;
  }
  return t;
}

}  // namespace

int cmd_validate(const std::vector<std::string>& args) {
  const ValidateOptions o = parse_validate_options(args);
  fpk::validation::SuiteOptions so;
  so.full = o.full;
  so.threads = o.threads;
  so.seed = o.seed;
  so.sections = o.sections;
  so.progress = [](const std::string& line) {
    std::fprintf(stderr, "  %s\n", line.c_str());
    std::fflush(stderr);
  };
  std::printf("fillerpack %s validate (%s set, seed %llu, %d thread(s)); runs: n = 12, kT = 1, kappa = 4.5, dt = 0.005,\n"
              "tau_p = 5, r_c = 2 d (LAMMPS set: 2.0); xi from the exact BH diameter; the MSER cut (cut%%) is the\n"
              "equilibration discarded (a run whose cut reaches half its samples is extended, at most twice, by its own\n"
              "length), error bars are block averages of what is kept\n",
              FPK_VERSION_STRING, o.full ? "full" : "quick", static_cast<unsigned long long>(o.seed), o.threads);
  std::fflush(stdout);
  const fpk::validation::SuiteResult r = fpk::validation::run_suite(so);
  print_tables(r);
  const std::string text = csv_text(r);
  fpk::write_text_atomically(o.csv, text);
  std::printf("\ntable written to %s (plot: /usr/bin/python3 tools/plot/plot_validation.py %s)\n", o.csv.c_str(), o.csv.c_str());
  const std::vector<std::string> failures = fpk::validation::suite_failures(r);
  if (failures.empty()) {
    std::printf("validation: every criterion holds\n");
    return kExitOk;
  }
  std::printf("validation FAILED:\n");
  for (const std::string& f : failures) std::printf("  %s\n", f.c_str());
  return kExitError;
}

}  // namespace cli
