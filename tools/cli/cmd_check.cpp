// `fillerpack check`: validates a scene by building its Simulation (which
// checks everything a run would) and prints the sizes the scene implies.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "blend_plan.h"
#include "commands.h"
#include "exit_codes.h"
#include "force/pair_kernel.h"
#include "io/binary_file.h"
#include "io/scene_file.h"
#include "math/det_math.h"
#include "model/sizes.h"
#include "options.h"
#include "sim/simulation.h"
#include "units_display.h"

namespace cli {

namespace {

int type_exponent(const fpk::Params& p, int t) {
  for (const fpk::ExponentOverride& o : p.n_overrides)
    if (o.type_a == t && o.type_b == t) return o.n;
  return p.n;
}

std::string bytes(double b) {
  char buf[64];
  if (b < 1024.0) std::snprintf(buf, sizeof buf, "%.0f B", b);
  else if (b < 1024.0 * 1024.0) std::snprintf(buf, sizeof buf, "%.1f KiB", b / 1024.0);
  else if (b < 1024.0 * 1024.0 * 1024.0) std::snprintf(buf, sizeof buf, "%.1f MiB", b / (1024.0 * 1024.0));
  else std::snprintf(buf, sizeof buf, "%.2f GiB", b / (1024.0 * 1024.0 * 1024.0));
  return buf;
}

void print_types(const fpk::Scene& sc, const fpk::Simulation& sim, const Shown& u, const BlendMembers& blend) {
  const fpk::Params& p = sim.params();
  std::printf("sphere types (Barker-Henderson diameter d; runs use the exact one):\n");
  for (size_t t = 0; t < sc.system.types.size(); ++t) {
    if (blend.types.count(static_cast<int>(t))) continue;
    const fpk::SphereType& ty = sc.system.types[t];
    const int n = type_exponent(p, static_cast<int>(t));
    const double exact = sim.bh_diameter_of(static_cast<int>(t));
    const double paper = fpk::bh_diameter_paper(ty.sigma, ty.epsilon, n, p.kT);
    std::printf("  %s: sigma = %g %s, epsilon = %g %s, mass = %g %s, n = %d\n", ty.name.c_str(), u.length(ty.sigma),
                u.L.c_str(), u.energy(ty.epsilon), u.E.c_str(), u.mass(ty.mass), u.M.c_str(), n);
    std::printf("    BH diameter d = %.6f %s (exact, sigma (beta eps)^(1/n) Gamma(1-1/n)); %.6f %s (paper, "
                "(1 + gamma_E/n)); contact length sigma (beta eps)^(1/n) = %.6f %s\n",
                u.length(exact), u.L.c_str(), u.length(paper), u.L.c_str(),
                u.length(fpk::contact_length(ty.sigma, ty.epsilon, n, p.kT)), u.L.c_str());
  }
  if (!blend.types.empty())
    std::printf("  and %zu types of the components' size classes (the scaled types above; sizes in the blend's plan)\n",
                blend.types.size());
}

void print_templates(const fpk::Scene& sc, const Shown& u, const BlendMembers& blend) {
  std::printf("body templates:\n");
  std::vector<size_t> count(sc.system.templates.size(), 0);
  for (const fpk::Body& b : sc.system.bodies) ++count[b.templ];
  if (!blend.templates.empty())
    std::printf("  %zu of the components' size classes (one per class with bodies; see the blend's plan)\n",
                blend.templates.size());
  for (size_t k = 0; k < sc.system.templates.size(); ++k) {
    if (blend.templates.count(static_cast<int>(k))) continue;
    const fpk::BodyTemplate& t = sc.system.templates[k];
    std::printf("  %zu: %s x %zu bodies: %d sphere(s), mass %g %s, principal moments (%g, %g, %g) %s %s^2\n", k,
                t.name.c_str(), count[k], t.size(), u.mass(t.mass), u.M.c_str(), u.inertia(t.inertia.x),
                u.inertia(t.inertia.y), u.inertia(t.inertia.z), u.M.c_str(), u.L.c_str());
    std::string shape;
    if (t.name.rfind("cube", 0) == 0) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "cube side l = %.6f %s, ", u.length(fpk::det_root(t.particle_volume, 3)), u.L.c_str());
      shape = buf;
    }
    std::printf("     %sparticle volume %.6f %s, size volume s_k = %.6f %s\n", shape.c_str(),
                u.volume(t.particle_volume), u.L3.c_str(), u.volume(t.size_volume), u.L3.c_str());
  }
}

void print_pressure(const fpk::Scene& sc, const fpk::Params& p, const Shown& u) {
  if (!p.constant_pressure) {
    std::printf("pressure: constant volume (no target pressure)\n");
    return;
  }
  std::printf("pressure: p* = beta p <s> with s_k = %s, <s> = sum_k x_k s_k = %.6f %s\n",
              sc.size_convention.c_str(), u.volume(sc.size_volume_mean), u.L3.c_str());
  std::printf("  p* = %.6g  <->  beta p = %.6g %s, p = %.6g %s", sc.p_star, u.per_volume(p.pressure / p.kT),
              u.invL3.c_str(), u.pressure(p.pressure), u.P.c_str());
  if (u.real()) std::printf(" = %.6g atm", u.units().atm(p.pressure));
  std::printf(" (T = %g %s)\n", u.temperature(p.kT), u.T.c_str());
}

