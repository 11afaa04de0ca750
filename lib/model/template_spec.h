// A body template as a scene or a C caller asks for it, before its sphere sizes are known (the set-up builder,
// model/setup_builder.h, sizes it).
#pragma once

#include <string>
#include <vector>

#include "math/vec3.h"
#include "model/shapes.h"

namespace fpk {

// One body template as asked for, before its sphere sizes are known.
struct TemplateSpec {
  enum class Kind { Sphere, Cube, Shape, Cluster } kind = Kind::Sphere;
  int type = 0;               // Sphere, Cube, Shape: the sphere type
  int k = 3;                  // Cube: spheres per edge; Shape: its k (rings for platelet_hex)
  bool hollow = true;         // Cube
  Shape shape = Shape::Rod;   // Shape
  double spacing = 0.0;       // Cube, Shape: a between neighbouring sites; 0 = the type's contact length
  std::string name;           // Cluster
  std::vector<int> sphere_types;  // Cluster
  std::vector<Vec3> positions;    // Cluster, any frame
  // Cluster: the particle volume as given (0 = unknown: p* and packing fractions then read NaN), or, when not
  // given, computed from the spheres by the volume convention.
  bool particle_volume_given = false;
  double particle_volume = 0.0;
};

}  // namespace fpk
