#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "analysis/block_average.h"
#include "io/scene_file.h"
#include "sim/simulation.h"

namespace fpk {
namespace {

struct Series {
  std::vector<double> t_trans, t_rot, pressure, volume;
};

Series sample(Simulation& sim, int equilibrate, int production, int every) {
  sim.run(equilibrate);
  Series s;
  for (int k = 0; k < production / every; ++k) {
    sim.run(every);
    const Observables o = sim.observables();
    s.t_trans.push_back(o.temperature_trans);
    s.t_rot.push_back(o.temperature_rot);
    s.pressure.push_back(o.pressure);
    s.volume.push_back(o.volume);
  }
  return s;
}

// Statistical test. The DPD pair forces are the only thermostat (SPEC section 2); at constant
// volume both the translational and the rotational temperature of a cube fluid must come out
// at T_eq within 2%, with a block-average error bar small enough for that to mean something.
// The cubes have 2 spheres per edge (8 spheres): light bodies thermalise fast and many bodies give
// small fluctuations, so 2% is resolved in seconds.
TEST(Thermostat, CubeFluidTranslationalAndRotationalTemperaturesMatchTeq) {
  Scene sc = parse_scene(R"(
n = 12
kappa = 4.5
dt = 0.005
sphere_type = s 1 1 1
body = cube 2 hollow s 512
orientations = random
lattice_spacing = 2.92
ensemble = nvt
seed = 31
)", "cube fluid");
  sc.params.threads = 2;
  Simulation sim(sc.system, sc.params);
  const Series s = sample(sim, 4000, 24000, 5);
  const MeanError tt = block_average(s.t_trans, 10), tr = block_average(s.t_rot, 10);
  std::printf("512 8-sphere cubes, xi = %.3f, dt = 0.005: T_trans = %.4f +- %.4f kT, T_rot = %.4f +- %.4f kT (T_eq = 1)\n",
              sim.observables().packing_fraction, tt.mean, tt.error, tr.mean, tr.error);
  EXPECT_NEAR(tt.mean, 1.0, 0.02) << "statistical test: T_trans = " << tt.mean << " +- " << tt.error;
  EXPECT_NEAR(tr.mean, 1.0, 0.02) << "statistical test: T_rot = " << tr.mean << " +- " << tr.error;
  EXPECT_LT(tt.error, 0.01);
  EXPECT_LT(tr.error, 0.01);
}

// Statistical test. At constant pressure the barostat drives the mean of p(t) to p_eq.
TEST(Barostat, MeanPressureMatchesTarget) {
  Scene sc = parse_scene(R"(
n = 12
kappa = 4.5
dt = 0.005
sphere_type = s 1 1 1
body = cube 3 hollow s 64
orientations = random
lattice_spacing = 4.6
ensemble = npt
p_star = 5
tau_p = 2
seed = 32
)", "cube npt");
  sc.params.threads = 2;
  Simulation sim(sc.system, sc.params);
  const Series s = sample(sim, 10000, 40000, 5);
  const MeanError p = block_average(s.pressure, 20), v = block_average(s.volume, 20);
  const double target = sim.params().pressure;
  std::printf("64 cubes at p* = 5: <p> = %.5f +- %.5f kT/sigma^3 (p_eq = %.5f), <V> = %.1f +- %.1f sigma^3\n", p.mean,
              p.error, target, v.mean, v.error);
  EXPECT_NEAR(p.mean, target, 3.0 * p.error) << "statistical test (3 error bars)";
  EXPECT_LT(p.error, 0.05 * target);
}

}  // namespace
}  // namespace fpk
