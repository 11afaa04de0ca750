// The pair loop: walks the Verlet list, evaluates the force law of pair_law.h
// for every pair inside its cutoff, and accumulates forces, the molecular virial
// and (when asked) the energy in fixed point (fixed_point.h). Each thread sums
// into its own integer buffers; the buffers are added in a fixed order, so the
// result is the same bit for bit for any thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "force/pair_kernel.h"
#include "force/pair_law.h"
#include "math/error.h"
#include "math/fixed_point.h"
#include "neighbor/verlet_list.h"
#include "parallel/chunk_claim.h"
#include "parallel/thread_pool.h"

namespace fpk {

struct PairInputs {
  SphereCoords coords;                       // world positions r_i = R_body + d_i
  const double *off_x, *off_y, *off_z;       // d_i = r_i - R_body (not wrapped), for the molecular virial
  const double *vel_x, *vel_y, *vel_z;       // sphere velocities
  bool offsets = true;                       // false when every d_i is zero (no body rotates): the virial skips them
  double box = 0.0;
  uint64_t step = 0;                         // noise counter: the step whose forces these are
  uint64_t seed = 0;
  bool forces_zero = false;                  // PairOutputs::f already holds 3 n zeros (PointBodies::forces_cleared)
};

struct PairOutputs {
  // Fixed-point force on each sphere slot (SphereCoords::id gives the sphere), x y z interleaved: the first
  // thread sums into it directly, so one thread keeps one copy of the forces.
  std::vector<int64_t> f;
  int64_t fx(size_t slot) const { return f[3 * slot + 0]; }
  int64_t fy(size_t slot) const { return f[3 * slot + 1]; }
  int64_t fz(size_t slot) const { return f[3 * slot + 2]; }
  int128 virial = 0;                // sum over pairs of (R_mu - R_nu) . f_ij, fixed point
  int128 energy = 0;                // sum over pairs of phi, fixed point (only if computed)
  // The smallest r^2 of the pairs inside their cutoff, per unordered type pair: [a * ntypes + b] for a <= b
  // (+inf where there is none). Exact minima, so the same for any thread count.
  std::vector<double> min_r2;
};

class PairForces {
 public:

  void configure(std::vector<PairCoeff> coeff, int ntypes, double kappa, double kT, double dt,
                 const FixedPointScale& scale, bool compute_energy, int threads);
  // New coefficients for the same ntypes, keeping the threads' buffers (the start-up relaxation rescales
  // every epsilon at each of its ramp steps).
  void set_coefficients(std::vector<PairCoeff> coeff);
  const PairCoeff& coeff(int a, int b) const { return coeff_[a * ntypes_ + b]; }

  // Throws OverflowError naming the step and the pair when a force leaves the fixed-point range.
  void compute(const PairInputs& in, const VerletList& list, ThreadPool& pool, PairOutputs& out);

  // The threads' shares of the list's pairs, share[t] / sum(share), from the next build on, in place of the
  // shares tuned from measured pair rates (tests: any split must give the same bits).
  void fix_shares(std::vector<double> share);
  const std::vector<size_t>& thread_bounds() const { return bounds_; }  // thread t: spheres [t], [t + 1]
  // Chunks of pairs that a thread took from another's share when it had finished its own, since configure().
  uint64_t stolen_chunks() const;

 private:
  struct ThreadState {
    // Each thread sums its own spheres' forces into PairOutputs::f directly and the slots outside its share
    // that its pairs reach (PairKernelState) here: with pairs under their lower slot, only those of the next
    // thread's first cells.
    std::vector<int64_t> spill;
    std::vector<uint32_t> spill_blocks;  // the blocks of slots outside its own that the thread's pairs reach
    std::vector<uint32_t> spill_at;      // per block of slots: where it starts in spill (PairKernelState)
    size_t longest = 0;                  // the longest neighbour list of the thread's spheres
    std::vector<double> min_r2;  // ntypes^2, by ordered type pair
    PairKernelScratch scratch;
    PairKernelState k;
    double busy_seconds = 0.0;  // in the pair loop since the last build, and the list entries it went through
    uint64_t entries = 0;
    // The thread's spheres in chunks, [chunks[c], chunks[c + 1]): the list's pieces cut to the thread's share
    // where the list has several per thread, else of about equal pair counts. The thread takes them from the
    // front, a thread that has finished its own from the back (claims_).
    std::vector<size_t> chunks;
    // The sums of the chunks this thread took from others (their owner writes the same slots directly
    // meanwhile): every one in the steal spill, by blocks as in spill; steal_at is kNoBlock where no block.
    std::vector<int64_t> steal_spill;
    std::vector<uint32_t> steal_blocks, steal_at;
    uint64_t stolen = 0;  // chunks taken from others, in all
  };
  // Thread t runs the pairs of spheres [lo, hi), a chunk of another thread's, into its steal spill.
  void run_stolen_chunk(const PairKernelArgs& args, const VerletList& list, PairRangeKernel kernel, int t, size_t lo,
                        size_t hi);
  std::unique_ptr<ChunkClaim[]> claims_;  // thread t's untaken chunks
  size_t longest_ = 0;  // the longest list of one sphere, over all threads (the batch room a stolen chunk needs)
  // At each build: the threads' shares of the pairs from the rates (entries per second) they reached since the
  // last, so that they finish together. The thread that writes the spill, or whose spheres' lines the other
  // core last held, is slower per pair; equal pair counts left the other waiting (32000 spheres, 2 threads:
  // 45 us per step). Any split gives the same bits (integer sums), so only the speed depends on the timings.
  void balance(const VerletList& list, int nthreads);
  std::vector<double> share_;
  bool shares_fixed_ = false;
  std::vector<size_t> bounds_;
  // The list build (VerletList::build_stamp()) and thread count that the threads' reaches (and longest lists)
  // were found for.
  uint64_t reach_stamp_ = 0;
  int reach_threads_ = 0;

  std::vector<PairCoeff> coeff_;
  int uniform_n_ = 0;  // the exponent of every pair, or 0 if they differ
  int ntypes_ = 0;
  double kappa_ = 0.0, random_amplitude_ = 0.0;
  FixedPointScale scale_;
  bool compute_energy_ = false;
  std::vector<ThreadState> threads_;
};

}  // namespace fpk