void print_cutoffs(const fpk::Scene& sc, const fpk::Simulation& sim, const Shown& u, const BlendMembers& blend) {
  const fpk::Params& p = sim.params();
  const char* mode = p.cutoff_mode == fpk::CutoffMode::PerPair ? "per pair, r_c,ij = 2 d_ij"
                     : p.r_cut > 0                              ? "global, given in the scene"
                                                                : "global, 2 x the largest BH diameter";
  std::printf("cutoffs (%s):\n", mode);
  const int nt = static_cast<int>(sc.system.types.size());
  double blend_min = 0.0, blend_max = 0.0;
  for (int a = 0; a < nt; ++a)
    for (int b = a; b < nt; ++b) {
      if (blend.types.count(a) || blend.types.count(b)) {
        const double r = sim.cutoff(a, b);
        blend_min = blend_min == 0.0 ? r : std::min(blend_min, r);
        blend_max = std::max(blend_max, r);
        continue;
      }
      std::printf("  r_c(%s, %s) = %.6f %s\n", sc.system.types[a].name.c_str(), sc.system.types[b].name.c_str(),
                  u.length(sim.cutoff(a, b)), u.L.c_str());
    }
  if (!blend.types.empty())
    std::printf("  pairs with the components' size classes: r_c from %.6f to %.6f %s\n", u.length(blend_min),
                u.length(blend_max), u.L.c_str());
  if (const fpk::SkinTuner* tuner = sim.skin_tuner()) {
    const std::vector<double>& c = tuner->candidates();
    const double start = sim.neighbour_list().skin();
    std::printf("  Verlet-list skin auto: the fastest of %g to %g %s, timed in the run's first %llu steps (starts at "
                "%g %s: pairs are listed within r_c + skin, up to %.6f %s)\n",
                u.length(c.front()), u.length(c.back()), u.L.c_str(),
                static_cast<unsigned long long>(tuner->steps_per_tuning()), u.length(start), u.L.c_str(),
                u.length(sim.neighbour_list().max_cut() + start), u.L.c_str());
  } else {
    std::printf("  Verlet-list skin %g %s: pairs are listed within r_c + skin (up to %.6f %s)\n", u.length(p.skin),
                u.L.c_str(), u.length(sim.neighbour_list().max_cut() + p.skin), u.L.c_str());
  }
}

// Returns the list's pairs at a packed state (the larger of the start's and the estimate at xi = 0.6).
double print_neighbours_and_memory(const fpk::Simulation& sim) {
  const fpk::VerletList& list = sim.neighbour_list();
  const size_t n = sim.sphere_count();
  std::vector<uint32_t> per(n, 0);
  const std::vector<uint32_t>& off = list.offsets();
  for (size_t i = 0; i + 1 < off.size() && i < n; ++i) {
    const uint32_t* js = list.neighbours_of(i);
    per[i] += off[i + 1] - off[i];
    for (uint32_t k = 0; k < off[i + 1] - off[i]; ++k) ++per[js[k]];
  }
  const uint32_t mx = n ? *std::max_element(per.begin(), per.end()) : 0;
  const uint32_t mn = n ? *std::min_element(per.begin(), per.end()) : 0;
  std::printf("neighbour list at the start: %zu pairs; per sphere %.2f on average (min %u, max %u)\n",
              list.pair_count(), n ? 2.0 * static_cast<double>(list.pair_count()) / static_cast<double>(n) : 0.0, mn,
              mx);
  // The start is dilute, so its list says little about a packed run; this bound (the spheres of each type at
  // their density at xi = 0.6, pairs of types within their own list range, no same-body exclusion) sizes the
  // list there.
  const fpk::Observables o = sim.observables();
  const double r_list = list.max_cut() + list.skin();
  double dense_pairs = 0.0;
  if (std::isfinite(o.packing_fraction) && o.packing_fraction > 0) {
    const fpk::System& sys = sim.system();
    const int nt = static_cast<int>(sys.types.size());
    std::vector<double> per_type(nt, 0.0);
    for (const fpk::Body& b : sys.bodies)
      for (int t : sys.templates[b.templ].sphere_types) per_type[t] += 1.0;
    const double dense_volume = o.volume * o.packing_fraction / 0.6;
    constexpr double kBall = 4.0 / 3.0 * 3.14159265358979;
    for (int a = 0; a < nt; ++a)
      for (int b = a; b < nt; ++b) {
        const double r = sim.cutoff(a, b) + list.skin();
        dense_pairs += (a == b ? 0.5 : 1.0) * per_type[a] * per_type[b] * kBall * r * r * r / dense_volume;
      }
    std::printf("  packed to xi = 0.6 (rough estimate): about %.0f per sphere, %.3g pairs\n",
                n ? 2.0 * dense_pairs / static_cast<double>(n) : 0.0, dense_pairs);
  }

  // The state as the Simulation holds it; the list and the thread buffers from their layout (verlet_list.h,
  // pair_forces.h).
  const double ns = static_cast<double>(n);
  const double state = static_cast<double>(sim.state_bytes());
  const double pairs = std::max(static_cast<double>(list.pair_count()), dense_pairs);
  const double neighbours = pairs * sizeof(uint32_t) + (ns + 1) * sizeof(uint32_t) + ns * 3 * sizeof(double);
  // Each thread sums its own spheres into the state's force array and the slots of other shares that its
  // pairs reach into a buffer (pair_forces.h): with pairs under their lower slot the next share's first cells
  // and, through the periodic boundary, the box's last ones, two slabs one list range thick; with size classes
  // up to every slot.
  const double threads = sim.params().threads;
  const double side = fpk::det_root(o.volume, 3);
  const double reached = list.lower_slot_first() ? std::min(1.0, 2.0 * r_list / side) : 1.0;
  const double per_thread = threads > 1 ? threads * reached * ns * 3 * sizeof(int64_t) : 0.0;
  std::printf("memory (estimate, list packed to xi = 0.6): state %s, neighbour list %s, threads' buffers for other shares %s (%d thread(s)); total %s\n",
              bytes(state).c_str(), bytes(neighbours).c_str(), bytes(per_thread).c_str(), sim.params().threads,
              bytes(state + neighbours + per_thread).c_str());
  return pairs;
}

