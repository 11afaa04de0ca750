// Checkpoints cross platforms: the file format is little-endian byte by byte (lib/io/binary_file.h), so a
// checkpoint written on x86-64 (tests/golden/hosts_step50.ckpt) resumes here to the golden state hash, and
// what this platform writes at the same step is that file byte for byte, so x86-64 resumes it the same way.
// Cross builds also run the exchange between two binaries (checkpoint_round_trip.py).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

#include "golden/golden_scenes.h"

namespace fpk {
namespace {

std::string pinned_path() { return std::string(FPK_GOLDEN_DIR) + "/" + test::kPortableCheckpoint; }

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(PortableCheckpoint, OneWrittenOnX86ResumesToTheGoldenHash) {
  for (int threads : {1, 2}) {
    std::unique_ptr<Simulation> sim = Simulation::load_checkpoint(pinned_path(), threads);
    ASSERT_EQ(sim->system().step, static_cast<uint64_t>(test::kPortableCheckpointStep));
    sim->run(100 - test::kPortableCheckpointStep);
    EXPECT_EQ(hex64(sim->state_hash()), test::pinned_hash(FPK_GOLDEN_DIR, "hosts_100steps")) << threads << " threads";
  }
}

TEST(PortableCheckpoint, WhatThisPlatformWritesIsTheX86File) {
  char dir[] = "/tmp/fpk_portable_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string path = std::string(dir) + "/hosts.ckpt";
  test::save_portable_checkpoint(path);
  const std::string written = read_bytes(path), pinned = read_bytes(pinned_path());
  ASSERT_FALSE(pinned.empty()) << "missing " << pinned_path();
  EXPECT_EQ(written.size(), pinned.size());
  size_t first = 0;
  while (first < written.size() && first < pinned.size() && written[first] == pinned[first]) ++first;
  EXPECT_EQ(first, pinned.size()) << "the checkpoint differs from " << pinned_path() << " from byte " << first;
  std::remove(path.c_str());
  rmdir(dir);
}

}  // namespace
}  // namespace fpk
