#include "model/components.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "math/det_math.h"
#include "math/error.h"

namespace fpk {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kShareIterations = 16;  // the body shares settle in 2-4 rounds; more means they oscillate by 1

// Volume fractions of the solids, from volume or mass fractions (mass / density), normalised to sum 1.
std::vector<double> volume_fractions(const BlendSpec& blend) {
  std::vector<double> phi;
  double sum = 0.0;
  for (const ComponentSpec& c : blend.components) {
    const std::string who = "component '" + c.name + "': ";
    const bool by_volume = c.volume_fraction > 0.0, by_mass = c.mass_fraction > 0.0;
    if (by_volume == by_mass) throw Error(who + "give its amount as a volume fraction or as a mass fraction, not " +
                                          std::string(by_volume ? "both" : "neither"));
    if (!(std::isfinite(c.volume_fraction) && std::isfinite(c.mass_fraction)))
      throw Error(who + "its fraction is not a finite number");
    if (by_mass && !(c.density > 0.0 && std::isfinite(c.density)))
      throw Error(who + "a mass fraction needs the component's density (> 0)");
    phi.push_back(by_volume ? c.volume_fraction : c.mass_fraction / c.density);
    sum += phi.back();
  }
  for (double& p : phi) p /= sum;
  return phi;
}

// Sum of d^3 over a sample's bodies, and its number-mean (0 for no body).
double sample_d3(const SizeSample& s) {
  double v = 0.0;
  for (const SizeClass& c : s.classes) v += static_cast<double>(c.count) * c.diameter * c.diameter * c.diameter;
  return v;
}

double mean_d3(const SizeSample& s) {
  const size_t n = s.bodies();
  return n ? sample_d3(s) / static_cast<double>(n) : 0.0;
}

// Bodies per component: in proportion to phi_c / <d^3>_c, by largest remainders (0 for a component too small
// for one body, which the caller reports).
std::vector<size_t> share_bodies(const std::vector<double>& phi, const std::vector<double>& d3, size_t total) {
  const size_t m = phi.size();
  std::vector<double> weight(m);
  double sum = 0.0;
  for (size_t c = 0; c < m; ++c) sum += weight[c] = phi[c] / d3[c];
  std::vector<size_t> n(m);
  std::vector<double> rest(m);
  size_t given = 0;
  for (size_t c = 0; c < m; ++c) {
    const double exact = weight[c] / sum * static_cast<double>(total);
    n[c] = static_cast<size_t>(std::floor(exact));
    rest[c] = exact - std::floor(exact);
    given += n[c];
  }
  while (given < total) {
    size_t best = 0;
    for (size_t c = 1; c < m; ++c)
      if (rest[c] > rest[best]) best = c;
    ++n[best];
    rest[best] = -1.0;
    ++given;
  }
  return n;
}

// The types a template's spheres use.
std::vector<int> template_types(const TemplateSpec& t) {
  if (t.kind == TemplateSpec::Kind::Cluster) {
    std::vector<int> out = t.sphere_types;
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  return {t.type};
}

}  // namespace

std::vector<ComponentPlan> add_components(
    const BlendSpec& blend, std::vector<SphereType>& types, std::vector<TemplateSpec>& templates,
    std::vector<int>& counts, Params& params,
    const std::function<double(const std::vector<SphereType>&, const TemplateSpec&)>& particle_volume) {
  if (blend.components.empty()) return {};
  const size_t m = blend.components.size();
  if (blend.bodies < m)
    throw Error("a blend of " + std::to_string(m) + " components needs at least as many bodies, got " +
                std::to_string(blend.bodies));
  const std::vector<double> phi = volume_fractions(blend);

  // Each component's body share, iterated with its sample's mean particle volume (the first guess samples with
  // every body; a sample that raises its fine cut has larger particles, so fewer of them fill its share).
  std::vector<SizeSample> samples(m);
  std::vector<double> d3(m);
  for (size_t c = 0; c < m; ++c) {
    samples[c] = sample_size_classes(blend.components[c].psd, blend.bodies, blend.sampling);
    d3[c] = mean_d3(samples[c]);
  }
  std::vector<size_t> share = share_bodies(phi, d3, blend.bodies), previous;
  for (int round = 0; round < kShareIterations && share != previous; ++round) {
    for (size_t c = 0; c < m; ++c) {
      if (share[c] == 0)
        throw Error("component '" + blend.components[c].name + "': its volume fraction " + std::to_string(phi[c]) +
                    " of " + std::to_string(blend.bodies) +
                    " bodies is less than one of its particles; raise the bodies or the fraction");
      samples[c] = sample_size_classes(blend.components[c].psd, share[c], blend.sampling);
      d3[c] = mean_d3(samples[c]);
    }
    previous = share;
    share = share_bodies(phi, d3, blend.bodies);
  }

  double solids = 0.0;
  for (size_t c = 0; c < m; ++c) solids += sample_d3(samples[c]);

  // The finest class of the blend: its spheres keep their reference masses (components.h).
  double finest = std::numeric_limits<double>::infinity();
  for (const SizeSample& sample : samples)
    for (const SizeClass& cl : sample.classes)
      if (cl.count > 0) finest = std::min(finest, cl.diameter);

  const size_t reference_types = types.size();
  std::vector<int> origin(reference_types);  // every type's reference type (itself for the scene's own)
  for (size_t t = 0; t < reference_types; ++t) origin[t] = static_cast<int>(t);
  std::vector<ComponentPlan> plans;
  for (size_t c = 0; c < m; ++c) {
    const ComponentSpec& spec = blend.components[c];
    ComponentPlan plan;
    plan.name = spec.name;
    plan.psd = spec.psd;
    plan.psd_origin = spec.psd_origin;
    const double v_ref = particle_volume(types, spec.shape);
    if (!(v_ref > 0.0 && std::isfinite(v_ref)))
      throw Error("component '" + spec.name + "': its shape has no particle volume to size it by (give the cluster's volume)");
    plan.reference_diameter = det_root(6.0 * v_ref / kPi, 3);
    plan.volume_share_asked = phi[c];
    plan.volume_share_given = sample_d3(samples[c]) / solids;
    plan.sample = samples[c];
    const std::vector<int> own = template_types(spec.shape);
    for (size_t k = 0; k < plan.sample.classes.size(); ++k) {
      const SizeClass& cl = plan.sample.classes[k];
      if (cl.count == 0) {
        plan.class_template.push_back(-1);
        continue;
      }
      const double f = cl.diameter / plan.reference_diameter, heavier = cl.diameter / finest;
      std::vector<int> derived(reference_types, -1);
      for (int t : own) {
        SphereType st = types[t];
        st.name = types[t].name + "_" + spec.name + "_" + std::to_string(k + 1);
        st.sigma *= f;
        st.mass *= heavier * heavier * heavier;  // see components.h
        derived[t] = static_cast<int>(types.size());
        origin.push_back(t);
        types.push_back(st);
      }
      TemplateSpec ts = spec.shape;
      if (ts.kind == TemplateSpec::Kind::Cluster) {
        for (int& t : ts.sphere_types) t = derived[t];
        for (Vec3& p : ts.positions) p = f * p;
        ts.particle_volume *= f * f * f;
        ts.name = spec.shape.name + " " + spec.name + " class " + std::to_string(k + 1);
      } else {
        ts.type = derived[ts.type];
      }
      ts.spacing *= f;  // 0 (the type's contact length) stays 0: the scaled type's contact length is f times
      plan.class_template.push_back(static_cast<int>(templates.size()));
      templates.push_back(ts);
      counts.push_back(static_cast<int>(cl.count));
    }
    plans.push_back(std::move(plan));
  }

  // A derived pair interacts with its reference pair's exponent.
  const std::vector<ExponentOverride> given = params.n_overrides;
  for (size_t a = 0; a < types.size(); ++a)
    for (size_t b = a; b < types.size(); ++b) {
      if (a < reference_types && b < reference_types) continue;  // already in the list, as given
      for (const ExponentOverride& o : given)
        if ((o.type_a == origin[a] && o.type_b == origin[b]) || (o.type_a == origin[b] && o.type_b == origin[a]))
          params.n_overrides.push_back(ExponentOverride{static_cast<int>(a), static_cast<int>(b), o.n});
    }
  return plans;
}

}  // namespace fpk
