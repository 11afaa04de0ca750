// Prints, or with --regenerate DIR rewrites, the golden state hashes and the pinned set-up bits
// (setup_bits.txt) of tests/golden.
// A normal test run never rewrites them.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "golden/golden_scenes.h"
#include "golden/golden_setup.h"

int main(int argc, char** argv) {
  const bool regenerate = argc == 3 && !std::strcmp(argv[1], "--regenerate");
  if (argc != 1 && !regenerate) {
    std::fprintf(stderr, "usage: fpk_golden               print the current hashes\n"
                         "       fpk_golden --regenerate DIR   rewrite DIR/<scene>.hash\n");
    return 2;
  }
  for (const fpk::test::GoldenScene& g : fpk::test::golden_scenes()) {
    const std::string h = fpk::test::golden_hash(g);
    std::printf("%-20s %s\n", g.name.c_str(), h.c_str());
    if (regenerate) {
      const std::string path = std::string(argv[2]) + "/" + g.name + ".hash";
      std::ofstream out(path);
      out << h << "\n";
      if (!out) {
        std::fprintf(stderr, "fpk_golden: cannot write %s\n", path.c_str());
        return 1;
      }
    }
  }
  const std::string setup = fpk::test::setup_bits_text(fpk::test::setup_bits(FPK_TEST_DATA_DIR));
  if (!regenerate) {
    std::fputs(setup.c_str(), stdout);
    return 0;
  }
  fpk::test::save_portable_checkpoint(std::string(argv[2]) + "/" + fpk::test::kPortableCheckpoint);
  const std::string path = std::string(argv[2]) + "/setup_bits.txt";
  std::ofstream out(path);
  out << setup;
  if (!out) {
    std::fprintf(stderr, "fpk_golden: cannot write %s\n", path.c_str());
    return 1;
  }
  return 0;
}
