#include "model/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <string>
#include <utility>

#include "math/error.h"

namespace fpk {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRelTol = 1e-9;  // coplanarity tolerance relative to the extent

struct Tri {
  int a, b, c;
  Vec3 n;
  double h;
  bool alive;
};

Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

Tri make_tri(const std::vector<Vec3>& p, int a, int b, int c) {
  Tri t{a, b, c, Vec3(), 0.0, true};
  t.n = unit(cross(p[b] - p[a], p[c] - p[a]));
  t.h = dot(t.n, (1.0 / 3.0) * (p[a] + p[b] + p[c]));
  return t;
}

// Any unit vector perpendicular to unit n.
Vec3 perpendicular(const Vec3& n) {
  const Vec3 e = std::fabs(n.x) <= std::fabs(n.y) && std::fabs(n.x) <= std::fabs(n.z) ? Vec3(1, 0, 0)
                 : std::fabs(n.y) <= std::fabs(n.z)                                  ? Vec3(0, 1, 0)
                                                                                     : Vec3(0, 0, 1);
  return unit(cross(n, e));
}

// 2D polygon clipping by alpha s + beta t <= gamma (Sutherland-Hodgman, one half-plane).
void clip(std::vector<double>& s, std::vector<double>& t, double alpha, double beta, double gamma) {
  const size_t n = s.size();
  // A half-plane that holds every vertex leaves the polygon as it is (every vertex kept, no crossing): return
  // before building a copy. Most planes of a large hull miss most facets, so this is where the time went; the
  // result is the same bits as the full pass, which would rebuild the same polygon.
  bool inside = true;
  for (size_t i = 0; i < n && inside; ++i) inside = alpha * s[i] + beta * t[i] - gamma <= 0;
  if (inside) return;
  std::vector<double> ns, nt;
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    const double fi = alpha * s[i] + beta * t[i] - gamma;
    const double fj = alpha * s[j] + beta * t[j] - gamma;
    if (fi <= 0) ns.push_back(s[i]), nt.push_back(t[i]);
    if ((fi < 0 && fj > 0) || (fi > 0 && fj < 0)) {
      const double w = fi / (fi - fj);
      ns.push_back(s[i] + w * (s[j] - s[i]));
      nt.push_back(t[i] + w * (t[j] - t[i]));
    }
  }
  s.swap(ns);
  t.swap(nt);
}

double shoelace(const std::vector<double>& s, const std::vector<double>& t) {
  double a = 0.0;
  for (size_t i = 0; i < s.size(); ++i) {
    const size_t j = (i + 1) % s.size();
    a += s[i] * t[j] - s[j] * t[i];
  }
  return 0.5 * a;
}

// Area of the convex polygon {x in R^2 : m_e . x <= c_e}, clipped from a square of half-side big.
double halfplane_polygon_area(const std::vector<double>& ms, const std::vector<double>& mt,
                              const std::vector<double>& c, double big) {
  std::vector<double> s = {-big, big, big, -big}, t = {-big, -big, big, big};
  for (size_t e = 0; e < c.size() && !s.empty(); ++e) clip(s, t, ms[e], mt[e], c[e]);
  return s.size() < 3 ? 0.0 : shoelace(s, t);
}

