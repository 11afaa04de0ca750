// A rigid body template: spheres at fixed body-frame positions (SPEC section 2).
// make_body_template() moves the centre of mass to the origin and rotates the
// spheres into the principal frame, so the inertia tensor is diagonal there.
#pragma once

#include <string>
#include <vector>

#include "math/mat3.h"
#include "math/vec3.h"
#include "model/sphere_type.h"

namespace fpk {

struct BodyTemplate {
  std::string name;
  std::vector<int> sphere_types;  // index into the scene's sphere types
  std::vector<Vec3> positions;    // principal body frame, centre of mass at the origin
  double mass = 0.0;
  Vec3 inertia;                   // principal moments, ascending; 0 for axes without rotational freedom
  Mat3 input_to_principal;        // rotation taking the caller's frame to the principal frame
  double particle_volume = 0.0;   // volume used for packing fractions (SPEC section 3); 0 if unknown
  double size_volume = 0.0;       // s_k of the reduced pressure (SPEC section 3); 0 if unknown

  bool rotates() const { return inertia.x > 0.0 || inertia.y > 0.0 || inertia.z > 0.0; }
  int rotational_dof() const { return (inertia.x > 0.0) + (inertia.y > 0.0) + (inertia.z > 0.0); }
  int size() const { return static_cast<int>(sphere_types.size()); }
};

// Throws fpk::Error on an empty template, unknown type index or non-finite position.
BodyTemplate make_body_template(const std::string& name, const std::vector<int>& sphere_types,
                                const std::vector<Vec3>& positions, const std::vector<SphereType>& types);

}  // namespace fpk
