#include "neighbor/distance_kernels.h"

#include <vector>

#include "neighbor/distance_loops.h"

namespace fpk {

// The candidate scans written with AVX-512 and AVX2 intrinsics (scan_run_x86_v4.cpp, scan_run_x86_v3.cpp).
FPK_IF_BUILT_X86_V4(size_t scan_runs_x86_v4(const RunScan& r, const SlotRun* runs, size_t nruns, uint32_t* out);)
FPK_IF_BUILT_X86_V3(size_t scan_runs_x86_v3(const RunScan& r, const SlotRun* runs, size_t nruns, uint32_t* out);)

namespace {

// The loops of the widest instruction set built that the CPU runs, chosen once.
const DistanceLoops& loops() {
  static const DistanceLoops l = FPK_WIDEST_ISA(distance_loops);
  return l;
}

size_t scan_run_generic(const RunScan& r, size_t lo, size_t count, uint32_t* out) {
  thread_local std::vector<double> scratch;
  if (scratch.size() < count) scratch.resize(2 * count);
  double* r2 = scratch.data();
  loops().run_distances(r.fx + lo, r.fy + lo, r.fz + lo, count, r.sxi, r.syi, r.szi, r.box2, r2);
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

// The candidate scan of each level built, for FPK_WIDEST_ISA.
ScanRunsFn candidate_scan_baseline() { return scan_runs_generic; }
FPK_IF_BUILT_X86_V4(ScanRunsFn candidate_scan_x86_v4() { return scan_runs_x86_v4; })
FPK_IF_BUILT_X86_V3(ScanRunsFn candidate_scan_x86_v3() { return scan_runs_x86_v3; })

}  // namespace

size_t scan_runs(const RunScan& r, const SlotRun* runs, size_t nruns, uint32_t* out) {
  static const ScanRunsFn fn = FPK_WIDEST_ISA(candidate_scan);
  return fn(r, runs, nruns, out);
}

void wrap_fractions(const double* x, size_t n, double inv_box, double* out) {
  loops().wrap_fractions(x, n, inv_box, out);
}

void run_distances(const double* fx, const double* fy, const double* fz, size_t count, double sxi, double syi,
                   double szi, double box2, double* r2) {
  loops().run_distances(fx, fy, fz, count, sxi, syi, szi, box2, r2);
}

void list_distances(const double* x, const double* y, const double* z, size_t i, const uint32_t* js, size_t count,
                    double box, double inv_box, double* r2) {
  loops().list_distances(x, y, z, i, js, count, box, inv_box, r2);
}

void fraction_displacements2(const double* x, const double* y, const double* z, const double* ref_x,
                             const double* ref_y, const double* ref_z, size_t n, double inv_box, double* out) {
  loops().fraction_displacements2(x, y, z, ref_x, ref_y, ref_z, n, inv_box, out);
}

double max_fraction_displacement2(const double* x, const double* y, const double* z, const double* ref_x,
                                  const double* ref_y, const double* ref_z, size_t n, double inv_box) {
  return loops().max_fraction_displacement2(x, y, z, ref_x, ref_y, ref_z, n, inv_box);
}

void max_of_three(const double* a, const double* b, const double* c, size_t n, double* out) {
  loops().max_of_three(a, b, c, n, out);
}

}  // namespace fpk
