// The velocity Verlet passes over free spheres (point bodies) in slot arrays, as plain loops over restrict
// arrays that vectorise, built for each instruction set (point_loops.cpp, platform/isa_variant.h). Each lane does the operations of the body loop in
// integrator.cpp in the same order, so these give the same bits as that loop; tests/integrate check it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "integrate/exact_sum.h"

namespace fpk {

// x - box floor(x / box). Most positions stay inside the box over a step: for 0 < x < box (1 - 2^-40) the
// quotient is below 1, floor gives 0 and the result is x itself, so the division is skipped with the same bits.
struct Wrap {
  double box, inside;
  explicit Wrap(double b) : box(b), inside(b * (1.0 - 0x1p-40)) {}
  // Always inlined: the per-ISA passes call them, and an out-of-line copy compiled for AVX-512 could stand in
  // for every other caller's (platform/isa_variant.h).
  __attribute__((always_inline)) bool keeps(double x) const { return x > 0.0 && x < inside; }
  __attribute__((always_inline)) double operator()(double x) const {
    return keeps(x) ? x : x - box * std::floor(x / box);
  }
};

// Slot arrays of the spheres [0, n) of a pass; force f[3 j + c] in fixed point (times fixed_to_force).
// templ[j] indexes the per-template arrays of the passes below; templ may be null when every sphere has template 0.
struct PointArrays {
  double *x, *y, *z, *px, *py, *pz;
  int64_t* f;
  double fixed_to_force;
  const int32_t* templ;
  size_t n;
};

// P += kick F (no kick when f is null), R <- grow R + flow_over_mass[templ] P, P <- shrink P, R wrapped; with
// clear_forces each F read is then set to zero. Returns whether every R and P it wrote is finite.
bool kick_drift_points(const PointArrays& a, double kick, double grow, double shrink, const double* flow_over_mass,
                       const Wrap& wrap, bool clear_forces = false);

// P += half F; adds P^2 / mass[templ] to sum (see ExactSum).
void kick_sum_points(const PointArrays& a, double half, const double* mass, ExactSum& sum);

// Whether x[0 .. n) are all finite (the guards' scan where no drift has checked the state).
bool all_finite(const double* x, size_t n);

}  // namespace fpk
