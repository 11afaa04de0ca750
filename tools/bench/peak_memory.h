// Peak resident memory of this process (Linux: VmHWM in /proc/self/status).
#pragma once

#include <cstdint>

namespace bench {

// Bytes; 0 where the kernel does not report it (then the report says "n/a").
uint64_t peak_resident_bytes();

}  // namespace bench