void hull_3d(const std::vector<Vec3>& p, int i0, int i1, int i2, int i3, const Vec3& centroid, ConvexHull& hull) {
  const double eps = hull.tolerance;
  std::vector<Tri> tris;
  const Vec3 inside = 0.25 * (p[i0] + p[i1] + p[i2] + p[i3]);
  auto add = [&](int a, int b, int c) {
    Tri t = make_tri(p, a, b, c);
    if (dot(t.n, inside) > t.h) t = make_tri(p, a, c, b);
    tris.push_back(t);
  };
  add(i0, i1, i2);
  add(i0, i1, i3);
  add(i0, i2, i3);
  add(i1, i2, i3);

  // Farthest from the centroid first (ties by index): extreme points go in early, interior ones are skipped.
  std::vector<int> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> r2(p.size());
  for (size_t i = 0; i < p.size(); ++i) r2[i] = norm2(p[i] - centroid);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return r2[a] != r2[b] ? r2[a] > r2[b] : a < b; });

  std::set<std::pair<int, int>> edges;
  std::vector<int> visible;
  for (int q : order) {
    if (q == i0 || q == i1 || q == i2 || q == i3) continue;
    visible.clear();
    for (size_t f = 0; f < tris.size(); ++f)
      if (tris[f].alive && dot(tris[f].n, p[q]) - tris[f].h > eps) visible.push_back(static_cast<int>(f));
    if (visible.empty()) continue;
    edges.clear();
    for (int f : visible) {
      const Tri& t = tris[f];
      edges.insert({t.a, t.b});
      edges.insert({t.b, t.c});
      edges.insert({t.c, t.a});
    }
    for (int f : visible) tris[f].alive = false;
    for (const auto& e : edges)
      if (!edges.count({e.second, e.first})) {
        Tri t = make_tri(p, e.first, e.second, q);  // keeps the horizon edge's direction: consistent winding
        tris.push_back(t);
      }
    if (tris.size() > 64 && tris.size() > 4 * static_cast<size_t>(std::count_if(tris.begin(), tris.end(), [](const Tri& t) { return t.alive; })))
      tris.erase(std::remove_if(tris.begin(), tris.end(), [](const Tri& t) { return !t.alive; }), tris.end());
  }
  tris.erase(std::remove_if(tris.begin(), tris.end(), [](const Tri& t) { return !t.alive; }), tris.end());

  // Self-check: a closed surface (every directed edge has its reverse) whose every plane supports all
  // points is the hull's boundary.
  edges.clear();
  std::set<int> verts;
  for (const Tri& t : tris) {
    edges.insert({t.a, t.b});
    edges.insert({t.b, t.c});
    edges.insert({t.c, t.a});
    verts.insert(t.a), verts.insert(t.b), verts.insert(t.c);
  }
  for (const auto& e : edges)
    if (!edges.count({e.second, e.first})) throw Error("convex hull: internal check failed (surface not closed)");
  for (const Tri& t : tris) {
    if (!std::isfinite(t.h)) throw Error("convex hull: internal check failed (degenerate facet)");
    for (const Vec3& q : p)
      if (dot(t.n, q) - t.h > 1000.0 * eps) throw Error("convex hull: internal check failed (point outside a facet)");
  }
  hull.vertices.assign(verts.begin(), verts.end());

  // Merge coplanar triangles into facets; a facet's offset is its largest so it supports every point.
  for (const Tri& t : tris) {
    bool merged = false;
    for (HullPlane& f : hull.facets)
      if (norm(f.normal - t.n) < kRelTol && std::fabs(f.offset - t.h) < eps) {
        f.offset = std::max(f.offset, t.h);
        merged = true;
        break;
      }
    if (!merged) hull.facets.push_back({t.n, t.h});
  }
}

void hull_2d(const std::vector<Vec3>& p, ConvexHull& hull) {
  const double eps = hull.tolerance;
  const size_t n = p.size();
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::vector<double> s(n), t(n);
  for (size_t i = 0; i < n; ++i) {
    s[i] = dot(p[i] - hull.origin, hull.u);
    t[i] = dot(p[i] - hull.origin, hull.v);
  }
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return s[a] != s[b] ? s[a] < s[b] : t[a] != t[b] ? t[a] < t[b] : a < b; });
  // Andrew's monotone chain; a point within eps of the line through the last two is dropped.
  auto left_turn = [&](int o, int a, int b) {
    const double ux = s[a] - s[o], uy = t[a] - t[o], vx = s[b] - s[o], vy = t[b] - t[o];
    const double len = std::sqrt(vx * vx + vy * vy);
    return ux * vy - uy * vx > eps * len;
  };
  std::vector<int> h(2 * n);
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    while (k >= 2 && !left_turn(h[k - 2], h[k - 1], idx[i])) --k;
    h[k++] = idx[i];
  }
  for (size_t i = n - 1, lo = k + 1; i-- > 0;) {
    while (k >= lo && !left_turn(h[k - 2], h[k - 1], idx[i])) --k;
    h[k++] = idx[i];
  }
  h.resize(k - 1);
  for (int i : h) hull.polygon_s.push_back(s[i]), hull.polygon_t.push_back(t[i]);
  hull.vertices.assign(h.begin(), h.end());
  std::sort(hull.vertices.begin(), hull.vertices.end());
}

}  // namespace

