// The AVX2 pair kernel converts with math/split_conversions.h instead of static_cast: the two must agree on
// every value the kernel can meet (forces below 2^56, virials and energies below 2^62 in fixed point, either
// sign), and on the Philox words for the noise.
#include "math/split_conversions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

namespace fpk {
namespace {

TEST(SplitConversions, TruncationMatchesTheCastAtTheEdges) {
  const double edges[] = {0.0, -0.0, 0.25, -0.25, 0.5, -0.5, 0.999999999, -0.999999999, 1.0, -1.0, 1.5, -1.5,
                          0x1p31 - 0.5, 0x1p31, -0x1p31, 0x1p32 - 1.0, 0x1p32 - 0.5, 0x1p32, 0x1p32 + 1.0,
                          -0x1p32 + 1.0, -0x1p32, -0x1p32 - 1.0, 0x1p51 + 0.5, 0x1p52 - 0.5, 0x1p52, 0x1p53 + 2.0,
                          -0x1p53 - 2.0, 0x1p56, -0x1p56, 0x1p62, -0x1p62, 0x1p63 - 1024.0, -0x1p63};
  for (double x : edges) EXPECT_EQ(trunc_to_int64_split(x), static_cast<int64_t>(x)) << x;
}

TEST(SplitConversions, TruncationMatchesTheCastOverEveryMagnitude) {
  std::mt19937_64 rng(7);
  for (int e = -4; e < 63; ++e)
    for (int k = 0; k < 2000; ++k) {
      // A random mantissa at scale 2^e, either sign: integers, halves and fractions alike.
      const double m = 1.0 + static_cast<double>(rng() >> 11) * 0x1p-53;
      const double x = std::ldexp(m, e) * ((rng() & 1) ? -1.0 : 1.0);
      if (!(std::fabs(x) < 0x1p63)) continue;
      ASSERT_EQ(trunc_to_int64_split(x), static_cast<int64_t>(x)) << x;
    }
}

TEST(SplitConversions, PhiloxWordsGiveTheSameSignedOddDouble) {
  const uint32_t edges[] = {0u, 1u, 2047u, 2048u, 0x7FFFFFFFu, 0x80000000u, 0x80000001u, 0xFFFFF800u, 0xFFFFFFFFu};
  for (uint32_t c0 : edges)
    for (uint32_t c1 : edges) {
      const double split = signed_odd_split(c0, c1), direct = signed_odd_direct(c0, c1);
      EXPECT_EQ(std::memcmp(&split, &direct, sizeof split), 0) << c0 << " " << c1;
    }
  std::mt19937 rng(11);
  for (int k = 0; k < 1000000; ++k) {
    const uint32_t c0 = rng(), c1 = rng();
    ASSERT_EQ(signed_odd_split(c0, c1), signed_odd_direct(c0, c1)) << c0 << " " << c1;
  }
  // The extremes are +-(2^53 - 1): odd, inside the doubles' exact integers.
  EXPECT_EQ(signed_odd_direct(0xFFFFFFFFu, 0xFFFFFFFFu), 0x1p53 - 1.0);
  EXPECT_EQ(signed_odd_direct(0u, 0u), -0x1p53 + 1.0);
}

}  // namespace
}  // namespace fpk
