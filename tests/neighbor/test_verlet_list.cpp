#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "math/error.h"
#include "model/initial_config.h"
#include "math/fixed_point.h"
#include "neighbor/verlet_list.h"
#include "parallel/thread_pool.h"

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

// The cloud with its slots in cell order, as the simulation keeps them (VerletList::spatial_order).
Cloud in_cell_order(const Cloud& c, const VerletList& list, double box) {
  std::vector<uint32_t> order;
  list.spatial_order(c.coords(), box, order);
  Cloud s;
  for (uint32_t k : order) {
    s.x.push_back(c.x[k]);
    s.y.push_back(c.y[k]);
    s.z.push_back(c.z[k]);
    s.body.push_back(c.body[k]);
    s.type.push_back(c.type[k]);
  }
  return s;
}

// Minimum image of sphere j's position minus sphere i's in d; returns its square.
double separation2(const Cloud& c, size_t i, size_t j, double box, double d[3]) {
  const std::vector<double>* v[3] = {&c.x, &c.y, &c.z};
  for (int a = 0; a < 3; ++a) {
    d[a] = (*v[a])[j] - (*v[a])[i];
    d[a] -= box * std::floor(d[a] / box + 0.5);
  }
  return d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
}

// Spheres of one type, each its own body: every pair within range is listed.
Cloud single_spheres(size_t n, double box, uint64_t seed) {
  Cloud c = random_cloud(n, box, seed);
  std::fill(c.type.begin(), c.type.end(), 0);
  for (size_t i = 0; i < c.body.size(); ++i) c.body[i] = static_cast<int32_t>(i);
  return c;
}

// The list's pairs, each as (smaller slot, larger slot).
std::set<std::pair<uint32_t, uint32_t>> listed_pairs(const VerletList& list) {
  std::set<std::pair<uint32_t, uint32_t>> got;
  for (size_t i = 0; i + 1 < list.offsets().size(); ++i)
    for (uint32_t k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
      const uint32_t j = list.neighbours_of(i)[k - list.offsets()[i]];
      got.insert({std::min<uint32_t>(static_cast<uint32_t>(i), j), std::max<uint32_t>(static_cast<uint32_t>(i), j)});
    }
  return got;
}

std::set<std::pair<uint32_t, uint32_t>> brute_force(const Cloud& c, double box, const std::vector<double>& cut, double skin) {
  std::set<std::pair<uint32_t, uint32_t>> pairs;
  for (size_t i = 0; i < c.x.size(); ++i)
    for (size_t j = i + 1; j < c.x.size(); ++j) {
      if (c.body[i] == c.body[j]) continue;
      double d[3];
      const double d2 = separation2(c, i, j, box, d);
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
    const std::set<std::pair<uint32_t, uint32_t>> got = listed_pairs(list);
    EXPECT_EQ(got.size(), list.pair_count()) << "a pair is listed twice, box " << box;
    EXPECT_EQ(got, brute_force(c, box, cut, 0.3)) << "box " << box;
  }
}

