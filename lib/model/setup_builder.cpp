#include "model/setup_builder.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "math/det_math.h"
#include "model/body_template.h"
#include "model/initial_config.h"
#include "model/random_start.h"
#include "model/sizes.h"

namespace fpk {

namespace {

constexpr double kRandomClosePacking = 0.64;  // of equal spheres

// A type's own exponent: its n_pair self override if any, else n, as the pair forces use it.
int own_exponent(const SetupDescription& d, int type) {
  if (type < 0 || static_cast<size_t>(type) >= d.types.size())
    throw Error("sphere type " + std::to_string(type) + " is not defined (" + std::to_string(d.types.size()) + " types)");
  return exponent_of(d.params, type, type);
}

double type_diameter(const SetupDescription& d, int type) {
  const int n = own_exponent(d, type);
  const SphereType& st = d.types[type];
  return bh_diameter(st.sigma, st.epsilon, n, d.params.kT);
}

struct SizedTemplate {
  BodyTemplate templ;
  double diameter = 0.0;  // d of a sphere template's size volume d^3 (a cluster: its largest sphere)
  double size = 0.0;      // size length, for the lattice's default spacing
};

// A cluster's spheres are sized by their own types.
SizedTemplate make_cluster(const SetupDescription& d, const TemplateSpec& s) {
  std::vector<double> diameters;
  for (int ty : s.sphere_types) diameters.push_back(type_diameter(d, ty));
  SizedTemplate out;
  if (s.particle_volume_given) {
    out.templ = make_body_template(s.name, s.sphere_types, s.positions, d.types);
    out.templ.particle_volume = s.particle_volume;
  } else {
    out.templ = make_cluster_template(s.name, s.sphere_types, s.positions, diameters, d.types, d.volume);
  }
  out.diameter = *std::max_element(diameters.begin(), diameters.end());  // not empty: the template has spheres
  out.size = cluster_size(out.templ, diameters);
  return out;
}

SizedTemplate make_template(const SetupDescription& d, const TemplateSpec& s) {
  if (s.kind == TemplateSpec::Kind::Cluster) return make_cluster(d, s);
  SizedTemplate out;
  const double dia = out.diameter = type_diameter(d, s.type);
  if (s.kind == TemplateSpec::Kind::Sphere) {
    out.templ = make_sphere_template(s.type, dia, d.types);
    out.size = dia;
    return out;
  }
  const SphereType& st = d.types[s.type];
  const double a = s.spacing > 0 ? s.spacing : contact_length(st.sigma, st.epsilon, own_exponent(d, s.type), d.params.kT);
  if (s.kind == TemplateSpec::Kind::Cube) {
    out.templ = make_cube_template(s.type, s.k, a, s.hollow, dia, d.types, d.volume);
    out.size = cube_side(s.k, a, dia);
  } else {
    out.templ = make_shape_template(s.shape, s.type, s.k, a, dia, d.types, d.volume);
    out.size = shape_size(s.shape, s.k, a, dia);
  }
  return out;
}

// Sum of counts[t] x the particle volume of template t, in template order.
double bodies_volume(const std::vector<int>& counts, const std::vector<BodyTemplate>& templates) {
  double v = 0.0;
  for (size_t t = 0; t < counts.size(); ++t) v += counts[t] * templates[t].particle_volume;
  return v;
}

void place_lattice(const SetupDescription& d, double largest_size, BuiltSetup& out) {
  const StartSpec& st = d.start;
  long long total = 0;
  for (int c : st.counts) total += c;
  int side = 1;
  while (static_cast<long long>(side) * side * side < total) ++side;
  LatticeStart start;
  start.counts = st.counts;
  start.spacing = st.box > 0 ? st.box / side : st.lattice_spacing > 0 ? st.lattice_spacing : 2.0 * largest_size;
  start.random_orientations = st.random_orientations;
  start.kT = d.params.kT;
  start.seed = d.params.seed;
  place_on_lattice(out.system, start);
  if (st.box > 0) out.system.box = st.box;  // exactly as given, not side x (L / side)
  out.lattice_spacing = start.spacing;
  out.start_packing_fraction = bodies_volume(st.counts, out.system.templates) / out.system.volume();
}

void place_random(const SetupDescription& d, BuiltSetup& out) {
  const StartSpec& st = d.start;
  RandomStart start;
  start.counts = st.counts;
  for (size_t t = 0; t < d.types.size(); ++t) start.type_diameters.push_back(type_diameter(d, static_cast<int>(t)));
  start.box = st.box > 0 ? st.box : det_root(bodies_volume(st.counts, out.system.templates) / st.packing_fraction, 3);
  start.random_orientations = st.random_orientations;
  start.attempts_per_body = st.attempts_per_body;
  start.kT = d.params.kT;
  start.seed = d.params.seed;
  try {
    out.start_packing_fraction = place_randomly(out.system, start).packing_fraction;
  } catch (const Error& e) {
    throw RandomStartError(e.what());
  }
}

void place_given(const SetupDescription& d, BuiltSetup& out) {
  const double box = d.start.box;
  if (!(box > 0)) throw Error("given bodies need a box side > 0");
  System& sys = out.system;
  sys.box = box;
  sys.bodies = d.start.bodies;
  for (Body& b : sys.bodies)
    for (int k = 0; k < 3; ++k) b.R[k] -= box * std::floor(b.R[k] / box);
  draw_momenta(sys, d.params.kT, d.params.seed);
}

void place_bodies(const SetupDescription& d, double largest_size, BuiltSetup& out) {
  switch (d.start.kind) {
    case StartSpec::Kind::Lattice: return place_lattice(d, largest_size, out);
    case StartSpec::Kind::Random: return place_random(d, out);
    case StartSpec::Kind::Given: return place_given(d, out);
  }
}

// The blend's sample must fit its box: at constant pressure the box shrinks towards its solids' volume, and below
// twice the largest cutoff the minimum image breaks. A box that would break before the solids reach the random
// close packing of equal spheres (0.64) is refused here; a denser packing would stop the run with the
// simulation's own box error, and `fillerpack check` prints the packing fraction at which that would happen.
void check_blend_box(const SetupDescription& d, size_t bodies, BuiltSetup& out) {
  const System& sys = out.system;
  std::vector<char> used(sys.types.size(), 0);
  for (const Body& b : sys.bodies)
    for (int t : sys.templates[b.templ].sphere_types) used[t] = 1;
  double d_max = 0.0;
  for (size_t t = 0; t < sys.types.size(); ++t)
    if (used[t]) d_max = std::max(d_max, type_diameter(d, static_cast<int>(t)));
  const Params& p = d.params;
  out.blend_largest_cutoff = p.cutoff_mode == CutoffMode::Global && p.r_cut > 0.0 ? p.r_cut : 2.0 * d_max;
  out.blend_solid_side = det_root(bodies_volume(d.start.counts, sys.templates), 3);
  const double side_at_rcp = out.blend_solid_side / det_root(kRandomClosePacking, 3);
  if (!d.pressure || side_at_rcp > 2.0 * out.blend_largest_cutoff) return;
  const double ratio = 2.0 * out.blend_largest_cutoff / side_at_rcp;
  const double need = static_cast<double>(bodies) * ratio * ratio * ratio;
  throw Error("the blend's " + std::to_string(bodies) + " bodies cannot hold its coarsest particles: at "
              "packing fraction 0.64 they fill a box of side " + std::to_string(side_at_rcp) +
              ", and the box must stay above twice the largest cutoff, " + std::to_string(2.0 * out.blend_largest_cutoff) +
              "; give at least " + std::to_string(static_cast<long long>(std::ceil(need))) +
              " bodies, or a narrower distribution");
}

SetupDescription with_blend_expanded(const SetupDescription& d, std::vector<ComponentPlan>& plans) {
  SetupDescription e = d;
  auto particle_volume = [&](const std::vector<SphereType>& types, const TemplateSpec& s) {
    SetupDescription probe;
    probe.types = types;
    probe.params = d.params;
    probe.volume = d.volume;
    return make_template(probe, s).templ.particle_volume;
  };
  plans = add_components(d.blend, e.types, e.templates, e.start.counts, e.params, particle_volume);
  e.blend = BlendSpec{};  // expanded: its types, templates and counts are the description's own now
  return e;
}

}  // namespace

BuiltSetup build_setup(const SetupDescription& given) {
  BuiltSetup out;
  SetupDescription expanded;
  if (!given.blend.components.empty()) expanded = with_blend_expanded(given, out.components);
  const SetupDescription& d = given.blend.components.empty() ? given : expanded;
  out.system.types = d.types;
  out.params = d.params;
  std::vector<double> diameters;
  double largest_size = 0.0;
  for (const TemplateSpec& s : d.templates) {
    SizedTemplate t = make_template(d, s);
    out.system.templates.push_back(std::move(t.templ));
    diameters.push_back(t.diameter);
    largest_size = std::max(largest_size, t.size);
  }
  assign_size_volumes(out.system.templates, diameters);
  out.sizes_are_d3 = only_free_spheres(out.system.templates);
  place_bodies(d, largest_size, out);
  if (!given.blend.components.empty()) check_blend_box(d, given.blend.bodies, out);
  out.size_volume_mean = mean_size_volume(out.system);
  out.params.constant_pressure = d.pressure.has_value();
  if (d.pressure) {
    const PressureValues v = convert_pressure(d.pressure->key, d.pressure->value, out.size_volume_mean, out.params.kT);
    out.p_star = v.p_star;
    out.params.pressure = v.pressure;
  }
  return out;
}

}  // namespace fpk
