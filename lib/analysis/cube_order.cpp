#include "analysis/cube_order.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "math/error.h"
#include "math/mat3.h"
#include "math/sym_eigen.h"
#include "model/initial_config.h"

namespace fpk {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Stream of the start-up generator used for isotropic baselines (initial_config.cpp uses 1..3).
constexpr uint32_t kStreamBaseline = 0xA0A1u;

Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

// Half-sphere Fibonacci lattice: z = (i + 1/2) / m, azimuth i times the golden angle.
std::vector<Vec3> fibonacci_half_sphere(int m) {
  std::vector<Vec3> pts;
  pts.reserve(m > 0 ? m : 0);
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < m; ++i) {
    const double z = (i + 0.5) / m;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * i;
    pts.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return pts;
}

using Objective = double (*)(const std::vector<CubeAxes>&, const Vec3&);
using Step = Vec3 (*)(const std::vector<CubeAxes>&, const Vec3&);

// n <- top eigenvector of (1/N) sum u u^T over each cube's axis closest to n.
Vec3 p2_step(const std::vector<CubeAxes>& cubes, const Vec3& n) {
  Mat3 t;
  for (const CubeAxes& c : cubes) {
    int best = 0;
    double cb = dot(c[0], n) * dot(c[0], n);
    for (int k = 1; k < 3; ++k) {
      const double ck = dot(c[k], n) * dot(c[k], n);
      if (ck > cb) best = k, cb = ck;
    }
    const Vec3& u = c[best];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) t.m[a][b] += u[a] * u[b];
  }
  return unit(sym_eigen(t).vectors.column(2));
}

// n <- g / |g|, g = sum (u . n)^3 u: the gradient direction of the convex function sum (u . n)^4.
Vec3 p4_step(const std::vector<CubeAxes>& cubes, const Vec3& n) {
  Vec3 g;
  for (const CubeAxes& c : cubes)
    for (const Vec3& u : c) {
      const double x = dot(u, n);
      g += (x * x * x) * u;
    }
  const double len = norm(g);
  return len > 0.0 ? (1.0 / len) * g : n;
}

OrderResult maximise(const std::vector<CubeAxes>& cubes, const DirectorSearch& search, Objective f, Step step,
                     bool polish) {
  OrderResult best;
  if (cubes.empty()) {
    best.value = std::numeric_limits<double>::quiet_NaN();
    best.director = Vec3(0, 0, 1);
    return best;
  }
  // Candidates: a fixed half-sphere grid, then the axes of the first cubes.
  std::vector<Vec3> cand = fibonacci_half_sphere(search.grid_points);
  const size_t na = std::min(search.axis_cubes, cubes.size());
  for (size_t i = 0; i < na; ++i)
    for (const Vec3& u : cubes[i]) cand.push_back(u);
  cand.push_back(Vec3(0, 0, 1));  // never empty
  std::vector<double> val(cand.size());
  for (size_t i = 0; i < cand.size(); ++i) val[i] = f(cubes, cand[i]);
  std::vector<size_t> order(cand.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  // Ties go to the lower index, so the order is total and the same everywhere.
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return val[a] > val[b] || (val[a] == val[b] && a < b); });

  const double cos_distinct = std::cos(search.distinct_deg * kPi / 180.0);
  std::vector<Vec3> starts;
  for (size_t idx : order) {
    if (static_cast<int>(starts.size()) >= std::max(1, search.starts)) break;
    bool distinct = true;
    for (const Vec3& s : starts) distinct = distinct && std::fabs(dot(s, cand[idx])) < cos_distinct;
    if (distinct) starts.push_back(cand[idx]);
  }

  // Local ascent from n to a fixed point of the step.
  auto ascend = [&](Vec3 n, int* iterations) {
    double fn = f(cubes, n);
    int it = 0;
    for (; it < search.max_iterations; ++it) {
      const Vec3 m = step(cubes, n);
      const double fm = f(cubes, m);
      // The step cannot decrease f in exact arithmetic; stop when it no longer increases it.
      if (!(fm > fn + 1e-15 * std::max(1.0, std::fabs(fn)))) {
        if (fm > fn) n = m, fn = fm;
        break;
      }
      n = m;
      fn = fm;
    }
    *iterations += it;
    OrderResult r;
    r.value = fn;
    r.director = n;
    return r;
  };

  best.value = -std::numeric_limits<double>::infinity();
  for (const Vec3& s : starts) {
    int it = 0;
    OrderResult r = ascend(s, &it);
    r.iterations = it;
    if (r.value > best.value) best = r;
  }
  // Polish (P2 only): the P2 objective is not smooth (a cube changes its assigned axis across a ridge), so
  // a fixed point can sit just below a better one across a ridge. P4 is smooth and needs none. Restart from 8 directions on a cone of
  // half-angle `cone` around the best director; keep any improvement; shrink the cone when none helps.
  for (double cone = search.polish_deg; polish && cone >= search.polish_deg / 16.0;) {
    const Vec3 n = best.director;
    const Vec3 ref = std::fabs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    const Vec3 t1 = unit(cross(n, ref)), t2 = cross(n, t1);
    const double c = std::cos(cone * kPi / 180.0), sn = std::sin(cone * kPi / 180.0);
    bool improved = false;
    for (int j = 0; j < 8; ++j) {
      const double phi = 2.0 * kPi * j / 8.0;
      const Vec3 start = unit(c * n + (sn * std::cos(phi)) * t1 + (sn * std::sin(phi)) * t2);
      int it = 0;
      OrderResult r = ascend(start, &it);
      if (r.value > best.value + 1e-14 * std::max(1.0, std::fabs(best.value))) {
        r.iterations = best.iterations + it;
        best = r;
        improved = true;
      }
    }
    if (!improved) cone *= 0.5;
  }
  return best;
}

}  // namespace

