#include "force/pair_forces.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace fpk {


void PairForces::configure(std::vector<PairCoeff> coeff, int ntypes, double kappa, double kT, double dt,
                           const FixedPointScale& scale, bool compute_energy, int threads) {
  ntypes_ = ntypes;
  kappa_ = kappa;
  random_amplitude_ = std::sqrt(2.0 * kappa * kT) / std::sqrt(dt);
  scale_ = scale;
  compute_energy_ = compute_energy;
  threads_.assign(threads, ThreadState());
  claims_.reset(new ChunkClaim[threads]);
  reach_stamp_ = 0;  // the new thread states know no reach
  set_coefficients(std::move(coeff));
}

void PairForces::set_coefficients(std::vector<PairCoeff> coeff) {
  if (coeff.size() != static_cast<size_t>(ntypes_) * ntypes_)
    throw Error("pair forces: " + std::to_string(coeff.size()) + " coefficients for " + std::to_string(ntypes_) +
                " sphere types (need " + std::to_string(ntypes_ * ntypes_) + ")");
  coeff_ = std::move(coeff);
  uniform_n_ = coeff_.empty() ? 0 : coeff_[0].n;
  for (const PairCoeff& c : coeff_)
    if (c.n != uniform_n_) uniform_n_ = 0;
}

void PairForces::fix_shares(std::vector<double> share) {
  for (double w : share)
    if (!(w > 0.0) || !std::isfinite(w)) throw Error("pair forces: a thread's share of the pairs must be positive");
  share_ = std::move(share);
  shares_fixed_ = true;
  reach_stamp_ = 0;  // split anew at the next call
}

void PairForces::balance(const VerletList& list, int nthreads) {
  const size_t parts = static_cast<size_t>(nthreads);
  if (share_.size() != parts) {
    if (shares_fixed_)
      throw Error("pair forces: " + std::to_string(share_.size()) + " fixed shares for " + std::to_string(nthreads) +
                  " threads");
    share_.assign(parts, 1.0 / nthreads);
  } else if (!shares_fixed_) {
    // Each thread's new share in proportion to its rate, half-way from the old one (the rates of a few steps
    // are noisy); no share below a quarter of the even one, whatever a descheduled thread measured.
    std::vector<double> rate(parts, 0.0);
    double rate_sum = 0.0;
    for (size_t t = 0; t < parts; ++t) {
      const ThreadState& ts = threads_[t];
      rate[t] = ts.busy_seconds > 0.0 ? static_cast<double>(ts.entries) / ts.busy_seconds : 0.0;
      rate_sum += rate[t];
    }
    bool measured = rate_sum > 0.0;
    for (double r : rate) measured = measured && r > 0.0;
    if (measured) {
      double sum = 0.0;
      for (size_t t = 0; t < parts; ++t) {
        share_[t] = std::max(0.5 * share_[t] + 0.5 * rate[t] / rate_sum, 0.25 / nthreads);
        sum += share_[t];
      }
      for (double& w : share_) w /= sum;
    }
  }
  for (ThreadState& ts : threads_) {
    ts.busy_seconds = 0.0;
    ts.entries = 0;
  }
  bounds_ = list.partition(nthreads, share_.data());
}

