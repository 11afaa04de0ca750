// What a simulation reports of its state at one step (sim/simulation.h, Simulation::observables), in internal
// units; the outputs (io/thermo_csv.h) convert it.
#pragma once

#include <cstdint>

namespace fpk {

struct Observables {
  uint64_t step = 0;
  double time = 0.0;
  double box = 0.0;
  double volume = 0.0;
  double packing_fraction = 0.0;  // sum of particle volumes / V; NaN if a template has no volume
  double temperature_trans = 0.0; // sum P^2/M / (3 N - 3)
  double temperature_rot = 0.0;   // sum L . omega / (rotational degrees of freedom); NaN if none
  double pressure = 0.0;          // p(t) of SPEC section 4
  double p_star = 0.0;            // beta p(t) sum_k x_k s_k (SPEC section 3); NaN if a size volume is unknown
  double kinetic = 0.0;           // translational + rotational kinetic energy
  double potential = 0.0;         // NaN unless Params::compute_energy
  double virial = 0.0;
  double eta = 0.0;
  double extended_energy = 0.0;   // H = K + U + p_eq V + (3N/2) kT tau_p^2 eta^2 (constant pressure)
};

}  // namespace fpk
