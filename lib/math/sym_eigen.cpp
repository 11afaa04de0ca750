#include "math/sym_eigen.h"

#include <cmath>
#include <utility>

namespace fpk {

SymEigen sym_eigen(const Mat3& input) {
  Mat3 a = input;
  Mat3 v = Mat3::identity();
  for (int sweep = 0; sweep < 64; ++sweep) {
    const double off = a.m[0][1] * a.m[0][1] + a.m[0][2] * a.m[0][2] + a.m[1][2] * a.m[1][2];
    const double diag = a.m[0][0] * a.m[0][0] + a.m[1][1] * a.m[1][1] + a.m[2][2] * a.m[2][2];
    if (off <= 1e-32 * diag || off == 0.0) break;
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (a.m[p][q] == 0.0) continue;
        // Rotation angle from the stable formula of Numerical Recipes (tan of the half-angle form).
        const double theta = (a.m[q][q] - a.m[p][p]) / (2.0 * a.m[p][q]);
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0);
        const double s = t * c;
        for (int k = 0; k < 3; ++k) {  // a <- a J
          const double akp = a.m[k][p], akq = a.m[k][q];
          a.m[k][p] = c * akp - s * akq;
          a.m[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // a <- J^T a
          const double apk = a.m[p][k], aqk = a.m[q][k];
          a.m[p][k] = c * apk - s * aqk;
          a.m[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v.m[k][p], vkq = v.m[k][q];
          v.m[k][p] = c * vkp - s * vkq;
          v.m[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  SymEigen out;
  int order[3] = {0, 1, 2};
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (a.m[order[j]][order[j]] < a.m[order[i]][order[i]]) std::swap(order[i], order[j]);
  Vec3 cols[3];
  for (int k = 0; k < 3; ++k) {
    out.values[k] = a.m[order[k]][order[k]];
    cols[k] = v.column(order[k]);
  }
  // Keep a right-handed frame so the body-frame map is a rotation, not a reflection.
  if (dot(cross(cols[0], cols[1]), cols[2]) < 0.0) cols[2] = -cols[2];
  out.vectors = Mat3::from_columns(cols[0], cols[1], cols[2]);
  return out;
}

}  // namespace fpk
