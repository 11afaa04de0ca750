// Size collections of a polydisperse mixture's neighbour search (VerletList::build with size classes): the
// sphere types grouped by list range so that the ranges within a group differ by at most a factor
// kCollectionRangeRatio, as LAMMPS groups them for `neigh_modify collection/interval` ("multi" lists). Each
// collection gets a cell grid sized by its own largest range; a pair of collections is searched from one side
// over the other's grid. The cost then follows the number of collections (log2 of the size ratio), not the
// number of types: 25 classes of a 20:1 log-normal are 4 collections.
#pragma once

#include <cstddef>
#include <vector>

namespace fpk {

// Within a collection the largest list range is at most this times the smallest (a small sphere then scans a
// 27-cell stencil at most twice its own range wide).
constexpr double kCollectionRangeRatio = 2.0;

struct SizeCollections {
  std::vector<int> of_type;        // the collection of each type, -1 for a type with no spheres
  std::vector<double> range;       // per collection: the largest list range of a type pair within it
  std::vector<size_t> count;       // per collection: its spheres
  std::vector<int> side;           // per collection: cells per box side; 0: no grid, all its spheres one cell
  std::vector<size_t> cell_base;   // per collection, and one past: its first cell in the global numbering
  size_t size() const { return range.size(); }
  size_t cells() const { return cell_base.empty() ? 0 : cell_base.back(); }
};

// The types with spheres (per_type[t] > 0), sorted by their own list range (range_tt = sqrt(list_cut2[t nt + t])),
// grouped greedily: a collection takes types while their range is at most kCollectionRangeRatio times its
// first's. Fills of_type, range and count; side and cell_base are the grid's (the caller's).
SizeCollections group_by_range(const std::vector<double>& list_cut2, int ntypes, const std::vector<size_t>& per_type);

// The largest list range of a pair of types from collections c and d.
double collection_pair_range(const SizeCollections& col, const std::vector<double>& list_cut2, int ntypes, int c, int d);

}  // namespace fpk
