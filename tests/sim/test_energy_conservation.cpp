#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "io/scene_file.h"
#include "sim/simulation.h"

namespace fpk {
namespace {

// n = 48: the potential is truncated, not shifted (SPEC section 2), so each pair crossing r_c makes H
// jump by phi(r_c), independent of dt. At n = 12 that is (1/2.11)^12 = 1.3e-4 kT per crossing and hides
// the integrator's error; at n = 48 it is 3e-16 kT.
const char* kCubes27 = R"(
n = 48
kappa = 0
sphere_type = s 1 1 1
body = cube 3 hollow s 27
orientations = random
lattice_spacing = 4.6
ensemble = nvt
seed = 21
)";

// Largest |H(t) - H(0)| per body, in kT, over a fixed simulated time T = steps * dt.
double max_energy_error(double dt, int steps, Integrator integrator, bool constant_pressure = false) {
  Scene sc = parse_scene(kCubes27, "cubes27");
  if (constant_pressure) {
    sc.params.constant_pressure = true;
    sc.params.pressure = 0.05;
    sc.params.tau_p = 2.0;
  }
  sc.params.dt = dt;
  sc.params.compute_energy = true;
  sc.params.integrator = integrator;
  Simulation sim(sc.system, sc.params);
  const double h0 = sim.observables().extended_energy;
  double worst = 0.0;
  for (int s = 0; s < steps; ++s) {
    sim.step();
    worst = std::max(worst, std::fabs(sim.observables().extended_energy - h0));
  }
  return worst / sc.system.bodies.size();
}

// With kappa = 0 and fixed volume there is no thermostat: H = K + U is conserved up to the
// O(dt^2) error of the symplectic scheme, so halving dt must cut the error about fourfold.
TEST(EnergyConservation, NoSquishVerletErrorShrinksAsDtSquared) {
  const double e1 = max_energy_error(0.002, 10000, Integrator::NoSquishVerlet);
  const double e2 = max_energy_error(0.001, 20000, Integrator::NoSquishVerlet);
  std::printf("27 cubes, kappa = 0, 20 time units: max |H - H0| per body = %.3e kT (dt 0.002), %.3e kT (dt 0.001), ratio %.2f\n",
              e1, e2, e1 / e2);
  // Stated bound at dt = 0.002 (10^4 steps): 3e-4 kT per body (measured 1.0e-4).
  EXPECT_LT(e1, 3e-4);
  EXPECT_GT(e1 / e2, 3.0);
  EXPECT_LT(e1 / e2, 5.0);
}

// At constant pressure with kappa = 0 the extended H = K + U + p_eq V + (3N/2) kT tau_p^2 eta^2 is
// conserved by the exact equations (with the -eta P term), so the same dt^2 law must hold.
TEST(EnergyConservation, ConstantPressureExtendedEnergyShrinksAsDtSquared) {
  const double e1 = max_energy_error(0.002, 10000, Integrator::NoSquishVerlet, true);
  const double e2 = max_energy_error(0.001, 20000, Integrator::NoSquishVerlet, true);
  std::printf("27 cubes, kappa = 0, constant pressure, 20 time units: max |H - H0| per body = %.3e kT (dt 0.002), "
              "%.3e kT (dt 0.001), ratio %.2f\n", e1, e2, e1 / e2);
  EXPECT_LT(e1, 3e-4);
  EXPECT_GT(e1 / e2, 3.0);
  EXPECT_LT(e1 / e2, 5.0);
}

}  // namespace
}  // namespace fpk
