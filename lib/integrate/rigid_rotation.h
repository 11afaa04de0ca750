// Rigid-body rotation steps.
//
// NO_SQUISH (Miller et al., J. Chem. Phys. 116, 8649 (2002)): the free rotor is
// split into exact rotations about the principal axes, R3(h/2) R2(h/2) R1(h)
// R2(h/2) R3(h/2); each is a rotation in the (q, P_k q) and (pi, P_k pi) planes,
// so |q| is kept to rounding and the map is symplectic and time-reversible.
//
// Fincham's implicit quaternion leapfrog (Mol. Simul. 8, 165 (1992)), the scheme
// of the paper's DL_POLY runs, kept for comparison.
#pragma once

#include "math/quat.h"
#include "math/vec3.h"

namespace fpk {

// Free rotation for time h of a body with principal moments inertia (0 = frozen axis).
void no_squish_free_rotor(Quat& q, Quat& pi, const Vec3& inertia, double h);

// Fincham step: q(t) -> q(t + h), given the space-frame angular momentum at the
// whole step j_now = j(t) and at the half step j_half = j(t + h/2). Iterates the
// implicit trapezoid to a fixed tolerance, then renormalises.
Quat fincham_quaternion_step(const Quat& q, const Vec3& j_now, const Vec3& j_half, const Vec3& inertia, double h);

// Body-frame angular velocity for a body-frame angular momentum.
inline Vec3 angular_velocity(const Vec3& L_body, const Vec3& inertia) {
  return {inertia.x > 0.0 ? L_body.x / inertia.x : 0.0, inertia.y > 0.0 ? L_body.y / inertia.y : 0.0,
          inertia.z > 0.0 ? L_body.z / inertia.z : 0.0};
}

}  // namespace fpk
