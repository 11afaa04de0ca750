#include "integrate/point_kernels.h"

#include "integrate/point_loops.h"

namespace fpk {

namespace {

// The passes of the widest instruction set built that the CPU runs, chosen once.
const PointLoops& loops() {
  static const PointLoops l = FPK_WIDEST_ISA(point_loops);
  return l;
}

}  // namespace

bool kick_drift_points(const PointArrays& a, double kick, double grow, double shrink, const double* flow_over_mass,
                       const Wrap& wrap, bool clear_forces) {
  return loops().kick_drift(a, kick, grow, shrink, flow_over_mass, wrap, clear_forces);
}

void kick_sum_points(const PointArrays& a, double half, const double* mass, ExactSum& sum) {
  sum.add(loops().kick_sum(a, half, mass, sum.to_fixed()));
}

bool all_finite(const double* x, size_t n) { return loops().all_finite(x, n); }

}  // namespace fpk