ConvexHull convex_hull(const std::vector<Vec3>& p) {
  if (p.empty()) throw Error("convex hull: no points");
  for (const Vec3& q : p)
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) throw Error("convex hull: non-finite point");
  ConvexHull hull;
  Vec3 centroid;
  for (const Vec3& q : p) centroid += q;
  centroid = (1.0 / static_cast<double>(p.size())) * centroid;
  double extent = 0.0;
  for (const Vec3& q : p) extent = std::max(extent, norm(q - centroid));
  const double eps = kRelTol * extent;
  hull.tolerance = eps;
  const int n = static_cast<int>(p.size());

  int i0 = 0;
  for (int i = 1; i < n; ++i)
    if (p[i].x < p[i0].x) i0 = i;
  hull.origin = p[i0];
  auto farthest = [&](auto&& dist) {
    int best = -1;
    double bd = -1.0;
    for (int i = 0; i < n; ++i) {
      const double d = dist(p[i]);
      if (d > bd) bd = d, best = i;
    }
    return std::make_pair(best, bd);
  };
  const auto f1 = farthest([&](const Vec3& q) { return norm(q - p[i0]); });
  if (!(f1.second > eps)) {
    hull.dimension = 0;
    hull.vertices = {i0};
    return hull;
  }
  const int i1 = f1.first;
  hull.u = unit(p[i1] - p[i0]);
  const auto f2 = farthest([&](const Vec3& q) { return norm(cross(q - p[i0], hull.u)); });
  if (!(f2.second > eps)) {
    hull.dimension = 1;
    hull.t_min = hull.t_max = 0.0;
    int lo = i0, hi = i0;
    for (int i = 0; i < n; ++i) {
      const double t = dot(p[i] - p[i0], hull.u);
      if (t < hull.t_min) hull.t_min = t, lo = i;
      if (t > hull.t_max) hull.t_max = t, hi = i;
    }
    hull.vertices = {std::min(lo, hi), std::max(lo, hi)};
    return hull;
  }
  const int i2 = f2.first;
  hull.w = unit(cross(p[i1] - p[i0], p[i2] - p[i0]));
  hull.v = cross(hull.w, hull.u);
  const auto f3 = farthest([&](const Vec3& q) { return std::fabs(dot(q - p[i0], hull.w)); });
  if (!(f3.second > eps)) {
    hull.dimension = 2;
    hull_2d(p, hull);
    return hull;
  }
  hull.dimension = 3;
  hull_3d(p, i0, i1, i2, f3.first, centroid, hull);
  return hull;
}

double halfspace_polytope_volume(const std::vector<HullPlane>& planes, const Vec3& c, double extent) {
  const double big = 4.0 * extent + 1.0;
  double volume = 0.0;
  std::vector<double> s, t;
  for (size_t f = 0; f < planes.size(); ++f) {
    const Vec3& n = planes[f].normal;
    const double dist = planes[f].offset - dot(n, c);
    if (!(dist > 0)) throw Error("offset hull: interior point is not inside a facet plane");
    const Vec3 q0 = c + dist * n;
    const Vec3 u = perpendicular(n), v = cross(n, u);
    s = {-big, big, big, -big};
    t = {-big, -big, big, big};
    for (size_t g = 0; g < planes.size() && !s.empty(); ++g) {
      if (g == f) continue;
      const Vec3& m = planes[g].normal;
      clip(s, t, dot(m, u), dot(m, v), planes[g].offset - dot(m, q0));
    }
    if (s.size() >= 3) volume += shoelace(s, t) * dist / 3.0;
  }
  return volume;
}