// The simulation keeps its slots in cell order, so the build scans contiguous runs of slots (scan_run, with
// AVX-512 or AVX2 where the CPU has it): one and two sphere types, against brute force. With 6 and 5 cells per
// side most runs skip the periodic images (SlotRun::image) and the cells at the faces do not; with 3 all use them.
TEST(VerletList, CellOrderedRunsFindExactlyTheBruteForcePairs) {
  for (int ntypes : {1, 2})
  for (double box : {11.0, 9.2, 5.6}) {
    const std::vector<double> cut = ntypes == 1 ? std::vector<double>{1.5} : std::vector<double>{1.0, 1.5, 1.5, 1.3};
    Cloud c = random_cloud(900, box, 23);
    if (ntypes == 1) std::fill(c.type.begin(), c.type.end(), 0);
    VerletList list;
    list.configure(cut, ntypes, 0.3);
    const Cloud sorted = in_cell_order(c, list, box);
    list.build(sorted.coords(), box);
    std::set<std::pair<uint32_t, uint32_t>> got;
    for (size_t i = 0; i + 1 < list.offsets().size(); ++i)
      for (uint32_t k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
        const uint32_t j = list.neighbours_of(i)[k - list.offsets()[i]];
        EXPECT_GT(j, i);
        got.insert({static_cast<uint32_t>(i), j});
      }
    const std::vector<double> cut4 = ntypes == 1 ? std::vector<double>{1.5, 1.5, 1.5, 1.5} : cut;
    EXPECT_EQ(got.size(), list.pair_count()) << "a pair is listed twice, types " << ntypes << ", box " << box;
    EXPECT_GT(got.size(), 1000u);
    EXPECT_EQ(got, brute_force(sorted, box, cut4, 0.3)) << "types " << ntypes << ", box " << box;
  }
}

// A 6:1 size ratio: the list is built with size classes (a grid for the small pairs, a wide stencil from the
// rare big spheres' side). With the slots sorted by cell first, as the simulation does, and without.
TEST(VerletList, SizeClassesFindExactlyTheBruteForcePairs) {
  const std::vector<double> cut = {2.1, 7.4, 7.4, 12.7};
  for (bool sorted : {false, true}) {
    Cloud c = random_cloud(3000, 40.0, 23);
    for (size_t i = 0; i < c.type.size(); ++i) c.type[i] = i % 50 == 0 ? 1 : 0;  // 2% big spheres
    VerletList list;
    list.configure(cut, 2, 0.3);
    if (sorted) c = in_cell_order(c, list, 40.0);
    list.build(c.coords(), 40.0);
    const std::set<std::pair<uint32_t, uint32_t>> got = listed_pairs(list);
    EXPECT_EQ(got.size(), list.pair_count()) << "a pair is listed twice, sorted " << sorted;
    EXPECT_EQ(got, brute_force(c, 40.0, cut, 0.3)) << "sorted " << sorted;
  }
}

// A parallel build leaves the list in several pieces per thread, read in place, whichever thread built which:
// the pieces must tile the spheres in order and read as the same list as a one-thread build, for the plain
// grid and for size classes, and again at a second build (the pieces sized from the first).
TEST(VerletList, PiecesOfAParallelBuildReadAsTheOneThreadList) {
  const std::vector<double> plain = {1.0, 1.5, 1.5, 1.3}, classes = {2.1, 7.4, 7.4, 12.7};
  for (bool by_class : {false, true}) {
    const double box = by_class ? 40.0 : 11.0;
    Cloud c = random_cloud(by_class ? 3000 : 900, box, 29);
    if (by_class)
      for (size_t i = 0; i < c.type.size(); ++i) c.type[i] = i % 50 == 0 ? 1 : 0;
    VerletList one;
    one.configure(by_class ? classes : plain, 2, 0.3);
    c = in_cell_order(c, one, box);
    one.build(c.coords(), box);
    ASSERT_EQ(one.piece_count(), 1u);
    for (int threads : {2, 3}) {
      ThreadPool pool(threads);
      VerletList many;
      many.configure(by_class ? classes : plain, 2, 0.3);
      for (int build = 0; build < 2; ++build) {
        many.build(c.coords(), box, &pool);
        ASSERT_EQ(many.piece_count() % threads, 0u);
        ASSERT_GT(many.piece_count(), static_cast<size_t>(threads)) << "one piece per thread: nothing to steal";
        EXPECT_EQ(many.lower_slot_first(), !by_class);
        ASSERT_EQ(many.offsets(), one.offsets());
        size_t next = 0;
        for (size_t p = 0; p < many.piece_count(); ++p) {
          const VerletList::Piece piece = many.piece(p);
          EXPECT_EQ(piece.first, next) << "piece " << p;
          next = piece.end;
          EXPECT_EQ(piece.base, many.offsets()[piece.first]);
          for (size_t i = piece.first; i < piece.end; ++i)
            for (uint32_t k = many.offsets()[i]; k < many.offsets()[i + 1]; ++k) {
              ASSERT_EQ(piece.nbr[k - piece.base], one.neighbours_of(i)[k - one.offsets()[i]]) << "sphere " << i;
              ASSERT_EQ(many.neighbours_of(i), piece.nbr + (many.offsets()[i] - piece.base)) << "sphere " << i;
            }
        }
        EXPECT_EQ(next, c.x.size());
        EXPECT_GT(many.pair_count(), 1000u);
      }
    }
  }
}

