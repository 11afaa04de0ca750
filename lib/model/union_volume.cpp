#include "model/union_volume.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "math/det_math.h"
#include "math/error.h"
#include "math/quadrature.h"

namespace fpk {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

struct Sphere {
  double x, y, z, r;
};

class Slicer {
 public:
  explicit Slicer(std::vector<Sphere> s) : s_(std::move(s)) {}

  // Area of the slice at x through the spheres active[lo..hi).
  double area(double x, const std::vector<int>& active) {
    y_.clear(), z_.clear(), rho_.clear();
    for (int i : active) {
      const Sphere& q = s_[i];
      const double dx = x - q.x;
      const double r2 = q.r * q.r - dx * dx;
      if (r2 <= 0.0) continue;
      y_.push_back(q.y), z_.push_back(q.z), rho_.push_back(std::sqrt(r2));
    }
    return disc_union_area(y_, z_, rho_);
  }

  // GK15 on [a, b] (math/quadrature.h); err is |K15 - G7|.
  double gk15(double a, double b, const std::vector<int>& active, double* err) {
    double g = 0.0;
    const double k = gauss_kronrod_15([&](double x) { return area(x, active); }, a, b, &g);
    *err = std::fabs(k - g);
    return k;
  }

  double adaptive(double a, double b, const std::vector<int>& active, double tol, int depth) {
    double err = 0.0;
    const double v = gk15(a, b, active, &err);
    if (err <= tol || depth >= 40) return v;
    const double m = 0.5 * (a + b);
    return adaptive(a, m, active, 0.5 * tol, depth + 1) + adaptive(m, b, active, 0.5 * tol, depth + 1);
  }

  const std::vector<Sphere>& spheres() const { return s_; }

 private:
  std::vector<Sphere> s_;
  std::vector<double> y_, z_, rho_;
};

}  // namespace

double disc_union_area(const std::vector<double>& y, const std::vector<double>& z, const std::vector<double>& rho) {
  const size_t n = rho.size();
  std::vector<int> order;
  for (size_t i = 0; i < n; ++i)
    if (rho[i] > 0.0) order.push_back(static_cast<int>(i));
  std::sort(order.begin(), order.end(), [&](int a, int b) { return y[a] != y[b] ? y[a] < y[b] : a < b; });
  double rho_max = 0.0;
  for (int i : order) rho_max = std::max(rho_max, rho[i]);
  // Discs inside another disc are dropped (of two identical discs, the later one).
  std::vector<char> dropped(n, 0);
  auto for_neighbours = [&](size_t k, auto&& f) {  // sorted neighbours whose y is within reach
    const int i = order[k];
    const double reach = rho[i] + rho_max;
    for (size_t m = k; m-- > 0 && y[i] - y[order[m]] < reach;) f(order[m]);
    for (size_t m = k + 1; m < order.size() && y[order[m]] - y[i] < reach; ++m) f(order[m]);
  };
  for (size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    for_neighbours(k, [&](int j) {
      if (dropped[i]) return;
      const double dy = y[j] - y[i], dz = z[j] - z[i];
      const double d = std::sqrt(dy * dy + dz * dz);
      if (d == 0.0 && rho[i] == rho[j]) {
        if (j < i) dropped[i] = 1;
      } else if (d + rho[i] <= rho[j]) {
        dropped[i] = 1;
      }
    });
  }
  double twice_area = 0.0;
  std::vector<std::pair<double, double>> cover;
  for (size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    if (dropped[i]) continue;
    cover.clear();
    bool covered = false;
    for_neighbours(k, [&](int j) {
      if (dropped[j] || covered) return;
      const double dy = y[j] - y[i], dz = z[j] - z[i];
      const double d = std::sqrt(dy * dy + dz * dz);
      if (!(d < rho[i] + rho[j])) return;
      const double c = (rho[i] * rho[i] + d * d - rho[j] * rho[j]) / (2.0 * rho[i] * d);
      if (c <= -1.0) {
        covered = true;
        return;
      }
      if (c >= 1.0) return;
      const double half = det_acos(c);
      double lo = det_atan2(dz, dy) - half;
      if (lo < 0.0) lo += kTwoPi;
      if (lo >= kTwoPi) lo -= kTwoPi;
      const double hi = lo + 2.0 * half;
      if (hi <= kTwoPi) {
        cover.push_back({lo, hi});
      } else {
        cover.push_back({lo, kTwoPi});
        cover.push_back({0.0, hi - kTwoPi});
      }
    });
    if (covered) continue;
    std::sort(cover.begin(), cover.end());
    // The uncovered arcs [a, b] of circle i, each adding r (r (b - a) + y (sin b - sin a) - z (cos b - cos a)).
    const double r = rho[i];
    auto arc = [&](double a, double b) {
      if (!(b > a)) return;
      double sa, ca, sb, cb;
      det_sincos(a, &sa, &ca);
      det_sincos(b, &sb, &cb);
      twice_area += r * (r * (b - a) + y[i] * (sb - sa) - z[i] * (cb - ca));
    };
    double at = 0.0;
    for (const auto& c : cover) {
      arc(at, c.first);
      at = std::max(at, c.second);
    }
    arc(at, kTwoPi);
  }
  return 0.5 * twice_area;
}

double sphere_union_volume(const std::vector<Vec3>& centres, const std::vector<double>& radii, double rel_tol) {
  if (centres.empty()) throw Error("union volume: no spheres");
  if (radii.size() != centres.size()) throw Error("union volume: one radius per centre expected");
  if (!(rel_tol > 0.0)) throw Error("union volume: rel_tol must be > 0");
  std::vector<Sphere> s;
  double r_max = 0.0;
  for (size_t i = 0; i < centres.size(); ++i) {
    const Vec3& c = centres[i];
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) throw Error("union volume: non-finite centre");
    if (!(radii[i] > 0.0) || !std::isfinite(radii[i])) throw Error("union volume: radii must be finite and > 0");
    s.push_back({c.x, c.y, c.z, radii[i]});
    r_max = std::max(r_max, radii[i]);
  }
  // Breakpoints: every sphere's x extremes; between two, the set of spheres cut is fixed.
  std::vector<double> xs;
  for (const Sphere& q : s) xs.push_back(q.x - q.r), xs.push_back(q.x + q.r);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  const double width = xs.back() - xs.front();
  const double tol = rel_tol * 4.0 / 3.0 * kPi * r_max * r_max * r_max;
  Slicer slicer(std::move(s));
  std::vector<int> active;
  double volume = 0.0;
  for (size_t k = 0; k + 1 < xs.size(); ++k) {
    const double a = xs[k], b = xs[k + 1];
    active.clear();
    for (size_t i = 0; i < slicer.spheres().size(); ++i) {
      const Sphere& q = slicer.spheres()[i];
      if (q.x - q.r < b && q.x + q.r > a) active.push_back(static_cast<int>(i));
    }
    if (active.empty()) continue;
    volume += slicer.adaptive(a, b, active, tol * (b - a) / width, 0);
  }
  return volume;
}

double sphere_union_volume(const std::vector<Vec3>& centres, double radius, double rel_tol) {
  return sphere_union_volume(centres, std::vector<double>(centres.size(), radius), rel_tol);
}

}  // namespace fpk
