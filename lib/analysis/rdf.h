// Radial distribution functions of body centres per component pair (SPEC section 6), in a cubic periodic
// box whose side may change from frame to frame (NPT).
//
// A component is a body template (or any integer label 0..C-1). For a frame with N_a bodies of a, N_b of b
// in volume V, bins [r_lo, r_hi) of width dr = r_max / bins and shell volume
// V_s = (4 pi / 3)(r_hi^3 - r_lo^3), with h_ab the number of distinct pairs whose minimum-image distance
// falls in the bin:
//   a != b:  g_ab = h_ab / (N_a N_b V_s / V)
//   a == b:  g_aa = h_aa / (N_a (N_a - 1) V_s / (2 V))
// so an ideal gas of any N gives g = 1 exactly in the mean. r_max <= L/2 in every frame, so the shell lies
// inside the minimum-image cube and V_s is exact. Coordination numbers per frame (number of b centres within
// r_hi of an a centre, and the reverse):
//   a != b:  n_ab = H_ab / N_a,  n_ba = H_ab / N_b;    a == b:  n_aa = 2 H_aa / N_a
// with H the cumulative pair count. Each frame is normalised with its own V and the frame values are
// averaged, so volume changes do not smear the normalisation.
//
// Error bars: the frame values are kept as block sums with a bounded memory (at most 128 blocks; when full,
// neighbouring blocks merge and the block length doubles), and the standard error of every bin comes from
// the spread of the block means (analysis/block_average.h). Consecutive frames are correlated; blocks of
// many frames absorb that.
//
// Pair search: all pairs, O(N^2) per frame (fine for the thousands of bodies of the paper's studies).
// The composition (N_a per component) must be the same in every frame.
#pragma once

#include <cstddef>
#include <vector>

#include "math/vec3.h"
#include "model/system.h"

namespace fpk {

struct RdfCurve {
  int a = 0, b = 0;                 // component pair, a <= b
  std::vector<double> g, g_err;     // per bin; NaN when N_a N_b (or N_a (N_a - 1)) is 0
  std::vector<double> n_ab, n_ab_err;  // b centres within r_hi of an a centre
  std::vector<double> n_ba, n_ba_err;  // a centres within r_hi of a b centre (== n_ab when a == b)
};

struct RdfResult {
  std::vector<double> r_lo, r_hi, r;  // bin edges and centres
  std::vector<RdfCurve> curves;       // pairs (0,0), (0,1), ..., (0,C-1), (1,1), ..., (C-1,C-1)
  std::vector<size_t> counts;         // N_a per component
  size_t frames = 0;
  size_t blocks = 0;                  // blocks behind the error bars (0 or 1: errors are NaN)
  const RdfCurve& curve(int a, int b) const;  // either order; throws Error if out of range
};

class RdfAccumulator {
 public:
  // Throws Error for components < 1, r_max <= 0 or bins < 1.
  RdfAccumulator(int components, double r_max, int bins);

  // pos: body centres (wrapped or not), component: label per body in [0, components), box: side L.
  // Throws Error if r_max > L/2, a label is out of range, sizes differ or the composition changed.
  void add_frame(const std::vector<Vec3>& pos, const std::vector<int>& component, double box);
  // Components are the template indices of s (components must be >= s.templates.size()).
  void add_frame(const System& s);

  size_t frames() const { return frames_; }
  int components() const { return components_; }
  double r_max() const { return r_max_; }
  // Means over all frames; errors from up to `blocks` blocks of frames.
  RdfResult result(size_t blocks = 10) const;

 private:
  int pair_index(int a, int b) const;
  void add_values(const std::vector<double>& v);

  int components_, bins_;
  double r_max_;
  std::vector<size_t> counts_;
  size_t frames_ = 0;
  // Frame-value layout: for each pair p, [g (bins), n_ab (bins), n_ba (bins)].
  size_t width_ = 0;
  std::vector<double> total_;
  std::vector<std::vector<double>> chunks_;  // full blocks: sums over chunk_len_ frames
  std::vector<double> open_;
  size_t open_count_ = 0, chunk_len_ = 1;
};

// The first coordination shell of a noisy g(r): its first peak and first minimum, with hysteresis so that
// noise is not taken for structure. g is smoothed by a running mean over +-smooth bins; a change counts when it
// exceeds twice the standard error of the smoothed value (the bins' block errors / sqrt(window)), or 1e-6 where
// the errors are zero or unknown. The first peak is the highest smoothed g from where it first exceeds 1 until
// it has dropped significantly (the first shell, not the global maximum, which in a crystal can be a later
// shell); the first minimum is the lowest smoothed g after that until g has risen significantly. Taking the
// first local minimum instead would, in a small sample, often find a noise dip inside the peak.
struct RdfShell {
  int peak = -1;     // bin of the first peak: the highest raw g below the first minimum; -1: g never above 1
  int min_bin = -1;  // bin of the first minimum; -1: g does not rise again significantly below r_max
  double r_min;      // the first minimum's bin centre, the usual contact distance; NaN without one
};
RdfShell rdf_first_shell(const RdfResult& rdf, const RdfCurve& curve, int smooth);

// A per-edge quantity (n_ab, n_ba or their errors) at distance r: linear interpolation between the bin edges
// r_hi, from 0 at r = 0; NaN if the sizes do not match the bins.
double value_at_edges(const RdfResult& rdf, const std::vector<double>& per_edge, double r);
// Coordination number n_ab at distance r.
inline double coordination_at(const RdfResult& rdf, const RdfCurve& curve, double r) {
  return value_at_edges(rdf, curve.n_ab, r);
}

}  // namespace fpk
