// 64-bit hash for pinning simulation states in golden tests and checkpoints.
// Input is consumed as 64-bit words (never as raw memory of structs), so the
// value is the same on every platform and byte order.
//
// Algorithm (a change to any of it changes every pinned value):
//   h = kSeed, n = 0
//   per word w:  h = mix64(h ^ w) * kMul;  n += 1
//   value()   =  mix64(h + n)
//   add_bytes(p, len): word len, then the bytes packed little-endian 8 per word,
//   the last word zero-padded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace fpk {

// splitmix64 finaliser: a bijection with full avalanche.
inline constexpr uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class StateHasher {
 public:
  void add_u64(uint64_t w) {
    h_ = mix64(h_ ^ w) * kMul;
    ++n_;
  }
  void add_i64(int64_t v) { add_u64(static_cast<uint64_t>(v)); }
  // Bit pattern, not value: +0.0 / -0.0 and distinct NaN payloads hash
  // differently, so a state that changed at the bit level is always caught.
  void add_double(double d) {
    uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    add_u64(bits);
  }
  // The length word keeps ("ab","c") and ("a","bc") apart despite the padding.
  void add_bytes(const void* data, size_t len) {
    const auto* p = static_cast<const unsigned char*>(data);
    add_u64(static_cast<uint64_t>(len));
    for (size_t i = 0; i < len; i += 8) {
      uint64_t w = 0;
      for (size_t k = 0; k < 8 && i + k < len; ++k) w |= static_cast<uint64_t>(p[i + k]) << (8 * k);
      add_u64(w);
    }
  }
  // Folding in the word count keeps sequences apart even if h ever hits a
  // state that a run of equal words maps to itself.
  uint64_t value() const { return mix64(h_ + n_); }

 private:
  static constexpr uint64_t kSeed = 0x6a09e667f3bcc908ULL;  // frac(sqrt 2)
  static constexpr uint64_t kMul = 0x9e3779b97f4a7c15ULL;   // odd, so a bijection
  uint64_t h_ = kSeed;
  uint64_t n_ = 0;
};

inline std::string hex64(uint64_t v) {
  static const char digits[] = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[static_cast<size_t>(i)] = digits[v & 0xf];
  return s;
}

}  // namespace fpk
