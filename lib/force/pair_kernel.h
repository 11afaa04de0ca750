// The inner pair loop, in three passes per sphere i so that the expensive middle
// one has no branches and vectorises:
//   1. gather:  the separations to i's list neighbours; the pairs inside their
//               cutoff are compacted into a scratch buffer (branch-free: the
//               write index advances by the comparison's result);
//   2. forces:  for the compacted pairs only, r, rhat, the pair noise (Philox) and
//               the force law of pair_law.h, with the exponent a compile-time
//               constant when the scene has a single one;
//   3. scatter: fixed-point conversion, range checks, sums into the thread's
//               integer buffers.
// The arithmetic of a pair is exactly that of pair_terms() and the sums are
// integers, so the passes change no bit of the result.
#pragma once

#include <cmath>
#include <cstdint>

#include "force/fixed_point.h"
#include "force/pair_law.h"
#include "math/det_math.h"
#include "rng/philox.h"

namespace fpk {

struct PairKernelArgs {
  const double *x, *y, *z;        // slot positions
  const double *ox, *oy, *oz;     // offsets from the body centre (only read when the kernel uses offsets)
  const double *vx, *vy, *vz;     // slot velocities
  const int32_t* type;
  const uint32_t* id;             // slot -> sphere id (noise key)
  const uint32_t* offsets;        // Verlet list
  const uint32_t* nbr;
  const PairCoeff* coeff;         // ntypes x ntypes
  int ntypes;
  double box, inv_box;
  uint64_t seed, step;
  double kappa, random_amplitude;
  FixedPointScale scale;
};

// Per-thread results and scratch.
struct PairKernelState {
  int64_t* f = nullptr;  // 3 n, interleaved
  int128 virial = 0, energy = 0;
  int heavy = 0;
  bool failed = false;
  uint32_t bad_i = 0, bad_j = 0;  // sphere ids of the first bad pair
  double bad_r = 0.0, bad_f = 0.0;
  // Scratch of one sphere's compacted pairs (capacity: the largest neighbour count).
  uint32_t* j = nullptr;
  uint16_t* c = nullptr;  // type-pair index
  double *dx = nullptr, *dy = nullptr, *dz = nullptr, *r2 = nullptr;
  double *total = nullptr, *cons = nullptr, *phi = nullptr, *inv_r = nullptr;

