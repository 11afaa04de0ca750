// A sphere type of the soft-sphere model (SPEC section 2):
// phi(r) = epsilon (sigma / r)^n between spheres of different bodies.
#pragma once

#include <string>

namespace fpk {

struct SphereType {
  std::string name;
  double sigma = 1.0;    // length
  double epsilon = 1.0;  // energy
  double mass = 1.0;     // mass
};

}  // namespace fpk
