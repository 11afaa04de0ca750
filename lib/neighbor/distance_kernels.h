// The neighbour search's inner loops over contiguous arrays. On x86-64 each is compiled for x86-64-v4,
// x86-64-v3 and the baseline, and the widest the CPU runs is used (distance_loops.h, platform/isa_variant.h).
// They only decide which pairs enter the list and when it is rebuilt, never a force, so they cannot change a
// result.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fpk {

// out[k] = s[k] - floor(s[k]) for s[k] = x[k] * inv_box: fractional positions in [0, 1).
void wrap_fractions(const double* x, size_t n, double inv_box, double* out);

// r2[k] = box^2 |minimum image of (s_i - s_k)|^2 over fractional positions fx, fy, fz in [0, 1), k < count.
void run_distances(const double* fx, const double* fy, const double* fz, size_t count, double sxi, double syi,
                   double szi, double box2, double* r2);

// |minimum image of (x * inv_box - ref)|^2 summed over the three coordinates, with ref a wrapped fractional
// position at the last build (floor, not a select: a body's spheres can sit any number of boxes away).
// out[k] = that squared fractional displacement of slot k, k < n.
void fraction_displacements2(const double* x, const double* y, const double* z, const double* ref_x,
                             const double* ref_y, const double* ref_z, size_t n, double inv_box, double* out);

// max over k < n of the same.
double max_fraction_displacement2(const double* x, const double* y, const double* z, const double* ref_x,
                                  const double* ref_y, const double* ref_z, size_t n, double inv_box);

// out[k] = max(a[k], b[k], c[k]) for k < n, of numbers that are not NaN (the rebuild check's max filters).
void max_of_three(const double* a, const double* b, const double* c, size_t n, double* out);

// Runs of candidate slots [lo, hi) for sphere i in a list build: the candidates of other bodies
// (body[k] != body_i) within their list range (r2 < cut2[type[k]], or cut2[0] when type is null), with r2 as
// run_distances gives it, are appended to out, run after run; returns how many. out must have room for all
// the runs' slots + 8 entries (the x86-64-v4 and v3 versions, picked at run time where the CPU has AVX-512 or
// AVX2, store whole vectors). One call per sphere for all its runs: the set-up and the dispatch are paid once.
struct RunScan {
  const double *fx, *fy, *fz;  // wrapped fractional positions of all slots
  const int32_t* body;
  const int32_t* type;         // nullptr: one sphere type
  const double* cut2;          // list range^2 by the candidate's type (the row of sphere i's type)
  double sxi, syi, szi, box2;
  int32_t body_i;
};
// image false: no candidate of the run is a periodic image away from sphere i (each fractional difference is
// below 0.4 in magnitude), so the AVX2 and AVX-512 scans skip the nearest-image selects, which give the same
// bits there.
struct SlotRun {
  size_t lo, hi;
  bool image = true;
};
size_t scan_runs(const RunScan& r, const SlotRun* runs, size_t nruns, uint32_t* out);

// r2[k] = |r_i - r_j|^2 under the minimum image for j = js[k], k < count: the same bits as the pair kernel's
// separations (floor by int32 truncation, exact for the |t| < 1e9 that a finite state gives).
void list_distances(const double* x, const double* y, const double* z, size_t i, const uint32_t* js, size_t count,
                    double box, double inv_box, double* r2);

}  // namespace fpk