// The sort by cell and the cell grid are split between threads (each counts and places its own slots): the
// order and the list must be those of one thread, for slots in any order and in cell order.
TEST(VerletList, SortAndGridOnSeveralThreadsMatchOneThread) {
  const std::vector<double> cut = {1.0, 1.5, 1.5, 1.3};
  const double box = 11.0;
  const Cloud c = random_cloud(4000, box, 31);  // 216 cells, fewer than spheres: the per-thread counting sort
  VerletList one;
  one.configure(cut, 2, 0.3);
  std::vector<uint32_t> order_one;
  one.spatial_order(c.coords(), box, order_one);
  const Cloud sorted = in_cell_order(c, one, box);
  for (int threads : {2, 3}) {
    ThreadPool pool(threads);
    VerletList many;
    many.configure(cut, 2, 0.3);
    std::vector<uint32_t> order_many;
    many.spatial_order(c.coords(), box, order_many, &pool);
    EXPECT_EQ(order_many, order_one) << threads << " threads";
    for (const Cloud* slots : {&c, &sorted}) {
      one.build(slots->coords(), box);
      many.build(slots->coords(), box, &pool);
      EXPECT_EQ(many.offsets(), one.offsets()) << threads << " threads, sorted " << (slots == &sorted);
      EXPECT_EQ(listed_pairs(many), listed_pairs(one)) << threads << " threads, sorted " << (slots == &sorted);
    }
  }
}

// The pair loop's split of the slots between threads follows their measured speeds and can move far between
// builds; the pieces do not follow it, so the list's memory stays close to its size (a piece grown during the
// build held two copies), and the list is the same.
TEST(VerletList, ASplitThatMovesFarKeepsTheListCompact) {
  const double box = 16.0;
  VerletList plain;
  plain.configure({1.0}, 1, 0.3);
  Cloud c = random_cloud(4000, box, 31);
  std::fill(c.type.begin(), c.type.end(), 0);
  c = in_cell_order(c, plain, box);
  plain.build(c.coords(), box);
  ThreadPool pool(2);
  VerletList list;
  list.configure({1.0}, 1, 0.3);
  const size_t n = c.x.size();
  for (size_t first_share : {n / 2, n / 8, 7 * n / 8, n / 2}) {
    pool.prefer_split({0, first_share, n});
    list.build(c.coords(), box, &pool);
    ASSERT_EQ(list.offsets(), plain.offsets());
    for (size_t i = 0; i < n; ++i)
      for (uint32_t k = 0; k < list.offsets()[i + 1] - list.offsets()[i]; ++k)
        ASSERT_EQ(list.neighbours_of(i)[k], plain.neighbours_of(i)[k]) << "sphere " << i;
    // The same spheres each time, so each piece's part is known exactly: a piece holds at most 1.25 x (its
    // pairs plus a tenth, plus 64 entries). Pieces laid out by the split and kept from the build before would
    // hold about 1.6x the pairs after the first move (one at its old half, the other grown by a quarter past
    // its 7/8).
    const double pairs_bytes = static_cast<double>(list.pair_count() * sizeof(uint32_t));
    const double offsets_bytes = static_cast<double>((n + 1) * sizeof(uint32_t));
    const double slack_bytes = static_cast<double>(list.piece_count() * 64 * sizeof(uint32_t));
    EXPECT_LE(static_cast<double>(list.list_bytes()), 1.25 * (1.1 * pairs_bytes + slack_bytes) + offsets_bytes + 64)
        << "split at " << first_share;
  }
}

