// The neighbour search's loops over contiguous arrays, compiled once per instruction set
// (platform/isa_variant.h): plain loops that the compiler vectorises for each level, with the same IEEE
// operations in every lane as the scalar code, so every level gives the same bits.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "neighbor/distance_loops.h"
#include "platform/isa_variant.h"

namespace {

using fpk::DistanceLoops;

// d - round(d) for |d| < 1.5 by selects: vectorises without a rounding instruction.
inline double nearest_image(double d) {
  d = d > 0.5 ? d - 1.0 : d;
  return d < -0.5 ? d + 1.0 : d;
}
// floor(t) for |t| < 1e9 (clamped beyond, no overflowing conversion), vectorisable where GCC's floor is not.
inline double floor_small(double t) {
  t = t < -1e9 ? -1e9 : (t > 1e9 ? 1e9 : t);
  const double f = static_cast<double>(static_cast<int32_t>(t));
  return f > t ? f - 1.0 : f;
}
// |minimum image of (x * inv_box - ref)|^2 summed over the three coordinates, with ref a wrapped fractional
// position at the last build. Any number of box lengths apart (a body's spheres can sit outside [0, L)):
// floor, not a select.
inline double fraction_displacement2(double x, double y, double z, double ref_x, double ref_y, double ref_z,
                                     double inv_box) {
  double dx = x * inv_box - ref_x, dy = y * inv_box - ref_y, dz = z * inv_box - ref_z;
  dx -= std::floor(dx + 0.5);
  dy -= std::floor(dy + 0.5);
  dz -= std::floor(dz + 0.5);
  return dx * dx + dy * dy + dz * dz;
}

void list_distances(const double* __restrict x, const double* __restrict y, const double* __restrict z, size_t i,
                    const uint32_t* __restrict js, size_t count, double box, double inv_box, double* __restrict r2) {
  const double xi = x[i], yi = y[i], zi = z[i];
  for (size_t k = 0; k < count; ++k) {
    const uint32_t j = js[k];
    double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
    dx -= box * floor_small(dx * inv_box + 0.5);
    dy -= box * floor_small(dy * inv_box + 0.5);
    dz -= box * floor_small(dz * inv_box + 0.5);
    r2[k] = dx * dx + dy * dy + dz * dz;
  }
}

void wrap_fractions(const double* __restrict x, size_t n, double inv_box, double* __restrict out) {
  for (size_t k = 0; k < n; ++k) {
    const double s = x[k] * inv_box;
    out[k] = s - std::floor(s);
  }
}

void run_distances(const double* __restrict fx, const double* __restrict fy, const double* __restrict fz,
                   size_t count, double sxi, double syi, double szi, double box2, double* __restrict r2) {
  for (size_t k = 0; k < count; ++k) {
    const double dx = nearest_image(sxi - fx[k]), dy = nearest_image(syi - fy[k]), dz = nearest_image(szi - fz[k]);
    r2[k] = (dx * dx + dy * dy + dz * dz) * box2;
  }
}

void max_of_three(const double* __restrict a, const double* __restrict b, const double* __restrict c, size_t n,
                  double* __restrict out) {
  for (size_t k = 0; k < n; ++k) {
    const double ab = a[k] > b[k] ? a[k] : b[k];
    out[k] = ab > c[k] ? ab : c[k];
  }
}

void fraction_displacements2(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                             const double* __restrict ref_x, const double* __restrict ref_y,
                             const double* __restrict ref_z, size_t n, double inv_box, double* __restrict out) {
  for (size_t k = 0; k < n; ++k) out[k] = fraction_displacement2(x[k], y[k], z[k], ref_x[k], ref_y[k], ref_z[k], inv_box);
}

double max_fraction_displacement2(const double* __restrict x, const double* __restrict y,
                                  const double* __restrict z, const double* __restrict ref_x,
                                  const double* __restrict ref_y, const double* __restrict ref_z, size_t n,
                                  double inv_box) {
  double max_d2 = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const double d2 = fraction_displacement2(x[k], y[k], z[k], ref_x[k], ref_y[k], ref_z[k], inv_box);
    max_d2 = d2 > max_d2 ? d2 : max_d2;
  }
  return max_d2;
}

}  // namespace

namespace fpk {
// Qualified: the public dispatchers of distance_kernels.h have the same names.
DistanceLoops FPK_ISA_NAME(distance_loops)() {
  return {::wrap_fractions, ::run_distances, ::list_distances, ::fraction_displacements2,
          ::max_fraction_displacement2, ::max_of_three};
}
}  // namespace fpk
