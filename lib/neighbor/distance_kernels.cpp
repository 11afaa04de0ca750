#include "neighbor/distance_kernels.h"

#include <cmath>
#include <vector>

#include "math/target_clones.h"
#include "platform/cpu_features.h"

namespace fpk {

#if defined(FPK_KERNEL_X86_V4)
size_t scan_runs_x86_v4(const RunScan& r, const SlotRun* runs, size_t nruns, uint32_t* out);  // scan_run_x86_v4.cpp
#endif
#if defined(FPK_KERNEL_X86_V3)
size_t scan_runs_x86_v3(const RunScan& r, const SlotRun* runs, size_t nruns, uint32_t* out);  // scan_run_x86_v3.cpp
#endif

namespace {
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

}  // namespace

FPK_CLONES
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

FPK_CLONES
void wrap_fractions(const double* __restrict x, size_t n, double inv_box, double* __restrict out) {
  for (size_t k = 0; k < n; ++k) {
    const double s = x[k] * inv_box;
    out[k] = s - std::floor(s);
  }
}

FPK_CLONES
void run_distances(const double* __restrict fx, const double* __restrict fy, const double* __restrict fz,
                   size_t count, double sxi, double syi, double szi, double box2, double* __restrict r2) {
  for (size_t k = 0; k < count; ++k) {
    const double dx = nearest_image(sxi - fx[k]), dy = nearest_image(syi - fy[k]), dz = nearest_image(szi - fz[k]);
    r2[k] = (dx * dx + dy * dy + dz * dz) * box2;
  }
}

namespace {

size_t scan_run_generic(const RunScan& r, size_t lo, size_t count, uint32_t* out) {
  thread_local std::vector<double> scratch;
  if (scratch.size() < count) scratch.resize(2 * count);
  double* r2 = scratch.data();
  run_distances(r.fx + lo, r.fy + lo, r.fz + lo, count, r.sxi, r.syi, r.szi, r.box2, r2);
  size_t m = 0;
  const int32_t* body = r.body + lo;
  if (!r.type) {
    const double c2 = r.cut2[0];
    for (size_t k = 0; k < count; ++k) {
      out[m] = static_cast<uint32_t>(lo + k);
      m += (body[k] != r.body_i) & (r2[k] < c2);
    }
  } else {
    const int32_t* type = r.type + lo;
    for (size_t k = 0; k < count; ++k) {
      out[m] = static_cast<uint32_t>(lo + k);
      m += (body[k] != r.body_i) & (r2[k] < r.cut2[type[k]]);
    }
  }
  return m;
}

size_t scan_runs_generic(const RunScan& r, const SlotRun* runs, size_t nruns, uint32_t* out) {
  size_t m = 0;
  for (size_t k = 0; k < nruns; ++k)
    if (runs[k].hi > runs[k].lo) m += scan_run_generic(r, runs[k].lo, runs[k].hi - runs[k].lo, out + m);
  return m;
}

using ScanRunsFn = size_t (*)(const RunScan&, const SlotRun*, size_t, uint32_t*);

ScanRunsFn pick_scan_runs() {
#if defined(FPK_KERNEL_X86_V4)
  if (x86_levels().v4) return scan_runs_x86_v4;
#endif
#if defined(FPK_KERNEL_X86_V3)
  if (x86_levels().v3) return scan_runs_x86_v3;
#endif
  return scan_runs_generic;
}

}  // namespace

size_t scan_runs(const RunScan& r, const SlotRun* runs, size_t nruns, uint32_t* out) {
  static const ScanRunsFn fn = pick_scan_runs();
  return fn(r, runs, nruns, out);
}

FPK_CLONES
void max_of_three(const double* __restrict a, const double* __restrict b, const double* __restrict c, size_t n,
                  double* __restrict out) {
  for (size_t k = 0; k < n; ++k) {
    const double ab = a[k] > b[k] ? a[k] : b[k];
    out[k] = ab > c[k] ? ab : c[k];
  }
}

FPK_CLONES
void fraction_displacements2(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                             const double* __restrict ref_x, const double* __restrict ref_y,
                             const double* __restrict ref_z, size_t n, double inv_box, double* __restrict out) {
  for (size_t k = 0; k < n; ++k) out[k] = fraction_displacement2(x[k], y[k], z[k], ref_x[k], ref_y[k], ref_z[k], inv_box);
}

FPK_CLONES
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

}  // namespace fpk
