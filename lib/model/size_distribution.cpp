#include "model/size_distribution.h"

#include <cmath>
#include <cstdio>

#include "math/det_math.h"
#include "math/error.h"

namespace fpk {

namespace {

constexpr double kSqrtHalf = 0.70710678118654752;  // 1 / sqrt(2)
constexpr double kZ90 = 1.2815515655446004;         // the standard normal's 90 % quantile
constexpr double kTail = 1e-16;                     // volume left beyond smallest() and largest()

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

bool positive_finite(double x) { return x > 0.0 && std::isfinite(x); }

// The standard normal distribution function, accurate in both tails.
double normal_cdf(double z) { return z < 0 ? 0.5 * det_erfc(-z * kSqrtHalf) : 1.0 - 0.5 * det_erfc(z * kSqrtHalf); }

}  // namespace

SizeDistribution SizeDistribution::log_normal(double median, double geometric_sd) {
  if (!positive_finite(median)) throw Error("log-normal size distribution: median " + num(median) + " is not a positive size");
  if (!(geometric_sd > 1.0) || !std::isfinite(geometric_sd))
    throw Error("log-normal size distribution: geometric standard deviation " + num(geometric_sd) +
                " must be above 1 (1 is a single size: give the size itself)");
  SizeDistribution s(Form::LogNormal, median, geometric_sd, 0.0);
  const double mu = det_log(median), sigma = det_log(geometric_sd);
  // Phi(-8.5) = 1e-17: beyond these the distribution holds nothing a sample could show.
  s.lo_ = det_exp(mu - 8.5 * sigma);
  s.hi_ = det_exp(mu + 8.5 * sigma);
  return s;
}

SizeDistribution SizeDistribution::rosin_rammler(double characteristic_size, double spread) {
  if (!positive_finite(characteristic_size))
    throw Error("Rosin-Rammler size distribution: characteristic size " + num(characteristic_size) + " is not a positive size");
  if (!(spread >= 0.2 && spread <= 50.0))
    throw Error("Rosin-Rammler size distribution: spread (uniformity) n = " + num(spread) + " must be in 0.2..50");
  SizeDistribution s(Form::RosinRammler, characteristic_size, spread, 0.0);
  // Q3 = 1 - exp(-t), t = (d / d')^n: t = 1e-16 and t = ln(1e16) bound it.
  s.lo_ = characteristic_size * det_pow(kTail, 1.0 / spread);
  s.hi_ = characteristic_size * det_pow(-det_log(kTail), 1.0 / spread);
  return s;
}

SizeDistribution SizeDistribution::power_law(double d_min, double d_max, double exponent) {
  if (!(d_min >= 0.0) || !std::isfinite(d_min))
    throw Error("power-law size distribution: d_min " + num(d_min) + " is not a size >= 0");
  if (!positive_finite(d_max) || !(d_max > d_min))
    throw Error("power-law size distribution: d_max " + num(d_max) + " must be a size above d_min " + num(d_min));
  if (!(exponent > 0.0 && exponent <= 10.0))
    throw Error("power-law size distribution: exponent q = " + num(exponent) + " must be in (0, 10]");
  SizeDistribution s(Form::PowerLaw, d_min, d_max, exponent);
  // d_min = 0 (Andreasen's own form): Q3 = (d / d_max)^q, below 1e-16 under d_max 1e-16^(1/q).
  s.lo_ = d_min > 0.0 ? d_min : d_max * det_pow(kTail, 1.0 / exponent);
  s.hi_ = d_max;
  return s;
}

SizeDistribution SizeDistribution::table(const std::vector<double>& edges, const std::vector<double>& percent) {
  if (percent.empty()) throw Error("size table: no bins");
  if (edges.size() != percent.size() + 1)
    throw Error("size table: " + std::to_string(percent.size()) + " bins need " + std::to_string(percent.size() + 1) +
                " edges, got " + std::to_string(edges.size()));
  for (size_t k = 0; k < edges.size(); ++k) {
    if (!positive_finite(edges[k])) throw Error("size table: edge " + std::to_string(k + 1) + " (" + num(edges[k]) + ") is not a positive size");
    if (k > 0 && !(edges[k] > edges[k - 1]))
      throw Error("size table: edges must increase, but edge " + std::to_string(k + 1) + " (" + num(edges[k]) +
                  ") does not exceed edge " + std::to_string(k) + " (" + num(edges[k - 1]) + ")");
  }
  double total = 0.0;
  for (size_t k = 0; k < percent.size(); ++k) {
    if (!(percent[k] >= 0.0) || !std::isfinite(percent[k]))
      throw Error("size table: bin " + std::to_string(k + 1) + " holds " + num(percent[k]) + " %, not a percentage >= 0");
    total += percent[k];
  }
  if (!(std::fabs(total - 100.0) <= 0.5))
    throw Error("size table: the bins sum to " + num(total) + " %, not 100 % within 0.5");
  SizeDistribution s(Form::Table, 0.0, 0.0, 0.0);
  double sum = 0.0;
  s.cumulative_.push_back(0.0);
  for (size_t k = 0; k < edges.size(); ++k) s.log_edges_.push_back(det_log(edges[k]));
  for (double p : percent) {
    sum += p;
    s.cumulative_.push_back(sum / total);
  }
  s.cumulative_.back() = 1.0;
  s.lo_ = edges.front();
  s.hi_ = edges.back();
  return s;
}

double SizeDistribution::cdf(double d) const {
  if (!(d > lo_)) return 0.0;
  if (!(d < hi_)) return 1.0;
  switch (form_) {
    case Form::LogNormal:
      return normal_cdf((det_log(d) - det_log(a_)) / det_log(b_));
    case Form::RosinRammler: {
      const double t = det_pow(d / a_, b_);
      return t * det_expm1_over_x(-t);  // 1 - e^(-t), accurate for small t
    }
    case Form::PowerLaw: {
      const double lo = a_ > 0.0 ? det_pow(a_, c_) : 0.0, hi = det_pow(b_, c_);
      const double q = (det_pow(d, c_) - lo) / (hi - lo);
      return q < 0.0 ? 0.0 : (q > 1.0 ? 1.0 : q);
    }
    case Form::Table: {
      const double u = det_log(d);
      size_t k = 1;
      while (k + 1 < log_edges_.size() && log_edges_[k] <= u) ++k;
      const double w = (u - log_edges_[k - 1]) / (log_edges_[k] - log_edges_[k - 1]);
      const double q = cumulative_[k - 1] + (cumulative_[k] - cumulative_[k - 1]) * (w < 0 ? 0 : (w > 1 ? 1 : w));
      return q;
    }
  }
  return 0.0;
}

double SizeDistribution::quantile(double q) const {
  if (!(q > 0.0 && q < 1.0)) throw Error("size distribution quantile: " + num(q) + " is not in (0, 1)");
  double u_lo = det_log(lo_), u_hi = det_log(hi_);
  // Bisection in ln d: halves until the bracket stops shrinking (at most ~60 halvings of a double range).
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (u_lo + u_hi);
    if (mid == u_lo || mid == u_hi) break;
    if (cdf(det_exp(mid)) < q) u_lo = mid;
    else u_hi = mid;
  }
  return det_exp(0.5 * (u_lo + u_hi));
}

