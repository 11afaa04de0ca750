// Convex hulls of sphere centres and the offset-hull particle volume of SPEC section 3: "the convex hull
// of the sphere centres with every face plane pushed out by d/2". See docs/shapes.md for the definition
// in the flat and linear cases and for accuracy.
#pragma once

#include <vector>

#include "math/vec3.h"

namespace fpk {

// A supporting plane of a hull: normal . x <= offset for every point, |normal| = 1.
struct HullPlane {
  Vec3 normal;
  double offset = 0.0;
};

struct ConvexHull {
  int dimension = 0;               // of the affine hull: 0 one point, 1 segment, 2 polygon, 3 polytope
  double tolerance = 0.0;          // distance below which a point counts as on a plane (1e-9 x extent)
  std::vector<HullPlane> facets;   // dimension 3: one plane per facet (coplanar triangles merged)
  std::vector<int> vertices;       // indices of the input points that are hull vertices (sorted)
  // dimension 1 and 2: origin and in-plane unit axes u (and v); w the polygon's unit normal.
  Vec3 origin, u, v, w;
  std::vector<double> polygon_s, polygon_t;  // dimension 2: counter-clockwise polygon in (u, v) coordinates
  double t_min = 0.0, t_max = 0.0;           // dimension 1: extent along u
};

// Incremental hull with a distance tolerance of 1e-9 x the point set's extent (points closer than that
// to a facet plane are on it, so lattices with many coplanar points give clean facets). Deterministic.
// Throws fpk::Error on an empty or non-finite input, or if the result fails its own consistency check.
ConvexHull convex_hull(const std::vector<Vec3>& points);

// The offset-hull volume: every facet plane of the hull of the centres pushed out by the largest radius
// of the spheres whose centres lie on that facet (radius d/2 for one sphere type). Flat and linear sets
// use the limit of a thin box: a polygon gives a prism of thickness 2 r over the polygon with its edges
// pushed out by r in plane; a segment of length L gives a square prism (2 r)^2 (L + 2 r); one point (or
// coincident points) the sphere volume 4/3 pi r^3. radii.size() must equal centres.size(); all > 0.
double offset_hull_volume(const std::vector<Vec3>& centres, const std::vector<double>& radii);
double offset_hull_volume(const std::vector<Vec3>& centres, double radius);

// Volume of the convex polytope {x : n_f . x <= h_f} that contains `interior` strictly inside
// (face polygons by half-plane clipping, then the pyramid sum). Every face polygon is clipped by every
// other plane, in index order: O(F^2). The reference for the pruned version below; exposed for tests.
double halfspace_polytope_volume(const std::vector<HullPlane>& planes, const Vec3& interior, double extent);

// The same volume (equal to rounding), with each face clipped only by the planes that can reach it: the
// planes are visited in rings of growing angle between their normal and the face's (a grid over normals),
// and the search stops as soon as a bound proves that every plane further out leaves the face polygon
// whole. About O(F) planes in all for round hulls (many facets), never more work than the reference's.
// extent bounds the distance of every vertex from interior. What offset_hull_volume uses.
double halfspace_polytope_volume_pruned(const std::vector<HullPlane>& planes, const Vec3& interior, double extent);

}  // namespace fpk