namespace {

// Plane normals bucketed in a grid over [-1, 1]^3, for the planes whose normal is within a chord of a given one.
class NormalGrid {
 public:
  explicit NormalGrid(const std::vector<HullPlane>& planes) {
    g_ = static_cast<int>(std::sqrt(static_cast<double>(planes.size()) / 4.0));
    g_ = std::max(1, std::min(g_, 64));
    cells_.resize(static_cast<size_t>(g_) * g_ * g_);
    for (size_t i = 0; i < planes.size(); ++i) cells_[index(planes[i].normal)].push_back(static_cast<int>(i));
  }
  double cell_size() const { return 2.0 / g_; }
  // Every plane whose normal lies in a cell that meets the cube of half-side r around n.
  template <class F>
  void near(const Vec3& n, double r, F&& visit) const {
    const int lo[3] = {cell(n.x - r), cell(n.y - r), cell(n.z - r)}, hi[3] = {cell(n.x + r), cell(n.y + r), cell(n.z + r)};
    for (int i = lo[0]; i <= hi[0]; ++i)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int k = lo[2]; k <= hi[2]; ++k)
          for (int p : cells_[(static_cast<size_t>(i) * g_ + j) * g_ + k]) visit(p);
  }

 private:
  int cell(double x) const { return std::max(0, std::min(g_ - 1, static_cast<int>((x + 1.0) * 0.5 * g_))); }
  size_t index(const Vec3& m) const { return (static_cast<size_t>(cell(m.x)) * g_ + cell(m.y)) * g_ + cell(m.z); }
  int g_ = 1;
  std::vector<std::vector<int>> cells_;
};

}  // namespace

double halfspace_polytope_volume_pruned(const std::vector<HullPlane>& planes, const Vec3& c, double extent) {
  const double big = 4.0 * extent + 1.0;
  // A plane counts as leaving the polygon whole only with this much room, far above the rounding of the
  // clip's own test, so a plane that is skipped would have been a no-op there too.
  const double margin = 1e-9 * (extent + 1.0);
  const size_t count = planes.size();
  std::vector<double> h(count);
  double h_min = std::numeric_limits<double>::infinity();
  for (size_t g = 0; g < count; ++g) {
    h[g] = planes[g].offset - dot(planes[g].normal, c);
    if (!(h[g] > 0)) throw Error("offset hull: interior point is not inside a facet plane");
    h_min = std::min(h_min, h[g]);
  }
  const NormalGrid grid(planes);
  std::vector<size_t> visited(count, count);  // visited[g] == f: plane g already clipped face f
  std::vector<int> ring;
  std::vector<double> s, t;
  double volume = 0.0;
  for (size_t f = 0; f < count; ++f) {
    const Vec3& n = planes[f].normal;
    const Vec3 q0 = c + h[f] * n;
    const Vec3 u = perpendicular(n), v = cross(n, u);
    s = {-big, big, big, -big};
    t = {-big, -big, big, big};
    visited[f] = f;
    // Rings of chord |m - n| <= chord (the angle a between m and n has |m - n| = 2 sin(a/2)).
    for (double chord = 1.5 * grid.cell_size();; chord *= 2.0) {
      const double reach = std::min(chord, 2.0);
      ring.clear();
      grid.near(n, reach, [&](int g) {
        if (visited[g] != f && norm(planes[g].normal - n) <= reach) ring.push_back(g), visited[g] = f;
      });
      std::sort(ring.begin(), ring.end());  // a fixed order, so the same input gives the same bits
      for (int g : ring) {
        if (s.empty()) break;
        const Vec3& m = planes[g].normal;
        clip(s, t, dot(m, u), dot(m, v), planes[g].offset - dot(m, q0));
      }
      if (s.empty() || reach >= 2.0) break;
      // Every plane not visited makes an angle a > a_k with n. For a point x = q0 + s u + t v of the polygon,
      // the distance inside plane g is h_g - m . (x - c) >= h_g - cos(a) h_f - sin(a) W, W the polygon's
      // largest in-plane radius; for a >= atan(W / h_f) this bound grows with a, so at a_k it bounds them all.
      double w2 = 0.0;
      for (size_t i = 0; i < s.size(); ++i) w2 = std::max(w2, s[i] * s[i] + t[i] * t[i]);
      const double W = std::sqrt(w2), cos_a = 1.0 - 0.5 * reach * reach, sin_a = std::sqrt(std::max(0.0, 1.0 - cos_a * cos_a));
      const bool past_turn = cos_a * W <= sin_a * h[f];  // a_k >= atan(W / h_f)
      if (past_turn && h_min - cos_a * h[f] - sin_a * W > margin) break;
    }
    if (s.size() >= 3) volume += shoelace(s, t) * h[f] / 3.0;
  }
  return volume;
}

