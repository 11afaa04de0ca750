// Fuzz target: fpk::parse_scene on arbitrary text. Any fpk::Error is an accepted answer; a crash, hang,
// sanitizer report or any other exception is a bug.
//
// Scenes may legally ask for up to 10^8 bodies of up to 10^6 spheres each (the parser then builds the
// lattice), which is a resource limit, not a parser bug; inputs whose 'body' lines hold an integer of 5
// or more digits are skipped so the fuzzer explores the parser instead of running out of memory. A scene
// that parses is built into a Simulation and stepped once when it has at most 1000 spheres.
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>

#include "fuzz_support.h"
#include "io/scene_file.h"
#include "math/error.h"
#include "sim/simulation.h"

namespace {

bool asks_for_huge_system(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    const size_t eq = line.find('=');
    if (eq == std::string::npos || line.find("body") == std::string::npos) continue;
    size_t run = 0;
    for (size_t i = eq + 1; i < line.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(line[i]);
      if (std::isdigit(c)) {
        if (run > 0 || c != '0') ++run;  // leading zeros do not count
        if (run >= 5) return true;
      } else {
        run = 0;
      }
    }
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (asks_for_huge_system(text)) return 0;
  FPK_FUZZ_GUARD("scene", {
    fpk::Scene s = fpk::parse_scene(text, "fuzz.scene");
    // A scene that parses must give a system that the simulation accepts, or refuses with fpk::Error, and
    // whose first step runs or stops with fpk::Error (small systems only, to keep executions fast).
    if (s.system.sphere_count() <= 1000) {
      s.params.threads = 1;
      fpk::Simulation sim(std::move(s.system), std::move(s.params));
      sim.step();
      (void)sim.observables();
    }
  });
  return 0;
}
