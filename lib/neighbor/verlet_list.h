// Neighbour search: a cell list builds a Verlet list with a skin, holding each
// pair of spheres from different bodies once (under the smaller index), and the
// list is rebuilt only when some sphere may have moved more than half the skin.
//
// Motion is measured in fractional coordinates s = r / L, so a change of the box
// counts as motion: with delta = L0 max|s - s0| since the build at box L0, a pair
// that was outside r_c + skin is still outside r_c at box L if
//   (L / L0) (r_c + skin - 2 delta) > r_c,  i.e.  2 delta < skin - r_c (L0 / L - 1).
// Pairs beyond their cutoff contribute nothing, so the skin and the rebuild
// schedule never change a result.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fpk {

struct SphereCoords {
  const double* x;
  const double* y;
  const double* z;
  const int32_t* body;
  const int32_t* type;
  size_t count;
};

class VerletList {
 public:
  // cut[a * ntypes + b] is the interaction cutoff r_c,ab; max_cut its largest value.
  void configure(std::vector<double> cut, int ntypes, double skin);

  void build(const SphereCoords& s, double box);
  bool needs_rebuild(const SphereCoords& s, double box) const;

  // Pairs (i, neighbours[k]) for k in [offsets[i], offsets[i+1]), neighbours[k] > i.
  const std::vector<uint32_t>& offsets() const { return offsets_; }
  const std::vector<uint32_t>& neighbours() const { return neighbours_; }
  size_t pair_count() const { return neighbours_.size(); }
  uint64_t build_count() const { return builds_; }
  double max_cut() const { return max_cut_; }
  double skin() const { return skin_; }

  // Contiguous ranges of i with about equal pair counts, one per thread.
  std::vector<size_t> partition(int parts) const;

 private:
  std::vector<double> list_cut2_;
  int ntypes_ = 0;
  double skin_ = 0.0;
  double max_cut_ = 0.0;
  std::vector<uint32_t> offsets_, neighbours_;
  std::vector<double> ref_s_;  // fractional positions at the last build
  double ref_box_ = 0.0;
  uint64_t builds_ = 0;
};

}  // namespace fpk
