// The fixed-point bound (math/fixed_point.h): with at most D list neighbours per sphere, 63 heavy pairs of at
// most 2^56 and D pairs at most the heavy threshold cannot wrap a 64-bit per-sphere sum, for any D the list
// accepts; and the threshold is 2^17 F0 for every list of one size's fluid.
#include <gtest/gtest.h>

#include <cstdint>

#include "math/fixed_point.h"

namespace fpk {
namespace {

TEST(FixedPoint, NoPerSphereSumCanWrapForAnyAcceptedNeighbourCount) {
  const FixedPointScale s = FixedPointScale::make(1.3, 0.7);
  const int128 limit = static_cast<int128>(1) << 63;
  const int128 heavy_pairs = static_cast<int128>(kMaxHeavyPairsPerStep - 1) << 56;
  double previous = s.heavy_pair_force;
  for (uint32_t d : {0u, 1u, 8191u, 8192u, 8193u, 8800u, 20000u, 100003u, kMaxNeighboursPerSphere}) {
    const double h = heavy_pair_force_for(s, d);
    const int128 h_fixed = to_fixed(h, s.force_to_fixed);  // the largest non-heavy pair in fixed units
    EXPECT_LT(heavy_pairs + static_cast<int128>(d) * h_fixed, limit) << "D = " << d;
    EXPECT_LE(h, previous) << "D = " << d;
    previous = h;
  }
  EXPECT_EQ(heavy_pair_force_for(s, kBoundedDegree), 131072.0 * s.force_unit);
  EXPECT_DOUBLE_EQ(heavy_pair_force_for(s, kMaxNeighboursPerSphere), 4096.0 * s.force_unit);
}

}  // namespace
}  // namespace fpk
