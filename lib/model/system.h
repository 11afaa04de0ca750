// The simulated state: sphere types, body templates, bodies and a cubic
// periodic box with its barostat variable (SPEC sections 2 and 4).
#pragma once

#include <cstdint>
#include <vector>

#include "math/quat.h"
#include "math/vec3.h"
#include "model/body_template.h"
#include "model/sphere_type.h"

namespace fpk {

// One rigid body. For free spheres q and pi stay at their initial values.
struct Body {
  int templ = 0;  // index into System::templates
  Vec3 R;         // centre of mass, wrapped into [0, box)
  Vec3 P;         // linear momentum (peculiar: the barostat's eta R flow is not in it)
  Quat q;         // orientation, body -> space
  Quat pi;        // NO_SQUISH conjugate momentum, pi = 2 S(q) (0, L_body)
};

struct System {
  std::vector<SphereType> types;
  std::vector<BodyTemplate> templates;
  std::vector<Body> bodies;
  double box = 0.0;   // side of the cubic box
  double eta = 0.0;   // barostat rate, dV/dt = 3 V eta
  uint64_t step = 0;  // number of completed time steps

  size_t sphere_count() const {
    size_t n = 0;
    for (const Body& b : bodies) n += templates[b.templ].sphere_types.size();
    return n;
  }
  double volume() const { return box * box * box; }
};

// Body-frame angular momentum from the NO_SQUISH pair (q, pi).
inline Vec3 body_angular_momentum(const Body& b) { return 0.5 * quat_conj_times(b.q, b.pi); }
// The conjugate momentum for a given body-frame angular momentum.
inline Quat conjugate_momentum(const Quat& q, const Vec3& L_body) { return 2.0 * quat_times_vec(q, L_body); }

}  // namespace fpk
