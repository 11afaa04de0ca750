// Fuzz target: the extended-XYZ trajectory reader (fpk::XyzReader through read_xyz_frames, and
// xyz_prefix_through_step, which --resume uses to cut a trajectory). Any fpk::Error is an accepted
// answer; anything else is a bug. The bytes go to a scratch file, as the reader takes a path.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "io/trajectory_xyz.h"
#include "math/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = fpk_fuzz::scratch_path(".xyz");
  fpk_fuzz::write_file(path, data, size);
  uint64_t total = 0;
  FPK_FUZZ_GUARD("xyz", {
    const std::vector<fpk::XyzFrame> frames = fpk::read_xyz_frames(path);
    for (const fpk::XyzFrame& f : frames) total += f.size();
  });
  FPK_FUZZ_GUARD("xyz", {
    const uint64_t keep = fpk::xyz_prefix_through_step(path, 100);
    if (keep > size) fpk_fuzz::unexpected("xyz", "xyz_prefix_through_step is longer than the file");
  });
  (void)total;
  return 0;
}
