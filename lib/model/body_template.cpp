#include "model/body_template.h"

#include <cmath>

#include "math/error.h"
#include "math/sym_eigen.h"

namespace fpk {

BodyTemplate make_body_template(const std::string& name, const std::vector<int>& sphere_types,
                                const std::vector<Vec3>& positions, const std::vector<SphereType>& types) {
  if (sphere_types.empty()) throw Error("body template '" + name + "': has no spheres");
  if (sphere_types.size() != positions.size())
    throw Error("body template '" + name + "': " + std::to_string(sphere_types.size()) + " types but " +
                std::to_string(positions.size()) + " positions");
  BodyTemplate t;
  t.name = name;
  t.sphere_types = sphere_types;
  Vec3 com;
  for (size_t i = 0; i < positions.size(); ++i) {
    const int ty = sphere_types[i];
    if (ty < 0 || ty >= static_cast<int>(types.size()))
      throw Error("body template '" + name + "': sphere " + std::to_string(i) + " has unknown type index " +
                  std::to_string(ty));
    const Vec3& p = positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error("body template '" + name + "': sphere " + std::to_string(i) + " has a non-finite position");
    const double m = types[ty].mass;
    if (!(m > 0.0) || !std::isfinite(m)) throw Error("body template '" + name + "': sphere type mass must be > 0");
    t.mass += m;
    com += m * p;
  }
  com = (1.0 / t.mass) * com;

  Mat3 inertia;
  std::vector<Vec3> rel(positions.size());
  double extent2 = 0.0;
  for (size_t i = 0; i < positions.size(); ++i) {
    rel[i] = positions[i] - com;
    const double m = types[sphere_types[i]].mass;
    const Vec3& r = rel[i];
    const double r2 = norm2(r);
    extent2 = r2 > extent2 ? r2 : extent2;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) inertia.m[a][b] += m * ((a == b ? r2 : 0.0) - r[a] * r[b]);
  }
  const SymEigen eig = sym_eigen(inertia);
  t.input_to_principal = eig.vectors.transposed();
  // Point masses on a line have one vanishing moment: that axis carries no rotation.
  const double tiny = 1e-12 * t.mass * extent2;
  for (int k = 0; k < 3; ++k) t.inertia[k] = eig.values[k] > tiny ? eig.values[k] : 0.0;
  t.positions.resize(rel.size());
  for (size_t i = 0; i < rel.size(); ++i) t.positions[i] = t.input_to_principal * rel[i];
  return t;
}

}  // namespace fpk
