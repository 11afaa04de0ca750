#include "math/quadrature.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "math/error.h"

namespace fpk {

namespace {

// Nodes and weights of the 15-point Kronrod extension of the 7-point Gauss-Legendre rule
// (QUADPACK qk15). Positive nodes, descending; the Gauss nodes are xgk[1], xgk[3], xgk[5], xgk[7].
constexpr double kXgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                            0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                            0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                            0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr double kWgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                            0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                            0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                            0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kWg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                           0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct Piece {
  double a, b, value, error;
  bool floor;  // at the rounding floor or too short: not split again
};

Piece rule(const RealFunction& f, double a, double b) {
  const double c = 0.5 * (a + b);
  const double h = 0.5 * (b - a);
  const double fc = f(c);
  double resg = fc * kWg[3];
  double resk = fc * kWgk[7];
  double resabs = std::fabs(resk);
  double fv1[7], fv2[7];
  for (int j = 0; j < 7; ++j) {
    const double dx = h * kXgk[j];
    const double f1 = f(c - dx);
    const double f2 = f(c + dx);
    fv1[j] = f1;
    fv2[j] = f2;
    resk += kWgk[j] * (f1 + f2);
    resabs += kWgk[j] * (std::fabs(f1) + std::fabs(f2));
    if (j % 2 == 1) resg += kWg[j / 2] * (f1 + f2);
  }
  const double reskh = 0.5 * resk;
  double resasc = kWgk[7] * std::fabs(fc - reskh);
  for (int j = 0; j < 7; ++j) resasc += kWgk[j] * (std::fabs(fv1[j] - reskh) + std::fabs(fv2[j] - reskh));
  const double ah = std::fabs(h);
  resk *= h;
  resg *= h;
  resabs *= ah;
  resasc *= ah;
  double err = std::fabs(resk - resg);
  if (resasc != 0.0 && err != 0.0) {
    const double q = 200.0 * err / resasc;
    err = resasc * std::min(1.0, q * std::sqrt(q));
  }
  const double floor = 50.0 * kEps * resabs;
  bool at_floor = false;
  if (err <= floor) {
    err = floor;
    at_floor = true;
  }
  // Too short to bisect: the midpoint would not lie strictly between the ends with room for the nodes.
  const double w = std::fabs(b - a);
  if (w <= 1000.0 * kEps * std::max(std::fabs(a), std::fabs(b))) at_floor = true;
  return Piece{a, b, resk, err, at_floor};
}

// Global adaptive bisection of g over the partition `cuts` (ascending, at least 2 points).
QuadResult adapt(const RealFunction& g, const std::vector<double>& cuts, const QuadOptions& opt, int* calls) {
  if (!(opt.rel_tol >= 0.0) || !(opt.abs_tol >= 0.0) || opt.max_intervals < 1)
    throw Error("quadrature: tolerances must be >= 0 and max_intervals >= 1");
  std::vector<Piece> pieces;
  for (size_t i = 0; i + 1 < cuts.size(); ++i)
    if (cuts[i + 1] > cuts[i]) pieces.push_back(rule(g, cuts[i], cuts[i + 1]));
  QuadResult r;
  auto cmp = [](const Piece& x, const Piece& y) { return x.error < y.error; };
  for (;;) {
    double value = 0.0, error = 0.0;
    bool splittable = false;
    for (const Piece& p : pieces) {
      value += p.value;
      error += p.error;
      if (!p.floor) splittable = true;
    }
    r.value = value;
    r.error = error;
    r.intervals = static_cast<int>(pieces.size());
    if (!std::isfinite(value) || !std::isfinite(error)) {
      r.converged = false;
      break;
    }
    if (error <= std::max(opt.abs_tol, opt.rel_tol * std::fabs(value))) {
      r.converged = true;
      break;
    }
    if (!splittable) {  // everything at the rounding floor: as good as it gets
      r.converged = true;
      break;
    }
    if (static_cast<int>(pieces.size()) >= opt.max_intervals) {
      r.converged = false;
      break;
    }
    // Split the splittable piece of largest error.
    size_t worst = pieces.size();
    for (size_t i = 0; i < pieces.size(); ++i)
      if (!pieces[i].floor && (worst == pieces.size() || cmp(pieces[worst], pieces[i]))) worst = i;
    const Piece p = pieces[worst];
    const double m = 0.5 * (p.a + p.b);
    pieces[worst] = rule(g, p.a, m);
    pieces.push_back(rule(g, m, p.b));
  }
  r.evaluations = *calls;
  return r;
}

}  // namespace

double gauss_kronrod_15(const RealFunction& f, double a, double b, double* gauss) {
  const double c = 0.5 * (a + b);
  const double h = 0.5 * (b - a);
  const double fc = f(c);
  double resg = fc * kWg[3];
  double resk = fc * kWgk[7];
  for (int j = 0; j < 7; ++j) {
    const double f1 = f(c - h * kXgk[j]);
    const double f2 = f(c + h * kXgk[j]);
    resk += kWgk[j] * (f1 + f2);
    if (j % 2 == 1) resg += kWg[j / 2] * (f1 + f2);
  }
  if (gauss != nullptr) *gauss = resg * h;
  return resk * h;
}

QuadResult integrate(const RealFunction& f, double a, double b, const QuadOptions& opt) {
  if (!std::isfinite(a) || !std::isfinite(b)) throw Error("integrate: limits must be finite");
  if (a == b) return QuadResult{0.0, 0.0, 0, 0, true};
  const double lo = std::min(a, b), hi = std::max(a, b);
  std::vector<double> cuts{lo};
  std::vector<double> bp = opt.breakpoints;
  std::sort(bp.begin(), bp.end());
  for (double x : bp)
    if (x > cuts.back() && x < hi) cuts.push_back(x);
  cuts.push_back(hi);
  int calls = 0;
  const RealFunction g = [&](double x) {
    ++calls;
    return f(x);
  };
  QuadResult r = adapt(g, cuts, opt, &calls);
  if (b < a) r.value = -r.value;
  return r;
}

QuadResult integrate_to_infinity(const RealFunction& f, double a, const QuadOptions& opt) {
  if (!std::isfinite(a)) throw Error("integrate_to_infinity: lower limit must be finite");
  const double L = opt.scale;
  if (!(L > 0.0) || !std::isfinite(L)) throw Error("integrate_to_infinity: scale must be > 0");
  // t = L / (x - a + L) maps [a, inf) onto (0, 1]; breakpoints map to descending t.
  std::vector<double> cuts{0.0, 1.0};
  for (double x : opt.breakpoints)
    if (x > a && std::isfinite(x)) cuts.push_back(L / (x - a + L));
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  int calls = 0;
  const RealFunction g = [&](double t) {
    ++calls;
    const double x = a + L * (1.0 - t) / t;
    return f(x) * L / (t * t);
  };
  return adapt(g, cuts, opt, &calls);
}

}  // namespace fpk
