// A filler's particle size distribution (PSD) as a datasheet gives it: the volume-weighted cumulative
// distribution Q3(d), the volume fraction of the powder in particles finer than d. Laser diffraction (ISO 13320)
// and sieving report volume (or mass, the same at one density) distributions, so that is what every form
// here describes; the number distribution follows from it (a particle of size d holds volume ~ d^3).
//
// The size d is the diameter of the sphere of the same volume as the particle (the equivalent-volume
// diameter) unless the scene says otherwise (docs/scene-format.md, "Size distributions"). Sizes are in the
// internal length unit.
//
// Everything here is built from det_math (no platform libm), since the sizes a distribution gives become
// the diameters of a trajectory.
#pragma once

#include <string>
#include <vector>

namespace fpk {

class SizeDistribution {
 public:
  enum class Form {
    LogNormal,     // ln d normal: median d50 and geometric standard deviation gsd = e^sigma_ln
    RosinRammler,  // Q3 = 1 - exp(-(d / d')^n): characteristic size d' (63.2 % finer) and spread n
    PowerLaw,      // modified Andreasen / Gates-Gaudin-Schuhmann: Q3 = (d^q - d_min^q) / (d_max^q - d_min^q)
    Table,         // size bins: edges and the volume percent in each, log-uniform inside a bin
  };

  // Each throws fpk::Error naming the offending value.
  static SizeDistribution log_normal(double median, double geometric_sd);
  static SizeDistribution rosin_rammler(double characteristic_size, double spread);
  static SizeDistribution power_law(double d_min, double d_max, double exponent);
  // edges: n + 1 strictly increasing positive sizes; percent: n bin contents (volume or mass percent, >= 0),
  // which must sum to 100 within 0.5 (they are scaled to 100 exactly).
  static SizeDistribution table(const std::vector<double>& edges, const std::vector<double>& percent);

  Form form() const { return form_; }
  // Q3(d) in [0, 1], non-decreasing; 0 below the support, 1 above.
  double cdf(double d) const;
  // The size below which the fraction q of the volume lies, 0 < q < 1 (bisection on cdf in ln d, so the
  // same bits everywhere); d10 = quantile(0.1), d50 = quantile(0.5), ...
  double quantile(double q) const;
  // Sizes below and above which the distribution holds less than 1e-16 of the volume (the bounds of a table
  // or a power law).
  double smallest() const { return lo_; }
  double largest() const { return hi_; }
  // One line: the form and its parameters, in the internal length unit times length_factor, named unit.
  std::string describe(double length_factor = 1.0, const std::string& unit = "l") const;

  // The parameters (meaning by form): log-normal median, gsd; Rosin-Rammler d', n; power law d_min, d_max, q.
  double a() const { return a_; }
  double b() const { return b_; }
  double c() const { return c_; }

 private:
  SizeDistribution(Form f, double a, double b, double c) : form_(f), a_(a), b_(b), c_(c) {}
  Form form_;
  double a_ = 0.0, b_ = 0.0, c_ = 0.0;
  double lo_ = 0.0, hi_ = 0.0;
  std::vector<double> log_edges_, cumulative_;  // a table: ln of the edges, Q3 at each edge
};

// A log-normal or Rosin-Rammler distribution through a datasheet's d10, d50 and d90 (least squares in ln d;
// two parameters for three sizes, so a residual is left).
struct QuantileFit {
  SizeDistribution psd;
  // sqrt(mean of (ln d_fit / d_given)^2) over the three sizes: 0.01 means the fit misses them by about 1 %.
  double residual;
  double d10_fit, d50_fit, d90_fit;
};
// form: LogNormal or RosinRammler. Throws fpk::Error unless 0 < d10 < d50 < d90.
QuantileFit fit_quantiles(double d10, double d50, double d90, SizeDistribution::Form form);

}  // namespace fpk
