// The list build by size collections (neighbor/size_collections.h): polydisperse mixtures of many size classes,
// whose list must be exactly the brute-force set of pairs within r_c,ij + skin, each pair once, for any
// thread count and whether or not the slots are in the build's cell order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "model/initial_config.h"
#include "neighbor/size_collections.h"
#include "neighbor/verlet_list.h"
#include "parallel/thread_pool.h"

namespace fpk {
namespace {

constexpr double kSkin = 0.3;

struct Mixture {
  std::vector<double> x, y, z;
  std::vector<int32_t> body, type;
  std::vector<double> cut;  // r_c,ab = 2 d_ab = sigma_a + sigma_b, the per-pair cutoff mode's rule
  int ntypes = 0;
  SphereCoords coords() const { return {x.data(), y.data(), z.data(), body.data(), type.data(), x.size(), nullptr}; }
};

// n spheres of `classes` sizes evenly spaced in ln sigma over [1, ratio], uniformly placed (overlaps are fine
// for a list), each class with at least one sphere and the numbers falling as 1 / sigma^2 beyond that.
// Every third sphere shares its body with the one before it (intra-body pairs are never listed).
Mixture random_mixture(size_t n, int classes, double ratio, double box, uint64_t seed) {
  Mixture m;
  m.ntypes = classes;
  std::vector<double> sigma(classes), weight(classes);
  for (int k = 0; k < classes; ++k) {
    sigma[k] = classes == 1 ? 1.0 : std::exp(std::log(ratio) * k / (classes - 1));
    weight[k] = 1.0 / (sigma[k] * sigma[k]) + (k ? weight[k - 1] : 0.0);
  }
  for (int a = 0; a < classes; ++a)
    for (int b = 0; b < classes; ++b) m.cut.push_back(sigma[a] + sigma[b]);
  for (size_t i = 0; i < n; ++i) {
    m.x.push_back((start_uniform(seed, 7, 3 * i) * 1.2 - 0.1) * box);  // a little outside the box too
    m.y.push_back((start_uniform(seed, 7, 3 * i + 1) * 1.2 - 0.1) * box);
    m.z.push_back((start_uniform(seed, 7, 3 * i + 2) * 1.2 - 0.1) * box);
    const double u = start_uniform(seed, 8, i) * weight.back();
    int t = static_cast<int>(std::lower_bound(weight.begin(), weight.end(), u) - weight.begin());
    if (i < static_cast<size_t>(classes)) t = static_cast<int>(i);
    m.type.push_back(std::min(t, classes - 1));
    m.body.push_back(static_cast<int32_t>(i % 3 == 2 ? i - 1 : i));
  }
  return m;
}

Mixture in_cell_order(const Mixture& m, const VerletList& list, double box, ThreadPool* pool) {
  std::vector<uint32_t> order;
  list.spatial_order(m.coords(), box, order, pool);
  Mixture s = m;
  for (size_t k = 0; k < order.size(); ++k) {
    s.x[k] = m.x[order[k]], s.y[k] = m.y[order[k]], s.z[k] = m.z[order[k]];
    s.body[k] = m.body[order[k]], s.type[k] = m.type[order[k]];
  }
  return s;
}

std::set<std::pair<uint32_t, uint32_t>> brute_force(const Mixture& m, double box) {
  std::set<std::pair<uint32_t, uint32_t>> pairs;
  const std::vector<double>* v[3] = {&m.x, &m.y, &m.z};
  for (size_t i = 0; i < m.x.size(); ++i)
    for (size_t j = i + 1; j < m.x.size(); ++j) {
      if (m.body[i] == m.body[j]) continue;
      double d2 = 0.0;
      for (int a = 0; a < 3; ++a) {
        double d = (*v[a])[j] - (*v[a])[i];
        d -= box * std::floor(d / box + 0.5);
        d2 += d * d;
      }
      const double rc = m.cut[m.type[i] * m.ntypes + m.type[j]] + kSkin;
      if (d2 < rc * rc) pairs.insert({static_cast<uint32_t>(i), static_cast<uint32_t>(j)});
    }
  return pairs;
}

// The list's pairs as (smaller slot, larger slot), and how many entries it has (a pair listed twice would
// leave the set smaller than that).
std::set<std::pair<uint32_t, uint32_t>> listed_pairs(const VerletList& list, size_t& entries) {
  std::set<std::pair<uint32_t, uint32_t>> got;
  entries = 0;
  for (size_t i = 0; i + 1 < list.offsets().size(); ++i)
    for (uint32_t k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k, ++entries) {
      const uint32_t j = list.neighbours_of(i)[k - list.offsets()[i]];
      got.insert({std::min<uint32_t>(static_cast<uint32_t>(i), j), std::max<uint32_t>(static_cast<uint32_t>(i), j)});
    }
  return got;
}

TEST(SizeCollections, GroupTypesWhoseRangesDifferByAtMostTwice) {
  // Self ranges 1, 1.9, 2.1, 4, 4.1 and 9 (a 1-sphere type), type 3 absent: {0, 1}, {2, 4, 5}, {6}.
  const std::vector<double> self = {1.0, 1.9, 2.1, 3.0, 4.0, 4.1, 9.0};
  const int nt = static_cast<int>(self.size());
  std::vector<double> cut2(nt * nt);
  for (int a = 0; a < nt; ++a)
    for (int b = 0; b < nt; ++b) cut2[a * nt + b] = std::pow(0.5 * (self[a] + self[b]), 2);
  const std::vector<size_t> per_type = {10, 5, 7, 0, 3, 2, 1};
  const SizeCollections col = group_by_range(cut2, nt, per_type);
  EXPECT_EQ(col.of_type, (std::vector<int>{0, 0, 1, -1, 1, 1, 2}));
  EXPECT_EQ(col.count, (std::vector<size_t>{15, 12, 1}));
  ASSERT_EQ(col.range.size(), 3u);
  EXPECT_DOUBLE_EQ(col.range[0], 1.9);
  EXPECT_DOUBLE_EQ(col.range[1], 4.1);
  EXPECT_DOUBLE_EQ(collection_pair_range(col, cut2, nt, 0, 2), 0.5 * (1.9 + 9.0));
}

// 24 classes over 20:1 (six collections at r_c,ab = sigma_a + sigma_b), 12 over 10:1, and a binary 20:1 whose
// big spheres are too few for a grid of their own: the list is the brute-force pair set on 1, 2 and 3 threads,
// with the slots in cell order and not.
TEST(SizeCollections, ListOfManyClassesIsTheBruteForcePairSet) {
  struct Case {
    size_t n;
    int classes;
    double ratio, box;
  };
  for (const Case& k : {Case{6000, 24, 20.0, 100.0}, Case{5000, 12, 10.0, 60.0}, Case{4000, 2, 20.0, 90.0}}) {
    const Mixture m = random_mixture(k.n, k.classes, k.ratio, k.box, 41 + k.classes);
    const std::set<std::pair<uint32_t, uint32_t>> want_unsorted = brute_force(m, k.box);
    for (int threads : {1, 2, 3}) {
      ThreadPool pool(threads);
      for (bool sorted : {false, true}) {
        VerletList list;
        list.configure(m.cut, m.ntypes, kSkin);
        const Mixture s = sorted ? in_cell_order(m, list, k.box, &pool) : m;
        for (int build = 0; build < 2; ++build) {  // the second build sizes its pieces from the first
          list.build(s.coords(), k.box, threads > 1 ? &pool : nullptr);
          EXPECT_FALSE(list.lower_slot_first()) << k.classes << " classes: not built by size collection";
          size_t entries = 0;
          const std::set<std::pair<uint32_t, uint32_t>> got = listed_pairs(list, entries);
          EXPECT_EQ(entries, list.pair_count());
          EXPECT_EQ(got.size(), entries) << "a pair is listed twice: " << k.classes << " classes, " << threads
                                         << " threads, sorted " << sorted;
          EXPECT_EQ(got, sorted ? brute_force(s, k.box) : want_unsorted)
              << k.classes << " classes, " << threads << " threads, sorted " << sorted;
          EXPECT_GT(got.size(), k.n / 2);
        }
      }
    }
  }
}

// Spatial order puts each collection's spheres in one block of slots: the grid's cell order is collection
// first, so a sorted build finds the slots already in order (and reads their arrays in place).
TEST(SizeCollections, SpatialOrderKeepsEachCollectionTogether) {
  const Mixture m = random_mixture(3000, 24, 20.0, 100.0, 5);
  VerletList list;
  list.configure(m.cut, m.ntypes, kSkin);
  const Mixture s = in_cell_order(m, list, 100.0, nullptr);
  std::vector<size_t> per_type(m.ntypes, 0);
  for (int32_t t : m.type) ++per_type[t];
  std::vector<double> cut2(m.cut.size());
  for (size_t k = 0; k < cut2.size(); ++k) cut2[k] = (m.cut[k] + kSkin) * (m.cut[k] + kSkin);
  const SizeCollections col = group_by_range(cut2, m.ntypes, per_type);
  ASSERT_GE(col.size(), 4u);
  for (size_t k = 1; k < s.type.size(); ++k)
    ASSERT_LE(col.of_type[s.type[k - 1]], col.of_type[s.type[k]]) << "slot " << k;
}

// Ranges within 2x but beyond 1.5x form one collection: the plain grid, sized by the largest range.
TEST(SizeCollections, OneCollectionIsThePlainGrid) {
  const Mixture m = random_mixture(2000, 4, 1.8, 30.0, 9);
  VerletList list;
  list.configure(m.cut, m.ntypes, kSkin);
  list.build(m.coords(), 30.0);
  EXPECT_TRUE(list.lower_slot_first());
  size_t entries = 0;
  EXPECT_EQ(listed_pairs(list, entries), brute_force(m, 30.0));
}

}  // namespace
}  // namespace fpk
