// Volume of a union of spheres (the second particle-volume convention of SPEC section 3).
// Slices perpendicular to x: each slice's area, the union of discs, is exact (Green's theorem over the
// uncovered boundary arcs); the slices are integrated by adaptive Gauss-Kronrod (7-15) between the
// spheres' x extremes. See docs/shapes.md for the accuracy.
#pragma once

#include <vector>

#include "math/vec3.h"

namespace fpk {

// Area of the union of discs (centre (y[i], z[i]), radius rho[i] >= 0), exact up to rounding.
double disc_union_area(const std::vector<double>& y, const std::vector<double>& z, const std::vector<double>& rho);

// Union volume of spheres of the given radii (> 0); rel_tol bounds the quadrature error relative to the
// volume of the largest sphere (so relative to the union volume, it is at most rel_tol). The same bits on
// every platform: only + - * / sqrt and lib/math's det_ functions.
double sphere_union_volume(const std::vector<Vec3>& centres, const std::vector<double>& radii, double rel_tol = 1e-10);
double sphere_union_volume(const std::vector<Vec3>& centres, double radius, double rel_tol = 1e-10);

}  // namespace fpk