  void record(uint32_t i, uint32_t jj, double r, double fv) {
    if (!failed || i < bad_i || (i == bad_i && jj < bad_j)) {
      failed = true;
      bad_i = i;
      bad_j = jj;
      bad_r = r;
      bad_f = fv;
    }
  }
};

// N > 0: every pair has exponent N (pow_int unrolls to the same multiplications); N = 0: per pair.
template <int N, bool kNoise, bool kEnergy, bool kOffsets>
void pair_kernel_range(const PairKernelArgs& a, size_t lo, size_t hi, PairKernelState& ts) {
  const double box = a.box, inv_box = a.inv_box;
  const int nt = a.ntypes;
  int64_t* f = ts.f;
  for (size_t i = lo; i < hi; ++i) {
    const double xi = a.x[i], yi = a.y[i], zi = a.z[i];
    const int ti = a.type[i];
    const uint32_t begin = a.offsets[i], end = a.offsets[i + 1];

    // 1. gather and compact
    size_t m = 0;
    for (uint32_t k = begin; k < end; ++k) {
      const uint32_t j = a.nbr[k];
      const int cidx = ti * nt + a.type[j];
      double dx = xi - a.x[j];
      double dy = yi - a.y[j];
      double dz = zi - a.z[j];
      dx -= box * std::floor(dx * inv_box + 0.5);
      dy -= box * std::floor(dy * inv_box + 0.5);
      dz -= box * std::floor(dz * inv_box + 0.5);
      const double r2 = dx * dx + dy * dy + dz * dz;
      ts.j[m] = j;
      ts.c[m] = static_cast<uint16_t>(cidx);
      ts.dx[m] = dx;
      ts.dy[m] = dy;
      ts.dz[m] = dz;
      ts.r2[m] = r2;
      m += r2 < a.coeff[cidx].r_cut2;  // beyond the cutoff a pair contributes nothing at all
    }
    if (m == 0) continue;

    // 2. forces of the pairs inside their cutoff
    const double vxi = a.vx[i], vyi = a.vy[i], vzi = a.vz[i];
    const uint32_t idi = a.id[i];
    const double kappa = a.kappa, amp = a.random_amplitude;
    for (size_t q = 0; q < m; ++q) {
      const uint32_t j = ts.j[q];
      const PairCoeff& c = a.coeff[ts.c[q]];
      const double r = std::sqrt(ts.r2[q]);
      const double inv_r = 1.0 / r;
      const double ex = ts.dx[q] * inv_r, ey = ts.dy[q] * inv_r, ez = ts.dz[q] * inv_r;
      const double rv = ex * (vxi - a.vx[j]) + ey * (vyi - a.vy[j]) + ez * (vzi - a.vz[j]);
      const double theta = kNoise ? pair_noise(a.seed, a.step, idi, a.id[j]) : 0.0;
      const double sr_n = pow_int(c.sigma * inv_r, N > 0 ? N : c.n);
      const double fc = (N > 0 ? N : c.n) * c.epsilon * sr_n * inv_r;
      const double w_r = 1.0 - r * c.inv_r_cut;
      const double fd = -kappa * w_r * w_r * rv;
      const double fr = amp * w_r * theta;
      ts.inv_r[q] = inv_r;
      ts.cons[q] = fc;
      ts.total[q] = fc + fd + fr;
      if (kEnergy) ts.phi[q] = c.epsilon * sr_n;
    }

    // 3. scatter in fixed point
    const double oxi = kOffsets ? a.ox[i] : 0.0, oyi = kOffsets ? a.oy[i] : 0.0, ozi = kOffsets ? a.oz[i] : 0.0;
    const FixedPointScale& sc = a.scale;
    int64_t fxi = 0, fyi = 0, fzi = 0;
    for (size_t q = 0; q < m; ++q) {
      const uint32_t j = ts.j[q];
      const double total = ts.total[q];
      const double fmag = std::fabs(total);
      const double inv_r = ts.inv_r[q];
      if (!(fmag < sc.max_pair_force)) {  // also catches NaN
        ts.record(idi < a.id[j] ? idi : a.id[j], idi < a.id[j] ? a.id[j] : idi, 1.0 / inv_r, total);
        continue;
      }
      ts.heavy += fmag > sc.heavy_pair_force;
      const double ex = ts.dx[q] * inv_r, ey = ts.dy[q] * inv_r, ez = ts.dz[q] * inv_r;
      const double s = total * sc.force_to_fixed;
      const int64_t qx = static_cast<int64_t>(s * ex), qy = static_cast<int64_t>(s * ey),
                    qz = static_cast<int64_t>(s * ez);
      fxi += qx;
      fyi += qy;
      fzi += qz;
      f[3 * j + 0] -= qx;
      f[3 * j + 1] -= qy;
      f[3 * j + 2] -= qz;
      // Molecular virial: the conservative pair force dotted with the separation of the two body
      // centres. The DPD forces average to zero virial, but their instantaneous virial is white noise
      // (variance ~ 1/dt) that would kick the barostat with no matching friction on eta (they act on
      // peculiar velocities) and heat the system: 64 26-sphere cubes ran 9% hot with it.
      double cx = ts.dx[q], cy = ts.dy[q], cz = ts.dz[q];
      if (kOffsets) {
        cx = cx - oxi + a.ox[j];
        cy = cy - oyi + a.oy[j];
        cz = cz - ozi + a.oz[j];
      }
      const double w = ts.cons[q] * (cx * ex + cy * ey + cz * ez);
      if (!(std::fabs(w) < sc.max_pair_energy)) {
        ts.record(idi < a.id[j] ? idi : a.id[j], idi < a.id[j] ? a.id[j] : idi, 1.0 / inv_r, total);
        continue;
      }
      ts.virial += to_fixed(w, sc.energy_to_fixed);
      if (kEnergy) {
        if (!(ts.phi[q] < sc.max_pair_energy)) {
          ts.record(idi < a.id[j] ? idi : a.id[j], idi < a.id[j] ? a.id[j] : idi, 1.0 / inv_r, total);
          continue;
        }
        ts.energy += to_fixed(ts.phi[q], sc.energy_to_fixed);
      }
    }
    f[3 * i + 0] += fxi;
    f[3 * i + 1] += fyi;
    f[3 * i + 2] += fzi;
  }
}

}  // namespace fpk
