// Only + - * / sqrt and exact operations appear here, never libm
// transcendentals, so every IEEE-754 platform produces the same bits.
// Polynomial coefficients are the fdlibm (Sun, 1993) minimax sets, whose
// approximation error sits well below half an ulp.
#include "math/det_math.h"

#include <cmath>
#include <limits>

namespace fpk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ln2 split so that k * kLn2Hi is exact for every k exp can produce.
constexpr double kLn2Hi = 0x1.62e42feep-1;
constexpr double kLn2Lo = 0x1.a39ef35793c76p-33;
constexpr double kInvLn2 = 0x1.71547652b82fep+0;

// pi/2 = kPio2_1 + kPio2_2 + kPio2_3 to ~119 bits; the first two have 33
// significant bits so n * part is exact while |n| < 2^20.
constexpr double kPio2_1 = 0x1.921fb544p+0;
constexpr double kPio2_2 = 0x1.0b4611a6p-34;
constexpr double kPio2_3 = 0x1.3198a2e037073p-69;
constexpr double kInvPio2 = 0x1.45f306dc9c883p-1;
constexpr double kTwoPi = 0x1.921fb54442d18p+2;
constexpr double kMediumReduction = 1.5e6;  // below 2^20 * pi/2

// (s, e) with s + e == a + b exactly, whatever the magnitudes (Knuth).
inline void two_sum(double a, double b, double* s, double* e) {
  *s = a + b;
  double bb = *s - a;
  *e = (a - (*s - bb)) + (b - bb);
}

// x - n*pi/2 as an unevaluated sum y0 + y1; returns n mod 4. The tail y1
// keeps the absolute error of the reduced argument far below an ulp.
int reduce_pio2(double x, double* y0, double* y1) {
  if (std::fabs(x) > kMediumReduction) {
    // fmod is exact; the rounding of 2*pi costs ~4e-17 * |x| absolute here,
    // accepted because such arguments carry little phase information anyway.
    x = std::fmod(x, kTwoPi);
  }
  double fn = std::floor(x * kInvPio2 + 0.5);
  double r1 = x - fn * kPio2_1;  // exact: Sterbenz, and fn*kPio2_1 is exact
  double r2, e2;
  two_sum(r1, -(fn * kPio2_2), &r2, &e2);
  two_sum(r2, e2 - fn * kPio2_3, y0, y1);
  double q = fn - 4.0 * std::floor(fn * 0.25);
  return static_cast<int>(q);
}

// sin(x + y) for |x + y| <= ~pi/4, |y| << ulp(x).
double kernel_sin(double x, double y) {
  constexpr double S1 = -1.66666666666666324348e-01;
  constexpr double S2 = 8.33333333332248946124e-03;
  constexpr double S3 = -1.98412698298579493134e-04;
  constexpr double S4 = 2.75573137070700676789e-06;
  constexpr double S5 = -2.50507602534068634195e-08;
  constexpr double S6 = 1.58969099521155010221e-10;
  double z = x * x;
  double w = z * z;
  double r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  double v = z * x;
  return x - ((z * (0.5 * y - v * r) - y) - v * S1);
}

// cos(x + y) for |x + y| <= ~pi/4, |y| << ulp(x).
double kernel_cos(double x, double y) {
  constexpr double C1 = 4.16666666666666019037e-02;
  constexpr double C2 = -1.38888888888741095749e-03;
  constexpr double C3 = 2.48015872894767294178e-05;
  constexpr double C4 = -2.75573143513906633035e-07;
  constexpr double C5 = 2.08757232129817482790e-09;
  constexpr double C6 = -1.13596475577881948265e-11;
  double z = x * x;
  double w = z * z;
  double r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  double hz = 0.5 * z;
  w = 1.0 - hz;
  // Recovers the rounding of 1 - hz, which would otherwise cost ~1 ulp.
  return w + (((1.0 - w) - hz) + (z * r - x * y));
}

// Gamma(z + 1) for z in [0, 1): Lanczos, g = 7, n = 9.
double lanczos(double z) {
  constexpr double p[9] = {0.99999999999980993,     676.5203681218851,
                           -1259.1392167224028,     771.32342877765313,
                           -176.61502916214059,     12.507343278686905,
                           -0.13857109526572012,    9.9843695780195716e-6,
                           1.5056327351493116e-7};
  // sqrt(2 pi) * e^-7: pulling e^-7 out of e^-t leaves an exponent of
  // magnitude < 2, so its rounding error is not amplified.
  constexpr double kSqrt2PiExpM7 = 0x1.2b99036ace7c1p-9;
  double a = 0.0;
  for (int i = 8; i >= 1; --i) a += p[i] / (z + i);
  a += p[0];
  double t = z + 7.5;
  return kSqrt2PiExpM7 * a * det_exp((z + 0.5) * (det_log(t) - 1.0));
}

}  // namespace

