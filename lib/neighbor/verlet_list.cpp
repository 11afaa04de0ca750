#include "neighbor/verlet_list.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <utility>

#include "math/det_math.h"
#include "math/error.h"
#include "math/fixed_point.h"
#include "neighbor/distance_kernels.h"
#include "parallel/thread_pool.h"

namespace fpk {

namespace {
// Thread t's slots in the passes over all spheres (ThreadPool::range), all of them without a pool.
inline std::pair<size_t, size_t> slots_of_thread(const ThreadPool* pool, size_t n, int t) {
  return pool ? pool->range(n, t) : std::pair<size_t, size_t>{0, n};
}

// part(t) for each thread t of the pool (part(0) alone without one).
template <class Part>
void run_on_threads(ThreadPool* pool, const Part& part) {
  if (pool && pool->size() > 1) pool->run(part);
  else part(0);
}

// The list's pieces per thread (VerletList::lay_out_pieces): a thread that finishes its own builds the others'
// last ones, so that the threads finish the build at most a piece apart. With one piece per thread they ended
// 0.5 ms apart on average (32000 spheres on two threads; a build takes about 5 ms there): the host slows one
// thread or the other, and the first thread's slots hold the pairs across the periodic boundary.
constexpr size_t kPiecesPerThread = 32;
constexpr size_t kLeastPieceSlots = 128;
// Entries a piece is sized beyond a tenth more than its expected part: the tenth covers a large piece's
// fluctuations, this a small one's (128 slots of ~8 entries: ~30 entries either way).
constexpr size_t kPieceSlack = 64;

// fn(p) once for each piece p of the list, on the pool's threads: thread t's pieces are
// [t per_thread, (t + 1) per_thread), taken as ThreadPool::run_stealing takes chunks.
template <class Fn>
void for_each_piece_on_threads(ThreadPool* pool, size_t pieces, const Fn& fn) {
  if (!pool || pool->size() == 1) {
    for (size_t p = 0; p < pieces; ++p) fn(p);
    return;
  }
  const uint32_t per_thread = static_cast<uint32_t>(pieces / static_cast<size_t>(pool->size()));
  pool->run_stealing(per_thread, [&](int owner, uint32_t c, int) { fn(size_t{per_thread} * owner + c); });
}

// Wrapped fractional positions of all spheres, on the pool's threads; returns the first slot whose position is
// not finite, or n.
size_t wrap_all(const SphereCoords& s, double inv_box, double* fx, double* fy, double* fz, ThreadPool* pool) {
  const size_t n = s.count;
  const int parts = pool ? pool->size() : 1;
  std::vector<size_t> first_bad(parts, n);
  auto part = [&](int t) {
    const auto [lo, hi] = slots_of_thread(pool, n, t);
    wrap_fractions(s.x + lo, hi - lo, inv_box, fx + lo);
    wrap_fractions(s.y + lo, hi - lo, inv_box, fy + lo);
    wrap_fractions(s.z + lo, hi - lo, inv_box, fz + lo);
    for (size_t i = lo; i < hi; ++i)
      if (!std::isfinite(fx[i] + fy[i] + fz[i])) {
        first_bad[t] = i;
        break;
      }
  };
  run_on_threads(pool, part);
  for (size_t b : first_bad)
    if (b < n) return b;
  return n;
}

// The cell of a wrapped fractional position, in a grid of cells^3 (row-major, z fastest).
inline uint32_t cell_index(double fx, double fy, double fz, int cells) {
  int c[3] = {static_cast<int>(fx * cells), static_cast<int>(fy * cells), static_cast<int>(fz * cells)};
  for (int& ck : c)
    if (ck >= cells) ck = cells - 1;
  return static_cast<uint32_t>((c[0] * cells + c[1]) * cells + c[2]);
}

// The grid coordinates of cell number c: the inverse of cell_index's numbering.
struct CellCoords {
  int x, y, z;
};
inline CellCoords cell_coords(size_t c, int cells) {
  const size_t side = static_cast<size_t>(cells);
  return {static_cast<int>(c / (side * side)), static_cast<int>((c / side) % side), static_cast<int>(c % side)};
}

// The 27 cells around a cell of a cell-ordered grid as runs of slots: a z column's three cells are one run
// where they do not wrap around the box. A run from cells that do not wrap either needs no periodic images
// (SlotRun::image): with 5 or more cells per side, two neighbouring cells' fractional coordinates differ by
// less than 2 / 5. That is the case of 51% of the cells at 4000 spheres, 73% at 32000 and 91% at 10^6
// (p* = 1); the build 14-15% faster at 4000 and 32000 (one thread, interleaved builds of one fluid).
struct CellStencil {
  size_t cell = SIZE_MAX;
  SlotRun runs[27];
  size_t nruns = 0;
  void set(const uint32_t* head, size_t c, int cells) {
    cell = c;
    nruns = 0;
    const CellCoords at = cell_coords(c, cells);
    auto wraps = [cells](int k) { return k < 0 || k >= cells; };
    for (int ox = -1; ox <= 1; ++ox)
      for (int oy = -1; oy <= 1; ++oy) {
        const int nx = (at.x + ox + cells) % cells, ny = (at.y + oy + cells) % cells;
        const size_t column = (static_cast<size_t>(nx) * cells + ny) * cells;
        const bool column_wraps = cells < 5 || wraps(at.x + ox) || wraps(at.y + oy);
        if (at.z > 0 && at.z + 1 < cells) {
          runs[nruns++] = SlotRun{head[column + at.z - 1], head[column + at.z + 2], column_wraps};
          continue;
        }
        for (int oz = -1; oz <= 1; ++oz) {
          const size_t nc = column + (at.z + oz + cells) % cells;
          runs[nruns++] = SlotRun{head[nc], head[nc + 1], column_wraps || wraps(at.z + oz)};
        }
      }
  }
};

// Makes room for `need` entries in a list piece. The pieces keep their capacity from build to build (the join
// shrinks the list's size, never its capacity), so this reallocates rarely; by a quarter, not the doubling of
// std::vector::resize, because at a million spheres the list is the largest array there is, and a reallocation
// holds the old and the new array at once. peak keeps the most any call needed (what size_pieces sizes by).
inline void ensure_room(std::vector<uint32_t>& piece, size_t need, size_t& peak) {
  peak = std::max(peak, need);
  if (piece.size() >= need) return;
  if (piece.capacity() < need) piece.reserve(need + need / 4 + 64);
  piece.resize(piece.capacity());
}

// box^2 |minimum image of (s_i - s_j)|^2 for wrapped fractional positions (|difference| < 1 per coordinate).
inline double fraction_distance2(double dx, double dy, double dz, double box2) {
  dx -= static_cast<double>((dx > 0.5) - (dx < -0.5));
  dy -= static_cast<double>((dy > 0.5) - (dy < -0.5));
  dz -= static_cast<double>((dz > 0.5) - (dz < -0.5));
  return (dx * dx + dy * dy + dz * dz) * box2;
}
}  // namespace


std::vector<size_t> VerletList::count_per_type(const SphereCoords& s) const {
  std::vector<size_t> per_type(ntypes_, 0);
  if (ntypes_ == 1) per_type[0] = s.count;
  else for (size_t i = 0; i < s.count; ++i) ++per_type[s.type[i]];
  return per_type;
}

// Size collections: when the list ranges of the type pairs present differ by more than 1.5x (a 6:1 mixture:
// 2.4 against 13), a grid sized by the largest would give small spheres hundreds of candidates, or fall
// back to all pairs. The types are then grouped into collections of ranges within 2x (size_collections.h),
// each with a grid sized by its own largest range and capped, as the plain grid, near 2 cells per sphere per
// side (a collection of a few big spheres has no grid at all: its spheres are one cell).
bool VerletList::plan_collections(const std::vector<size_t>& per_type, double box, SizeCollections& col) const {
  double min_range = 0.0, max_range = 0.0;
  for (int a = 0; a < ntypes_; ++a)
    for (int b = 0; b < ntypes_; ++b) {
      if (per_type[a] == 0 || per_type[b] == 0) continue;
      const double r = std::sqrt(list_cut2_[a * ntypes_ + b]);
      min_range = min_range == 0.0 ? r : std::min(min_range, r);
      max_range = std::max(max_range, r);
    }
  if (ntypes_ == 1 || !(max_range > 1.5 * min_range)) return false;
  col = group_by_range(list_cut2_, ntypes_, per_type);
  if (col.size() < 2) return false;  // ranges within 2x: the plain grid, sized by the largest
  col.side.resize(col.size());
  col.cell_base.assign(col.size() + 1, 0);
  for (size_t c = 0; c < col.size(); ++c) {
    col.side[c] = cells_per_side(box, col.count[c], col.range[c]);
    const size_t side = static_cast<size_t>(col.side[c]);
    col.cell_base[c + 1] = col.cell_base[c] + (side == 0 ? 1 : side * side * side);
  }
  return true;
}

uint32_t VerletList::collection_cell(const SizeCollections& col, int t, double fx, double fy, double fz) {
  const int c = col.of_type[t];
  const int side = col.side[c];
  return static_cast<uint32_t>(col.cell_base[c]) + (side == 0 ? 0u : cell_index(fx, fy, fz, side));
}

bool VerletList::slots_in_cell_order() const { return grid_.in_slot_order; }

void VerletList::configure(std::vector<double> cut, int ntypes, double skin) {
  ntypes_ = ntypes;
  skin_ = skin;
  max_cut_ = 0.0;
  list_cut2_.resize(cut.size());
  for (size_t k = 0; k < cut.size(); ++k) {
    max_cut_ = cut[k] > max_cut_ ? cut[k] : max_cut_;
    const double c = cut[k] + skin;
    list_cut2_[k] = c * c;
  }
  cut_ = std::move(cut);
  ref_box_ = 0.0;
}

void VerletList::set_skin(double skin) {
  if (skin == skin_) return;
  configure(cut_, ntypes_, skin);  // copies cut_ before it is moved back
}

int VerletList::cells_per_side(double box, size_t n, double range) const {
  // Cells at least `range` wide, but never many more than spheres: a huge, nearly empty box (or a
  // corrupt one) must not allocate gigabytes. Larger cells only add candidates, never drop a pair.
  const double by_range = box / range;
  const double cap = std::max(3.0, std::ceil(2.0 * det_root(static_cast<double>(n), 3)));
  if (!(by_range >= 0.0)) throw Error("neighbour list: box side " + std::to_string(box) + " is not a positive number");
  const int cells = static_cast<int>(std::min(by_range, cap));
  return cells < 3 ? 0 : cells;  // fewer than 3: a 27-cell stencil would count pairs twice
}

namespace {
// Counting sort of the slots by cell, stable: cell c's slots are sorted[head[c] .. head[c + 1]). On several
// threads each counts and places its own slots, after the lower threads' in each cell (the same order), unless
// the cells outnumber the slots (a sparse box: per-thread counts would cost more than they save).
void sort_by_cell(const std::vector<uint32_t>& cell_of, size_t ncell, std::vector<uint32_t>& head,
                  std::vector<uint32_t>& sorted, ThreadPool* pool) {
  const size_t n = cell_of.size();
  const int parts = pool ? pool->size() : 1;
  head.assign(ncell + 1, 0);
  sorted.resize(n);
  if (parts == 1 || ncell > n) {
    for (size_t i = 0; i < n; ++i) ++head[cell_of[i] + 1];
    for (size_t c = 0; c < ncell; ++c) head[c + 1] += head[c];
    std::vector<uint32_t> fill(head.begin(), head.end() - 1);
    for (size_t i = 0; i < n; ++i) sorted[fill[cell_of[i]]++] = static_cast<uint32_t>(i);
    return;
  }
  // Per thread and cell: its count, then where its next slot goes; thread 0's in head itself, so that two
  // threads need no more memory than one (at 10^6 spheres the sort's scratch is part of the peak). After the
  // placing, the last thread's next of cell c is where cell c + 1 starts.
  std::vector<std::vector<uint32_t>> next(parts - 1);
  auto at_of = [&](int t) { return t == 0 ? head.data() : next[t - 1].data(); };
  run_on_threads(pool, [&](int t) {
    const auto [lo, hi] = slots_of_thread(pool, n, t);
    if (t > 0) next[t - 1].assign(ncell, 0);
    uint32_t* at = at_of(t);
    for (size_t i = lo; i < hi; ++i) ++at[cell_of[i]];
  });
  uint32_t placed = 0;
  for (size_t c = 0; c < ncell; ++c)
    for (int t = 0; t < parts; ++t) placed += std::exchange(at_of(t)[c], placed);
  run_on_threads(pool, [&](int t) {
    const auto [lo, hi] = slots_of_thread(pool, n, t);
    uint32_t* at = at_of(t);
    for (size_t i = lo; i < hi; ++i) sorted[at[cell_of[i]]++] = static_cast<uint32_t>(i);
  });
  const uint32_t* last = at_of(parts - 1);
  for (size_t c = ncell; c-- > 0;) head[c + 1] = last[c];
  head[0] = 0;
}
}  // namespace

void VerletList::fill_grid(const double* fx, const double* fy, const double* fz, size_t n, CellGrid& g,
                           ThreadPool* pool) const {
  const int cells = g.side;
  g.cell_of.resize(n);
  run_on_threads(pool, [&](int t) {
    const auto [lo, hi] = slots_of_thread(pool, n, t);
    for (size_t i = lo; i < hi; ++i) g.cell_of[i] = cell_index(fx[i], fy[i], fz[i], cells);
  });
  index_grid(g, static_cast<size_t>(cells) * cells * cells, pool);
}

void VerletList::index_grid(CellGrid& g, size_t ncell, ThreadPool* pool) const {
  const size_t n = g.cell_of.size();
  const int parts = pool ? pool->size() : 1;
  std::vector<char> ordered(parts, 1);
  run_on_threads(pool, [&](int t) {
    const auto [lo, hi] = slots_of_thread(pool, n, t);
    bool in_order = true;  // written to the shared flags once: they share a cache line
    for (size_t i = lo + 1; i < hi && in_order; ++i) in_order = g.cell_of[i - 1] <= g.cell_of[i];
    ordered[t] = in_order;
  });
  bool in_order = n > 0;
  for (int t = 0; t < parts; ++t) {
    const size_t lo = slots_of_thread(pool, n, t).first;
    in_order = in_order && ordered[t] && (lo == 0 || lo >= n || g.cell_of[lo - 1] <= g.cell_of[lo]);
  }
  g.in_slot_order = in_order;
  if (!in_order) {
    sort_by_cell(g.cell_of, ncell, g.head, g.sorted, pool);
    return;
  }
  // The simulation sorts the slots by cell just before a build: then cell c's slots start at the first slot
  // of a cell >= c, and every head is written once, by the thread whose slots cross it (the one-thread
  // counting sort was a tenth of a two-thread rebuild at 32000 spheres).
  g.head.resize(ncell + 1);
  g.sorted.resize(n);
  run_on_threads(pool, [&](int t) {
    const auto [lo, hi] = slots_of_thread(pool, n, t);
    for (size_t i = lo; i < hi; ++i) {
      g.sorted[i] = static_cast<uint32_t>(i);
      for (size_t c = i == 0 ? 0 : g.cell_of[i - 1] + size_t{1}; c <= g.cell_of[i]; ++c) g.head[c] = static_cast<uint32_t>(i);
    }
    if (lo < hi && hi == n)
      for (size_t c = g.cell_of[n - 1] + size_t{1}; c <= ncell; ++c) g.head[c] = static_cast<uint32_t>(n);
  });
}

void VerletList::spatial_order(const SphereCoords& s, double box, std::vector<uint32_t>& order,
                               ThreadPool* pool) const {
  cell_scratch_ = CellScratch();  // the rebuild that follows needs the memory
  const size_t n = s.count;
  const double inv_box = 1.0 / box;
  SizeCollections col;
  const bool by_collection = plan_collections(count_per_type(s), box, col);
  const int cells = by_collection ? 0 : std::max(1, cells_per_side(box, n, max_cut_ + skin_));
  // The cells that build() will find (the same wrapping, the same rounding), computed a block at a time so
  // that no n-sized arrays of fractions are needed.
  std::vector<uint32_t> cell_of(n);
  const int parts = pool ? pool->size() : 1;
  std::vector<size_t> first_bad(parts, n);
  auto part = [&](int t) {
    constexpr size_t kBlock = 256;
    double fx[kBlock], fy[kBlock], fz[kBlock];
    const auto [lo, hi] = slots_of_thread(pool, n, t);
    for (size_t b = lo; b < hi; b += kBlock) {
      const size_t m = std::min(kBlock, hi - b);
      wrap_fractions(s.x + b, m, inv_box, fx);
      wrap_fractions(s.y + b, m, inv_box, fy);
      wrap_fractions(s.z + b, m, inv_box, fz);
      for (size_t k = 0; k < m; ++k) {
        if (!std::isfinite(fx[k] + fy[k] + fz[k])) {
          first_bad[t] = b + k;
          return;
        }
        cell_of[b + k] = by_collection ? collection_cell(col, s.type[b + k], fx[k], fy[k], fz[k])
                                       : cell_index(fx[k], fy[k], fz[k], cells);
      }
    }
  };
  run_on_threads(pool, part);
  order.resize(n);
  for (size_t bad : first_bad)
    if (bad < n) {
      for (size_t k = 0; k < n; ++k) order[k] = static_cast<uint32_t>(k);  // build() reports the sphere
      return;
    }
  std::vector<uint32_t> head;
  sort_by_cell(cell_of, by_collection ? col.cells() : static_cast<size_t>(cells) * cells * cells, head, order, pool);
}

void VerletList::build(const SphereCoords& s, double box, ThreadPool* pool) {
  cell_scratch_ = CellScratch();
  const size_t n = s.count;
  const double inv_box = 1.0 / box;
  frac_x_.resize(n);
  frac_y_.resize(n);
  frac_z_.resize(n);
  const size_t bad = wrap_all(s, inv_box, frac_x_.data(), frac_y_.data(), frac_z_.data(), pool);
  if (bad < n)
    throw Error("neighbour list: sphere " + std::to_string(s.id ? s.id[bad] : bad) +
                " has a non-finite position (box " + std::to_string(box) + ")");
  ref_box_ = box;
  ++builds_;
  static std::atomic<uint64_t> last_stamp{0};
  stamp_ = ++last_stamp;

  const std::vector<size_t> per_type = count_per_type(s);
  by_class_ = plan_collections(per_type, box, collections_);
  lay_out_pieces(n, pool);
  if (builds_ == 1) reserve_for_uniform_density(per_type, box);
  cell_ordered_ = false;
  first_read_lead_ = 0;
  grid_.in_slot_order = false;
  if (by_class_) {
    build_by_collection(s, box, pool);
    return;
  }
  collections_ = SizeCollections();
  grid_.side = cells_per_side(box, n, max_cut_ + skin_);
  if (grid_.side > 0) fill_grid(frac_x_.data(), frac_y_.data(), frac_z_.data(), n, grid_, pool);
  const int cells = grid_.side;

  // When the slots are already in cell order (the simulation sorts them just before a build), every slot
  // of a lower cell is a lower slot, the cells of a z column are consecutive slots, and a candidate range
  // is a plain run of slots: the distance loop reads contiguous memory and vectorises.
  const bool cell_ordered = cells > 0 && slots_in_cell_order();
  cell_ordered_ = cell_ordered;
  if (cell_ordered) {  // cells numbered row-major, z fastest: the stencil's last cell is (x + 1, y + 1, z + 1)
    const double side = cells;
    first_read_lead_ = static_cast<size_t>(static_cast<double>(n) * (side * side + side + 1.0) / (side * side * side));
  }

  // Candidates of slot i: the slots j > i of its 27 cells (or all j > i without a grid). Distances come from
  // the wrapped fractional positions: the list only has to be a superset of the pairs within r_c + skin.
  // The loops write every candidate and advance the end only for accepted ones (no branch to mispredict);
  // `out` always has room for the next range's candidates.
  const double* fx = frac_x_.data();
  const double* fy = frac_y_.data();
  const double* fz = frac_z_.data();
  const double box2 = box * box;
  const bool one_type = ntypes_ == 1;
  auto collect = [&](size_t i, std::vector<uint32_t>& out, size_t& used, size_t& peak, CellStencil& stencil) {
    const int32_t bi = s.body[i];
    const double sxi = fx[i], syi = fy[i], szi = fz[i];
    const double* cut2 = &list_cut2_[s.type[i] * ntypes_];
    const RunScan run{fx, fy, fz, s.body, one_type ? nullptr : s.type, cut2, sxi, syi, szi, box2, bi};
    auto scan = [&](const uint32_t* js, size_t count) {
      ensure_room(out, used + count, peak);
      uint32_t* o = out.data() + used;
      size_t m = 0;
      for (size_t k = 0; k < count; ++k) {
        const uint32_t j = js[k];
        const double r2 = fraction_distance2(sxi - fx[j], syi - fy[j], szi - fz[j], box2);
        o[m] = j;
        m += (j > i) & (s.body[j] != bi) & (r2 < cut2[s.type[j]]);
      }
      used += m;
    };
    if (cells == 0) {
      std::vector<uint32_t> all(n - i - 1);
      for (size_t j = i + 1; j < n; ++j) all[j - i - 1] = static_cast<uint32_t>(j);
      scan(all.data(), all.size());
      return;
    }
    if (!cell_ordered) {
      const CellCoords at = cell_coords(grid_.cell_of[i], cells);
      for (int ox = -1; ox <= 1; ++ox)
        for (int oy = -1; oy <= 1; ++oy)
          for (int oz = -1; oz <= 1; ++oz) {
            const size_t c = ((static_cast<size_t>((at.x + ox + cells) % cells) * cells + (at.y + oy + cells) % cells) *
                              cells) + (at.z + oz + cells) % cells;
            scan(grid_.sorted.data() + grid_.head[c], grid_.head[c + 1] - grid_.head[c]);
          }
      return;
    }
    // Cell order: the stencil is runs of slots, the same for every sphere of the cell (computed when the cell
    // changes: the divisions and wraps cost as much as a short scan), of which only slots > i count.
    if (grid_.cell_of[i] != stencil.cell) stencil.set(grid_.head.data(), grid_.cell_of[i], cells);
    SlotRun runs[27];
    size_t nruns = 0, room = 8;
    for (size_t r = 0; r < stencil.nruns; ++r) {
      const size_t lo = std::max<size_t>(stencil.runs[r].lo, i + 1), hi = stencil.runs[r].hi;
      if (hi <= lo) continue;
      runs[nruns++] = SlotRun{lo, hi, stencil.runs[r].image};
      room += hi - lo;
    }
    if (nruns == 0) return;
    ensure_room(out, used + room, peak);
    used += scan_runs(run, runs, nruns, out.data() + used);
  };

  // Each piece lists a contiguous range of slots; read in order, the pieces are the same list for any thread
  // count and whichever thread built them.
  size_pieces(n);
  offsets_.assign(n + 1, 0);
  for_each_piece_on_threads(pool, pieces_.size(), [&](size_t p) {
    std::vector<uint32_t>& piece = pieces_[p];  // keeps its size
    size_t used = 0, peak = 0;
    CellStencil stencil;
    for (size_t i = piece_first_[p]; i < piece_first_[p + 1]; ++i) {
      collect(i, piece, used, peak, stencil);
      offsets_[i + 1] = static_cast<uint32_t>(used);  // local; made global in join_parts
    }
    part_used_[p] = used;
    part_peak_[p] = peak;
  });
  // A sphere's neighbours all sit in the 27 cells around it (cells at least one list range wide): when 27 x
  // the fullest cell is at most kBoundedDegree, no sphere has more and the exact count is skipped.
  uint32_t fullest = 0;
  for (size_t c = 0; cells > 0 && c + 1 < grid_.head.size(); ++c) fullest = std::max(fullest, grid_.head[c + 1] - grid_.head[c]);
  join_parts(n, s, cells > 0 && 27u * fullest <= kBoundedDegree, pool);
}

const uint32_t* VerletList::neighbours_of(size_t i) const {
  // the last piece starting at or before i: the one holding i (an empty piece starting there comes before it)
  const size_t p = static_cast<size_t>(std::upper_bound(piece_first_.begin(), piece_first_.end() - 1, i) -
                                       piece_first_.begin()) - 1;
  return pieces_[p].data() + (offsets_[i] - offsets_[piece_first_[p]]);
}

void VerletList::join_parts(size_t n, const SphereCoords& s, bool degrees_bounded, ThreadPool* pool) {
  const size_t parts = pieces_.size();
  std::vector<size_t> base(parts + 1, 0);
  for (size_t p = 0; p < parts; ++p) base[p + 1] = base[p] + part_used_[p];
  const size_t total = base[parts];
  if (total >= (size_t{1} << 32))
    throw Error("neighbour list: " + std::to_string(total) + " pairs within r_c + skin exceed 2^32");
  for_each_piece_on_threads(pool, parts, [&](size_t p) {  // the same offsets for any thread count
    for (size_t i = piece_first_[p]; p > 0 && i < piece_first_[p + 1]; ++i) offsets_[i + 1] += static_cast<uint32_t>(base[p]);
  });
  max_degree_ = kBoundedDegree;
  if (degrees_bounded) return;

  std::vector<uint32_t> degree(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t count = offsets_[i + 1] - offsets_[i];
    const uint32_t* js = neighbours_of(i);
    degree[i] += count;
    for (uint32_t k = 0; k < count; ++k) ++degree[js[k]];
  }
  uint32_t most = 0;
  for (size_t i = 0; i < n; ++i) {
    most = std::max(most, degree[i]);
    if (degree[i] > kMaxNeighboursPerSphere)
      throw Error("neighbour list: sphere " + std::to_string(s.id ? s.id[i] : i) + " has " +
                  std::to_string(degree[i]) + " neighbours within r_c + skin (limit " +
                  std::to_string(kMaxNeighboursPerSphere) +
                  "): the system is far too dense or the cutoff far too large");
  }
  max_degree_ = std::max(most, kBoundedDegree);
}

void VerletList::build_by_collection(const SphereCoords& s, double box, ThreadPool* pool) {
  const size_t n = s.count;
  const int nt = ntypes_;
  const SizeCollections& col = collections_;
  const int ncol = static_cast<int>(col.size());
  const double* fx = frac_x_.data();
  const double* fy = frac_y_.data();
  const double* fz = frac_z_.data();
  // One grid over all collections: a sphere's cell is its collection's first cell plus its cell in the
  // collection's grid, so that in cell order (the simulation's slots after spatial_order()) each collection's
  // spheres are a block of slots, themselves in the cell order of its own grid.
  grid_.side = 0;
  grid_.cell_of.resize(n);
  run_on_threads(pool, [&](int t) {
    const auto [lo, hi] = slots_of_thread(pool, n, t);
    for (size_t i = lo; i < hi; ++i) grid_.cell_of[i] = collection_cell(col, s.type[i], fx[i], fy[i], fz[i]);
  });
  index_grid(grid_, col.cells(), pool);
  const uint32_t* head = grid_.head.data();
  // The scans read positions in cell order: the slots' own arrays when the slots are in cell order, else copies
  // in that order (at[k] is then the slot at place k, place_of its inverse).
  const bool slot_ordered = slots_in_cell_order();
  std::vector<double> ox, oy, oz;
  std::vector<int32_t> obody, otype;
  std::vector<uint32_t> place_of;
  const uint32_t* at = grid_.sorted.data();
  if (!slot_ordered) {
    ox.resize(n), oy.resize(n), oz.resize(n), obody.resize(n), otype.resize(n), place_of.resize(n);
    for (size_t k = 0; k < n; ++k) {
      const uint32_t i = at[k];
      ox[k] = fx[i], oy[k] = fy[i], oz[k] = fz[i], obody[k] = s.body[i], otype[k] = s.type[i];
      place_of[i] = static_cast<uint32_t>(k);
    }
  }
  const double* px = slot_ordered ? fx : ox.data();
  const double* py = slot_ordered ? fy : oy.data();
  const double* pz = slot_ordered ? fz : oz.data();
  const int32_t* pbody = slot_ordered ? s.body : obody.data();
  const int32_t* ptype = slot_ordered ? s.type : otype.data();

  // Sphere i of type a looks for neighbours in collection d within type_range[a ncol + d], the largest list
  // range of a with d's types, over the columns of d's cells that come that close to i's position (not its
  // cell's): a ball of 1.44 cells (a 9.6 sphere's range among 4.5 ones, in their grid of 10.5 cells) then
  // meets ~40 cells instead of the 125 of the cube around its cell.
  const double box2 = box * box;
  std::vector<double> type_range(static_cast<size_t>(nt) * ncol, 0.0);
  for (int a = 0; a < nt; ++a)
    for (int b = 0; b < nt; ++b)
      if (col.of_type[a] >= 0 && col.of_type[b] >= 0) {
        double& r = type_range[static_cast<size_t>(a) * ncol + col.of_type[b]];
        r = std::max(r, std::sqrt(list_cut2_[static_cast<size_t>(a) * nt + b]));
      }
  // Within range of all of d's cells: its spheres are one run.
  auto spans_all = [&](double range, int d) {
    return col.side[d] == 0 || 2.0 * std::ceil(range * col.side[d] / box) + 1.0 >= col.side[d];
  };
  // How a sphere of type a searches collection d, worked out once per build rather than per sphere (the
  // division and rounding were a seventh of the search loop's time): all of d's spheres as one run, or the
  // cells within `reach` (in d's cell units) of its position, `r` cells either way, whose runs need periodic
  // images unless `near` (the cells do not wrap and span less than 0.4 of the box).
  struct TypeSearch {
    double reach = 0.0;
    int r = 0;
    bool all = true, near = false;
  };
  std::vector<TypeSearch> type_search(static_cast<size_t>(nt) * ncol);
  for (int a = 0; a < nt; ++a)
    for (int d = 0; d < ncol; ++d) {
      TypeSearch& how = type_search[static_cast<size_t>(a) * ncol + d];
      const double range = type_range[static_cast<size_t>(a) * ncol + d];
      how.all = spans_all(range, d);
      if (how.all) continue;
      how.reach = range * col.side[d] / box;
      how.r = static_cast<int>(std::ceil(how.reach));
      how.near = 5 * (how.r + 1) <= 2 * col.side[d];
    }
  // A pair of collections c != d is searched from one side only, the side whose estimated cost is lower:
  // spheres of c each walk the runs of d's cells near them and measure the candidates in them. Few big
  // spheres over many cells of small ones beats many small spheres over mostly empty cells of big ones;
  // between neighbouring collections of similar volume fractions the two are close. A run costs about as much
  // as kRunCost distances (its set-up and the cells' heads).
  constexpr double kRunCost = 8.0;
  // In its own collection a sphere whose range is most of a cell scans the 27 cells around its cell, whose runs
  // are the same for all spheres of the cell: the walk over the columns near its position would skip few of
  // them, and cost more than the scans it saves (binary10to1's small spheres: neighbour search 40% slower).
  constexpr double kFullStencilReach = 0.75;
  auto cost = [&](int c, int d) {
    const double range = collection_pair_range(col, list_cut2_, nt, c, d);
    const double side = col.side[d];
    if (spans_all(range, d)) return static_cast<double>(col.count[c]) * (kRunCost + static_cast<double>(col.count[d]));
    const double reach = range * side / box + 0.6;  // cells met by a ball, about those within this of its centre
    const double runs = 3.14159 * reach * reach, cells = 4.18879 * reach * reach * reach;
    return static_cast<double>(col.count[c]) *
           (kRunCost * runs + cells / (side * side * side) * static_cast<double>(col.count[d]));
  };
  std::vector<char> searches(static_cast<size_t>(ncol) * ncol, 0);  // [c ncol + d]: c's spheres search d's cells
  for (int c = 0; c < ncol; ++c) {
    searches[c * ncol + c] = 1;
    for (int d = c + 1; d < ncol; ++d) {
      const bool from_c = cost(c, d) <= cost(d, c);
      searches[c * ncol + d] = from_c;
      searches[d * ncol + c] = !from_c;
    }
  }

  size_pieces(n);
  offsets_.assign(n + 1, 0);
  for_each_piece_on_threads(pool, pieces_.size(), [&](size_t p) {
    std::vector<uint32_t>& out = pieces_[p];
    size_t used = 0, peak = 0;
    constexpr size_t kRuns = 64;
    SlotRun runs[kRuns];
    CellStencil stencil;
    for (size_t i = piece_first_[p]; i < piece_first_[p + 1]; ++i) {
      const int a = s.type[i];
      const int c = col.of_type[a];
      const size_t place = slot_ordered ? i : place_of[i];
      const RunScan scan{px, py, pz, pbody, ptype, &list_cut2_[static_cast<size_t>(a) * nt], fx[i], fy[i], fz[i], box2, s.body[i]};
      size_t nruns = 0, room = 8;
      // Scans the runs collected so far; places become slots, and within i's own collection only slots > i
      // stay (in cell order the runs already start past i).
      auto flush = [&](bool own) {
        if (nruns == 0) return;
        ensure_room(out, used + room, peak);
        uint32_t* o = out.data() + used;
        const size_t m = scan_runs(scan, runs, nruns, o);
        if (slot_ordered) {
          used += m;
        } else {
          size_t kept = 0;
          for (size_t q = 0; q < m; ++q) {
            const uint32_t j = at[o[q]];
            o[kept] = j;
            kept += !own || j > i;
          }
          used += kept;
        }
        nruns = 0;
        room = 8;
      };
      auto add_run = [&](size_t k0, size_t k1, bool image, bool own) {
        if (own && slot_ordered) k0 = std::max(k0, place + 1);
        if (k1 <= k0) return;
        if (nruns == kRuns) flush(own);
        runs[nruns++] = SlotRun{k0, k1, image};
        room += k1 - k0;
      };
      // Its own collection (only slots above i), then those it searches.
      for (int d = 0; d < ncol; ++d) {
        if (!searches[c * ncol + d]) continue;
        const bool own = d == c;
        const size_t base = col.cell_base[d];
        const TypeSearch& how = type_search[static_cast<size_t>(a) * ncol + d];
        if (how.all) {
          add_run(head[base], head[col.cell_base[d + 1]], true, own);
          flush(own);
          continue;
        }
        const int cells = col.side[d];
        const double reach = how.reach;
        if (own && reach > kFullStencilReach && reach <= 1.0) {  // the 27 cells around its cell, as the plain grid's
          const size_t cell = grid_.cell_of[i];
          if (cell != stencil.cell) {
            stencil.set(head + base, cell - base, cells);
            stencil.cell = cell;
          }
          for (size_t q = 0; q < stencil.nruns; ++q) add_run(stencil.runs[q].lo, stencil.runs[q].hi, stencil.runs[q].image, true);
          flush(true);
          continue;
        }
        // In d's cell units: i's position u, its cell k = floor(u), and the reach R. Along an axis, the cells
        // at offset o > 0 start o - (u - k) away, those at o < 0 end -o - 1 + (u - k) away.
        const double to_cells = cells, reach2 = reach * reach;
        const int r = how.r;
        const double ux = fx[i] * to_cells, uy = fy[i] * to_cells, uz = fz[i] * to_cells;
        const int kx = std::min(static_cast<int>(ux), cells - 1), ky = std::min(static_cast<int>(uy), cells - 1),
                  kz = std::min(static_cast<int>(uz), cells - 1);
        const double px_in = ux - kx, py_in = uy - ky, pz_in = uz - kz;
        auto gap = [](int o, double in) { return o > 0 ? o - in : o < 0 ? -o - 1 + in : 0.0; };
        // An index k + o (|o| <= r < cells, not spans-all) back in the box without a division.
        auto wrapped = [cells](int k) { return k < 0 ? k + cells : k >= cells ? k - cells : k; };
        for (int ox = -r; ox <= r; ++ox) {
          const double gx = gap(ox, px_in), gx2 = gx * gx;
          if (gx2 >= reach2) continue;
          for (int oy = -r; oy <= r; ++oy) {
            const double gy = gap(oy, py_in), rest = reach2 - gx2 - gy * gy;
            if (rest <= 0.0) continue;
            // The cells of the column within the reach: offset o > 0 while (o - pz)^2 <= rest, o < 0 while
            // (-o - 1 + pz)^2 <= rest (no square root: r is 1 for most spheres).
            int z_hi = 0, z_lo = 0;
            while (z_hi < r && (z_hi + 1 - pz_in) * (z_hi + 1 - pz_in) <= rest) ++z_hi;
            while (-z_lo < r && (pz_in - z_lo) * (pz_in - z_lo) <= rest) --z_lo;
            const int nx = kx + ox, ny = ky + oy;
            const bool column_wraps = nx < 0 || nx >= cells || ny < 0 || ny >= cells;
            const size_t column = base + (static_cast<size_t>(wrapped(nx)) * cells + wrapped(ny)) * cells;
            if (kz + z_lo >= 0 && kz + z_hi < cells) {  // the column's cells kz + z_lo .. kz + z_hi are one run
              add_run(head[column + kz + z_lo], head[column + kz + z_hi + 1], column_wraps || !how.near, own);
            } else {
              for (int oz = z_lo; oz <= z_hi; ++oz) {
                const int nz = kz + oz;
                const size_t k = column + wrapped(nz);
                add_run(head[k], head[k + 1], true, own);
              }
            }
          }
        }
        flush(own);
      }
      offsets_[i + 1] = static_cast<uint32_t>(used);  // local; made global in join_parts
    }
    part_used_[p] = used;
    part_peak_[p] = peak;
  });
  join_parts(n, s, false, pool);
}

void VerletList::lay_out_pieces(size_t n, const ThreadPool* pool) {
  // Fixed by n and the thread count, not by the pair loop's measured-rate split: a piece's size then follows
  // only the list's (with the split's slots, the sizes moved with the split and pieces were reallocated at
  // most builds, 0.1-0.2 ms each at 32000 spheres on two threads).
  const size_t threads = pool ? static_cast<size_t>(pool->size()) : 1;
  const size_t per_thread = threads == 1 ? 1 : std::clamp<size_t>(n / (threads * kLeastPieceSlots), 1, kPiecesPerThread);
  const size_t parts = threads * per_thread;
  pieces_.resize(parts);
  part_used_.assign(parts, 0);
  part_peak_.assign(parts, 0);
  piece_first_.resize(parts + 1);
  for (size_t p = 0; p <= parts; ++p) piece_first_[p] = n * p / parts;
}

void VerletList::size_pieces(size_t n) {
  // Each piece sized before the build for its slots, from the last build's list over the same slots plus a
  // tenth and kPieceSlack. A piece that grew during the build held its old and new arrays at once (a vector's
  // reallocation copies): at 10^6 spheres the list is the largest array there is. The old array is freed
  // before the new one is allocated (the build overwrites it). A piece is reallocated only when it has less than
  // a twentieth to spare (or less than the last build's peak need: a large sphere's candidates) or is more than a
  // quarter larger than its part (reallocating costs a page-faulted pass over the piece): with the tenth as the
  // trigger, a list that grew by a few pairs per build was reallocated at nearly every build (a 20:1 binary of
  // 160000 spheres compressing: 7% of its run time).
  if (offsets_.size() != n + 1) return;  // no earlier build of this size: reserve_for_uniform_density's sizes
  for (size_t p = 0; p < pieces_.size(); ++p) {
    const size_t lo = piece_first_[p], hi = piece_first_[p + 1];
    const double entries = static_cast<double>(offsets_[hi] - offsets_[lo]);
    const size_t least = std::max(static_cast<size_t>(1.05 * entries) + kPieceSlack, part_peak_[p]);
    const size_t want = std::max(static_cast<size_t>(1.1 * entries) + kPieceSlack, least + least / 16);
    std::vector<uint32_t>& piece = pieces_[p];
    if (piece.capacity() >= least && piece.capacity() <= want + want / 4) continue;
    std::vector<uint32_t>().swap(piece);
    piece.resize(want);
  }
}

size_t VerletList::list_bytes() const {
  size_t bytes = offsets_.capacity() * sizeof(uint32_t);
  for (const std::vector<uint32_t>& piece : pieces_) bytes += piece.capacity() * sizeof(uint32_t);
  return bytes;
}

void VerletList::reserve_for_uniform_density(const std::vector<size_t>& per_type, double box) {
  // Pairs within the list ranges of a uniform fluid at the mean density, plus a tenth (same-body pairs are
  // counted too, which only overestimates). Without it the list grows during the first builds, and each growth
  // holds the old and the new array at once: at a million spheres the largest moment of the run.
  constexpr double kFourThirdsPi = 4.18879020478639;
  double pairs = 0.0;
  const double volume = box * box * box;
  for (int a = 0; a < ntypes_; ++a)
    for (int b = 0; b < ntypes_; ++b) {
      const double r = std::sqrt(list_cut2_[a * ntypes_ + b]);
      pairs += 0.5 * static_cast<double>(per_type[a]) * static_cast<double>(per_type[b]) / volume * kFourThirdsPi * r * r * r;
    }
  // Never more than every pair once: a list range beyond the box (a skin larger than a tiny box, as at
  // k_B T = 1e300, where the Barker-Henderson diameters shrink to 1e-25 l) would otherwise ask for 2^32 entries
  // per piece, 16 GiB.
  double spheres = 0.0;
  for (size_t c : per_type) spheres += static_cast<double>(c);
  pairs = std::min(pairs, 0.5 * spheres * (spheres - 1.0));
  const double parts = static_cast<double>(pieces_.size());  // as lay_out_pieces laid them out
  const size_t per_part = static_cast<size_t>(std::min(1.1 * pairs / parts, 4294967295.0)) + kPieceSlack;
  auto presize = [per_part](std::vector<uint32_t>& piece) {
    if (piece.size() >= per_part) return;
    piece.reserve(per_part);
    piece.resize(per_part);
  };
  for (std::vector<uint32_t>& piece : pieces_) presize(piece);
}

bool VerletList::needs_rebuild(const SphereCoords& s, double box, ThreadPool* pool) const {
  if (ref_box_ == 0.0 || frac_x_.size() != s.count) return true;
  // A maximum is exact: per-thread ranges give the same answer in any order.
  const size_t n = s.count;
  const double inv_box = 1.0 / box;
  auto range_max = [&](size_t lo, size_t hi) {
    return max_fraction_displacement2(s.x + lo, s.y + lo, s.z + lo, frac_x_.data() + lo, frac_y_.data() + lo,
                                      frac_z_.data() + lo, hi - lo, inv_box);
  };
  std::vector<OnOwnLine<double>> part_max(pool ? pool->size() : 1, {0.0});
  parallel_chunks(pool, n, [&](size_t lo, size_t hi, int t) { part_max[t].value = std::max(part_max[t].value, range_max(lo, hi)); });
  double max_ds2 = 0.0;
  for (const OnOwnLine<double>& m : part_max) max_ds2 = m.value > max_ds2 ? m.value : max_ds2;
  const double delta = ref_box_ * std::sqrt(max_ds2);
  const double shrink = std::max(0.0, ref_box_ / box - 1.0);
  const double allowed = skin_ - max_cut_ * shrink;  // the bound on delta_i + delta_j (verlet_list.h)
  if (2.0 * delta < allowed) return false;
  // Two spheres of cells three or more apart were at least two cells (each >= r_c + skin) apart at the build.
  const double width = ref_box_ / std::max(1, grid_.side);
  const double far_allowed = 2.0 * width - max_cut_ * (1.0 + shrink);
  if (!cell_ordered_ || !(2.0 * delta < far_allowed)) return true;
  // Two spheres of cells two apart were at least one cell apart: they may together move a cell's width less the
  // cutoff (more than the skin when the grid's cells are wider than the list range).
  const double next_allowed = std::max(allowed, width - max_cut_ * (1.0 + shrink));
  return needs_rebuild_by_cells(s, box, allowed, grid_.side >= 5 ? next_allowed : allowed, pool);
}

bool VerletList::needs_rebuild_by_cells(const SphereCoords& s, double box, double allowed, double next_allowed,
                                        ThreadPool* pool) const {
  // Largest and second largest displacement (L0 |s - s0|) of the spheres each cell held at the build.
  const int cells = grid_.side;
  const size_t ncell = static_cast<size_t>(cells) * cells * cells;
  CellScratch& cs = cell_scratch_;
  for (std::vector<double>* v : {&cs.first, &cs.second, &cs.near1, &cs.near2, &cs.scratch}) v->resize(ncell);
  std::vector<double>& first = cs.first;
  std::vector<double>& second = cs.second;
  std::vector<double>& near1 = cs.near1;
  std::vector<double>& near2 = cs.near2;
  std::vector<double>& scratch = cs.scratch;
  const double inv_box = 1.0 / box;
  const uint32_t* head = grid_.head.data();
  parallel_ranges(pool, ncell, [&](size_t lo, size_t hi) {
    std::vector<double> d2;  // the displacements of a run of cells, computed in one vectorised call
    for (size_t c = lo; c < hi;) {
      size_t end = c + 1;
      while (end < hi && head[end + 1] - head[c] <= 4096) ++end;
      const size_t k0 = head[c], count = head[end] - k0;
      if (d2.size() < count) d2.resize(count);
      fraction_displacements2(s.x + k0, s.y + k0, s.z + k0, frac_x_.data() + k0, frac_y_.data() + k0,
                              frac_z_.data() + k0, count, inv_box, d2.data());
      for (; c < end; ++c) {
        double m1 = 0.0, m2 = 0.0;
        for (size_t k = head[c] - k0; k < head[c + 1] - k0; ++k) {
          m2 = std::max(m2, std::min(m1, d2[k]));
          m1 = std::max(m1, d2[k]);
        }
        first[c] = ref_box_ * std::sqrt(m1);
        second[c] = ref_box_ * std::sqrt(m2);
      }
    }
  });
  // near1[c], near2[c]: the largest of first[] over the 3 x 3 x 3 and the 5 x 5 x 5 cells around c (periodic),
  // by max filters of width 3 one axis at a time (twice for 5). Spheres of cells within one of each other bound
  // delta_i + delta_j by allowed, of cells two apart by next_allowed; those further apart are covered by
  // far_allowed (needs_rebuild).
  const size_t side = static_cast<size_t>(cells);
  const size_t stride[3] = {side * side, side, 1};
  // to = the filter of `from` along x, then y, then z (through scratch); each pass whole z rows at a time, the
  // threads on their own x planes (no cache line is written by two of them). Below 2^16 cells one thread is
  // faster (32000 spheres, 6859 cells: 15 us for both filters, 22 us on two threads).
  ThreadPool* filter_pool = ncell >= (size_t{1} << 16) ? pool : nullptr;
  auto max_filter_3 = [&](const std::vector<double>& from, std::vector<double>& to) {
    auto along = [&](const double* src, double* dst, size_t axis) {
      parallel_ranges(filter_pool, side, [&](size_t x_lo, size_t x_hi) {
        for (size_t x = x_lo; x < x_hi; ++x)
          for (size_t y = 0; y < side; ++y) {
            const size_t row = x * stride[0] + y * stride[1];
            double* out = dst + row;
            const double* at = src + row;
            if (axis == 2) {
              out[0] = std::max(std::max(at[side - 1], at[0]), at[1]);
              max_of_three(at, at + 1, at + 2, side - 2, out + 1);
              out[side - 1] = std::max(std::max(at[side - 2], at[side - 1]), at[0]);
              continue;
            }
            const size_t k = axis == 0 ? x : y, up = (k + 1) % side, down = (k + side - 1) % side;
            max_of_three(at + (down - k) * stride[axis], at, at + (up - k) * stride[axis], side, out);
          }
      });
    };
    along(from.data(), to.data(), 0);
    along(to.data(), scratch.data(), 1);
    along(scratch.data(), to.data(), 2);
  };
  max_filter_3(first, near1);
  max_filter_3(near1, near2);
  auto cell_may_pair_beyond_list = [&](size_t c) {
    if (first[c] + near1[c] < allowed && first[c] + near2[c] < next_allowed) return false;
    // The largest around c may be c's own: then the other cells' largest, one by one, by distance.
    double within_one = 0.0, two_apart = 0.0;
    const CellCoords at = cell_coords(c, cells);
    for (int ox = -2; ox <= 2; ++ox)
      for (int oy = -2; oy <= 2; ++oy)
        for (int oz = -2; oz <= 2; ++oz) {
          if (ox == 0 && oy == 0 && oz == 0) continue;
          const size_t b = ((at.x + ox + cells) % cells) * stride[0] + ((at.y + oy + cells) % cells) * stride[1] +
                           (at.z + oz + cells) % cells;
          const int distance = std::max(std::max(std::abs(ox), std::abs(oy)), std::abs(oz));
          double& m = distance <= 1 ? within_one : two_apart;
          m = std::max(m, first[b]);
        }
    return !(first[c] + std::max(second[c], within_one) < allowed) || !(first[c] + two_apart < next_allowed);
  };
  // Whether any cell's spheres may now pair beyond the list (a logical or over the threads' ranges).
  std::atomic<bool> due{false};
  parallel_ranges(pool, ncell, [&](size_t lo, size_t hi) {
    for (size_t c = lo; c < hi && !due.load(std::memory_order_relaxed); ++c)
      if (cell_may_pair_beyond_list(c)) due.store(true);
  });
  return due.load();
}

std::vector<size_t> VerletList::partition(int parts, const double* share) const {
  const size_t n = offsets_.empty() ? 0 : offsets_.size() - 1;
  std::vector<size_t> bounds(parts + 1, n);
  bounds[0] = 0;
  const size_t total = pair_count();
  double share_sum = 0.0, share_before = 0.0;
  for (int p = 0; share && p < parts; ++p) share_sum += share[p];
  for (int p = 1; p < parts; ++p) {  // the first sphere whose pairs start at or past the share's target
    share_before += share ? share[p - 1] : 0.0;
    const size_t target = share ? static_cast<size_t>(static_cast<double>(total) * std::min(1.0, share_before / share_sum))
                                : total * p / parts;
    bounds[p] = static_cast<size_t>(std::lower_bound(offsets_.begin() + bounds[p - 1], offsets_.begin() + n, target) -
                                    offsets_.begin());
  }
  return bounds;
}

}  // namespace fpk
