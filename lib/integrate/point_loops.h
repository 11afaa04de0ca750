// The passes of point_loops.cpp, one table per instruction set it was compiled for (platform/isa_variant.h);
// point_kernels.cpp picks one per process. What each computes is documented in point_kernels.h.
#pragma once

#include "integrate/exact_sum.h"
#include "integrate/point_kernels.h"
#include "platform/isa_variant.h"

namespace fpk {

struct PointLoops {
  bool (*kick_drift)(const PointArrays& a, double kick, double grow, double shrink, const double* flow_over_mass,
                     const Wrap& wrap, bool clear_forces);
  // The kinetic sum's terms P^2 / mass in the limbs of ExactSum (to_fixed: ExactSum::to_fixed()).
  ExactLimbs (*kick_sum)(const PointArrays& a, double half, const double* mass, double to_fixed);
  bool (*all_finite)(const double* x, size_t n);
};

FPK_DECLARE_PER_ISA(PointLoops, point_loops)

}  // namespace fpk