bool template_edge_axes(const BodyTemplate& t, CubeAxes* axes) {
  const std::vector<Vec3>& p = t.positions;
  if (p.size() < 4) return false;
  double dmin2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) dmin2 = std::min(dmin2, norm2(p[i] - p[j]));
  if (!(dmin2 > 0.0)) return false;
  constexpr double kTol = 1e-6;
  std::vector<Vec3> dirs;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) {
      const Vec3 d = p[j] - p[i];
      if (norm2(d) > dmin2 * (1.0 + kTol)) continue;
      const Vec3 u = unit(d);
      bool known = false;
      for (const Vec3& v : dirs) known = known || std::fabs(dot(u, v)) > 1.0 - kTol;
      if (!known) {
        if (dirs.size() == 3) return false;
        dirs.push_back(u);
      }
    }
  if (dirs.size() != 3) return false;
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      if (std::fabs(dot(dirs[a], dirs[b])) > kTol) return false;
  // Make the axes orthonormal to rounding and right-handed, keeping the first two directions.
  CubeAxes e;
  e[0] = dirs[0];
  e[1] = unit(dirs[1] - dot(dirs[1], e[0]) * e[0]);
  e[2] = cross(e[0], e[1]);
  *axes = e;
  return true;
}

CubeAxes rotate_axes(const CubeAxes& body_axes, const Quat& q) {
  const Mat3 a = rotation(normalized(q));
  return {a * body_axes[0], a * body_axes[1], a * body_axes[2]};
}

std::vector<CubeAxes> cube_axes(const System& s, int templ_filter) {
  std::vector<CubeAxes> body(s.templates.size());
  std::vector<char> has(s.templates.size(), 0);
  for (size_t k = 0; k < s.templates.size(); ++k) has[k] = template_edge_axes(s.templates[k], &body[k]) ? 1 : 0;
  std::vector<CubeAxes> out;
  for (const Body& b : s.bodies) {
    if (b.templ < 0 || b.templ >= static_cast<int>(has.size()) || !has[b.templ]) continue;
    if (templ_filter >= 0 && b.templ != templ_filter) continue;
    out.push_back(rotate_axes(body[b.templ], b.q));
  }
  return out;
}

std::vector<CubeAxes> cube_axes(const std::vector<Quat>& q, const CubeAxes& body_axes) {
  std::vector<CubeAxes> out;
  out.reserve(q.size());
  for (const Quat& qi : q) out.push_back(rotate_axes(body_axes, qi));
  return out;
}

double p2_at(const std::vector<CubeAxes>& cubes, const Vec3& n) {
  if (cubes.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0.0;
  for (const CubeAxes& c : cubes) {
    double m = 0.0;
    for (const Vec3& u : c) m = std::max(m, dot(u, n) * dot(u, n));
    s += 1.5 * m - 0.5;
  }
  return s / cubes.size();
}

double p4_at(const std::vector<CubeAxes>& cubes, const Vec3& n) {
  if (cubes.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0.0;
  for (const CubeAxes& c : cubes)
    for (const Vec3& u : c) {
      const double x2 = dot(u, n) * dot(u, n);
      s += 35.0 * x2 * x2 - 30.0 * x2 + 3.0;
    }
  return s / (14.0 * cubes.size());
}

OrderResult cube_p2(const std::vector<CubeAxes>& cubes, const DirectorSearch& search) {
  return maximise(cubes, search, p2_at, p2_step, true);
}

OrderResult cubatic_p4(const std::vector<CubeAxes>& cubes, const DirectorSearch& search) {
  return maximise(cubes, search, p4_at, p4_step, false);
}

std::vector<Quat> random_orientations(size_t n, uint64_t seed, uint64_t sample) {
  std::vector<Quat> q(n);
  const uint64_t base = 3 * sample * static_cast<uint64_t>(n);
  for (size_t i = 0; i < n; ++i)
    q[i] = uniform_quaternion(start_uniform(seed, kStreamBaseline, base + 3 * i),
                              start_uniform(seed, kStreamBaseline, base + 3 * i + 1),
                              start_uniform(seed, kStreamBaseline, base + 3 * i + 2));
  return q;
}

double IsotropicBaseline::p2_error() const { return p2_sd / std::sqrt(static_cast<double>(samples)); }
double IsotropicBaseline::p4_error() const { return p4_sd / std::sqrt(static_cast<double>(samples)); }

IsotropicBaseline isotropic_baseline(size_t n, size_t samples, uint64_t seed, const DirectorSearch& search) {
  if (n == 0 || samples < 2)
    throw Error("isotropic baseline: needs n >= 1 cubes and >= 2 samples (got n = " + std::to_string(n) +
                ", samples = " + std::to_string(samples) + ")");
  const CubeAxes e = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  std::vector<double> p2(samples), p4(samples);
  for (size_t s = 0; s < samples; ++s) {
    const std::vector<CubeAxes> cubes = cube_axes(random_orientations(n, seed, s), e);
    p2[s] = cube_p2(cubes, search).value;
    p4[s] = cubatic_p4(cubes, search).value;
  }
  auto stats = [samples](const std::vector<double>& x, double* mean, double* sd) {
    double m = 0.0;
    for (double v : x) m += v;
    m /= samples;
    double var = 0.0;
    for (double v : x) var += (v - m) * (v - m);
    *mean = m;
    *sd = std::sqrt(var / (samples - 1));
  };
  IsotropicBaseline b;
  b.n = n;
  b.samples = samples;
  stats(p2, &b.p2_mean, &b.p2_sd);
  stats(p4, &b.p4_mean, &b.p4_sd);
  return b;
}

}  // namespace fpk
