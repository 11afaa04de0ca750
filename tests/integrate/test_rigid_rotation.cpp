#include <gtest/gtest.h>

#include <cmath>

#include "integrate/rigid_rotation.h"
#include "model/system.h"

namespace fpk {
namespace {

double rotor_energy(const Quat& q, const Quat& pi, const Vec3& inertia) {
  Body b;
  b.q = q;
  b.pi = pi;
  const Vec3 L = body_angular_momentum(b);
  return 0.5 * dot(L, angular_velocity(L, inertia));
}

// An asymmetric free rotor over 10^6 NO_SQUISH steps: the energy error is bounded (a symplectic
// map has no secular drift), second order in dt, and |q| stays 1 to rounding.
TEST(NoSquish, FreeAsymmetricRotorConservesEnergyAndNorm) {
  const Vec3 inertia(1.0, 2.0, 3.0);
  const Vec3 L0(0.3, 1.0, 0.5);
  const double dt = 0.01;
  Quat q = normalized(Quat(0.9, 0.1, -0.3, 0.2));
  Quat pi = conjugate_momentum(q, L0);
  const double e0 = rotor_energy(q, pi, inertia);
  double max_err_early = 0.0, max_err_late = 0.0, max_norm_err = 0.0;
  const int steps = 1000000;
  for (int s = 0; s < steps; ++s) {
    no_squish_free_rotor(q, pi, inertia, dt);
    const double err = std::fabs(rotor_energy(q, pi, inertia) / e0 - 1.0);
    if (s < steps / 10) max_err_early = std::max(max_err_early, err);
    if (s >= steps - steps / 10) max_err_late = std::max(max_err_late, err);
    max_norm_err = std::max(max_norm_err, std::fabs(norm(q) - 1.0));
  }
  // Bound: the splitting error of the free rotor is O((omega dt)^2) ~ 3e-5 here; 1e-4 leaves a margin.
  EXPECT_LT(max_err_early, 1e-4);
  EXPECT_LT(max_err_late, 1e-4);
  // No drift: the late error envelope is not larger than the early one by more than rounding growth.
  EXPECT_LT(max_err_late, 1.5 * max_err_early + 1e-12);
  // Rounding only: 10^6 steps of 1e-16 relative errors, a random walk of ~1e-13.
  EXPECT_LT(max_norm_err, 1e-12);
  // |L| is conserved by each exact sub-rotation (they rotate L about a body axis).
  Body b;
  b.q = q;
  b.pi = pi;
  EXPECT_NEAR(norm(body_angular_momentum(b)), norm(L0), 1e-10);
}

TEST(NoSquish, EnergyErrorIsSecondOrderInDt) {
  const Vec3 inertia(1.0, 2.0, 3.0);
  auto max_error = [&](double dt) {
    Quat q = normalized(Quat(0.9, 0.1, -0.3, 0.2));
    Quat pi = conjugate_momentum(q, Vec3(0.3, 1.0, 0.5));
    const double e0 = rotor_energy(q, pi, inertia);
    double m = 0.0;
    for (int s = 0; s < static_cast<int>(100.0 / dt); ++s) {
      no_squish_free_rotor(q, pi, inertia, dt);
      m = std::max(m, std::fabs(rotor_energy(q, pi, inertia) / e0 - 1.0));
    }
    return m;
  };
  const double ratio = max_error(0.02) / max_error(0.01);
  EXPECT_GT(ratio, 3.5);
  EXPECT_LT(ratio, 4.5);
}

// Over one small step both schemes follow dq/dt = q (0, omega_body) / 2.
TEST(RigidRotation, SchemesAgreeWithQuaternionKinematics) {
  const Vec3 inertia(1.0, 2.0, 3.0), L(0.3, 1.0, 0.5);
  const Quat q0 = normalized(Quat(0.9, 0.1, -0.3, 0.2));
  const double h = 1e-4;
  const Quat rate = 0.5 * quat_times_vec(q0, angular_velocity(L, inertia));
  const Quat expect = q0 + h * rate;
  Quat q = q0, pi = conjugate_momentum(q0, L);
  no_squish_free_rotor(q, pi, inertia, h);
  const Quat d1 = q - expect;
  EXPECT_LT(norm(d1), 1e-8);
  const Vec3 j = rotation(q0) * L;
  const Quat qf = fincham_quaternion_step(q0, j, j, inertia, h);
  const Quat d2 = qf - expect;
  EXPECT_LT(norm(d2), 1e-8);
  EXPECT_NEAR(norm(qf), 1.0, 1e-15);
}

}  // namespace
}  // namespace fpk
