// How the process's allocator treats the large arrays (lists, force buffers, state) of a big run.
//
// glibc serves an allocation above its mmap threshold (128 KiB to start) with its own mapping, returned to
// the system when freed, but it raises the threshold to the size of each such block that is freed (up to
// 32 MiB). After the first list piece or force buffer of a 10^6-sphere run is freed, blocks of that size
// come from the heap instead, where freed space is kept and fragments: at 10^6 spheres on two threads the
// peak was 224 B/sphere with the default and 188 with the threshold held at 1 MiB (fillerpack_bench
// spheres1M.scene --threads 2, MALLOC_MMAP_THRESHOLD_=1048576, 2026-12-21, AMD EPYC family 25).
//
// A process-wide setting: the library never calls this itself (a host that embeds it owns its allocator);
// fillerpack's own programs call it first thing in main(). Changes no result.
#pragma once

namespace fpk {

// Holds glibc's mmap threshold at 1 MiB (no dynamic raise); no effect elsewhere, or where the environment sets
// MALLOC_MMAP_THRESHOLD_ (the user's choice wins). Returns whether it changed the setting.
bool keep_large_blocks_mapped();

}  // namespace fpk