std::string SizeDistribution::describe(double f, const std::string& unit) const {
  switch (form_) {
    case Form::LogNormal:
      return "log-normal, median " + num(a_ * f) + " " + unit + ", geometric standard deviation " + num(b_) +
             " (sigma_ln " + num(det_log(b_)) + ")";
    case Form::RosinRammler:
      return "Rosin-Rammler, characteristic size " + num(a_ * f) + " " + unit + " (63.2 % finer), spread n " + num(b_);
    case Form::PowerLaw:
      return "power law (modified Andreasen), " + num(a_ * f) + " to " + num(b_ * f) + " " + unit + ", exponent q " +
             num(c_);
    case Form::Table:
      return "table of " + std::to_string(cumulative_.size() - 1) + " size bins, " + num(lo_ * f) + " to " +
             num(hi_ * f) + " " + unit;
  }
  return "";
}

QuantileFit fit_quantiles(double d10, double d50, double d90, SizeDistribution::Form form) {
  if (!positive_finite(d10) || !(d50 > d10) || !(d90 > d50) || !std::isfinite(d90))
    throw Error("d10, d50, d90: need 0 < d10 < d50 < d90, got " + num(d10) + ", " + num(d50) + ", " + num(d90));
  const double x[3] = {det_log(d10), det_log(d50), det_log(d90)};
  // The standardised coordinate of each quantile in the form's linearisation: ln d = alpha + beta y.
  double y[3];
  if (form == SizeDistribution::Form::LogNormal) {
    y[0] = -kZ90, y[1] = 0.0, y[2] = kZ90;
  } else if (form == SizeDistribution::Form::RosinRammler) {
    // ln(-ln(1 - Q)) = n ln d - n ln d'
    const double q[3] = {0.1, 0.5, 0.9};
    for (int i = 0; i < 3; ++i) y[i] = det_log(-det_log(1.0 - q[i]));
  } else {
    throw Error("d10, d50, d90: fit to a log-normal or a Rosin-Rammler distribution");
  }
  const double xm = (x[0] + x[1] + x[2]) / 3.0, ym = (y[0] + y[1] + y[2]) / 3.0;
  double sxy = 0.0, syy = 0.0;
  for (int i = 0; i < 3; ++i) {
    sxy += (y[i] - ym) * (x[i] - xm);
    syy += (y[i] - ym) * (y[i] - ym);
  }
  const double beta = sxy / syy, alpha = xm - beta * ym;
  double fit[3], r2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double xf = alpha + beta * y[i];
    fit[i] = det_exp(xf);
    r2 += (xf - x[i]) * (xf - x[i]);
  }
  const SizeDistribution psd = form == SizeDistribution::Form::LogNormal
                                   ? SizeDistribution::log_normal(det_exp(alpha), det_exp(beta))
                                   : SizeDistribution::rosin_rammler(det_exp(alpha), 1.0 / beta);
  return {psd, std::sqrt(r2 / 3.0), fit[0], fit[1], fit[2]};
}

}  // namespace fpk
