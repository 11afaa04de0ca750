// Neighbour search: a cell list builds a Verlet list with a skin, holding each
// pair of spheres from different bodies once (under the smaller slot), and the
// list is rebuilt only when some sphere may have moved more than half the skin.
//
// Spheres live in "slots". The simulation keeps its sphere arrays sorted by cell
// (spatial_order(), applied at every rebuild), so the spheres a pair loop visits
// together also sit together in memory; SphereCoords::id maps a slot back to the
// sphere id that keys the pair noise and names spheres in messages.
//
// Motion is measured in fractional coordinates s = r / L, so a change of the box
// counts as motion: with delta_i = L0 |s_i - s0_i| since the build at box L0, a pair
// that was outside r_c + skin is still outside r_c at box L if
//   (L / L0) (r_c + skin - delta_i - delta_j) > r_c,  i.e.  delta_i + delta_j < skin - r_c (L0 / L - 1).
// With 2 max delta for delta_i + delta_j that is the usual half-skin rule. Where the
// slots were in cell order at the build, the pairs are bounded by cells instead
// (needs_rebuild_by_cells()): the largest displacement of a million spheres then
// needs a second one near it before a rebuild, not merely itself (10^6 spheres at
// skin 0.3: 150 rebuilds per 1000 steps instead of 170; 4000: 131 instead of 137).
// Pairs beyond their cutoff contribute nothing, so the skin and the rebuild
// schedule never change a result.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "neighbor/size_collections.h"

namespace fpk {

struct SphereCoords {
  const double* x;
  const double* y;
  const double* z;
  const int32_t* body;
  const int32_t* type;
  size_t count;
  const uint32_t* id;  // sphere id of each slot; nullptr: slot = id
};

class ThreadPool;

class VerletList {
 public:
  // cut[a * ntypes + b] is the interaction cutoff r_c,ab; max_cut its largest value.
  void configure(std::vector<double> cut, int ntypes, double skin);
  // Another skin for the same cutoffs: the next needs_rebuild() says yes.
  void set_skin(double skin);

  void build(const SphereCoords& s, double box, ThreadPool* pool = nullptr);
  // The slots in cell order (stable within a cell): order[k] is the slot that should move to slot k.
  void spatial_order(const SphereCoords& s, double box, std::vector<uint32_t>& order,
                     ThreadPool* pool = nullptr) const;
  bool needs_rebuild(const SphereCoords& s, double box, ThreadPool* pool = nullptr) const;

  // Pairs (i, neighbours[k]) for k in [offsets[i], offsets[i+1]), each pair once: neighbours[k] > i, except
  // with size collections (a large size ratio, see size_collections.h), where a pair of spheres of two
  // collections is listed under the sphere of the collection that searches the other's grid.
  const std::vector<uint32_t>& offsets() const { return offsets_; }
  // True when every pair is listed under its lower slot (no size collections at the last build): then the pairs of
  // spheres i >= s only touch slots >= s.
  bool lower_slot_first() const { return !by_class_; }
  // The list stays in the pieces that its building threads wrote, several per thread (joining them into one
  // array would hold a second copy of all but the first at once): piece p lists the neighbours of spheres
  // [first, end), entry k of offsets()'s numbering at nbr[k - base]; the pieces tile the slots in order.
  struct Piece {
    size_t first, end;
    const uint32_t* nbr;
    uint32_t base;
  };
  size_t piece_count() const { return pieces_.size(); }
  Piece piece(size_t p) const {
    return Piece{piece_first_[p], piece_first_[p + 1], pieces_[p].data(), offsets_[piece_first_[p]]};
  }
  // The neighbours of sphere i: neighbours_of(i)[0 .. offsets()[i + 1] - offsets()[i]).
  const uint32_t* neighbours_of(size_t i) const;
  size_t pair_count() const { return offsets_.empty() ? 0 : offsets_.back(); }
  // A bound on any sphere's neighbour count at the last build, at least kBoundedDegree (math/fixed_point.h): the
  // exact largest count where it exceeds that, counted only when the cells' occupancies do not rule it out.
  uint32_t max_degree() const { return max_degree_; }
  // The memory the list holds (offsets and the pieces' capacities).
  size_t list_bytes() const;
  uint64_t build_count() const { return builds_; }
  // Different for every build of every list in the process (never 0): what a cache of anything derived from
  // the list is keyed on.
  uint64_t build_stamp() const { return stamp_; }
  double max_cut() const { return max_cut_; }
  // How far ahead of sphere i, in slots, the pair loop first reads a slot's data when the list was built on
  // cell-ordered slots: the last cell of i's stencil, (side^2 + side + 1) cells on; 0 otherwise.
  size_t first_read_lead() const { return first_read_lead_; }
  double skin() const { return skin_; }