double det_exp(double x) {
  if (x != x) return x + x;
  if (x > 709.782712893384) return kInf;
  if (x < -745.1332191019412) return 0.0;
  double k = std::floor(x * kInvLn2 + 0.5);
  // hi is exact (Sterbenz); keeping lo separate recovers the rounding of r.
  double hi = x - k * kLn2Hi;
  double lo = k * kLn2Lo;
  double r = hi - lo;
  constexpr double P1 = 1.66666666666666019037e-01;
  constexpr double P2 = -2.77777777770155933842e-03;
  constexpr double P3 = 6.61375632143793436117e-05;
  constexpr double P4 = -1.65339022054652515390e-06;
  constexpr double P5 = 4.13813679705723846039e-08;
  double z = r * r;
  // c approximates r*(e^r + 1)/(e^r - 1) - 2 so e^r = 1 + 2r/(2 - c').
  double c = r - z * (P1 + z * (P2 + z * (P3 + z * (P4 + z * P5))));
  double y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
  return std::ldexp(y, static_cast<int>(k));
}

double det_expm1_over_x(double x) {
  if (x == kInf) return kInf;
  if (std::fabs(x) < 0.5) {
    // sum x^k / (k+1)!; the k = 17 term is below 2^-53 relative for |x| < 0.5.
    constexpr double c[17] = {1.0,
                              0.5,
                              0.16666666666666666,
                              0.041666666666666664,
                              0.008333333333333333,
                              0.001388888888888889,
                              0.0001984126984126984,
                              2.48015873015873e-05,
                              2.7557319223985893e-06,
                              2.755731922398589e-07,
                              2.505210838544172e-08,
                              2.08767569878681e-09,
                              1.6059043836821613e-10,
                              1.1470745597729725e-11,
                              7.647163731819816e-13,
                              4.779477332387385e-14,
                              2.8114572543455206e-15};
    double s = c[16];
    for (int k = 15; k >= 0; --k) s = s * x + c[k];
    return s;
  }
  return (det_exp(x) - 1.0) / x;
}

double det_log(double x) {
  if (x != x || x < 0.0) return kNaN;
  if (x == 0.0) return -kInf;
  if (x == kInf) return x;
  int e = 0;
  double m = std::frexp(x, &e);
  if (m < 0x1.6a09e667f3bcdp-1) {  // sqrt(1/2)
    m *= 2.0;
    e -= 1;
  }
  // log(m) = 2 atanh(s), s = f / (2 + f); R carries the s^3, s^5, ... terms.
  double f = m - 1.0;  // exact
  constexpr double Lg1 = 6.666666666666735130e-01;
  constexpr double Lg2 = 3.999999999940941908e-01;
  constexpr double Lg3 = 2.857142874366239149e-01;
  constexpr double Lg4 = 2.222219843214978396e-01;
  constexpr double Lg5 = 1.818357216161805012e-01;
  constexpr double Lg6 = 1.531383769920937332e-01;
  constexpr double Lg7 = 1.479819860511658591e-01;
  double hfsq = 0.5 * f * f;
  double s = f / (2.0 + f);
  double z = s * s;
  double w = z * z;
  double t1 = w * (Lg2 + w * (Lg4 + w * Lg6));
  double t2 = z * (Lg1 + w * (Lg3 + w * (Lg5 + w * Lg7)));
  double dk = e;
  // f - hfsq is the leading part; folding corrections in this order keeps
  // the big terms exact until the last additions.
  return dk * kLn2Hi - ((hfsq - (s * (hfsq + t1 + t2) + dk * kLn2Lo)) - f);
}

double det_pow(double x, double y) {
  if (y == 0.0 || x == 1.0) return 1.0;
  if (x != x || y != y || x < 0.0) return kNaN;
  if (x == 0.0) return y > 0.0 ? 0.0 : kInf;
  return det_exp(y * det_log(x));
}

void det_sincos(double x, double* s, double* c) {
  if (x != x || std::fabs(x) == kInf) {
    *s = *c = kNaN;
    return;
  }
  double y0, y1;
  int q = reduce_pio2(x, &y0, &y1);
  double ks = kernel_sin(y0, y1);
  double kc = kernel_cos(y0, y1);
  switch (q) {
    case 0: *s = ks; *c = kc; break;
    case 1: *s = kc; *c = -ks; break;
    case 2: *s = -ks; *c = -kc; break;
    default: *s = -kc; *c = ks; break;
  }
}

double det_sin(double x) {
  double s, c;
  det_sincos(x, &s, &c);
  return s;
}

double det_cos(double x) {
  double s, c;
  det_sincos(x, &s, &c);
  return c;
}

double det_atan(double x) {
  if (x != x) return x;
  double a = std::fabs(x);
  // atan(a) = pi/2 - atan(1/a): the series below then never sees an argument above 1.
  const bool inverted = a > 1.0;
  if (inverted) a = 1.0 / a;
  // atan(a) = 2 atan(a / (1 + sqrt(1 + a^2))), three times: |t| <= tan(pi/32) < 0.0985, where the series'
  // terms fall by t^2 < 0.0097 each.
  double t = a;
  for (int k = 0; k < 3; ++k) t = t / (1.0 + std::sqrt(1.0 + t * t));
  const double t2 = t * t;
  // t - t^3/3 + t^5/5 - ... to t^23 (the next term is below 1e-24 of t).
  double s = 0.0;
  for (int k = 11; k >= 1; --k) s = ((k % 2 ? -1.0 : 1.0) / (2 * k + 1)) + t2 * s;
  double r = 8.0 * (t + t * (t2 * s));
  if (inverted) r = (kPio2_1 - r) + (kPio2_2 + kPio2_3);
  return std::signbit(x) ? -r : r;  // atan(-0) = -0
}

