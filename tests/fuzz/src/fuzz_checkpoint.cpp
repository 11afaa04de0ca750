// Fuzz target: fpk::Simulation::load_checkpoint on arbitrary bytes (it reads a path, so the bytes go to a
// scratch file). Any fpk::Error is an accepted answer; anything else is a bug.
//
// Each input is tried twice: as given (the container checks: magic, version, length, checksum), and
// "repaired": the same bytes with the magic, version, length and checksum fields rewritten to be valid,
// so that mutations reach the payload parser and Simulation's validation behind the checksum. A
// checkpoint that loads is then run for one step, which must also succeed or throw fpk::Error.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "io/hash.h"
#include "math/error.h"
#include "sim/simulation.h"

namespace {

constexpr size_t kHeader = 20, kChecksum = 8;
constexpr char kMagic[8] = {'F', 'P', 'K', 'C', 'K', 'P', 'T', '1'};
constexpr uint32_t kVersion = 1;

void put_le(unsigned char* p, uint64_t v, size_t len) {
  for (size_t i = 0; i < len; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}

void load_and_step(const std::string& path) {
  FPK_FUZZ_GUARD("checkpoint", {
    std::unique_ptr<fpk::Simulation> sim = fpk::Simulation::load_checkpoint(path, 1);
    (void)sim->state_hash();
    sim->step();
    (void)sim->observables();
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = fpk_fuzz::scratch_path(".ckpt");
  fpk_fuzz::write_file(path, data, size);
  load_and_step(path);

  if (size >= kHeader + kChecksum) {
    std::vector<unsigned char> fixed(data, data + size);
    std::memcpy(fixed.data(), kMagic, 8);
    put_le(fixed.data() + 8, kVersion, 4);
    put_le(fixed.data() + 12, size - kHeader - kChecksum, 8);
    fpk::StateHasher h;
    h.add_bytes(fixed.data(), size - kChecksum);
    put_le(fixed.data() + size - kChecksum, h.value(), 8);
    if (std::memcmp(fixed.data(), data, size) != 0) {
      fpk_fuzz::write_file(path, fixed.data(), size);
      load_and_step(path);
    }
  }
  return 0;
}
