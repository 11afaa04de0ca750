#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "model/initial_config.h"
#include "neighbor/verlet_list.h"

namespace fpk {
namespace {

struct Cloud {
  std::vector<double> x, y, z;
  std::vector<int32_t> body, type;
  SphereCoords coords() const { return {x.data(), y.data(), z.data(), body.data(), type.data(), x.size(), nullptr}; }
};

Cloud random_cloud(size_t n, double box, uint64_t seed) {
  Cloud c;
  for (size_t i = 0; i < n; ++i) {
    // Positions a little outside [0, box) too: the list must wrap them itself.
    c.x.push_back((start_uniform(seed, 7, 3 * i) * 1.2 - 0.1) * box);
    c.y.push_back((start_uniform(seed, 7, 3 * i + 1) * 1.2 - 0.1) * box);
    c.z.push_back((start_uniform(seed, 7, 3 * i + 2) * 1.2 - 0.1) * box);
    c.body.push_back(static_cast<int32_t>(i / 3));  // bodies of three spheres: intra-body pairs excluded
    c.type.push_back(static_cast<int32_t>(i % 2));
  }
  return c;
}

std::set<std::pair<uint32_t, uint32_t>> brute_force(const Cloud& c, double box, const std::vector<double>& cut, double skin) {
  std::set<std::pair<uint32_t, uint32_t>> pairs;
  for (size_t i = 0; i < c.x.size(); ++i)
    for (size_t j = i + 1; j < c.x.size(); ++j) {
      if (c.body[i] == c.body[j]) continue;
      double d2 = 0.0;
      for (const std::vector<double>* v : {&c.x, &c.y, &c.z}) {
        double d = (*v)[i] - (*v)[j];
        d -= box * std::floor(d / box + 0.5);
        d2 += d * d;
      }
      const double rc = cut[c.type[i] * 2 + c.type[j]] + skin;
      if (d2 < rc * rc) pairs.insert({static_cast<uint32_t>(i), static_cast<uint32_t>(j)});
    }
  return pairs;
}

TEST(VerletList, CellListFindsExactlyTheBruteForcePairs) {
  const std::vector<double> cut = {1.0, 1.5, 1.5, 2.0};  // per type pair, as in the per-pair cutoff mode
  for (double box : {5.0, 9.0, 14.0}) {  // 5: fewer than 3 cells, all-pairs path; 9, 14: cell path
    const Cloud c = random_cloud(600, box, 17);
    VerletList list;
    list.configure(cut, 2, 0.3);
    list.build(c.coords(), box);
    std::set<std::pair<uint32_t, uint32_t>> got;
    for (size_t i = 0; i + 1 < list.offsets().size(); ++i)
      for (uint32_t k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
        EXPECT_GT(list.neighbours()[k], i);
        got.insert({static_cast<uint32_t>(i), list.neighbours()[k]});
      }
    EXPECT_EQ(got.size(), list.pair_count()) << "a pair is listed twice, box " << box;
    EXPECT_EQ(got, brute_force(c, box, cut, 0.3)) << "box " << box;
  }
}

TEST(VerletList, RebuildsWhenMotionOrBoxScalingMayExceedTheSkin) {
  Cloud c = random_cloud(300, 12.0, 5);
  VerletList list;
  list.configure({2.0, 2.0, 2.0, 2.0}, 2, 0.4);
  list.build(c.coords(), 12.0);
  EXPECT_FALSE(list.needs_rebuild(c.coords(), 12.0));
  c.x[7] += 0.19;  // under half the skin
  EXPECT_FALSE(list.needs_rebuild(c.coords(), 12.0));
  c.x[7] += 0.02;  // over half the skin
  EXPECT_TRUE(list.needs_rebuild(c.coords(), 12.0));
  c.x[7] -= 0.21;
  // Shrinking the box by 1% with the spheres fixed in space moves them in fractional coordinates
  // and brings outside pairs closer: a rebuild is needed.
  EXPECT_TRUE(list.needs_rebuild(c.coords(), 12.0 * 0.99));
}

}  // namespace
}  // namespace fpk
