#include "blend_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "math/det_math.h"

namespace cli {

namespace {

// Step cost per listed pair and per sphere, from spheres4000.scene on one core of an AMD EPYC (family 26,
// AVX-512) at commit 5882b5c, 2026-12-22: 237.6 us of pair loop for 31920 pairs, 77.5 us of list and
// integrator for 4000 spheres. A rough guide for other machines and scenes, not a promise.
constexpr double kSecondsPerPair = 7.5e-9;
constexpr double kSecondsPerSphere = 20e-9;
constexpr double kRandomClosePacking = 0.64;  // of equal spheres

// Particle sizes in the scene's length unit, or in micrometres in a real-units scene of particles above 100 nm.
struct SizeUnit {
  double per_internal;
  std::string name;
};
SizeUnit size_unit(const fpk::Scene& sc, const Shown& u) {
  double largest = 0.0;
  for (const fpk::ComponentPlan& c : sc.components) largest = std::max(largest, c.sample.classes.back().d_hi);
  if (u.real() && u.length(largest) >= 1.0e3) return {u.length(1.0) / 1.0e4, "um"};
  return {u.length(1.0), u.L};
}

void print_classes(const fpk::ComponentPlan& c, const SizeUnit& s) {
  std::printf("    class   d_lo (%s)   d_hi (%s)   d (%s)   bodies   volume share asked   given\n", s.name.c_str(),
              s.name.c_str(), s.name.c_str());
  for (size_t k = 0; k < c.sample.classes.size(); ++k) {
    const fpk::SizeClass& cl = c.sample.classes[k];
    std::printf("    %5zu  %10.5g  %10.5g  %10.5g   %8zu   %8.4f %%          %8.4f %%%s\n", k + 1, cl.d_lo * s.per_internal,
                cl.d_hi * s.per_internal, cl.diameter * s.per_internal, cl.count, 100.0 * cl.share_asked,
                100.0 * cl.share_given, cl.count == 0 ? "   (rounded to no body)" : "");
  }
}

void print_tails(const fpk::ComponentPlan& c, const fpk::SizeSampling& asked) {
  const fpk::SizeSample& s = c.sample;
  std::printf("    left out of the distribution's volume: fine tail %.3f %% (below %s), coarse tail %.3f %%, rounded "
              "away %.3f %%\n", 100.0 * s.fine_tail, "the finest class", 100.0 * s.coarse_tail, 100.0 * s.rounded_away);
  if (s.fine_tail > asked.fine_tail + 1e-12)
    std::printf("    the fine tail asked (%.3f %%) would leave the coarsest class without one body: with %zu bodies "
                "the fine cut rose (the coarse particles are the packing's skeleton); about %zu bodies keep it\n",
                100.0 * asked.fine_tail, s.bodies(), s.bodies_for_asked_tails);
  if (s.rounded_away > 0.0)
    std::printf("    coarse classes with less than one body's volume were left out (fine_tail = keep): about %zu "
                "bodies would give them one\n", s.bodies_for_asked_tails);
  std::printf("    the sample's volume distribution is within %.4f of the datasheet's (Kolmogorov-Smirnov distance on "
              "Q3 at the class edges)\n", s.ks_distance);
}

}  // namespace

BlendMembers blend_members(const fpk::Scene& sc) {
  BlendMembers m;
  for (const fpk::ComponentPlan& c : sc.components)
    for (int t : c.class_template)
      if (t >= 0) {
        m.templates.insert(t);
        for (int ty : sc.system.templates[t].sphere_types) m.types.insert(ty);
      }
  return m;
}

void print_blend_plan(const fpk::Scene& sc, const fpk::Simulation& sim, const Shown& u, double listed_pairs) {
  if (sc.components.empty()) return;
  size_t bodies = 0, classes = 0;
  for (const fpk::ComponentPlan& c : sc.components) {
    bodies += c.sample.bodies();
    classes += c.sample.classes.size();
  }
  std::printf("blend: %zu component(s) sampled into %zu bodies in %zu size classes (even in ln d; counts follow the "
              "VOLUME distribution Q3, sizes are equivalent-volume sphere diameters)\n",
              sc.components.size(), bodies, classes);
  const SizeUnit su = size_unit(sc, u);
  for (const fpk::ComponentPlan& c : sc.components) {
    // The shape's name, from a class that has bodies (every class's template is the same shape, scaled).
    const fpk::BodyTemplate& shape = sc.system.templates[*std::max_element(c.class_template.begin(), c.class_template.end())];
    std::printf("  component %s: %s, %s%s%s\n", c.name.c_str(), shape.name.c_str(),
                c.psd->describe(su.per_internal, su.name).c_str(), c.psd_origin.empty() ? "" : "; ", c.psd_origin.c_str());
    std::printf("    its shape at its sphere types' own size has d_ref = %.6g %s; volume share of the solids asked %.4f "
                "%%, given %.4f %%\n", c.reference_diameter * su.per_internal, su.name.c_str(), 100.0 * c.volume_share_asked,
                100.0 * c.volume_share_given);
    print_classes(c, su);
    print_tails(c, sc.sampling);
  }
  const double side = sc.blend_solid_side, need = 2.0 * sc.blend_largest_cutoff;
  if (side > 0.0) {
    const double ratio = need / side;
    const double densest = std::min(1.0, 1.0 / (ratio * ratio * ratio));  // (side / need)^3
    std::printf("  box: the solids fill a box of side %.6g %s at xi = %.2f (%.6g %s packed solid); it must stay above "
                "twice the largest cutoff, %.6g %s, which holds up to xi = %.3f%s; %.0f bodies would hold it to "
                "xi = %.2f\n", u.length(side / fpk::det_root(kRandomClosePacking, 3)), u.L.c_str(), kRandomClosePacking,
                u.length(side), u.L.c_str(), u.length(need), u.L.c_str(), densest,
                densest < 1.0 ? " (a denser packing would stop the run)" : "",
                std::ceil(static_cast<double>(bodies) * ratio * ratio * ratio * kRandomClosePacking), kRandomClosePacking);
  }
  const double seconds = listed_pairs * kSecondsPerPair + static_cast<double>(sim.sphere_count()) * kSecondsPerSphere;
  std::printf("  cost: about %.3g ms per step on one thread once packed (%.3g listed pairs x %.1f ns + %zu spheres x "
              "%.0f ns, from spheres4000 on one AMD EPYC core: a rough guide)\n",
              1e3 * seconds, listed_pairs, 1e9 * kSecondsPerPair, sim.sphere_count(), 1e9 * kSecondsPerSphere);
}

std::string blend_plan_csv(const fpk::Scene& sc, const Shown& u) {
  const SizeUnit su = size_unit(sc, u);
  std::string t = "kind,component,class,d_lo,d_hi,d,bodies,share_asked,share_given,unit\n";
  char line[512];
  for (const fpk::ComponentPlan& c : sc.components) {
    for (size_t k = 0; k < c.sample.classes.size(); ++k) {
      const fpk::SizeClass& cl = c.sample.classes[k];
      std::snprintf(line, sizeof line, "class,%s,%zu,%.9g,%.9g,%.9g,%zu,%.9g,%.9g,%s\n", c.name.c_str(), k + 1,
                    cl.d_lo * su.per_internal, cl.d_hi * su.per_internal, cl.diameter * su.per_internal, cl.count,
                    cl.share_asked, cl.share_given, su.name.c_str());
      t += line;
    }
    // The distribution between its 0.1 % and 99.9 % sizes, even in ln d.
    const double lo = fpk::det_log(c.psd->quantile(0.001)), hi = fpk::det_log(c.psd->quantile(0.999));
    for (int k = 0; k <= 199; ++k) {
      const double d = fpk::det_exp(lo + (hi - lo) * k / 199.0);
      std::snprintf(line, sizeof line, "psd,%s,,,,%.9g,,%.9g,,%s\n", c.name.c_str(), d * su.per_internal,
                    c.psd->cdf(d), su.name.c_str());
      t += line;
    }
  }
  return t;
}

}  // namespace cli
