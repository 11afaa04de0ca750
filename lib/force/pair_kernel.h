// The inner pair loop's interface. The loop itself (pair_kernel_impl.h) is
// compiled three times on x86-64, for the baseline ISA, x86-64-v3 (AVX2) and
// x86-64-v4 (AVX-512), and pair_kernel_for() picks the widest one the CPU runs.
// The three give the same bits: only + - * / sqrt of IEEE doubles (no FMA:
// -ffp-contract=off), integer Philox and integer sums, lane by lane.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "force/pair_law.h"

namespace fpk {

using int128 = __int128;

struct PairKernelArgs {
  const double *x, *y, *z;     // slot positions
  const double *ox, *oy, *oz;  // offsets from the body centre; nullptr when every offset is zero
  const double *vx, *vy, *vz;  // slot velocities
  const int32_t* type;
  const uint32_t* id;          // slot -> sphere id (noise key)
  const uint32_t* offsets;     // Verlet list: sphere i's neighbours are nbr[offsets[i] - nbr_base ..
  const uint32_t* nbr;         // offsets[i + 1] - nbr_base) (one piece of it, VerletList::Piece)
  uint32_t nbr_base;
  const PairCoeff* coeff;      // ntypes x ntypes
  int ntypes;
  double box, inv_box;
  uint64_t seed, step;
  double kappa, random_amplitude;
  // fixed-point scale (math/fixed_point.h)
  double force_to_fixed, energy_to_fixed, max_pair_force, heavy_pair_force, max_pair_energy;
  // Slots [0, slots); sphere i's loop prefetches the data of slot i + lead (VerletList::first_read_lead; 0: none).
  size_t slots, lead;
};

// Per-thread results and scratch.
struct PairKernelState {
  // Interleaved integer force sums. The thread's own slots [own_lo, own_hi) (its spheres i: no other thread
  // writes there) go straight to f[3 s]; the few outside that its pairs reach go to spill, by blocks of
  // kSpillBlock slots: slot s at spill[3 (spill_at[s / kSpillBlock] + s % kSpillBlock)]. spill is nullptr when
  // the pairs reach no slot outside. For pairs taken from another thread's share the own range is empty: the
  // sums of i go to the spill as well.
  static constexpr int kSpillBlockShift = 8;
  static constexpr size_t kSpillBlock = size_t{1} << kSpillBlockShift;
  int64_t* f = nullptr;
  size_t own_lo = 0, own_hi = SIZE_MAX;
  int64_t* spill = nullptr;
  const uint32_t* spill_at = nullptr;
  int128 virial = 0, energy = 0;
  int heavy = 0;
  // The smallest r^2 of the pairs inside their cutoff, per type pair c = type_i * ntypes + type_j (ntypes^2
  // entries, set to +inf by the caller): what the time-step guard needs, at no extra pass over the list.
  double* min_r2 = nullptr;
  bool failed = false;
  uint32_t bad_i = 0, bad_j = 0;  // sphere ids of the first bad pair (smaller id first)
  double bad_r = 0.0, bad_f = 0.0;
  // The batch of pairs inside their cutoff (pair_kernel_impl.h): batch_capacity entries per array, and
  // at least max_count (the longest list of one sphere in the thread's range) more than the flush point.
  size_t batch_capacity = 0, max_count = 0;
  uint32_t *bi = nullptr, *bj = nullptr, *bc = nullptr;
  double *dx = nullptr, *dy = nullptr, *dz = nullptr, *r2 = nullptr;
  double* theta = nullptr;  // the pairs' noise, where a pass of its own draws it (AVX2)
  int64_t *qx = nullptr, *qy = nullptr, *qz = nullptr, *qw = nullptr, *qe = nullptr;
  uint32_t *run_i = nullptr, *run_end = nullptr;  // the batch's spheres i with pairs, and where their pairs end
  // bytes per batch entry: 5 uint32_t, 5 double, 5 int64_t
  static constexpr size_t kBatchBytesPerPair = 5 * 4 + 5 * 8 + 5 * 8;
};

// Owns the batch arrays of one thread's kernel state.
class PairKernelScratch {
 public:
  // Resets k (sums, flags) and points it at batch arrays large enough for lists of up to longest_list.
  void prepare(PairKernelState& k, int64_t* forces, size_t longest_list);

 private:
  std::vector<unsigned char> bytes_;
};

using PairRangeKernel = void (*)(const PairKernelArgs&, size_t lo, size_t hi, PairKernelState&);
// The kernels of one instruction set, by the scene's properties (pair_kernel_variant.cpp).
using PairKernelPicker = PairRangeKernel (*)(int uniform_n, bool noise, bool one_type, bool offsets, bool energy);

// uniform_n: the exponent of every pair, or 0 when they differ; one_type: the scene has one sphere type;
// offsets: some sphere sits off its body's centre (the virial needs them); energy: sum the potential energy.
PairRangeKernel pair_kernel_for(int uniform_n, bool noise, bool one_type, bool offsets, bool energy);
// The instruction set of the kernel pair_kernel_for() picks on this CPU ("x86-64-v4", ...).
const char* pair_kernel_isa();
// The kernel for one instruction set ("baseline", "x86-64-v3", "x86-64-v4"), or nullptr if it is not built in
// or this CPU cannot run it (the tests compare them all).
PairRangeKernel pair_kernel_for_isa(const char* isa, int uniform_n, bool noise, bool one_type, bool offsets,
                                    bool energy);

}  // namespace fpk
