#include "peak_memory.h"

#include <cstdio>
#include <cstring>

namespace bench {

uint64_t peak_resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  char line[256];
  unsigned long long kib = 0;
  while (std::fgets(line, sizeof line, f)) {
    // "VmHWM:     12345 kB": the high-water mark of the resident set, in KiB.
    if (std::strncmp(line, "VmHWM:", 6) == 0) {
      if (std::sscanf(line + 6, "%llu", &kib) != 1) kib = 0;
      break;
    }
  }
  std::fclose(f);
  return static_cast<uint64_t>(kib) * 1024u;
}

}  // namespace bench