namespace {

constexpr uint32_t kNoBlock = UINT32_MAX;
// The pair loop prefetches the slots it reads first (pair_kernel_impl.h, prefetch_first_reads) only where its
// arrays (~120 bytes per slot with the list) outgrow a last-level cache of 32 MB: below that the data comes from
// cache, and the prefetches cost load slots (4000 spheres, one thread: pair loop 2-4% slower with them).
constexpr size_t kFirstReadPrefetchSlots = size_t{1} << 18;
// Chunks per thread: a thread that finishes first waits at most for one chunk of the other's (1/64 of the
// pairs on two threads); each costs one claim and one kernel call.
constexpr size_t kChunksPerThread = 32;
constexpr size_t kLeastChunkSpheres = 64;
constexpr size_t kLeastStealSpillSlots = size_t{1} << 16;

// fn(piece, from, to) for each piece of the list that holds spheres of [lo, hi), with [from, to) their overlap.
template <class Fn>
void for_each_piece(const VerletList& list, size_t lo, size_t hi, Fn&& fn) {
  // The pieces tile the slots in order (a few dozen per thread): from the first that ends past lo.
  size_t p = 0;
  for (size_t step = list.piece_count(); step > 0; step /= 2)
    while (p + step <= list.piece_count() && list.piece(p + step - 1).end <= lo) p += step;
  for (; p < list.piece_count(); ++p) {
    const VerletList::Piece piece = list.piece(p);
    if (piece.first >= hi) break;
    const size_t from = std::max(lo, piece.first), to = std::min(hi, piece.end);
    if (from < to) fn(piece, from, to);
  }
}

// The kernel over spheres [lo, hi), piece by piece of the list.
void run_kernel(PairRangeKernel kernel, const PairKernelArgs& args, const VerletList& list, size_t lo, size_t hi,
                PairKernelState& k) {
  for_each_piece(list, lo, hi, [&](const VerletList::Piece& p, size_t from, size_t to) {
    PairKernelArgs piece_args = args;
    piece_args.nbr = p.nbr;
    piece_args.nbr_base = p.base;
    kernel(piece_args, from, to, k);
  });
}

// The blocks of slots outside [lo, hi) that the pairs of spheres [lo, hi) reach (PairKernelState::spill_at), in
// order, and where each starts in the spill. With pairs under their lower slot these are the first cells of
// the next thread's share and, through the periodic boundary, the last cells of the box.
void blocks_reached(const VerletList& list, size_t lo, size_t hi, size_t n, std::vector<uint32_t>& blocks,
                    std::vector<uint32_t>& spill_at) {
  constexpr int kShift = PairKernelState::kSpillBlockShift;
  spill_at.assign((n >> kShift) + 1, 0);
  blocks.clear();
  if (lo == 0 && hi >= n) return;  // one thread: nothing lies outside (no pass over a list of 45 MB at 10^6)
  for_each_piece(list, lo, hi, [&](const VerletList::Piece& p, size_t from, size_t to) {
    for (uint32_t k = list.offsets()[from]; k < list.offsets()[to]; ++k) {
      const size_t j = p.nbr[k - p.base];
      if (j < lo || j >= hi) spill_at[j >> kShift] = 1;
    }
  });
  for (size_t b = 0; b < spill_at.size(); ++b)
    if (spill_at[b]) {
      spill_at[b] = static_cast<uint32_t>(blocks.size() * PairKernelState::kSpillBlock);
      blocks.push_back(static_cast<uint32_t>(b));
    }
}
}  // namespace

uint64_t PairForces::stolen_chunks() const {
  uint64_t n = 0;
  for (const ThreadState& ts : threads_) n += ts.stolen;
  return n;
}

void PairForces::run_stolen_chunk(const PairKernelArgs& args, const VerletList& list, PairRangeKernel kernel, int t,
                                  size_t lo, size_t hi) {
  constexpr int kShift = PairKernelState::kSpillBlockShift;
  if (lo >= hi) return;  // a thread with (almost) no spheres has empty chunks
  ThreadState& ts = threads_[t];
  // The blocks of the chunk's own slots and of every slot its pairs reach, each once in the steal spill.
  auto mark = [&ts](size_t block) {
    if (ts.steal_at[block] != kNoBlock) return;
    ts.steal_at[block] = static_cast<uint32_t>(ts.steal_blocks.size() * PairKernelState::kSpillBlock);
    ts.steal_blocks.push_back(static_cast<uint32_t>(block));
  };
  for (size_t b = lo >> kShift; b <= (hi - 1) >> kShift; ++b) mark(b);
  for_each_piece(list, lo, hi, [&](const VerletList::Piece& p, size_t from, size_t to) {
    for (uint32_t k = list.offsets()[from]; k < list.offsets()[to]; ++k) mark(p.nbr[k - p.base] >> kShift);
  });
  ts.steal_spill.resize(3 * ts.steal_blocks.size() * PairKernelState::kSpillBlock, 0);
  ts.k.own_lo = ts.k.own_hi = 0;
  ts.k.spill = ts.steal_spill.data();
  ts.k.spill_at = ts.steal_at.data();
  run_kernel(kernel, args, list, lo, hi, ts.k);
  ts.entries += list.offsets()[hi] - list.offsets()[lo];
  ++ts.stolen;
}