TEST(VerletList, AListRangeBeyondTheBoxReservesNoMoreThanEveryPair) {
  // k_B T = 1e300 shrinks the Barker-Henderson diameters, and so the box, to 1e-25 l, while the skin stays
  // 0.3 l: a uniform-density estimate of the pairs within 0.3 l is then 1e74. 27 spheres have 351 pairs.
  const double box = 6e-25;
  Cloud c = random_cloud(27, box, 5);
  for (int32_t& t : c.type) t = 0;
  VerletList list;
  list.configure({2e-25}, 1, 0.3);
  list.build(c.coords(), box);
  EXPECT_EQ(list.pair_count(), 27u * 26u / 2u - 27u / 3u * 3u);  // every pair but the bodies' own
  EXPECT_LT(list.list_bytes(), size_t{1} << 20);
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
  ThreadPool pool(3);  // the per-thread maxima give the same decisions
  EXPECT_TRUE(list.needs_rebuild(c.coords(), 12.0 * 0.99, &pool));
  EXPECT_FALSE(list.needs_rebuild(c.coords(), 12.0, &pool));
  c.x[299] += 0.21;  // the last thread's range
  EXPECT_TRUE(list.needs_rebuild(c.coords(), 12.0, &pool));
}

// Slots in cell order at the build: a rebuild is due only when two spheres near each other (cells within two)
// may together have moved a skin, not when one sphere has moved half of one.
TEST(VerletList, InCellOrderOnlyNearbyPairsOfMovedSpheresForceARebuild) {
  const double box = 24.0, skin = 0.4;
  VerletList list;
  list.configure({1.0}, 1, skin);
  Cloud c = in_cell_order(single_spheres(1500, box, 41), list, box);
  list.build(c.coords(), box);
  auto distance = [&](size_t i, size_t j) {
    double d[3];
    return std::sqrt(separation2(c, i, j, box, d));
  };
  size_t near = 0, far = 0;
  for (size_t j = 1; j < c.x.size() && (!near || !far); ++j) {
    if (!near && distance(0, j) < 1.4) near = j;
    if (!far && distance(0, j) > 10.0) far = j;
  }
  ASSERT_TRUE(near && far);
  const Cloud start = c;
  c.x[0] += 0.3;  // more than half the skin, alone
  EXPECT_FALSE(list.needs_rebuild(c.coords(), box));
  c.y[far] -= 0.3;  // a sphere far away too
  EXPECT_FALSE(list.needs_rebuild(c.coords(), box));
  ThreadPool pool(3);
  EXPECT_FALSE(list.needs_rebuild(c.coords(), box, &pool));
  c.z[near] += 0.11;  // together with a neighbour's move, more than the skin
  EXPECT_TRUE(list.needs_rebuild(c.coords(), box));
  EXPECT_TRUE(list.needs_rebuild(c.coords(), box, &pool));
  c = start;
  c.x[0] += 0.15;
  EXPECT_FALSE(list.needs_rebuild(c.coords(), box));
  // A box 1% smaller moves the spheres by up to 0.24 in fractional terms (those near the far corner), and
  // their neighbours by as much.
  EXPECT_TRUE(list.needs_rebuild(c.coords(), box * 0.99));
}

