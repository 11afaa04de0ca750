// Unit quaternion q = (w, x, y, z) for body orientation, and the 4x4 helpers of
// NO_SQUISH (Miller et al., J. Chem. Phys. 116, 8649 (2002)).
//
// Convention: rotation(q) maps body-frame vectors to the space frame,
// r_space = A(q) r_body, as in LAMMPS' quat_to_mat.
#pragma once

#include <cmath>

#include "math/mat3.h"
#include "math/vec3.h"

namespace fpk {

struct Quat {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;

  constexpr Quat() = default;
  constexpr Quat(double w_, double x_, double y_, double z_) : w(w_), x(x_), y(y_), z(z_) {}

  constexpr double operator[](int i) const { return i == 0 ? w : (i == 1 ? x : (i == 2 ? y : z)); }
};

constexpr Quat operator+(const Quat& a, const Quat& b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Quat operator-(const Quat& a, const Quat& b) { return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Quat operator*(double s, const Quat& a) { return {s * a.w, s * a.x, s * a.y, s * a.z}; }
constexpr bool operator==(const Quat& a, const Quat& b) { return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z; }
constexpr double dot(const Quat& a, const Quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(const Quat& a) { return std::sqrt(dot(a, a)); }
inline Quat normalized(const Quat& a) { return (1.0 / norm(a)) * a; }

// Hamilton product a*b.
constexpr Quat operator*(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// Rotation matrix A(q): body frame -> space frame (q need not be renormalised here).
inline Mat3 rotation(const Quat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  Mat3 a;
  a.m[0][0] = w * w + x * x - y * y - z * z;
  a.m[0][1] = 2.0 * (x * y - w * z);
  a.m[0][2] = 2.0 * (x * z + w * y);
  a.m[1][0] = 2.0 * (x * y + w * z);
  a.m[1][1] = w * w - x * x + y * y - z * z;
  a.m[1][2] = 2.0 * (y * z - w * x);
  a.m[2][0] = 2.0 * (x * z - w * y);
  a.m[2][1] = 2.0 * (y * z + w * x);
  a.m[2][2] = w * w - x * x - y * y + z * z;
  return a;
}

// S(q) (0, v): the quaternion q * (0, v). NO_SQUISH's conjugate momentum is
// p = 2 S(q) (0, L_body); LAMMPS calls this quatvec.
constexpr Quat quat_times_vec(const Quat& q, const Vec3& v) { return q * Quat(0.0, v.x, v.y, v.z); }

// Vector part of S(q)^T p = conj(q) * p; LAMMPS calls this invquatvec.
constexpr Vec3 quat_conj_times(const Quat& q, const Quat& p) {
  return {-q.x * p.w + q.w * p.x + q.z * p.y - q.y * p.z, -q.y * p.w - q.z * p.x + q.w * p.y + q.x * p.z,
          -q.z * p.w + q.y * p.x - q.x * p.y + q.w * p.z};
}

// The permutations P_k of NO_SQUISH (k = 1, 2, 3), applied to q or p alike.
constexpr Quat no_squish_perm(int k, const Quat& q) {
  return k == 1 ? Quat(-q.x, q.w, q.z, -q.y) : (k == 2 ? Quat(-q.y, -q.z, q.w, q.x) : Quat(-q.z, q.y, -q.x, q.w));
}

}  // namespace fpk
