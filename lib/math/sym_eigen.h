// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations.
// Only + - * / sqrt are used, so the principal frame of a body template is the
// same bit for bit on every platform.
#pragma once

#include "math/mat3.h"
#include "math/vec3.h"

namespace fpk {

struct SymEigen {
  Vec3 values;   // ascending
  Mat3 vectors;  // column k is the unit eigenvector of values[k]; a proper rotation (det = +1)
};

SymEigen sym_eigen(const Mat3& a);

}  // namespace fpk