  // Contiguous ranges of i, one per thread, with about equal pair counts, or with pair counts in proportion to
  // share[0 .. parts) where share is given.
  std::vector<size_t> partition(int parts, const double* share = nullptr) const;

 private:
  std::vector<double> list_cut2_;
  std::vector<double> cut_;  // the cutoffs configure() was given
  int ntypes_ = 0;
  double skin_ = 0.0;
  double max_cut_ = 0.0;
  struct CellGrid {
    int side = 0;                        // cells per box side; 0: too few cells, all pairs are candidates
    std::vector<uint32_t> head, sorted;  // slots of cell c: sorted[head[c] .. head[c+1])
    std::vector<uint32_t> cell_of;
    bool in_slot_order = false;          // sorted[k] == k: the slots were already in cell order
  };
  int cells_per_side(double box, size_t n, double range) const;
  std::vector<size_t> count_per_type(const SphereCoords& s) const;
  // The grid's cell order is the slots' own (the simulation sorted them with spatial_order()).
  bool slots_in_cell_order() const;
  // Whether the list ranges of the type pairs present differ by more than 1.5x and group into two or more size
  // collections; then col holds them with their grids for this box.
  bool plan_collections(const std::vector<size_t>& per_type, double box, SizeCollections& col) const;
  // The global cell (size_collections.h) of a sphere of type t at wrapped fractional position (fx, fy, fz).
  static uint32_t collection_cell(const SizeCollections& col, int t, double fx, double fy, double fz);
  void build_by_collection(const SphereCoords& s, double box, ThreadPool* pool);
  // Makes the pieces' offsets global; checks every sphere's neighbour count unless degrees_bounded.
  void join_parts(size_t n, const SphereCoords& s, bool degrees_bounded, ThreadPool* pool);
  // The pieces' slots for n spheres on the pool's threads: an even split into a few dozen per thread.
  void lay_out_pieces(size_t n, const ThreadPool* pool);
  void reserve_for_uniform_density(const std::vector<size_t>& per_type, double box);
  void size_pieces(size_t n);
  void fill_grid(const double* fx, const double* fy, const double* fz, size_t n, CellGrid& g, ThreadPool* pool) const;
  // Heads and order of a grid whose cell_of is filled, over ncell cells.
  void index_grid(CellGrid& g, size_t ncell, ThreadPool* pool) const;
  bool needs_rebuild_by_cells(const SphereCoords& s, double box, double allowed, double next_allowed,
                              ThreadPool* pool) const;
  // needs_rebuild_by_cells' per-cell arrays, kept from one call to the next until the list is rebuilt: at 10^6
  // spheres they are five arrays of 1.9 MB, which came fresh from mmap, page faults and zeroing included, at
  // nearly every step (1-1.5% of a step in perf). spatial_order() and build() drop them, so that they never
  // add to a rebuild's peak memory (and needs_rebuild() must not run on one list from two threads at once).
  struct CellScratch {
    std::vector<double> first, second, near1, near2, scratch;
  };
  mutable CellScratch cell_scratch_;

  std::vector<uint32_t> offsets_;
  std::vector<std::vector<uint32_t>> pieces_;  // piece p: spheres [piece_first_[p], piece_first_[p + 1])
  std::vector<size_t> piece_first_, part_used_;  // part_used_[p]: the entries piece p holds
  std::vector<size_t> part_peak_;  // the most room piece p's last build asked for (its entries and candidates)
  CellGrid grid_;
  std::vector<double> frac_x_, frac_y_, frac_z_;  // wrapped fractional positions at the last build
  double ref_box_ = 0.0;
  bool by_class_ = false;  // the last build listed pairs by size collection
  uint32_t max_degree_ = 0;
  SizeCollections collections_;  // the last build's, when by_class_
  bool cell_ordered_ = false;
  size_t first_read_lead_ = 0;  // the slots were in grid_ cell order at the last build: cell c's are head[c] ..
  uint64_t builds_ = 0;
  uint64_t stamp_ = 0;
};

}  // namespace fpk
