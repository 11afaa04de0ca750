#include "integrate/rigid_rotation.h"

#include <cmath>

#include "math/det_math.h"

namespace fpk {

namespace {

void rotate_about(int k, Quat& q, Quat& pi, double moment, double h) {
  if (moment == 0.0) return;
  const Quat kq = no_squish_perm(k, q);
  const Quat kp = no_squish_perm(k, pi);
  const double phi = dot(pi, kq) / (4.0 * moment);
  double s, c;
  det_sincos(h * phi, &s, &c);
  q = c * q + s * kq;
  pi = c * pi + s * kp;
}

Quat quat_rate(const Quat& q, const Vec3& j_space, const Vec3& inertia) {
  const Vec3 L_body = rotation(q).transposed() * j_space;
  return 0.5 * quat_times_vec(q, angular_velocity(L_body, inertia));
}

}  // namespace

void no_squish_free_rotor(Quat& q, Quat& pi, const Vec3& inertia, double h) {
  const double half = 0.5 * h;
  rotate_about(3, q, pi, inertia.z, half);
  rotate_about(2, q, pi, inertia.y, half);
  rotate_about(1, q, pi, inertia.x, h);
  rotate_about(2, q, pi, inertia.y, half);
  rotate_about(3, q, pi, inertia.z, half);
}

Quat fincham_quaternion_step(const Quat& q, const Vec3& j_now, const Vec3& j_half, const Vec3& inertia, double h) {
  const Quat rate_now = quat_rate(q, j_now, inertia);
  Quat next = normalized(q + h * rate_now);
  for (int iter = 0; iter < 50; ++iter) {
    const Quat trial = q + (0.5 * h) * (rate_now + quat_rate(next, j_half, inertia));
    const Quat diff = trial - next;
    next = trial;
    if (dot(diff, diff) < 1e-26) break;
  }
  return normalized(next);
}

}  // namespace fpk
