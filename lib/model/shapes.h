// Shipped body templates (SPEC section 2). Sizes follow SPEC section 3:
// d is the sphere's (Barker-Henderson) diameter, a the spacing of adjacent
// sphere centres in a cube; a cube's side is l = (k - 1) a + d.
#pragma once

#include <vector>

#include "model/body_template.h"

namespace fpk {

// A free sphere: one sphere, no rotational freedom. Particle volume pi d^3 / 6.
BodyTemplate make_sphere_template(int type, double d, const std::vector<SphereType>& types);

// A cube of k x k x k sphere sites at spacing a, hollow (surface sites only) or
// filled. k = 3, hollow is the paper's 26-sphere cube. Particle volume l^3.
BodyTemplate make_cube_template(int type, int k, double a, bool hollow, double d,
                                const std::vector<SphereType>& types);

inline BodyTemplate make_cube26_template(int type, double a, double d, const std::vector<SphereType>& types) {
  return make_cube_template(type, 3, a, true, d, types);
}

// Side length l of a k-per-edge cube.
inline double cube_side(int k, double a, double d) { return (k - 1) * a + d; }

}  // namespace fpk
