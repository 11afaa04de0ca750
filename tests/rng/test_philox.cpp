#include "rng/philox.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace fpk {
namespace {

using Ctr = std::array<uint32_t, 4>;
using Key = std::array<uint32_t, 2>;

// Known-answer vectors from Random123's kat_vectors.
TEST(Philox, KnownAnswerZero) {
  EXPECT_EQ(philox4x32_10(Ctr{0, 0, 0, 0}, Key{0, 0}),
            (Ctr{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}));
}

TEST(Philox, KnownAnswerOnes) {
  EXPECT_EQ(philox4x32_10(Ctr{0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff},
                          Key{0xffffffff, 0xffffffff}),
            (Ctr{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}));
}

TEST(Philox, KnownAnswerPi) {
  const Philox4x32 s{{0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}, {0xa4093822, 0x299f31d0}};
  const Ctr expected{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1};
  EXPECT_EQ(philox4x32_10(s.ctr, s.key), expected);
  EXPECT_EQ(philox4x32_10(s), expected);
}

// A word type like the pair kernel's vector lanes: a word in the low 32 bits of 64, whose high bits the round
// may fill with garbage; only mul_hi_lo reads a word, and it reads the low 32 bits.
struct WideWord {
  uint64_t v;
  WideWord() = default;
  explicit WideWord(uint32_t w) : v(w | 0xA5A5000000000000ull) {}
  static WideWord of(uint64_t bits) {
    WideWord w;
    w.v = bits;
    return w;
  }
};
WideWord operator^(WideWord a, WideWord b) { return WideWord::of(a.v ^ b.v); }
WideWord operator+(WideWord a, WideWord b) { return WideWord::of(a.v + b.v); }
PhiloxProduct<WideWord> mul_hi_lo(uint32_t m, WideWord c) {
  const uint64_t p = uint64_t{m} * static_cast<uint32_t>(c.v);
  return {WideWord::of(p >> 32 | 0x5A5A000000000000ull), WideWord::of(p)};
}
uint32_t low(WideWord w) { return static_cast<uint32_t>(w.v); }

// The rounds written once serve every word type, and interleaving counters changes none of them.
TEST(Philox, RoundsOnOtherWordTypesAndInterleavedCountersGiveTheSameWords) {
  for (uint32_t i = 0; i < 200; ++i) {
    const Ctr ca{i, i * 2654435761u, ~i, i ^ 0x9E3779B9u}, cb{~i, i * 40503u, i, 7u};
    const Key key{i * 0x85EBCA6Bu, i + 1u};
    PhiloxCounter<WideWord> a{WideWord(ca[0]), WideWord(ca[1]), WideWord(ca[2]), WideWord(ca[3])};
    PhiloxCounter<WideWord> b{WideWord(cb[0]), WideWord(cb[1]), WideWord(cb[2]), WideWord(cb[3])};
    philox4x32_10_rounds(WideWord(key[0]), WideWord(key[1]), a, b);
    EXPECT_EQ((Ctr{low(a.c0), low(a.c1), low(a.c2), low(a.c3)}), philox4x32_10(ca, key)) << i;
    EXPECT_EQ((Ctr{low(b.c0), low(b.c1), low(b.c2), low(b.c3)}), philox4x32_10(cb, key)) << i;
  }
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Philox, PairNoiseSymmetric) {
  for (uint32_t i = 0; i < 2000; ++i) {
    const uint32_t a = i * 2654435761u, b = i * 40503u + 17u;
    const uint64_t step = uint64_t{i} * 0x100000001ull;
    EXPECT_TRUE(same_bits(pair_noise(42, step, a, b), pair_noise(42, step, b, a))) << i;
  }
}

// Statistical test: with a correct generator each check fails with
// probability ~6e-7; the inputs are fixed, so the outcome is reproducible.
TEST(Philox, PairNoiseMomentsStatistical) {
  const int n = 1000000;
  const double bound = std::sqrt(3.0);
  double s1 = 0.0, s2 = 0.0;
  std::vector<double> draws(n);
  for (int i = 0; i < n; ++i) {
    const uint64_t step = static_cast<uint64_t>(i >> 10);
    const uint32_t a = static_cast<uint32_t>(i & 1023);
    const uint32_t b = a + 1u + static_cast<uint32_t>((i * 7919u) % 5000u);
    const double t = pair_noise(12345, step, a, b);
    ASSERT_LE(std::fabs(t), bound) << "draw " << i;
    draws[i] = t;
    s1 += t;
  }
  const double mean = s1 / n;
  double m4 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double d = draws[i] - mean;
    s2 += d * d;
    m4 += d * d * d * d;
  }
  const double var = s2 / (n - 1);
  m4 /= n;
  const double se_mean = std::sqrt(var / n);
  const double se_var = std::sqrt((m4 - var * var) / n);
  EXPECT_LT(std::fabs(mean), 5.0 * se_mean)
      << "statistical test: mean " << mean << ", bound +-" << 5.0 * se_mean;
  EXPECT_LT(std::fabs(var - 1.0), 5.0 * se_var)
      << "statistical test: variance " << var << ", bound 1 +- " << 5.0 * se_var;
}

TEST(Philox, PairNoiseExtremesStayInside) {
  // theta = +-sqrt(3) would need u = 0 or 1, which the construction excludes.
  const double bound = std::sqrt(3.0);
  for (uint64_t seed = 0; seed < 4; ++seed)
    for (uint32_t a = 0; a < 50000; ++a) {
      const double t = pair_noise(seed, 0, a, a + 1);
      ASSERT_LT(std::fabs(t), bound);
      ASSERT_FALSE(std::isnan(t));
    }
}

TEST(Philox, DifferentSeedsDiffer) {
  // Seeds differing only in the low word, only in the high word, and by one.
  const uint64_t seeds[] = {1, 2, 1 + (uint64_t{1} << 32), 0xdeadbeefcafef00dull};
  for (int x = 0; x < 4; ++x)
    for (int y = x + 1; y < 4; ++y) {
      int equal = 0;
      for (uint32_t i = 0; i < 1000; ++i)
        equal += same_bits(pair_noise(seeds[x], i, i, i + 3), pair_noise(seeds[y], i, i, i + 3));
      EXPECT_EQ(equal, 0) << "seeds " << seeds[x] << " and " << seeds[y];
    }
  // The step's high word and the ids must also reach the output.
  EXPECT_FALSE(same_bits(pair_noise(1, 5, 1, 2), pair_noise(1, 5 + (uint64_t{1} << 32), 1, 2)));
  EXPECT_FALSE(same_bits(pair_noise(1, 5, 1, 2), pair_noise(1, 5, 1, 3)));
}

}  // namespace
}  // namespace fpk
