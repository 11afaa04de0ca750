// Sphere sizes from the pair potential (SPEC section 3).
#pragma once

namespace fpk {

// sigma (beta epsilon)^(1/n): where one pair's energy equals k_B T. Default cube spacing a.
double contact_length(double sigma, double epsilon, int n, double kT);

// Barker-Henderson diameter of phi = epsilon (sigma/r)^n, exact:
// d = sigma (beta epsilon)^(1/n) Gamma(1 - 1/n).
double bh_diameter(double sigma, double epsilon, int n, double kT);

// The paper's first-order expansion sigma (beta epsilon)^(1/n) (1 + gamma_E / n); always a little smaller.
double bh_diameter_paper(double sigma, double epsilon, int n, double kT);

}  // namespace fpk
