// The kernels of distance_loops.cpp, one table per instruction set it was compiled for
// (platform/isa_variant.h); distance_kernels.cpp picks one per process and calls through it. What each
// computes is documented at its public entry point in distance_kernels.h.
#pragma once

#include <cstddef>
#include <cstdint>

#include "platform/isa_variant.h"

namespace fpk {

struct DistanceLoops {
  void (*wrap_fractions)(const double* x, size_t n, double inv_box, double* out);
  void (*run_distances)(const double* fx, const double* fy, const double* fz, size_t count, double sxi, double syi,
                        double szi, double box2, double* r2);
  void (*list_distances)(const double* x, const double* y, const double* z, size_t i, const uint32_t* js,
                         size_t count, double box, double inv_box, double* r2);
  void (*fraction_displacements2)(const double* x, const double* y, const double* z, const double* ref_x,
                                  const double* ref_y, const double* ref_z, size_t n, double inv_box, double* out);
  double (*max_fraction_displacement2)(const double* x, const double* y, const double* z, const double* ref_x,
                                       const double* ref_y, const double* ref_z, size_t n, double inv_box);
  void (*max_of_three)(const double* a, const double* b, const double* c, size_t n, double* out);
};

FPK_DECLARE_PER_ISA(DistanceLoops, distance_loops)

}  // namespace fpk
