// Fixed-point representation of forces, virial and energy (SPEC section 5).
//
// Each pair's force is converted once to 64-bit integers with the scale
//   force_to_fixed = 2^32 / F0,   F0 = k_B T / l_min,
// where l_min is the smallest contact length sigma (beta eps)^(1/n) of the scene:
// F0 is the natural force unit, so the resolution is 2^-32 F0 (2.3e-10 F0) in any
// unit system. A pair force must stay below 2^24 F0 (1.7e7 F0), so one pair is
// below 2^56 in fixed units. Integer sums are exact and associative, so the thread
// count and visiting order cannot change a bit of the result.
//
// Why the per-sphere sums cannot wrap: with at most D list neighbours per sphere, a
// pair counts as "heavy" above H = 2^62 / max(D, 8192) in fixed units (2^17 F0 for the
// D <= 8192 of any fluid of one size; a large sphere among spheres 20x smaller has
// ~9000). Fewer than 64 heavy pairs per step bound every per-sphere sum below
// 63*2^56 + D*H <= 2^62 - 2^56 + 2^62 < 2^63. Exceeding the heavy-pair count stops the
// run with an error naming the step; D may not exceed kMaxNeighboursPerSphere, where H
// is 2^12 F0, still far above the forces of any state that is not overlapping.
//
// The pair virial and the energy use the scale 2^32 / k_B T, at most 2^30 k_B T per
// pair, summed in 128-bit integers.
#pragma once

#include <cstdint>

namespace fpk {

using int128 = __int128;

struct FixedPointScale {
  double force_unit = 1.0;      // F0
  double force_to_fixed = 0.0;  // 2^32 / F0
  double fixed_to_force = 0.0;  // F0 / 2^32
  double max_pair_force = 0.0;  // 2^24 F0
  double heavy_pair_force = 0.0;  // 2^17 F0: H for D <= kBoundedDegree (heavy_pair_force_for() otherwise)
  double energy_to_fixed = 0.0;   // 2^32 / kT
  double fixed_to_energy = 0.0;
  double max_pair_energy = 0.0;   // 2^30 kT

  static FixedPointScale make(double kT, double l_min) {
    constexpr double two32 = 4294967296.0;
    FixedPointScale s;
    s.force_unit = kT / l_min;
    s.force_to_fixed = two32 / s.force_unit;
    s.fixed_to_force = s.force_unit / two32;
    s.max_pair_force = 16777216.0 * s.force_unit;
    s.heavy_pair_force = 131072.0 * s.force_unit;
    s.energy_to_fixed = two32 / kT;
    s.fixed_to_energy = kT / two32;
    s.max_pair_energy = 1073741824.0 * kT;
    return s;
  }
};

constexpr int kMaxHeavyPairsPerStep = 64;
// Up to kBoundedDegree list neighbours per sphere, H is 2^17 F0; above it H falls as 1 / D.
constexpr uint32_t kBoundedDegree = 8192;
constexpr uint32_t kMaxNeighboursPerSphere = 262144;  // 2^18: H = 2^12 F0

// H in force units for a list whose spheres have at most max_degree neighbours.
inline double heavy_pair_force_for(const FixedPointScale& s, uint32_t max_degree) {
  return max_degree <= kBoundedDegree ? s.heavy_pair_force
                                      : s.heavy_pair_force * (static_cast<double>(kBoundedDegree) / max_degree);
}

// Truncation toward zero: exact, and the same on every IEEE platform.
inline int64_t to_fixed(double x, double scale) { return static_cast<int64_t>(x * scale); }

}  // namespace fpk
