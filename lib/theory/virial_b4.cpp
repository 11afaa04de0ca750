#include "theory/virial_b4.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "math/error.h"
#include "rng/philox.h"

namespace fpk {
namespace theory {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Bond lengths drawn from a piecewise-constant density proportional to |f| r^2 at the bin centres.
class BondSampler {
 public:
  BondSampler(const PairPotential& phi, double kT, double r_max, int bins) : dr_(r_max / bins), phi_(phi), kT_(kT) {
    cdf_.assign(bins + 1, 0.0);
    for (int k = 0; k < bins; ++k) {
      const double r = (k + 0.5) * dr_;
      cdf_[k + 1] = cdf_[k] + std::max(mayer_abs(r) * r * r, 1e-300);
    }
    for (double& c : cdf_) c /= cdf_.back();
  }

  double mayer(double r) const {
    const double b = phi_(r) / kT_;
    return b == INFINITY ? -1.0 : -one_minus_exp_neg(b);
  }

  // r from the density and the weight 4 pi r^2 f(r) / q(r) of the bond.
  void draw(double u, double* r, double* weight) const {
    const size_t k = std::min(static_cast<size_t>(std::upper_bound(cdf_.begin(), cdf_.end(), u) - cdf_.begin()) - 1,
                              cdf_.size() - 2);
    const double p = cdf_[k + 1] - cdf_[k];
    *r = (k + (u - cdf_[k]) / p) * dr_;
    const double q = p / dr_;
    *weight = 4.0 * kPi * (*r) * (*r) * mayer(*r) / q;
  }

 private:
  double mayer_abs(double r) const { return std::fabs(mayer(r)); }
  std::vector<double> cdf_;
  double dr_;
  const PairPotential& phi_;
  double kT_;
};

struct Uniforms {
  std::array<uint32_t, 2> key;
  double at(uint64_t sample, uint32_t k) const {
    const std::array<uint32_t, 4> out =
        philox4x32_10({static_cast<uint32_t>(sample), static_cast<uint32_t>(sample >> 32), k, 0x42344u}, key);
    const uint64_t bits = (static_cast<uint64_t>(out[0]) << 21) ^ (out[1] >> 11);
    return (static_cast<double>(bits) + 0.5) * (1.0 / 9007199254740992.0);
  }
};

struct P {
  double x, y, z;
};

double dist(const P& a, const P& b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z)); }

}  // namespace

MonteCarloResult b4_mayer_sampling(const PairPotential& phi, double kT, double r_max, uint64_t samples, uint64_t seed) {
  if (!(r_max > 0) || samples < 100) throw Error("b4_mayer_sampling: need r_max > 0 and at least 100 samples");
  const BondSampler bond(phi, kT, r_max, 20000);
  const Uniforms u{{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32) ^ 0xB4B4B4B4u}};
  double sum = 0.0, sum2 = 0.0;
  for (uint64_t s = 0; s < samples; ++s) {
    P pos[4] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    double w = 1.0;
    for (int b = 0; b < 3; ++b) {
      double r, wb;
      bond.draw(u.at(s, 3 * b), &r, &wb);
      // A uniform direction.
      const double cz = 2.0 * u.at(s, 3 * b + 1) - 1.0, ph = 2.0 * kPi * u.at(s, 3 * b + 2);
      const double sz = std::sqrt(std::max(0.0, 1.0 - cz * cz));
      pos[b + 1] = {pos[b].x + r * sz * std::cos(ph), pos[b].y + r * sz * std::sin(ph), pos[b].z + r * cz};
      w *= wb;
    }
    const double f41 = bond.mayer(dist(pos[3], pos[0]));
    const double f13 = bond.mayer(dist(pos[0], pos[2]));
    const double f24 = bond.mayer(dist(pos[1], pos[3]));
    const double ring = w * f41;
    const double x = -0.125 * (3.0 * ring + 6.0 * ring * f13 + ring * f13 * f24);
    sum += x;
    sum2 += x * x;
  }
  MonteCarloResult r;
  r.samples = samples;
  r.value = sum / samples;
  r.error = std::sqrt(std::max(0.0, sum2 / samples - r.value * r.value) / (samples - 1));
  return r;
}

}  // namespace theory
}  // namespace fpk
