#include "model/size_classes.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "math/det_math.h"
#include "math/error.h"

namespace fpk {

namespace {

constexpr int kMaxAutoClasses = 64;
constexpr double kAutoRatio = 1.12;  // neighbouring class sizes at most this far apart by default
constexpr int kSubIntervals = 32;    // per class, for its number of particles (midpoint rule in ln d)

// Particles per unit volume of powder in [d_lo, d_hi] (up to the constant pi/6): the integral of dQ3 / d^3.
double number_in(const SizeDistribution& psd, double u_lo, double u_hi) {
  double n = 0.0, q_prev = psd.cdf(det_exp(u_lo));
  for (int s = 1; s <= kSubIntervals; ++s) {
    const double u = s == kSubIntervals ? u_hi : u_lo + (u_hi - u_lo) * s / kSubIntervals;
    const double q = s == kSubIntervals ? psd.cdf(det_exp(u_hi)) : psd.cdf(det_exp(u));
    const double u_mid = u_lo + (u_hi - u_lo) * (s - 0.5) / kSubIntervals;
    n += (q - q_prev) * det_exp(-3.0 * u_mid);
    q_prev = q;
  }
  return n;
}

// Largest-remainder rounding of real counts to whole ones that sum to total; ties go to the finer class.
std::vector<size_t> round_counts(const std::vector<double>& real, size_t total) {
  std::vector<size_t> n(real.size());
  std::vector<size_t> order(real.size());
  size_t sum = 0;
  for (size_t k = 0; k < real.size(); ++k) {
    n[k] = static_cast<size_t>(std::floor(real[k]));
    sum += n[k];
    order[k] = k;
  }
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return real[a] - std::floor(real[a]) > real[b] - std::floor(real[b]);
  });
  for (size_t k = 0; sum < total && k < order.size(); ++k, ++sum) ++n[order[k]];
  return n;
}

}  // namespace

size_t SizeSample::bodies() const {
  size_t n = 0;
  for (const SizeClass& c : classes) n += c.count;
  return n;
}

namespace {

// The classes between the fine cut lo and the coarse cut hi; also the real-valued body count of the coarsest
// class that holds anything.
SizeSample sample_between(const SizeDistribution& psd, size_t bodies, double lo, double hi, int classes,
                          double* coarsest_real) {
  const double u_lo = det_log(lo), u_hi = det_log(hi);
  int k_count = classes;
  if (k_count == 0)
    k_count = std::clamp(static_cast<int>(std::ceil((u_hi - u_lo) / det_log(kAutoRatio))), 1, kMaxAutoClasses);
  SizeSample out;
  out.fine_tail = psd.cdf(lo);
  out.coarse_tail = 1.0 - psd.cdf(hi);
  std::vector<double> number(k_count), real(k_count);
  double number_total = 0.0;
  for (int k = 0; k < k_count; ++k) {
    const double a = k == 0 ? u_lo : u_lo + (u_hi - u_lo) * k / k_count;
    const double b = k + 1 == k_count ? u_hi : u_lo + (u_hi - u_lo) * (k + 1) / k_count;
    SizeClass c;
    c.d_lo = k == 0 ? lo : det_exp(a);
    c.d_hi = k + 1 == k_count ? hi : det_exp(b);
    c.share_asked = psd.cdf(c.d_hi) - psd.cdf(c.d_lo);
    number[k] = number_in(psd, a, b);
    // A class with no volume (a gap in a table) keeps its geometric mean size and gets no body.
    c.diameter = number[k] > 0.0 && c.share_asked > 0.0 ? det_root(c.share_asked / number[k], 3) : det_exp(0.5 * (a + b));
    number_total += number[k];
    out.classes.push_back(c);
  }
  if (!(number_total > 0.0)) throw Error("size classes: the distribution holds no particles between its tails");
  for (int k = 0; k < k_count; ++k) real[k] = static_cast<double>(bodies) * number[k] / number_total;
  *coarsest_real = 0.0;
  for (int k = k_count - 1; k >= 0; --k)
    if (number[k] > 0.0) {
      *coarsest_real = real[k];
      break;
    }
  const std::vector<size_t> n = round_counts(real, bodies);
  double volume = 0.0;
  for (int k = 0; k < k_count; ++k) {
    out.classes[k].count = n[k];
    volume += static_cast<double>(n[k]) * pow_int(out.classes[k].diameter, 3);
    if (n[k] == 0) out.rounded_away += out.classes[k].share_asked;
  }
  double asked = out.fine_tail, given = 0.0;
  out.ks_distance = asked;
  for (SizeClass& c : out.classes) {
    c.share_given = static_cast<double>(c.count) * pow_int(c.diameter, 3) / volume;
    asked += c.share_asked;
    given += c.share_given;
    out.ks_distance = std::max(out.ks_distance, std::fabs(asked - given));
  }
  return out;
}

}  // namespace

SizeSample sample_size_classes(const SizeDistribution& psd, size_t bodies, const SizeSampling& how) {
  if (bodies < 1) throw Error("size classes: need at least one body");
  if (!(how.fine_tail >= 0.0 && how.fine_tail <= 0.2) || !(how.coarse_tail >= 0.0 && how.coarse_tail <= 0.2))
    throw Error("size classes: the tails left out must be volume shares in 0..0.2, got " +
                std::to_string(how.fine_tail) + " and " + std::to_string(how.coarse_tail));
  if (how.classes < 0 || how.classes > 256)
    throw Error("size classes: " + std::to_string(how.classes) + " classes asked for, at most 256 (0: automatic)");
  const double hi = how.coarse_tail > 0.0 ? psd.quantile(1.0 - how.coarse_tail) : psd.largest();
  const double lo = how.fine_tail > 0.0 ? psd.quantile(how.fine_tail) : psd.smallest();
  double coarsest = 0.0;
  SizeSample s = sample_between(psd, bodies, lo, hi, how.classes, &coarsest);
  if (coarsest >= 1.0) return s;
  const size_t needed = static_cast<size_t>(std::ceil(static_cast<double>(bodies) / coarsest));
  if (how.keep_fine_tail) {
    s.bodies_for_asked_tails = needed;
    return s;
  }
  // The smallest fine cut (as a volume share) at which the coarsest class gets a whole body: bisection, with
  // q_hi always a cut that holds it (just below the coarse cut, where the classes are few and alike).
  double q_lo = how.fine_tail, q_hi = psd.cdf(hi) - 1e-9;
  SizeSample held = sample_between(psd, bodies, psd.quantile(q_hi), hi, how.classes, &coarsest);
  if (coarsest < 1.0) {  // not even then (one body for a wide class set): keep the asked tail
    s.bodies_for_asked_tails = needed;
    return s;
  }
  for (int it = 0; it < 60 && q_hi - q_lo > 1e-7; ++it) {
    const double q = 0.5 * (q_lo + q_hi);
    SizeSample t = sample_between(psd, bodies, psd.quantile(q), hi, how.classes, &coarsest);
    if (coarsest >= 1.0) {
      q_hi = q;
      held = std::move(t);
    } else {
      q_lo = q;
    }
  }
  held.bodies_for_asked_tails = needed;
  return held;
}

}  // namespace fpk
