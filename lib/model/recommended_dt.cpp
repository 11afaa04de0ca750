#include "model/recommended_dt.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "math/error.h"
#include "model/sizes.h"

namespace fpk {

double recommended_dt(const System& s, const Params& p) {
  if (!(std::isfinite(p.kT) && p.kT > 0.0)) throw Error("recommended_dt: kT must be finite and > 0");
  const int nt = static_cast<int>(s.types.size());
  std::vector<char> used(nt, 0);
  if (s.bodies.empty())  // a simulation holds the bodies in its compact state: every template is present
    for (const BodyTemplate& t : s.templates)
      for (int ty : t.sphere_types)
        if (ty >= 0 && ty < nt) used[ty] = 1;
  for (const Body& b : s.bodies) {
    if (b.templ < 0 || b.templ >= static_cast<int>(s.templates.size()))
      throw Error("recommended_dt: body with an unknown template");
    for (int ty : s.templates[b.templ].sphere_types)
      if (ty >= 0 && ty < nt) used[ty] = 1;
  }
  double omega_max = 0.0, mu_min = std::numeric_limits<double>::infinity();
  for (int a = 0; a < nt; ++a)
    for (int c = a; c < nt; ++c) {
      if (!used[a] || !used[c]) continue;
      const SphereType &ta = s.types[a], &tc = s.types[c];
      if (!(ta.sigma > 0.0 && ta.epsilon > 0.0 && ta.mass > 0.0 && tc.sigma > 0.0 && tc.epsilon > 0.0 &&
            tc.mass > 0.0))
        throw Error("recommended_dt: sphere types need sigma, epsilon and mass > 0");
      const int n = exponent_of(p, a, c);
      const double sigma = 0.5 * (ta.sigma + tc.sigma), eps = std::sqrt(ta.epsilon * tc.epsilon);
      const double l = contact_length(sigma, eps, n, p.kT);
      const double k = n * (n + 1.0) * p.kT / (l * l);
      const double mu = ta.mass * tc.mass / (ta.mass + tc.mass);
      omega_max = std::max(omega_max, std::sqrt(k / mu));
      mu_min = std::min(mu_min, mu);
    }
  if (!(omega_max > 0.0)) throw Error("recommended_dt: no sphere types in use");
  double dt = kRecommendedOmegaDt / omega_max;
  if (p.kappa > 0.0) dt = std::min(dt, kRecommendedDampingDt * mu_min / p.kappa);
  return dt;
}

}  // namespace fpk
