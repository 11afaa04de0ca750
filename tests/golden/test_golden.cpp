#include <gtest/gtest.h>

#include <string>

#include "golden/golden_scenes.h"

namespace fpk {
namespace {

// A golden hash changes only in a commit that says why; regenerate with
//   ./build/tests/fpk_golden --regenerate tests/golden
TEST(Golden, StateHashAfterItsStepsMatchesThePinnedValue) {
  for (const test::GoldenScene& g : test::golden_scenes()) {
    const std::string file = std::string(FPK_GOLDEN_DIR) + "/" + g.name + ".hash";
    const std::string pinned = test::pinned_hash(FPK_GOLDEN_DIR, g.name);
    ASSERT_FALSE(pinned.empty()) << "missing golden file " << file;
    EXPECT_EQ(test::golden_hash(g), pinned) << "scene " << g.name << " (golden file " << file << ")";
  }
}

}  // namespace
}  // namespace fpk
