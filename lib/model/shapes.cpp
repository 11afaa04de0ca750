#include "model/shapes.h"

#include <string>

#include "io/error.h"

namespace fpk {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

BodyTemplate make_sphere_template(int type, double d, const std::vector<SphereType>& types) {
  if (!(d > 0.0)) throw Error("sphere template: diameter must be > 0");
  BodyTemplate t = make_body_template("sphere", {type}, {Vec3()}, types);
  t.particle_volume = kPi * d * d * d / 6.0;
  t.size_volume = t.particle_volume;
  return t;
}

BodyTemplate make_cube_template(int type, int k, double a, bool hollow, double d,
                                const std::vector<SphereType>& types) {
  if (k < 2) throw Error("cube template: spheres per edge k must be >= 2 (got " + std::to_string(k) + ")");
  if (!(a > 0.0) || !(d > 0.0)) throw Error("cube template: spacing a and diameter d must be > 0");
  std::vector<int> ty;
  std::vector<Vec3> pos;
  const double half = 0.5 * (k - 1);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < k; ++l) {
        const bool surface = i == 0 || j == 0 || l == 0 || i == k - 1 || j == k - 1 || l == k - 1;
        if (hollow && !surface) continue;
        ty.push_back(type);
        pos.push_back(Vec3((i - half) * a, (j - half) * a, (l - half) * a));
      }
  const std::string name = "cube" + std::to_string(ty.size());
  BodyTemplate t = make_body_template(name, ty, pos, types);
  const double l = cube_side(k, a, d);
  t.particle_volume = l * l * l;
  t.size_volume = t.particle_volume;
  return t;
}

}  // namespace fpk
