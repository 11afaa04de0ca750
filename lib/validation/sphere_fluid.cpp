#include "validation/sphere_fluid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "io/scene_file.h"
#include "math/det_math.h"
#include "math/error.h"
#include "model/sizes.h"
#include "sim/simulation.h"

namespace fpk {
namespace validation {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> diameters(const FluidSpec& s) {
  std::vector<double> d;
  for (const FluidComponent& c : s.components) d.push_back(bh_diameter(c.sigma, 1.0, s.n, 1.0));
  return d;
}

// <d^3> = sum_k x_k d_k^3 and the total count.
double mean_d3(const FluidSpec& s, const std::vector<double>& d, int* total) {
  *total = 0;
  double w = 0.0;
  for (size_t k = 0; k < d.size(); ++k) {
    *total += s.components[k].count;
    w += s.components[k].count * d[k] * d[k] * d[k];
  }
  return w / *total;
}

}  // namespace

std::string fluid_scene_text(const FluidSpec& s) {
  if (s.components.empty()) throw Error("validation fluid: no components");
  const std::vector<double> d = diameters(s);
  int total = 0;
  const double d3 = mean_d3(s, d, &total);
  // Start on a simple cubic lattice at start_xi, but never closer than the largest diameter.
  int side = 1;
  while (side * side * side < total) ++side;
  const double volume = total * (kPi / 6.0) * d3 / s.start_xi;
  const double spacing = std::max(det_root(volume, 3) / side, *std::max_element(d.begin(), d.end()));
  std::ostringstream t;
  t.precision(17);
  t << "# validation fluid: " << s.components.size() << " component(s), one-fluid p* = " << s.p_star << "\n"
    << "n = " << s.n << "\nkT = 1\nkappa = " << s.kappa << "\ndt = " << s.dt << "\ntau_p = " << s.tau_p << "\n";
  for (size_t k = 0; k < s.components.size(); ++k) t << "sphere_type = s" << k << " " << s.components[k].sigma << " 1 1\n";
  for (size_t k = 0; k < s.components.size(); ++k) t << "body = sphere s" << k << " " << s.components[k].count << "\n";
  if (s.cutoff_mode == CutoffMode::PerPair) t << "cutoff = per_pair\n";
  else if (s.r_cut > 0) t << "cutoff = " << s.r_cut << "\n";
  // beta p from the one-fluid p*; the scene's p_star for spheres uses the same <d^3>.
  t << "beta_p = " << s.p_star / d3 << "\n";
  if (s.random_start) t << "start = random\nstart_packing_fraction = " << s.start_xi << "\n";
  else t << "lattice_spacing = " << spacing << "\n";
  t << "seed = " << s.seed
    << "\nthreads = " << s.threads << "\nsteps = " << s.steps << "\n";
  return t.str();
}

FluidResult run_fluid(const FluidSpec& spec) {
  if (spec.sample_every == 0 || spec.steps < 40 * spec.sample_every)
    throw Error("validation fluid: need at least 40 samples (steps / sample_every)");
  Scene sc = parse_scene(fluid_scene_text(spec), "validation fluid");
  FluidResult r;
  r.d = diameters(spec);
  r.beta_p = sc.params.pressure / sc.params.kT;
  int total = 0;
  double spheres_volume = 0.0;
  for (size_t k = 0; k < r.d.size(); ++k) spheres_volume += spec.components[k].count * (kPi / 6.0) * r.d[k] * r.d[k] * r.d[k];
  for (const FluidComponent& c : spec.components) total += c.count;

  Simulation sim(std::move(sc.system), sc.params);
  std::vector<double> xi, rho, t_trans;
  const auto t0 = std::chrono::steady_clock::now();
  auto run_steps = [&](uint64_t steps) {
    for (uint64_t done = 0; done < steps; done += spec.sample_every) {
      sim.run(spec.sample_every);
      const Observables o = sim.observables();
      xi.push_back(spheres_volume / o.volume);
      rho.push_back(total / o.volume);
      t_trans.push_back(o.temperature_trans);
    }
    r.steps += steps;
  };
  run_steps(spec.steps);
  r.xi = equilibrated_average(xi);
  // An MSER cut at its limit (half the samples) says the run is too short to tell equilibration from a slow
  // fluctuation: the run goes on, by its own length, at most kMaxExtensions times, before it is judged.
  for (int k = 0; k < kMaxExtensions && r.xi.cut.at_limit; ++k) {
    run_steps(spec.steps);
    r.xi = equilibrated_average(xi);
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.sphere_steps_per_second = static_cast<double>(total) * r.steps / r.wall_seconds;
  r.samples = xi.size();
  r.spheres = total;
  r.rho = equilibrated_average(rho);
  // The temperature over the samples the packing fraction kept.
  r.t_trans = block_average(std::vector<double>(t_trans.begin() + r.xi.cut.discarded, t_trans.end()));
  return r;
}

}  // namespace validation
}  // namespace fpk
