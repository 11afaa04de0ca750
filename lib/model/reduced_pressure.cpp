#include "model/reduced_pressure.h"

#include <limits>

#include "math/error.h"

namespace fpk {

bool is_free_sphere(const BodyTemplate& t) { return t.size() == 1 && !t.rotates(); }

bool only_free_spheres(const std::vector<BodyTemplate>& templates) {
  bool only_spheres = true;
  for (const BodyTemplate& t : templates) only_spheres = only_spheres && is_free_sphere(t);
  return only_spheres;
}

void assign_size_volumes(std::vector<BodyTemplate>& templates, const std::vector<double>& d_of_template) {
  if (d_of_template.size() != templates.size()) throw Error("size volumes: one diameter per template expected");
  const bool only_spheres = only_free_spheres(templates);
  for (size_t k = 0; k < templates.size(); ++k) {
    const double d = d_of_template[k];
    templates[k].size_volume = only_spheres ? d * d * d : templates[k].particle_volume;
  }
}

double mean_size_volume(const System& s) {
  std::vector<long long> counts(s.templates.size(), 0);
  for (const Body& b : s.bodies) ++counts[b.templ];
  return mean_size_volume(s.templates, counts);
}

double mean_size_volume(const std::vector<BodyTemplate>& templates, const std::vector<long long>& counts) {
  double total = 0.0, weighted = 0.0;
  for (size_t k = 0; k < counts.size(); ++k) {
    if (counts[k] == 0) continue;
    if (!(templates[k].size_volume > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    total += static_cast<double>(counts[k]);
    weighted += static_cast<double>(counts[k]) * templates[k].size_volume;
  }
  return total > 0.0 ? weighted / total : std::numeric_limits<double>::quiet_NaN();
}

PressureValues convert_pressure(PressureKey key, double value, double size_volume_mean, double kT) {
  PressureValues v;
  switch (key) {
    case PressureKey::PStar:
      v.p_star = value;
      v.beta_p = value / size_volume_mean;
      v.pressure = v.beta_p * kT;
      break;
    case PressureKey::BetaP:
      v.beta_p = value;
      v.p_star = value * size_volume_mean;
      v.pressure = value * kT;
      break;
    case PressureKey::Pressure:
      v.pressure = value;
      v.beta_p = value / kT;
      v.p_star = v.beta_p * size_volume_mean;
      break;
  }
  return v;
}

}  // namespace fpk