// What the rebuild rule promises: while it says no rebuild, every pair within its cutoff is in the list. Against
// all pairs, after random moves: in even trials a pair from just outside the list range is brought inside the
// cutoff (each sphere moving less than the skin), in odd ones a few spheres move a lot; with box changes.
// two_apart: the pairs pulled in are only those of cells two apart (the grid's cells are box / side wide).
void expect_no_pair_missed_while_no_rebuild_is_due(double box, int two_apart_side = 0) {
  const double skin = 0.4, cut = 1.0;
  VerletList list;
  list.configure({cut}, 1, skin);
  const Cloud built = in_cell_order(single_spheres(1500, box, 43), list, box);
  list.build(built.coords(), box);
  const std::set<std::pair<uint32_t, uint32_t>> listed = listed_pairs(list);
  const size_t n = built.x.size();
  auto separation = [](const Cloud& c, size_t i, size_t j, double side, double d[3]) {
    return std::sqrt(separation2(c, i, j, side, d));
  };
  std::vector<std::pair<size_t, size_t>> outside;  // pairs just beyond the list range
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      double d[3];
      const double r = separation(built, i, j, box, d);
      if (!(r > cut + skin && r < cut + skin + (two_apart_side > 0 ? 0.3 : 0.1))) continue;
      if (two_apart_side > 0) {
        const double w = box / two_apart_side;
        auto cell = [&](double x) { return static_cast<int>(std::floor((x - box * std::floor(x / box)) / w)); };
        const double xi[3] = {built.x[i], built.y[i], built.z[i]}, xj[3] = {built.x[j], built.y[j], built.z[j]};
        int apart = 0;
        for (int a = 0; a < 3; ++a) {
          const int dc = std::abs(cell(xi[a]) - cell(xj[a]));
          apart = std::max(apart, std::min(dc, two_apart_side - dc));
        }
        if (apart != 2) continue;
      }
      outside.push_back({i, j});
    }
  ASSERT_GT(outside.size(), two_apart_side > 0 ? 3u : 30u);
  size_t kept = 0, kept_beyond_half_skin = 0, pulled_in = 0;
  for (uint64_t trial = 0; trial < 60; ++trial) {
    Cloud c = built;
    const bool adversarial = trial % 2 == 0;
    const double big = 0.15 + 0.25 * start_uniform(trial, 1, 1);  // the few large moves
    double max_move = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const double size = !adversarial && i % 97 == trial % 97 ? big : 0.03;
      double d[3];
      for (int a = 0; a < 3; ++a) d[a] = size * (2.0 * start_uniform(trial, 2 + a, i) - 1.0) / std::sqrt(3.0);
      max_move = std::max(max_move, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
      c.x[i] += d[0];
      c.y[i] += d[1];
      c.z[i] += d[2];
    }
    if (adversarial) {  // the pair moves toward each other by enough to end 0.02 inside the cutoff
      const auto [i, j] = outside[(trial / 2) * 7 % outside.size()];
      double d[3];
      const double r = separation(c, i, j, box, d);
      const double u = 0.3 + 0.4 * start_uniform(trial, 5, 0), total = r - cut + 0.02;
      double* xi[3] = {&c.x[i], &c.y[i], &c.z[i]};
      double* xj[3] = {&c.x[j], &c.y[j], &c.z[j]};
      for (int a = 0; a < 3; ++a) {
        *xi[a] += u * total * d[a] / r;
        *xj[a] -= (1.0 - u) * total * d[a] / r;
      }
      max_move = std::max(max_move, std::max(u, 1.0 - u) * total);
    }
    const double scale = 1.0 + 0.004 * (start_uniform(trial, 1, 0) - 0.5);
    for (size_t i = 0; i < n; ++i) {
      c.x[i] *= scale;
      c.y[i] *= scale;
      c.z[i] *= scale;
    }
    const double now = box * scale;
    if (list.needs_rebuild(c.coords(), now)) continue;
    ++kept;
    kept_beyond_half_skin += 2.0 * max_move >= skin;
    pulled_in += adversarial;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) {
        double d[3];
        const double r = separation(c, i, j, now, d);
        if (r < cut) {
          ASSERT_TRUE(listed.count({static_cast<uint32_t>(i), static_cast<uint32_t>(j)}))
              << "pair " << i << ", " << j << " at r = " << r << " is not in the list, trial " << trial;
        }
      }
  }
  EXPECT_EQ(pulled_in, 0u);  // each of those trials has a pair inside the cutoff that is not listed
  EXPECT_GT(kept, 10u);
  EXPECT_GT(kept_beyond_half_skin, 5u);  // the cases the half-skin rule would have rebuilt for
}