void print_fixed_point(const fpk::Simulation& sim, const Shown& u) {
  const fpk::FixedPointScale& s = sim.fixed_point_scale();
  std::printf("fixed point: force unit F0 = kT / l_min = %.6g %s; forces in units of 2^-32 F0 = %.3g %s\n",
              u.force(s.force_unit), u.F.c_str(), u.force(s.fixed_to_force), u.F.c_str());
  std::printf("  a pair force above 2^24 F0 = %.3g %s stops the run; virial and energy in units of 2^-32 kT = "
              "%.3g %s (at most 2^30 kT per pair)\n",
              u.force(s.max_pair_force), u.F.c_str(), u.energy(s.fixed_to_energy), u.E.c_str());
}

}  // namespace

int cmd_check(const std::vector<std::string>& args) {
  const CheckOptions opt = parse_check_options(args);
  fpk::Scene sc = fpk::load_scene_file(opt.scene);
  if (opt.threads > 0) sc.params.threads = opt.threads;
  const fpk::Simulation sim(sc.system, sc.params);  // throws the scene's first error
  const fpk::System& s = sim.system();
  const fpk::Observables o = sim.observables();
  const Shown u(sc.units);
  std::printf("scene %s: valid (%s units)\n", opt.scene.c_str(), sc.units.name.c_str());
  print_internal_units(sc.units);
  std::printf("  %zu bodies, %zu spheres, %zu sphere type(s), %zu body template(s); %llu steps of dt = %g %s\n",
              s.bodies.size(), s.sphere_count(), s.types.size(), s.templates.size(),
              static_cast<unsigned long long>(sc.steps), u.time(sc.params.dt), u.t.c_str());
  std::printf("  start (%s): box side %.6f %s, volume %.6g %s, packing fraction xi = %.6f\n",
              sc.start == "random" ? "random, spheres of different bodies >= (d_i + d_j)/2 apart" : "simple cubic lattice",
              u.length(s.box), u.L.c_str(), u.volume(s.volume()), u.L3.c_str(), o.packing_fraction);
  const BlendMembers blend = blend_members(sc);
  print_types(sc, sim, u, blend);
  print_templates(sc, u, blend);
  print_pressure(sc, sim.params(), u);
  print_cutoffs(sc, sim, u, blend);
  const double packed_pairs = print_neighbours_and_memory(sim);
  print_blend_plan(sc, sim, u, packed_pairs);
  if (!opt.plan_csv.empty()) {
    if (sc.components.empty()) throw UsageError("--plan-csv: scene " + opt.scene + " has no components (no blend to plan)");
    fpk::write_text_atomically(opt.plan_csv, blend_plan_csv(sc, u));
    std::printf("blend plan written to %s (plot: /usr/bin/python3 tools/plot/plot_blend.py %s)\n", opt.plan_csv.c_str(),
                opt.plan_csv.c_str());
  }
  print_fixed_point(sim, u);
  std::printf("time step: dt = %g %s; recommended %.4g %s (hardest pair at its contact length, omega dt = 0.1)%s\n",
              u.time(sc.params.dt), u.t.c_str(), u.time(sim.recommended_dt()), u.t.c_str(),
              sim.start_relaxation_pending() ? "; the start overlaps: a start-up relaxation runs before step 1" : "");
  std::printf("pair kernel: %s (the widest this build and CPU run, capped by FPK_KERNEL_LEVEL; every kernel gives "
              "the same bits)\n", fpk::pair_kernel_isa());
  return kExitOk;
}

}  // namespace cli
