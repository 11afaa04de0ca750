// AVX2 has no compress instruction (AVX-512 has): a loop that keeps the accepted lanes of a 4-lane vector
// moves them to the front with vpermd, whose word indices for each of the 16 masks of accepted lanes are here.
#pragma once

#include <cstdint>

namespace fpk {

struct CompactTable4 {
  // For mask (bit k: lane k accepted): the accepted lanes' 32-bit words in lane order, as 64-bit lanes (pairs
  // of words: w64) and as 32-bit lanes (w32); the rest repeat word 0.
  int32_t w64[16][8], w32[16][8];
  constexpr CompactTable4() : w64(), w32() {
    for (int mask = 0; mask < 16; ++mask) {
      int n = 0;
      for (int lane = 0; lane < 4; ++lane)
        if (mask >> lane & 1) {
          w64[mask][2 * n] = 2 * lane;
          w64[mask][2 * n + 1] = 2 * lane + 1;
          w32[mask][n] = lane;
          ++n;
        }
    }
  }
};

// const at namespace scope: internal linkage, a copy in each kernel translation unit.
constexpr CompactTable4 kCompact4{};

}  // namespace fpk