void PairForces::compute(const PairInputs& in, const VerletList& list, ThreadPool& pool, PairOutputs& out) {
  const size_t n = in.coords.count;
  const int nthreads = pool.size();
  // The threads' reaches change only with the list (or the thread count): found once per build.
  const bool reach_known = reach_stamp_ == list.build_stamp() && reach_threads_ == nthreads;
  if (!reach_known) balance(list, nthreads);
  const std::vector<size_t>& bounds = bounds_;
  const uint32_t* offsets = list.offsets().data();

  // Identity ids when the caller keeps spheres unsorted.
  std::vector<uint32_t> identity;
  const uint32_t* id = in.coords.id;
  if (!id) {
    identity.resize(n);
    for (size_t i = 0; i < n; ++i) identity[i] = static_cast<uint32_t>(i);
    id = identity.data();
  }
  const bool offsets_used = in.offsets;

  const PairKernelArgs args{in.coords.x, in.coords.y, in.coords.z, offsets_used ? in.off_x : nullptr,
                            offsets_used ? in.off_y : nullptr, offsets_used ? in.off_z : nullptr,
                            in.vel_x, in.vel_y, in.vel_z, in.coords.type, id, offsets,
                            nullptr, 0, coeff_.data(), ntypes_, in.box, 1.0 / in.box,
                            in.seed, in.step, kappa_, random_amplitude_,
                            scale_.force_to_fixed, scale_.energy_to_fixed, scale_.max_pair_force,
                            heavy_pair_force_for(scale_, list.max_degree()), scale_.max_pair_energy,
                            n, n >= kFirstReadPrefetchSlots ? list.first_read_lead() : 0};
  // Without friction there is no noise either (lambda^2 = 2 kappa kT): no draws.
  const PairRangeKernel kernel = pair_kernel_for(uniform_n_, random_amplitude_ != 0.0, ntypes_ == 1, offsets_used, compute_energy_);

  if (!reach_known) {
    // Each thread's reach, longest list and chunks, in a pass of their own: a thread that steals at this
    // step needs the others' chunks and the longest list of all (at a build, a step in seven at 32000
    // spheres, the threads of a split by the old rates finished 9% apart without steals).
    pool.run([&](int t) {
      ThreadState& ts = threads_[t];
      const size_t lo = bounds[t], hi = bounds[t + 1];
      blocks_reached(list, lo, hi, n, ts.spill_blocks, ts.spill_at);
      ts.longest = 0;
      for (size_t i = lo; i < hi; ++i) ts.longest = std::max<size_t>(ts.longest, offsets[i + 1] - offsets[i]);
      ts.chunks.assign(1, lo);
      if (list.piece_count() > static_cast<size_t>(nthreads)) {
        // The list's own pieces (a few dozen per thread), cut at [lo, hi): a kernel call ends at a piece's end
        // (run_kernel), and chunks across them made twice the calls, each with its batch flushed and its list
        // prefetches started afresh (32000 spheres, two threads: the pair loop 3% slower).
        for (size_t p = 0; p < list.piece_count(); ++p)
          if (list.piece(p).first > lo && list.piece(p).first < hi) ts.chunks.push_back(list.piece(p).first);
      } else {
        const size_t parts = std::max<size_t>(1, std::min(kChunksPerThread, (hi - lo) / kLeastChunkSpheres));
        for (size_t c = 1; c < parts; ++c)  // by list entries, as the split between threads
          ts.chunks.push_back(static_cast<size_t>(std::lower_bound(offsets + ts.chunks.back(), offsets + hi,
                                                                   offsets[lo] + (offsets[hi] - offsets[lo]) * c / parts) - offsets));
      }
      ts.chunks.push_back(hi);
      ts.steal_at.assign((n >> PairKernelState::kSpillBlockShift) + 1, kNoBlock);
      ts.steal_blocks.clear();  // steal_at is new
    });
    longest_ = 0;
    for (const ThreadState& ts : threads_) longest_ = std::max(longest_, ts.longest);
    reach_stamp_ = list.build_stamp();
    reach_threads_ = nthreads;
  }

  const bool cleared = in.forces_zero && out.f.size() == 3 * n;
  out.f.resize(3 * n);  // each thread clears its own share, unless the caller did
  // Work stealing (parallel/chunk_claim.h) on top of the measured-rate split, which keeps the steals to the
  // end of the loop.
  const bool steal = nthreads > 1;
  for (int t = 0; t < nthreads; ++t)
    claims_[t].reset(steal ? static_cast<uint32_t>(threads_[t].chunks.size() - 1) : 0);
  pool.run([&](int t) {
    const auto started = std::chrono::steady_clock::now();
    ThreadState& ts = threads_[t];
    const size_t lo = bounds[t], hi = bounds[t + 1];
    for (const uint32_t b : ts.steal_blocks) ts.steal_at[b] = kNoBlock;  // the last step's, already added
    ts.steal_blocks.clear();
    ts.steal_spill.clear();
    if (!cleared) std::fill(out.f.begin() + 3 * lo, out.f.begin() + 3 * hi, int64_t{0});
    const size_t need = 3 * ts.spill_blocks.size() * PairKernelState::kSpillBlock;
    // The reach changes a little at every rebuild: room for an eighth more, so that the buffer is not
    // reallocated (and the allocator's heap fragmented) each time it grows by a block.
    if (ts.spill.capacity() < need) ts.spill.reserve(need + need / 8);
    ts.spill.assign(need, 0);
    ts.scratch.prepare(ts.k, out.f.data(), steal ? longest_ : ts.longest);
    ts.min_r2.assign(static_cast<size_t>(ntypes_) * ntypes_, std::numeric_limits<double>::infinity());
    ts.k.min_r2 = ts.min_r2.data();
    ts.k.own_lo = lo;  // the own chunks' targets; a stolen chunk sets its own after them
    ts.k.own_hi = hi;
    ts.k.spill = need > 0 ? ts.spill.data() : nullptr;
    ts.k.spill_at = ts.spill_at.data();
    auto run_own = [&](size_t from_slot, size_t to_slot) {
      run_kernel(kernel, args, list, from_slot, to_slot, ts.k);
      ts.entries += offsets[to_slot] - offsets[from_slot];
    };
    if (!steal) {
      run_own(lo, hi);
    } else {
      for (long c; (c = claims_[t].take_front()) >= 0;) run_own(ts.chunks[c], ts.chunks[c + 1]);
      // The steal spill stays below a sixteenth of the slots (1.5 B per sphere: the memory budget at 10^6
      // spheres), or 2^16 slots (1.5 MB) where that is more: a stolen chunk's blocks with those its pairs
      // reach are a twentieth of the slots at 32000 spheres, so a sixteenth let a thread steal one chunk.
      const size_t steal_room = std::max(n / 16, kLeastStealSpillSlots);
      for (int u = (t + 1) % nthreads; u != t; u = (u + 1) % nthreads)
        for (long c; ts.steal_blocks.size() * PairKernelState::kSpillBlock < steal_room && (c = claims_[u].take_back()) >= 0;)
          run_stolen_chunk(args, list, kernel, t, threads_[u].chunks[c], threads_[u].chunks[c + 1]);
    }
    ts.busy_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  });

  int heavy = 0;
  const PairKernelState* bad = nullptr;
  for (const ThreadState& ts : threads_) {
    const PairKernelState& k = ts.k;
    heavy += k.heavy;
    if (k.failed && (!bad || k.bad_i < bad->bad_i || (k.bad_i == bad->bad_i && k.bad_j < bad->bad_j))) bad = &k;
  }
  if (bad || heavy >= kMaxHeavyPairsPerStep) {
    std::vector<uint32_t> slot_of(n);
    for (size_t s = 0; s < n; ++s) slot_of[id[s]] = static_cast<uint32_t>(s);
    std::ostringstream msg;
    msg << "fixed-point overflow at step " << in.step << ": ";
    if (bad) {
      const uint32_t si = slot_of[bad->bad_i], sj = slot_of[bad->bad_j];
      msg << "pair of spheres " << bad->bad_i << " (body " << in.coords.body[si] << ", type " << in.coords.type[si]
          << ") and " << bad->bad_j << " (body " << in.coords.body[sj] << ", type " << in.coords.type[sj]
          << ") at r = " << bad->bad_r << " has force " << bad->bad_f << " (" << bad->bad_f / scale_.force_unit
          << " F0; limit 2^24 F0 = " << scale_.max_pair_force << ")";
    } else {
      const double heavy_f = heavy_pair_force_for(scale_, list.max_degree());
      msg << heavy << " pairs have forces above " << heavy_f / scale_.force_unit << " F0 = " << heavy_f << " (limit "
          << kMaxHeavyPairsPerStep << " per step, with up to " << list.max_degree() << " neighbours per sphere)";
    }
    msg << "; spheres overlap far too deeply: use a smaller time step, a larger tau_p, or a start without overlaps";
    throw OverflowError(msg.str());
  }

  out.virial = out.energy = 0;
  const int nt = ntypes_;
  out.min_r2.assign(static_cast<size_t>(nt) * nt, std::numeric_limits<double>::infinity());
  for (const ThreadState& ts : threads_) {
    out.virial += ts.k.virial;
    out.energy += ts.k.energy;
    for (int a = 0; a < nt; ++a)
      for (int b = 0; b < nt; ++b) {
        double& m = out.min_r2[a <= b ? a * nt + b : b * nt + a];
        m = std::min(m, ts.min_r2[a * nt + b]);
      }
  }
  if (nthreads == 1) return;
  // Integer sums: adding the threads' spills into the shared array in any grouping gives the same bits (a
  // spill holds zeros for the slots of its blocks that are the thread's own). With pairs under their lower
  // slot nearly all of it lands in the last thread's share: its chunks are shared out (run_chunks).
  pool.run_chunks(n, [&](size_t lo, size_t hi, int) {
    int64_t* f = out.f.data();
    auto add = [&](const std::vector<uint32_t>& blocks, const std::vector<uint32_t>& at, const std::vector<int64_t>& spill) {
      for (const uint32_t b : blocks) {
        const size_t first = size_t{b} << PairKernelState::kSpillBlockShift;
        const int64_t* g = spill.data() + 3 * size_t{at[b]};
        const size_t from = std::max(lo, first), to = std::min(hi, std::min(n, first + PairKernelState::kSpillBlock));
        for (size_t k = 3 * from; k < 3 * to; ++k) f[k] += g[k - 3 * first];
      }
    };
    for (const ThreadState& ts : threads_) {
      add(ts.spill_blocks, ts.spill_at, ts.spill);
      add(ts.steal_blocks, ts.steal_at, ts.steal_spill);
    }
  });
}

}  // namespace fpk
