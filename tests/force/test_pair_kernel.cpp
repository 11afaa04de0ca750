// The batched, vectorised pair kernels (lib/force/pair_kernel_impl.h), for every instruction set this CPU
// runs, against a plain loop over the list with pair_terms() and pair_noise(): forces, virial and energy must
// agree bit for bit, for one and several sphere types, the paper's and other exponents, with and without
// noise, body offsets and energy, and with pairs that leave the fixed-point range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "force/pair_kernel.h"
#include "force/pair_law.h"
#include "math/fixed_point.h"
#include "model/initial_config.h"
#include "neighbor/verlet_list.h"
#include "rng/philox.h"

namespace fpk {
namespace {

struct Scene {
  size_t n = 0;
  double box = 0.0;
  int ntypes = 1;
  std::vector<double> x, y, z, ox, oy, oz, vx, vy, vz;
  std::vector<int32_t> body, type;
  std::vector<uint32_t> id;
  std::vector<PairCoeff> coeff;
  VerletList list;
};

Scene make_scene(size_t n, int ntypes, bool mixed_exponents, bool offsets, double box, uint64_t seed) {
  Scene s;
  s.n = n;
  s.box = box;
  s.ntypes = ntypes;
  auto u = [&](uint64_t k) { return start_uniform(seed, 11, k); };
  for (size_t i = 0; i < n; ++i) {
    s.x.push_back(u(9 * i) * box);
    s.y.push_back(u(9 * i + 1) * box);
    s.z.push_back(u(9 * i + 2) * box);
    s.vx.push_back(u(9 * i + 3) * 4.0 - 2.0);
    s.vy.push_back(u(9 * i + 4) * 4.0 - 2.0);
    s.vz.push_back(u(9 * i + 5) * 4.0 - 2.0);
    s.ox.push_back(offsets ? u(9 * i + 6) - 0.5 : 0.0);
    s.oy.push_back(offsets ? u(9 * i + 7) - 0.5 : 0.0);
    s.oz.push_back(offsets ? u(9 * i + 8) - 0.5 : 0.0);
    s.body.push_back(static_cast<int32_t>(i / 2));
    s.type.push_back(static_cast<int32_t>(i % ntypes));
    s.id.push_back(static_cast<uint32_t>((i * 7919) % n));  // slots are not ids
  }
  std::vector<double> cut(ntypes * ntypes);
  for (int a = 0; a < ntypes; ++a)
    for (int b = 0; b < ntypes; ++b) {
      PairCoeff c;
      c.sigma = 0.8 + 0.15 * (a + b);
      c.epsilon = 1.0 + 0.25 * a * b;
      c.n = mixed_exponents ? 12 + 12 * ((a + b) % 3) + (a == b ? 0 : 7) : 12;
      c.r_cut = 2.0 * c.sigma;
      c.r_cut2 = c.r_cut * c.r_cut;
      c.inv_r_cut = 1.0 / c.r_cut;
      s.coeff.push_back(c);
      cut[a * ntypes + b] = c.r_cut;
    }
  s.list.configure(cut, ntypes, 0.3);
  s.list.build({s.x.data(), s.y.data(), s.z.data(), s.body.data(), s.type.data(), n, s.id.data()}, box);
  return s;
}

struct Result {
  std::vector<int64_t> f;
  int128 virial = 0, energy = 0;
  int heavy = 0;
  bool failed = false;
  uint32_t bad_i = 0, bad_j = 0;
  std::vector<double> min_r2;  // by unordered type pair [a * ntypes + b], a <= b
};

std::vector<double> no_minima(int ntypes) {
  return std::vector<double>(static_cast<size_t>(ntypes) * ntypes, std::numeric_limits<double>::infinity());
}

constexpr uint64_t kSeed = 0x1234567890ull, kStep = 4242;
constexpr double kKappa = 4.5, kAmplitude = 42.0;

// The loop of lib/force before the kernels: one pair at a time, in list order.
Result reference(const Scene& s, const FixedPointScale& sc, bool noise, bool energy) {
  Result r;
  r.f.assign(3 * s.n, 0);
  r.min_r2 = no_minima(s.ntypes);
  const double amp = noise ? kAmplitude : 0.0;
  for (size_t i = 0; i < s.n; ++i)
    for (uint32_t k = s.list.offsets()[i]; k < s.list.offsets()[i + 1]; ++k) {
      const uint32_t j = s.list.neighbours_of(i)[k - s.list.offsets()[i]];
      const PairCoeff& c = s.coeff[s.type[i] * s.ntypes + s.type[j]];
      double d[3] = {s.x[i] - s.x[j], s.y[i] - s.y[j], s.z[i] - s.z[j]};
      for (double& v : d) v -= s.box * std::floor(v * (1.0 / s.box) + 0.5);
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (!(r2 < c.r_cut2)) continue;
      const int ta = std::min(s.type[i], s.type[j]), tb = std::max(s.type[i], s.type[j]);
      r.min_r2[ta * s.ntypes + tb] = std::min(r.min_r2[ta * s.ntypes + tb], r2);
      const double rr = std::sqrt(r2), inv_r = 1.0 / rr;
      const double ex = d[0] * inv_r, ey = d[1] * inv_r, ez = d[2] * inv_r;
      const double rv = ex * (s.vx[i] - s.vx[j]) + ey * (s.vy[i] - s.vy[j]) + ez * (s.vz[i] - s.vz[j]);
      const double theta = noise ? pair_noise(kSeed, kStep, s.id[i], s.id[j]) : 0.0;
      const PairTerms t = pair_terms(c, rr, inv_r, rv, theta, kKappa, amp);
      auto fail = [&] {
        const uint32_t lo = std::min(s.id[i], s.id[j]), hi = std::max(s.id[i], s.id[j]);
        if (!r.failed || lo < r.bad_i || (lo == r.bad_i && hi < r.bad_j)) r.bad_i = lo, r.bad_j = hi;
        r.failed = true;
      };
      if (!(std::fabs(t.total) < sc.max_pair_force)) {
        fail();
        continue;
      }
      r.heavy += std::fabs(t.total) > sc.heavy_pair_force;
      const double q = t.total * sc.force_to_fixed;
      const int64_t q3[3] = {static_cast<int64_t>(q * ex), static_cast<int64_t>(q * ey), static_cast<int64_t>(q * ez)};
      for (int c = 0; c < 3; ++c) {
        r.f[3 * i + c] += q3[c];
        r.f[3 * j + c] -= q3[c];
      }
      // The virial from the lower sphere id to the higher (the order the list had before slots were sorted).
      const bool fwd = s.id[i] < s.id[j];
      const size_t a = fwd ? i : j, b = fwd ? j : i;
      const double g = fwd ? 1.0 : -1.0;
      const double cx = g * d[0] - s.ox[a] + s.ox[b], cy = g * d[1] - s.oy[a] + s.oy[b],
                   cz = g * d[2] - s.oz[a] + s.oz[b];
      const double w = t.conservative * (cx * (g * ex) + cy * (g * ey) + cz * (g * ez));
      if (!(std::fabs(w) < sc.max_pair_energy)) {
        fail();
        continue;
      }
      r.virial += to_fixed(w, sc.energy_to_fixed);
      if (energy) {
        if (!(t.energy < sc.max_pair_energy)) {
          fail();
          continue;
        }
        r.energy += to_fixed(t.energy, sc.energy_to_fixed);
      }
    }
  return r;
}

// (The kernel itself knows whether it sums the energy.)
Result run_kernel(PairRangeKernel kernel, const Scene& s, const FixedPointScale& sc, bool noise, bool offsets,
                  int parts) {
  Result r;
  r.f.assign(3 * s.n, 0);
  r.min_r2 = no_minima(s.ntypes);
  EXPECT_EQ(s.list.piece_count(), 1u);  // built without a pool: one piece, entry k at piece(0).nbr[k]
  const PairKernelArgs args{s.x.data(), s.y.data(), s.z.data(), offsets ? s.ox.data() : nullptr,
                            offsets ? s.oy.data() : nullptr, offsets ? s.oz.data() : nullptr, s.vx.data(),
                            s.vy.data(), s.vz.data(), s.type.data(), s.id.data(), s.list.offsets().data(),
                            s.list.piece(0).nbr, 0, s.coeff.data(), s.ntypes, s.box, 1.0 / s.box, kSeed,
                            kStep, kKappa, noise ? kAmplitude : 0.0, sc.force_to_fixed, sc.energy_to_fixed,
                            sc.max_pair_force, sc.heavy_pair_force, sc.max_pair_energy, s.n,
                            s.list.first_read_lead()};
  const std::vector<size_t> bounds = s.list.partition(parts);
  for (int t = 0; t < parts; ++t) {  // thread ranges, run one after the other
    std::vector<int64_t> f(3 * s.n, 0);
    size_t longest = 0;
    for (size_t i = bounds[t]; i < bounds[t + 1]; ++i)
      longest = std::max<size_t>(longest, s.list.offsets()[i + 1] - s.list.offsets()[i]);
    PairKernelScratch scratch;
    PairKernelState k;
    scratch.prepare(k, f.data(), longest);
    std::vector<double> min_r2 = no_minima(s.ntypes);  // by ordered type pair
    k.min_r2 = min_r2.data();
    kernel(args, bounds[t], bounds[t + 1], k);
    for (int a = 0; a < s.ntypes; ++a)
      for (int b = 0; b < s.ntypes; ++b) {
        double& m = r.min_r2[std::min(a, b) * s.ntypes + std::max(a, b)];
        m = std::min(m, min_r2[a * s.ntypes + b]);
      }
    for (size_t a = 0; a < f.size(); ++a) r.f[a] += f[a];
    r.virial += k.virial;
    r.energy += k.energy;
    r.heavy += k.heavy;
    if (k.failed && (!r.failed || k.bad_i < r.bad_i || (k.bad_i == r.bad_i && k.bad_j < r.bad_j)))
      r.bad_i = k.bad_i, r.bad_j = k.bad_j;
    r.failed = r.failed || k.failed;
  }
  return r;
}

void expect_same(const Result& a, const Result& b, const std::string& what) {
  ASSERT_EQ(a.f.size(), b.f.size()) << what;
  size_t differ = 0;
  for (size_t k = 0; k < a.f.size(); ++k) differ += a.f[k] != b.f[k];
  EXPECT_EQ(differ, 0u) << what;
  EXPECT_TRUE(a.virial == b.virial) << what;
  EXPECT_TRUE(a.energy == b.energy) << what;
  EXPECT_EQ(a.heavy, b.heavy) << what;
  EXPECT_EQ(a.failed, b.failed) << what;
  EXPECT_EQ(a.min_r2, b.min_r2) << what;
  if (a.failed && b.failed) {
    EXPECT_EQ(a.bad_i, b.bad_i) << what;
    EXPECT_EQ(a.bad_j, b.bad_j) << what;
  }
}

TEST(PairKernel, EveryInstructionSetMatchesThePlainLoopBitwise) {
  const char* isas[] = {"baseline", "x86-64-v3", "x86-64-v4"};
  int compared = 0;
  for (int ntypes : {1, 3})
    for (bool mixed : {false, true})
      for (bool offsets : {false, true}) {
        if (ntypes == 1 && mixed) continue;  // one type has one exponent
        const Scene s = make_scene(1500, ntypes, mixed, offsets, 14.0, 5 + ntypes + 2 * mixed + 4 * offsets);
        const FixedPointScale sc = FixedPointScale::make(1.0, 0.8);
        const int uniform_n = mixed ? 0 : 12;
        for (bool noise : {false, true})
          for (bool energy : {false, true}) {
            const Result ref = reference(s, sc, noise, energy);
            ASSERT_GT(s.list.pair_count(), 1000u);
            ASSERT_LT(ref.min_r2[0], std::numeric_limits<double>::infinity());
            for (const char* isa : isas)
              for (int n_arg : {uniform_n, 0}) {  // the n = 12 instance and the general one
                const PairRangeKernel k = pair_kernel_for_isa(isa, n_arg, noise, ntypes == 1, offsets, energy);
                if (!k) continue;
                for (int parts : {1, 3}) {
                  const std::string what = std::string(isa) + " types " + std::to_string(ntypes) + " mixed " +
                                           std::to_string(mixed) + " offsets " + std::to_string(offsets) +
                                           " noise " + std::to_string(noise) + " energy " +
                                           std::to_string(energy) + " n " + std::to_string(n_arg) + " parts " +
                                           std::to_string(parts);
                  expect_same(ref, run_kernel(k, s, sc, noise, offsets, parts), what);
                  ++compared;
                }
              }
          }
      }
  EXPECT_GT(compared, 0);
  std::printf("compared %d kernel variants; this CPU runs %s\n", compared, pair_kernel_isa());
}

// Deep overlaps: some pairs leave the fixed-point range. Every kernel flags the same first pair (by sphere id)
// and sums the rest exactly as the plain loop does.
TEST(PairKernel, OutOfRangePairsAreFlaggedTheSameWay) {
  Scene s = make_scene(3000, 2, false, true, 9.0, 77);  // dense: many close pairs
  FixedPointScale sc = FixedPointScale::make(1.0, 0.8);
  sc.max_pair_force = 200.0;  // a tight range so that some pairs fail
  sc.heavy_pair_force = 50.0;
  const Result ref = reference(s, sc, true, true);
  ASSERT_TRUE(ref.failed);
  ASSERT_GT(ref.heavy, 0);
  for (const char* isa : {"baseline", "x86-64-v3", "x86-64-v4"}) {
    const PairRangeKernel k = pair_kernel_for_isa(isa, 12, true, false, true, true);
    if (!k) continue;
    expect_same(ref, run_kernel(k, s, sc, true, true, 2), isa);
  }
}

// The slots are re-sorted at every list rebuild, so a pair is visited from either sphere: reversing the slot
// order (and so the orientation of every listed pair) must not change a bit of the forces, virial or energy.
TEST(PairKernel, SlotOrderChangesNothing) {
  const Scene s = make_scene(1200, 2, false, true, 12.0, 99);
  Scene r = s;  // the same spheres in reverse slot order, ids kept
  const size_t n = s.n;
  for (size_t k = 0; k < n; ++k) {
    const size_t o = n - 1 - k;
    r.x[k] = s.x[o], r.y[k] = s.y[o], r.z[k] = s.z[o], r.vx[k] = s.vx[o], r.vy[k] = s.vy[o], r.vz[k] = s.vz[o];
    r.ox[k] = s.ox[o], r.oy[k] = s.oy[o], r.oz[k] = s.oz[o], r.body[k] = s.body[o], r.type[k] = s.type[o];
    r.id[k] = s.id[o];
  }
  r.list.build({r.x.data(), r.y.data(), r.z.data(), r.body.data(), r.type.data(), n, r.id.data()}, r.box);
  FixedPointScale sc = FixedPointScale::make(1.0, 0.8);
  // A virial resolution of 2^-50 kT instead of 2^-32, so that a last-bit difference of one pair's virial
  // shows in the sum (pair virials stay far below 2^12 kT here).
  sc.energy_to_fixed = 0x1p50;
  sc.max_pair_energy = 4096.0;
  const PairRangeKernel k = pair_kernel_for(12, true, false, true, true);
  const Result a = run_kernel(k, s, sc, true, true, 1), b = run_kernel(k, r, sc, true, true, 1);
  EXPECT_TRUE(a.virial == b.virial);
  EXPECT_TRUE(a.energy == b.energy);
  for (size_t q = 0; q < n; ++q)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(a.f[3 * q + c], b.f[3 * (n - 1 - q) + c]) << "sphere slot " << q;
}

}  // namespace
}  // namespace fpk
