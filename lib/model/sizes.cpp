#include "model/sizes.h"

#include "math/det_math.h"

namespace fpk {

namespace {
constexpr double kEulerGamma = 0.57721566490153286061;
}

double contact_length(double sigma, double epsilon, int n, double kT) { return sigma * det_root(epsilon / kT, n); }

double bh_diameter(double sigma, double epsilon, int n, double kT) {
  return contact_length(sigma, epsilon, n, kT) * det_gamma(1.0 - 1.0 / n);
}

double bh_diameter_paper(double sigma, double epsilon, int n, double kT) {
  return contact_length(sigma, epsilon, n, kT) * (1.0 + kEulerGamma / n);
}

}  // namespace fpk