TEST(VerletList, NoPairWithinTheCutoffIsMissedWhileNoRebuildIsDue) {
  expect_no_pair_missed_while_no_rebuild_is_due(24.0);  // 17 cells of 1.41 per side: as wide as the list range
}

// Cells wider than the list range (18 of 1.439 for 1.4): spheres of cells two apart may together move 0.439,
// more than the skin, before a rebuild is due.
TEST(VerletList, NoPairOfCellsTwoApartIsMissedWhenCellsAreWiderThanTheListRange) {
  expect_no_pair_missed_while_no_rebuild_is_due(25.9);
  expect_no_pair_missed_while_no_rebuild_is_due(25.9, 18);
}

// A sphere at (centre, centre, centre) with `others` spheres on a Fibonacci shell of `radius` around it, each its
// own body; the centre of type centre_type, the shell of shell_type.
Cloud sphere_in_a_shell(size_t others, double radius, double centre, int centre_type, int shell_type) {
  Cloud c;
  const size_t n = others + 1;
  for (size_t k = 0; k < n; ++k) {
    const double t = k == 0 ? 0.0 : (static_cast<double>(k) - 0.5) / (n - 1);
    const double zc = 1.0 - 2.0 * t, rho = std::sqrt(std::max(0.0, 1.0 - zc * zc)), phi = 2.399963229728653 * k;
    const double r = k == 0 ? 0.0 : radius;
    c.x.push_back(centre + r * rho * std::cos(phi));
    c.y.push_back(centre + r * rho * std::sin(phi));
    c.z.push_back(centre + r * zc);
    c.body.push_back(static_cast<int32_t>(k));
    c.type.push_back(k == 0 ? centre_type : shell_type);
  }
  return c;
}

// The fixed-point bound of math/fixed_point.h lowers the heavy-pair force in proportion to the most list
// neighbours of any sphere: the build must report that count exactly once it may exceed kBoundedDegree (it skips
// the count only when the cells' occupancies rule that out), whether its slots are in cell order or not. One
// sphere with 8200 others on a shell of radius 1.2 around it (the list range is 1.3): max_degree() is 8200.
TEST(VerletList, ReportsTheMostNeighboursOfAnySphereAboveTheBoundedDegree) {
  for (bool sorted : {false, true}) {
    Cloud c = sphere_in_a_shell(8200, 1.2, 10.0, 0, 0);
    VerletList list;
    list.configure({1.0}, 1, 0.3);
    if (sorted) c = in_cell_order(c, list, 20.0);
    list.build(c.coords(), 20.0);
    EXPECT_EQ(list.max_degree(), 8200u) << "sorted " << sorted;
  }
}

// Beyond kMaxNeighboursPerSphere the heavy-pair force would fall below 2^12 F0: the build refuses. A large
// sphere (type 0) with 2^18 + 1 small ones (type 1) on a shell of radius 20 around it, the small ones 0.14
// apart, beyond their own list range of 0.011.
TEST(VerletList, RefusesASphereWithMoreNeighboursThanTheFixedPointBoundAllows) {
  const Cloud c = sphere_in_a_shell(kMaxNeighboursPerSphere + 1, 20.0, 30.0, 0, 1);
  VerletList list;
  list.configure({20.05, 20.05, 20.05, 0.001}, 2, 0.01);
  try {
    list.build(c.coords(), 60.0);
    FAIL() << "expected the neighbour limit to stop the build";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("neighbours within r_c + skin (limit 262144)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fpk
