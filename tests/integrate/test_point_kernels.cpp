#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "integrate/exact_sum.h"
#include "integrate/integrator.h"
#include "model/params.h"
#include "parallel/thread_pool.h"

namespace fpk {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Free spheres in slot arrays, with forces as the pair loop leaves them (fixed point) and, for the reference
// run, the same forces by id: PointBodies then takes the body loop, not the vectorised passes.
struct PointState {
  std::vector<double> x, y, z, px, py, pz;
  std::vector<int32_t> templ;
  std::vector<uint32_t> id;
  std::vector<int64_t> fixed;
  std::vector<Vec3> saved;
  static constexpr double kFixedToForce = 0x1p-32;

  bool drift_finite = false;
  bool clear_forces = false, forces_cleared = false;  // with clear_forces the opening kick may zero `fixed`
  PointBodies view() {
    return {x.data(), y.data(), z.data(), px.data(), py.data(), pz.data(), templ.data(), id.data(), x.size(),
            &fixed, kFixedToForce, &saved, &drift_finite, clear_forces ? &forces_cleared : nullptr};
  }
  // Forces that depend on the step and the slot; by id as well when `by_id` (the reference).
  void set_forces(uint64_t step, bool by_id) {
    const size_t n = x.size();
    fixed.resize(3 * n);
    std::mt19937_64 rng(1000 + step);
    for (int64_t& f : fixed) f = static_cast<int64_t>(rng() >> 20) - (int64_t{1} << 43);  // |F| < 2^11
    saved.clear();
    if (!by_id) return;
    saved.resize(n);
    for (size_t j = 0; j < n; ++j)
      saved[id[j]] = Vec3(static_cast<double>(fixed[3 * j]) * kFixedToForce,
                          static_cast<double>(fixed[3 * j + 1]) * kFixedToForce,
                          static_cast<double>(fixed[3 * j + 2]) * kFixedToForce);
  }
};

// 1003 spheres (not a multiple of any vector width or block) in a box of side 10, a tenth of them within 10^-3
// of a face and moving out of it, so that wraps happen in most blocks at every step.
PointState start_state(int templates) {
  PointState st;
  const size_t n = 1003;
  const double box = 10.0;
  std::mt19937_64 rng(7);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53; };
  for (size_t j = 0; j < n; ++j) {
    double r[3] = {box * uniform(), box * uniform(), box * uniform()};
    double p[3] = {uniform() - 0.5, uniform() - 0.5, uniform() - 0.5};
    if (j % 10 == 3) {
      const int axis = static_cast<int>(j / 10) % 3;
      const bool low = (j / 30) % 2 == 0;
      r[axis] = low ? 1e-3 * uniform() : box - 1e-3 * uniform();
      p[axis] = low ? -50.0 : 50.0;
    }
    st.x.push_back(r[0]);
    st.y.push_back(r[1]);
    st.z.push_back(r[2]);
    st.px.push_back(p[0]);
    st.py.push_back(p[1]);
    st.pz.push_back(p[2]);
    st.templ.push_back(static_cast<int32_t>(j % templates));
    st.id.push_back(static_cast<uint32_t>((j * 389) % n));  // slots in another order than ids
  }
  return st;
}

System point_system(int templates) {
  System s;
  for (int k = 0; k < templates; ++k) {
    BodyTemplate t;
    t.mass = 1.0 + 1.7 * k;
    s.templates.push_back(t);
  }
  s.box = 10.0;
  s.eta = 0.013;  // the barostat flow scales positions and momenta at every step
  return s;
}

Params npt_params() {
  Params p;
  p.dt = 0.01;
  p.constant_pressure = true;
  p.pressure = 1.0;
  p.tau_p = 5.0;
  return p;
}