double det_atan2(double y, double x) {
  if (x != x || y != y) return kNaN;
  constexpr double kPi = 2.0 * kPio2_1, kPiLo = 2.0 * (kPio2_2 + kPio2_3);
  const double pi_y = std::signbit(y) ? -kPi : kPi, pi_y_lo = std::signbit(y) ? -kPiLo : kPiLo;
  if (y == 0.0) return std::signbit(x) ? pi_y + pi_y_lo : y;
  if (std::fabs(x) == kInf && std::fabs(y) == kInf) return (x > 0.0 ? 0.25 : 0.75) * (pi_y + pi_y_lo);
  if (std::fabs(y) <= std::fabs(x)) {
    const double a = det_atan(y / x);
    return x > 0.0 ? a : (pi_y + a) + pi_y_lo;
  }
  return (0.5 * pi_y - det_atan(x / y)) + 0.5 * pi_y_lo;
}

double det_acos(double c) {
  if (!(c >= -1.0 && c <= 1.0)) return kNaN;
  return det_atan2(std::sqrt((1.0 - c) * (1.0 + c)), c);
}

double det_gamma(double x) {
  if (!(x > 0.0)) return x == 0.0 ? 1.0 / x : kNaN;
  if (x > 171.62437695630272) return kInf;
  if (x < 1.0) return lanczos(x) / x;
  // Recur down to [1, 2): each y is exact (x - k for integer k), so only the
  // product rounds, ~0.5 ulp per factor.
  double scale = 1.0;
  double y = x;
  while (y >= 2.0) {
    y -= 1.0;
    scale *= y;
  }
  // Integers land on y == 1 and come out as exact factorials (up to 22!).
  return y == 1.0 ? scale : scale * lanczos(y - 1.0);
}

double det_root(double x, int n) {
  if (!(x >= 0.0) || n < 1) return kNaN;
  if (n == 1 || x == 0.0 || x == kInf) return x;
  if (n == 2) return std::sqrt(x);  // sqrt is correctly rounded
  // Split off 2^(n*q) so the Newton powers stay far from overflow/underflow.
  int e = 0;
  double m = std::frexp(x, &e);
  int q = e / n;
  double xs = std::ldexp(m, e - n * q);
  double y = det_pow(xs, 1.0 / n);
  // det_pow is good to ~1e-14, so two Newton steps leave only rounding.
  for (int it = 0; it < 2; ++it) {
    double yn = pow_int(y, n);
    y -= y * ((yn - xs) / yn) / n;
  }
  return std::ldexp(y, q);
}

namespace {

constexpr double kTwoOverSqrtPi = 1.1283791670955126;   // 2 / sqrt(pi)
constexpr double kOneOverSqrtPi = 0.56418958354775628;  // 1 / sqrt(pi)

// e^(-x^2) for |x| < 32, with x^2 split so that its rounding is not magnified by the exponential (at x = 25,
// a rounded x^2 = 625 would carry a relative error of 7e-14): hi has 20 fraction bits, so hi^2 is exact.
double exp_minus_square(double x) {
  const double hi = std::ldexp(std::floor(std::ldexp(x, 20)), -20);
  const double lo = x - hi;
  return det_exp(-hi * hi) * det_exp(-lo * (x + hi));
}

// erf(a) for 0 <= a < 2: the positive series, summed until a term no longer changes the sum.
double erf_series(double a) {
  const double a2 = a * a;
  double term = a, sum = a;
  for (int n = 1; n < 400; ++n) {
    term *= 2.0 * a2 / (2 * n + 1);
    sum += term;
    if (term < sum * 1e-17) break;
  }
  return kTwoOverSqrtPi * exp_minus_square(a) * sum;
}

// erfc(x) for x >= 2: e^(-x^2) / sqrt(pi) / (x + (1/2) / (x + 1 / (x + (3/2) / (x + ...)))), from level 60 up.
double erfc_fraction(double x) {
  if (!(x < 27.3)) return 0.0;  // erfc(27.3) < 2^-1074
  double t = x;
  for (int k = 60; k >= 1; --k) t = x + (0.5 * k) / t;
  return kOneOverSqrtPi * exp_minus_square(x) / t;
}

}  // namespace

double det_erf(double x) {
  if (x != x) return x;
  const double a = std::fabs(x);
  const double r = a < 2.0 ? erf_series(a) : 1.0 - erfc_fraction(a);
  return x < 0 ? -r : r;
}

double det_erfc(double x) {
  if (x != x) return x;
  if (x < 0) return 2.0 - det_erfc(-x);
  return x < 2.0 ? 1.0 - erf_series(x) : erfc_fraction(x);
}

}  // namespace fpk
