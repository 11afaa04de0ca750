// The time step a scene is recommended (and gets with 'dt = auto'), from its sphere types alone.
#pragma once

#include "model/params.h"
#include "model/system.h"

namespace fpk {

constexpr double kRecommendedOmegaDt = 0.1;    // omega dt at the contact length
constexpr double kRecommendedDampingDt = 0.1;  // (kappa / mu) dt

// The time step recommended for a scene: the hardest pair of sphere types in use at its contact length
// l_ab = sigma_ab (eps_ab / kT)^(1/n_ab) (where phi = kT, met in every collision), with the reduced mass
// mu_ab of the two spheres (the smallest effective mass a contact between rigid bodies can have):
//   k_ab = n_ab (n_ab + 1) kT / l_ab^2,  omega_ab = sqrt(k_ab / mu_ab),
//   dt = min( kRecommendedOmegaDt / max omega_ab,  kRecommendedDampingDt min mu_ab / kappa ).
// For sigma = eps = kT = m = 1, n = 12, kappa = 4.5 this is 0.1 / sqrt(312) = 0.00566.
// Uses only the types that some body contains (every template's, when s.bodies is empty because a
// simulation holds the bodies in its compact state); throws fpk::Error if the parameters are invalid.
double recommended_dt(const System& system, const Params& params);

}  // namespace fpk