// Velocity Verlet steps on the vectorised passes (fixed-point forces) and on the body loop (forces by id):
// positions, momenta, box, eta and pressure the same bits at every step, with and without a pool.
void expect_passes_match_body_loop(int templates, ThreadPool* pool) {
  PointState fast = start_state(templates), ref = start_state(templates);
  System s_fast = point_system(templates), s_ref = point_system(templates);
  const Params p = npt_params();
  fast.set_forces(0, false);
  ref.set_forces(0, true);
  BodyLoads loads_fast, loads_ref;
  KineticCache cache_fast, cache_ref;
  auto step_of = [&](PointState& st, System& s, BodyLoads& loads, KineticCache& cache, bool by_id, ThreadPool* with) {
    return advance_points(
        s, [&] { return st.view(); }, p, loads,
        [&](const System& sys, BodyLoads& l) {
          st.set_forces(sys.step, by_id);
          l.virial = 3.0;
        },
        with, &cache);
  };
  for (int step = 0; step < 20; ++step) {
    const double p_fast = step_of(fast, s_fast, loads_fast, cache_fast, false, pool);
    const double p_ref = step_of(ref, s_ref, loads_ref, cache_ref, true, nullptr);
    ASSERT_TRUE(same_bits(p_fast, p_ref)) << "pressure at step " << step;
    ASSERT_TRUE(same_bits(s_fast.box, s_ref.box)) << "box at step " << step;
    ASSERT_TRUE(same_bits(s_fast.eta, s_ref.eta)) << "eta at step " << step;
    for (size_t j = 0; j < fast.x.size(); ++j) {
      const double* a[6] = {&fast.x[j], &fast.y[j], &fast.z[j], &fast.px[j], &fast.py[j], &fast.pz[j]};
      const double* b[6] = {&ref.x[j], &ref.y[j], &ref.z[j], &ref.px[j], &ref.py[j], &ref.pz[j]};
      for (int c = 0; c < 6; ++c) ASSERT_TRUE(same_bits(*a[c], *b[c])) << "slot " << j << " component " << c << " at step " << step;
      for (int c = 0; c < 3; ++c) ASSERT_TRUE(*a[c] >= 0.0 && *a[c] < s_fast.box) << "slot " << j << " not wrapped";
    }
  }
  // The spheres started at a face moving out: they crossed it (and were wrapped to the far side) on step 1.
  PointState once = start_state(templates);
  System s_once = point_system(templates);
  once.set_forces(0, false);
  BodyLoads l_once;
  advance_points(s_once, [&] { return once.view(); }, p, l_once, [&](const System& s, BodyLoads&) { once.set_forces(s.step, false); });
  const PointState start = start_state(templates);
  size_t crossed = 0;
  for (size_t j = 3; j < start.x.size(); j += 10) {
    const double before[3] = {start.x[j], start.y[j], start.z[j]}, after[3] = {once.x[j], once.y[j], once.z[j]};
    const int axis = static_cast<int>(j / 10) % 3;
    crossed += std::fabs(after[axis] - before[axis]) > 0.5 * s_once.box;
  }
  EXPECT_EQ(crossed, (start.x.size() + 6) / 10);
}

TEST(PointPasses, VectorisedStepsMatchTheBodyLoopBitForBitWithOneTemplate) {
  expect_passes_match_body_loop(1, nullptr);
}

TEST(PointPasses, VectorisedStepsMatchTheBodyLoopBitForBitWithThreeTemplates) {
  expect_passes_match_body_loop(3, nullptr);
}

TEST(PointPasses, VectorisedStepsOnTwoThreadsMatchTheBodyLoopBitForBit) {
  ThreadPool pool(2);
  expect_passes_match_body_loop(3, &pool);
}

// The drift reports whether it wrote only finite values (the per-step guard then skips its scan): true for a
// finite state, false when one momentum or one position is infinite or NaN, wherever it sits in the blocks.
TEST(PointPasses, DriftReportsWhetherEveryValueItWroteIsFinite) {
  const Params p = npt_params();
  auto drift_finite_with = [&](size_t slot, int component, double value) {
    PointState st = start_state(2);
    System s = point_system(2);
    st.set_forces(0, false);
    std::vector<double>* arrays[6] = {&st.x, &st.y, &st.z, &st.px, &st.py, &st.pz};
    if (component >= 0) (*arrays[component])[slot] = value;
    BodyLoads loads;
    bool seen = true;
    advance_points(s, [&] { return st.view(); }, p, loads, [&](const System& sys, BodyLoads&) {
      seen = st.drift_finite;  // what the drift of this step recorded
      st.set_forces(sys.step, false);
    });
    return seen;
  };
  EXPECT_TRUE(drift_finite_with(0, -1, 0.0));
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t slot : {size_t{0}, size_t{500}, size_t{1002}})
    for (int component = 0; component < 6; ++component) {
      EXPECT_FALSE(drift_finite_with(slot, component, nan)) << "slot " << slot << " component " << component;
      EXPECT_FALSE(drift_finite_with(slot, component, inf)) << "slot " << slot << " component " << component;
    }
}

