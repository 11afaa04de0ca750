#include "force/pair_kernel.h"

#include <cstring>
#include <type_traits>

#include "platform/isa_variant.h"

namespace fpk {

FPK_DECLARE_PER_ISA(PairKernelPicker, pair_kernels)

namespace {

// Pairs per batch of the kernel: enough for many full vectors, and for the passes' fixed costs per batch to
// matter little. On the Zen 3 (family 25) machine, spheres4000 one thread, six alternating runs each: pair /
// neighbour time 3.53 at 256 pairs, 3.41 at 512, about the same at 1024 and 2048 (the batch, ~93 B per pair,
// then outgrows L1, but the passes stream through it).
constexpr size_t kPairBatch = 512;

// The widest built level the CPU runs, picked once: pair_kernel_for runs at every step.
struct Chosen {
  PairKernelPicker kernels;
  const char* isa;
};
const Chosen& chosen() {
  static const Chosen c = [] {
    FPK_IF_BUILT_X86_V4(if (x86_levels().v4) return Chosen{pair_kernels_x86_v4(), "x86-64-v4 (AVX-512)"};)
    FPK_IF_BUILT_X86_V3(if (x86_levels().v3) return Chosen{pair_kernels_x86_v3(), "x86-64-v3 (AVX2)"};)
    return Chosen{pair_kernels_baseline(), "baseline"};
  }();
  return c;
}

}  // namespace

void PairKernelScratch::prepare(PairKernelState& k, int64_t* forces, size_t longest_list) {
  const size_t capacity = kPairBatch + longest_list;
  // One block, each array 64-byte aligned (a multiple of 8 entries): the force pass uses full vectors.
  // Eight entries of slack: the AVX-512 separation pass stores whole vectors past the batch's end.
  const size_t stride = (capacity + 8 + 7) / 8 * 8;
  const size_t bytes = stride * PairKernelState::kBatchBytesPerPair + 64;
  if (bytes_.size() < bytes) bytes_.assign(bytes, 0);
  k = PairKernelState();
  k.f = forces;
  k.batch_capacity = capacity;
  k.max_count = longest_list;
  unsigned char* p = bytes_.data();
  p += (64 - reinterpret_cast<uintptr_t>(p) % 64) % 64;
  auto take = [&](auto*& ptr, size_t size) {
    ptr = reinterpret_cast<std::remove_reference_t<decltype(ptr)>>(p);
    p += stride * size;
  };
  take(k.dx, 8);
  take(k.dy, 8);
  take(k.dz, 8);
  take(k.r2, 8);
  take(k.theta, 8);
  take(k.qx, 8);
  take(k.qy, 8);
  take(k.qz, 8);
  take(k.qw, 8);
  take(k.qe, 8);
  take(k.bi, 4);
  take(k.bj, 4);
  take(k.bc, 4);
  take(k.run_i, 4);
  take(k.run_end, 4);
}

PairRangeKernel pair_kernel_for(int uniform_n, bool noise, bool one_type, bool offsets, bool energy) {
  return chosen().kernels(uniform_n, noise, one_type, offsets, energy);
}

const char* pair_kernel_isa() { return chosen().isa; }

PairRangeKernel pair_kernel_for_isa(const char* isa, int uniform_n, bool noise, bool one_type, bool offsets,
                                    bool energy) {
  if (!isa) return nullptr;
  PairKernelPicker kernels = nullptr;
  if (std::strcmp(isa, "baseline") == 0) kernels = pair_kernels_baseline();
  FPK_IF_BUILT_X86_V3(if (std::strcmp(isa, "x86-64-v3") == 0 && x86_levels().v3) kernels = pair_kernels_x86_v3();)
  FPK_IF_BUILT_X86_V4(if (std::strcmp(isa, "x86-64-v4") == 0 && x86_levels().v4) kernels = pair_kernels_x86_v4();)
  return kernels ? kernels(uniform_n, noise, one_type, offsets, energy) : nullptr;
}

}  // namespace fpk
