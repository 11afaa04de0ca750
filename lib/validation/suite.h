// The validation of SPEC section 7 as runnable sets of points, each compared with theory:
//   - monodisperse soft spheres, packing fraction against Carnahan-Starling with BH diameters (exact and the
//     paper's expansion), p* from 0.05 to 10;
//   - the exact low-density check: Z = beta p / rho against the virial series with the exact B2 (quadrature of
//     the truncated potential), B3 (power law) and B4 (Mayer sampling of the truncated potential), p* <= 0.2;
//   - the same model in LAMMPS (tests/../shared peers decks, values in lammps_reference.h), p* = 0.5 ... 10;
//   - binary mixtures at p* = 1, x1 = x2 = 0.5, diameter ratio 1..6, at fixed d1 and at fixed <d^3>, with both
//     cutoff modes, against BMCSL;
//   - polydisperse mixtures at p* = 0.2, 0.5, 1: a log-normal volume distribution with sigma_ln = 0.3 (geometric
//     standard deviation 1.35) sampled into size classes as a scene's component is (model/size_classes.h), and a
//     10:1 binary at equal volume fractions, per-pair cutoffs, against BMCSL from the sample's diameter moments.
// `quick` sizes everything for CI (about a minute on 2 cores); the full set is the documented one.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "validation/sphere_fluid.h"

namespace fpk {
namespace validation {

struct SuiteOptions {
  bool full = false;
  int threads = 1;
  uint64_t seed = 2026;
  std::vector<std::string> sections;                 // empty = all: eos, virial, lammps, binary, polydisperse
  std::function<void(const std::string&)> progress;  // one line per finished point
};

struct EosPoint {
  double p_star = 0.0;
  FluidResult run;
  double xi_cs = 0.0;          // CS at p*, exact BH diameter
  double p_star_paper = 0.0;   // the same state with the paper's diameter: p*' = beta p d'^3
  double xi_paper = 0.0;       // xi re-expressed with d': xi (d'/d)^3
  double xi_cs_paper = 0.0;    // CS at p*'
  double dev_sigma() const { return (run.xi.stat.mean - xi_cs) / run.xi.stat.error; }
};

struct VirialPoint {
  double p_star = 0.0;
  FluidResult run;
  double z = 0.0, z_error = 0.0;  // beta p / <rho>
  double z_b2 = 0.0, z_b3 = 0.0, z_b4 = 0.0;  // 1 + B2 rho (+ B3 rho^2 (+ B4 rho^3)) at the measured rho
  double z_b4_error = 0.0;                    // from the Monte Carlo error of B4
  double b2 = 0.0, b3 = 0.0, b4 = 0.0, b4_error = 0.0;
  double dev_sigma() const;                   // (Z - Z_B4) / combined error
};

struct LammpsPoint {
  double p_star = 0.0;
  FluidResult run;
  double xi_lammps = 0.0, xi_lammps_error = 0.0;
  double dev_sigma() const;  // (ours - LAMMPS) / combined error
};

struct BinaryPoint {
  char section = 'x';  // 'x': d1 fixed, d2 = ratio d1; 'v': <d^3> fixed at the monodisperse d^3
  double ratio = 1.0;
  CutoffMode mode = CutoffMode::PerPair;
  FluidResult run;
  double xi_bmcsl = 0.0;
};

struct PolydispersePoint {
  std::string mixture;  // "log-normal sigma_ln 0.3" or "binary 10:1"
  double p_star = 0.0;
  int classes = 0;
  FluidResult run;
  double xi_bmcsl = 0.0;      // BMCSL from the moments of the simulated classes' BH diameters
  double xi_bmcsl_psd = 0.0;  // from the continuous distribution's moments (log-normal, untruncated); NaN else
  double dev() const { return run.xi.stat.mean - xi_bmcsl; }
};

struct SuiteResult {
  std::vector<EosPoint> eos;
  std::vector<VirialPoint> virial;
  std::vector<LammpsPoint> lammps;
  std::vector<BinaryPoint> binary;
  std::vector<PolydispersePoint> polydisperse;
};

SuiteResult run_suite(const SuiteOptions& opt);

// The validation's pass/fail criteria (docs/validation.md), one line each; empty when everything holds.
std::vector<std::string> suite_failures(const SuiteResult& r);

}  // namespace validation
}  // namespace fpk