// Asked to, the opening kick zeroes the fixed-point forces it read (the pair loop then skips its own clearing)
// and says so; the steps stay the same bits. Not asked, the forces are left as they were.
TEST(PointPasses, OpeningKickClearsTheForcesItReadOnlyWhenAsked) {
  const Params p = npt_params();
  for (bool clear : {false, true}) {
    ThreadPool pool(2);
    PointState st = start_state(3), ref = start_state(3);
    System s = point_system(3), s_ref = point_system(3);
    st.clear_forces = clear;
    for (PointState* state : {&st, &ref}) state->set_forces(0, false);
    BodyLoads loads, loads_ref;
    for (int step = 0; step < 3; ++step) {
      const std::vector<int64_t> before = st.fixed;
      size_t nonzero = 0;
      advance_points(s, [&] { return st.view(); }, p, loads, [&](const System& sys, BodyLoads&) {
        EXPECT_EQ(st.forces_cleared, clear);
        for (int64_t f : st.fixed) nonzero += f != 0;
        if (!clear) {
          EXPECT_EQ(st.fixed, before);
        }
        st.set_forces(sys.step, false);
      }, &pool);
      advance_points(s_ref, [&] { return ref.view(); }, p, loads_ref, [&](const System& sys, BodyLoads&) {
        ref.set_forces(sys.step, false);
      });
      EXPECT_EQ(nonzero, clear ? 0u : st.fixed.size()) << "step " << step;
      for (size_t j = 0; j < st.x.size(); ++j)
        ASSERT_TRUE(same_bits(st.x[j], ref.x[j]) && same_bits(st.px[j], ref.px[j])) << "slot " << j << ", step " << step;
    }
  }
}

// Both sums of the same terms, the same bits.
void expect_limbs_match(const std::vector<double>& terms, double unit) {
  ExactSum one_by_one(unit), by_limbs(unit);
  uint64_t low = 0, mid = 0, high = 0;
  uint32_t bad = 0;
  for (double t : terms) {
    one_by_one.add(t);
    add_to_limbs(t * by_limbs.to_fixed(), low, mid, high, bad);
  }
  by_limbs.add(ExactLimbs{low, mid, high, bad != 0});
  EXPECT_TRUE(same_bits(one_by_one.value(), by_limbs.value())) << one_by_one.value() << " vs " << by_limbs.value();
}

// The limbs a vectorised loop keeps give the bits of adding the terms one by one: over the whole range of
// magnitudes (zero, subnormal, around the unit, just below the 2^30-unit limit), and for sums a double holds
// exactly, where every limb shows: terms below 2^-31 units (the low and middle limbs) and multiples of
// 2^-20 units up to 2^20 (the middle and high limbs). A term out of range makes both NaN.
TEST(ExactLimbs, SumMatchesTermByTermAddition) {
  const double unit = 1.3;
  std::mt19937_64 rng(3);
  auto mantissa = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53; };
  std::vector<double> wide = {0.0, std::numeric_limits<double>::denorm_min(), 1e-300, 0x1p30 * unit * 0.999999,
                              unit, 0.5 * unit}, small, coarse;
  for (int k = 0; k < 5000; ++k) {
    wide.push_back(std::ldexp(mantissa(), static_cast<int>(rng() % 100) - 70) * unit);
    small.push_back(std::ldexp(mantissa(), -31 - static_cast<int>(rng() % 20)) * unit);
    coarse.push_back(static_cast<double>(rng() >> 24) * 0x1p-20 * unit);
  }
  expect_limbs_match(wide, unit);
  expect_limbs_match(small, unit);
  expect_limbs_match(coarse, unit);

  for (double wrong : {-1.0, std::numeric_limits<double>::quiet_NaN(), 0x1p31 * unit}) {
    ExactSum limbs(unit);
    uint64_t l = 0, m = 0, h = 0;
    uint32_t b = 0;
    add_to_limbs(1.0 * limbs.to_fixed(), l, m, h, b);
    add_to_limbs(wrong * limbs.to_fixed(), l, m, h, b);
    limbs.add(ExactLimbs{l, m, h, b != 0});
    EXPECT_TRUE(std::isnan(limbs.value())) << wrong;
  }
}

}  // namespace
}  // namespace fpk
