#include "model/shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>

#include "math/error.h"
#include "model/convex_hull.h"
#include "model/union_volume.h"

namespace fpk {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Integer lattice points i P + j Q + l R (i + j + l = m) of the triangle faces, deduplicated, sorted.
std::vector<Vec3> face_lattice(const std::vector<std::array<std::array<int, 3>, 3>>& faces, int m, double scale) {
  std::set<std::array<int, 3>> pts;
  for (const auto& f : faces)
    for (int i = 0; i <= m; ++i)
      for (int j = 0; i + j <= m; ++j) {
        const int l = m - i - j;
        std::array<int, 3> p;
        for (int c = 0; c < 3; ++c) p[c] = i * f[0][c] + j * f[1][c] + l * f[2][c];
        pts.insert(p);
      }
  std::vector<Vec3> out;
  for (const auto& p : pts) out.emplace_back(p[0] * scale, p[1] * scale, p[2] * scale);
  return out;
}

void check_size(const char* what, double a, double d) {
  if (!(a > 0.0) || !(d > 0.0) || !std::isfinite(a) || !std::isfinite(d))
    throw Error(std::string(what) + " template: spacing a and diameter d must be finite and > 0");
}
}  // namespace

double particle_volume(const std::vector<Vec3>& centres, const std::vector<double>& diameters, VolumeConvention v) {
  std::vector<double> radii(diameters.size());
  for (size_t i = 0; i < diameters.size(); ++i) radii[i] = 0.5 * diameters[i];
  return v == VolumeConvention::Hull ? offset_hull_volume(centres, radii) : sphere_union_volume(centres, radii);
}

BodyTemplate make_sphere_template(int type, double d, const std::vector<SphereType>& types) {
  if (!(d > 0.0)) throw Error("sphere template: diameter must be > 0");
  BodyTemplate t = make_body_template("sphere", {type}, {Vec3()}, types);
  t.particle_volume = kPi * d * d * d / 6.0;
  t.size_volume = t.particle_volume;
  return t;
}

BodyTemplate make_cube_template(int type, int k, double a, bool hollow, double d,
                                const std::vector<SphereType>& types, VolumeConvention v) {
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
  t.particle_volume = v == VolumeConvention::Hull ? l * l * l : sphere_union_volume(pos, 0.5 * d);
  t.size_volume = t.particle_volume;
  return t;
}

const char* shape_name(Shape s) {
  switch (s) {
    case Shape::Rod: return "rod";
    case Shape::PlateletSquare: return "platelet_square";
    case Shape::PlateletHex: return "platelet_hex";
    case Shape::Tetrahedron: return "tetrahedron";
    case Shape::Octahedron: return "octahedron";
  }
  return "?";
}

bool shape_from_name(const std::string& name, Shape* out) {
  for (Shape s : {Shape::Rod, Shape::PlateletSquare, Shape::PlateletHex, Shape::Tetrahedron, Shape::Octahedron})
    if (name == shape_name(s)) {
      *out = s;
      return true;
    }
  return false;
}

int shape_min_k(Shape s) { return s == Shape::PlateletHex ? 1 : 2; }
int shape_max_k(Shape s) { return s == Shape::Rod ? 1000 : 100; }

std::vector<Vec3> shape_sites(Shape s, int k, double a) {
  if (k < shape_min_k(s) || k > shape_max_k(s))
    throw Error(std::string(shape_name(s)) + " template: " + (s == Shape::PlateletHex ? "rings" : "k") + " must be in " +
                std::to_string(shape_min_k(s)) + ".." + std::to_string(shape_max_k(s)) + " (got " + std::to_string(k) + ")");
  std::vector<Vec3> p;
  const double half = 0.5 * (k - 1);
  switch (s) {
    case Shape::Rod:
      for (int i = 0; i < k; ++i) p.emplace_back((i - half) * a, 0.0, 0.0);
      break;
    case Shape::PlateletSquare:
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) p.emplace_back((i - half) * a, (j - half) * a, 0.0);
      break;
    case Shape::PlateletHex: {
      const double h = 0.5 * std::sqrt(3.0);
      for (int r = -k; r <= k; ++r)
        for (int q = -k; q <= k; ++q)
          if (std::abs(q + r) <= k) p.emplace_back((q + 0.5 * r) * a, r * h * a, 0.0);
      break;
    }
    case Shape::Tetrahedron: {
      const std::array<int, 3> A{1, 1, 1}, B{1, -1, -1}, C{-1, 1, -1}, D{-1, -1, 1};  // edge 2 sqrt(2)
      p = face_lattice({{A, B, C}, {A, B, D}, {A, C, D}, {B, C, D}}, k - 1, a / (2.0 * std::sqrt(2.0)));
      break;
    }
    case Shape::Octahedron: {
      std::vector<std::array<std::array<int, 3>, 3>> faces;
      for (int sx : {1, -1})
        for (int sy : {1, -1})
          for (int sz : {1, -1}) faces.push_back({{{sx, 0, 0}, {0, sy, 0}, {0, 0, sz}}});  // edge sqrt(2)
      p = face_lattice(faces, k - 1, a / std::sqrt(2.0));
      break;
    }
  }
  return p;
}

BodyTemplate make_shape_template(Shape s, int type, int k, double a, double d, const std::vector<SphereType>& types,
                                 VolumeConvention v) {
  check_size(shape_name(s), a, d);
  const std::vector<Vec3> pos = shape_sites(s, k, a);
  const std::vector<int> ty(pos.size(), type);
  BodyTemplate t = make_body_template(shape_name(s) + std::to_string(pos.size()), ty, pos, types);
  t.particle_volume = particle_volume(pos, std::vector<double>(pos.size(), d), v);
  t.size_volume = t.particle_volume;
  return t;
}

double shape_size(Shape s, int k, double a, double d) {
  switch (s) {
    case Shape::Rod:
    case Shape::PlateletSquare: return (k - 1) * a + d;
    case Shape::PlateletHex: return 2.0 * k * a + d;
    case Shape::Tetrahedron: return (k - 1) * a + std::sqrt(6.0) * d;
    case Shape::Octahedron: return (k - 1) * a + 0.5 * std::sqrt(6.0) * d;
  }
  return 0.0;
}

BodyTemplate make_cluster_template(const std::string& name, const std::vector<int>& sphere_types,
                                   const std::vector<Vec3>& positions, const std::vector<double>& diameters,
                                   const std::vector<SphereType>& types, VolumeConvention v) {
  if (diameters.size() != positions.size()) throw Error("cluster template '" + name + "': one diameter per sphere expected");
  for (double d : diameters)
    if (!(d > 0.0) || !std::isfinite(d)) throw Error("cluster template '" + name + "': diameters must be finite and > 0");
  BodyTemplate t = make_body_template(name, sphere_types, positions, types);
  t.particle_volume = particle_volume(positions, diameters, v);
  t.size_volume = t.particle_volume;
  return t;
}

double cluster_size(const BodyTemplate& t, const std::vector<double>& diameters) {
  double size = 0.0;
  for (size_t k = 0; k < t.positions.size() && k < diameters.size(); ++k)
    size = std::max(size, 2.0 * norm(t.positions[k]) + diameters[k]);
  return size;
}

}  // namespace fpk