double offset_hull_volume(const std::vector<Vec3>& centres, const std::vector<double>& radii) {
  if (radii.size() != centres.size()) throw Error("offset hull: one radius per centre expected");
  for (double r : radii)
    if (!(r > 0.0) || !std::isfinite(r)) throw Error("offset hull: radii must be finite and > 0");
  const ConvexHull hull = convex_hull(centres);
  const double r_max = *std::max_element(radii.begin(), radii.end());
  const double eps = 10.0 * hull.tolerance;
  const size_t n = centres.size();
  if (hull.dimension == 0) return 4.0 / 3.0 * kPi * r_max * r_max * r_max;
  if (hull.dimension == 1) {
    double r_lo = 0.0, r_hi = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const double t = dot(centres[i] - hull.origin, hull.u);
      if (t <= hull.t_min + eps) r_lo = std::max(r_lo, radii[i]);
      if (t >= hull.t_max - eps) r_hi = std::max(r_hi, radii[i]);
    }
    return 4.0 * r_max * r_max * (hull.t_max - hull.t_min + r_lo + r_hi);
  }
  if (hull.dimension == 2) {
    const size_t m = hull.polygon_s.size();
    std::vector<double> ms(m), mt(m), c(m);
    double extent = 0.0;
    for (size_t e = 0; e < m; ++e) {
      const size_t f = (e + 1) % m;
      const double dx = hull.polygon_s[f] - hull.polygon_s[e], dy = hull.polygon_t[f] - hull.polygon_t[e];
      const double len = std::sqrt(dx * dx + dy * dy);
      ms[e] = dy / len;
      mt[e] = -dx / len;
      const double off = ms[e] * hull.polygon_s[e] + mt[e] * hull.polygon_t[e];
      double r_e = 0.0;
      for (size_t i = 0; i < n; ++i) {
        const Vec3 q = centres[i] - hull.origin;
        const double s = dot(q, hull.u), t = dot(q, hull.v);
        if (ms[e] * s + mt[e] * t >= off - eps) r_e = std::max(r_e, radii[i]);
        extent = std::max(extent, std::sqrt(s * s + t * t));
      }
      c[e] = off + r_e;
    }
    return 2.0 * r_max * halfplane_polygon_area(ms, mt, c, 4.0 * (extent + r_max) + 1.0);
  }
  std::vector<HullPlane> planes = hull.facets;
  bool uniform = true;
  for (double r : radii) uniform = uniform && r == radii[0];
  Vec3 centroid;
  for (const Vec3& q : centres) centroid += q;
  centroid = (1.0 / static_cast<double>(n)) * centroid;
  double extent = 0.0;
  for (const Vec3& q : centres) extent = std::max(extent, norm(q - centroid));
  for (HullPlane& f : planes) {
    double r_f = radii[0];
    if (!uniform) {
      r_f = 0.0;
      for (size_t i = 0; i < n; ++i)
        if (dot(f.normal, centres[i]) >= f.offset - eps) r_f = std::max(r_f, radii[i]);
    }
    f.offset += r_f;
  }
  return halfspace_polytope_volume_pruned(planes, centroid, extent + r_max);
}

double offset_hull_volume(const std::vector<Vec3>& centres, double radius) {
  return offset_hull_volume(centres, std::vector<double>(centres.size(), radius));
}

}  // namespace fpk
