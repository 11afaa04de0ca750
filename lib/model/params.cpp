#include "model/params.h"

namespace fpk {

const char* compression_mode_name(CompressionMode m) {
  switch (m) {
    case CompressionMode::Off: return "off";
    case CompressionMode::Auto: return "auto";
    case CompressionMode::Ramp: return "ramp";
  }
  return "?";
}

bool parse_compression_mode(const std::string& word, CompressionMode& out) {
  for (CompressionMode m : {CompressionMode::Off, CompressionMode::Auto, CompressionMode::Ramp})
    if (word == compression_mode_name(m)) {
      out = m;
      return true;
    }
  return false;
}

int exponent_of(const Params& p, int a, int b) {
  for (const ExponentOverride& o : p.n_overrides)
    if ((o.type_a == a && o.type_b == b) || (o.type_a == b && o.type_b == a)) return o.n;
  return p.n;
}

std::string thread_count_problem(long long threads) {
  if (threads >= 1 && threads <= kMaxThreads) return "";
  return "must be in 1.." + std::to_string(kMaxThreads) + ", got " + std::to_string(threads);
}

}  // namespace fpk
