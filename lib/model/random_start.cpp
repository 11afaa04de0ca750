#include "model/random_start.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "math/error.h"
#include "model/initial_config.h"

namespace fpk {

namespace {

// Streams of the start-up generator of their own (the lattice start uses 1..3), so a random start never
// reuses the lattice start's draws.
constexpr uint32_t kStreamRandomOrder = 11, kStreamRandomPlace = 12;

double wrap(double x, double box) {
  double w = x - box * std::floor(x / box);
  if (w >= box) w = 0.0;  // x / box rounded up to an integer
  return w;
}

double min_image(double dx, double box) { return dx - box * std::floor(dx / box + 0.5); }

// Placed spheres in cell grids, one per size group: the types grouped by clearance diameter so that within a
// group the widest is at most twice the narrowest, each group's grid with cells at least as wide as its widest.
// A trial sphere meets the cells of each group that come within its clearance of that group's widest, so a
// small sphere among few large ones scans 27 small cells and the large ones' few, not a grid sized by the large
// diameter (a 20:1 binary of 160000 spheres in 4^3 cells: two thirds of all placed spheres per trial, minutes
// of start-up). The test itself is exact (every placed sphere within reach is measured), so the grids only
// change the cost, never which trial is accepted. Too small a box for 3 cells per side: one cell, every
// sphere. At most about two cells per sphere of the group: a dilute start in a huge box gets coarser cells,
// not a huge grid. Each cell is a linked list through the spheres (head, next_): 4 bytes per cell and per
// sphere, where a vector per cell cost about 80 bytes per sphere, the largest transient of a 10^6-sphere start.
class PlacedSpheres {
 public:
  // spheres_of_type[t]: how many spheres of type t will be placed (what sizes the grids).
  PlacedSpheres(double box, const std::vector<double>& d, const std::vector<size_t>& spheres_of_type)
      : box_(box), d_(d), group_of_type_(d.size(), -1) {
    std::vector<int> by_size;
    for (size_t t = 0; t < d.size(); ++t)
      if (spheres_of_type[t] > 0) by_size.push_back(static_cast<int>(t));
    std::stable_sort(by_size.begin(), by_size.end(), [&](int a, int b) { return d[a] < d[b]; });
    size_t spheres = 0;
    std::vector<size_t> count;  // per group: the spheres of its types to be placed
    double narrowest = 0.0;     // the current group's first diameter
    for (const int t : by_size) {
      if (groups_.empty() || d[t] > 2.0 * narrowest) {
        groups_.push_back(Group{});
        count.push_back(0);
        narrowest = d[t];
      }
      groups_.back().widest = d[t];
      count.back() += spheres_of_type[t];
      group_of_type_[t] = static_cast<int>(groups_.size() - 1);
      spheres += spheres_of_type[t];
    }
    for (size_t k = 0; k < groups_.size(); ++k) {
      Group& g = groups_[k];
      const double cells = std::floor(box / g.widest);
      int n = cells >= 3.0 ? static_cast<int>(std::min(cells, 1024.0)) : 1;
      while (n > 3 && static_cast<double>(n) * n * n > 2.0 * static_cast<double>(count[k]) + 27.0) --n;
      g.side = n;
      g.head.assign(static_cast<size_t>(n) * n * n, kNone);
    }
    next_.reserve(spheres);
    pos_.reserve(spheres);
    type_.reserve(spheres);
  }

  // Whether a sphere of type t at p keeps its clearance from every placed sphere.
  bool clear(const Vec3& p, int t) const {
    for (const Group& g : groups_) {
      const int n = g.side;
      // cells of g that a sphere of g can be in and still reach p: within (d_t + widest) / 2 of p's cell
      const int reach = static_cast<int>(std::ceil(0.5 * (d_[t] + g.widest) * n / box_));
      const bool all = n < 3 || 2 * reach + 1 >= n;
      const int c[3] = {cell(p.x, n), cell(p.y, n), cell(p.z, n)};
      const int lo = all ? 0 : -reach, hi = all ? n - 1 : reach;
      for (int i = lo; i <= hi; ++i)
        for (int j = lo; j <= hi; ++j)
          for (int k = lo; k <= hi; ++k) {
            const size_t at = all ? index(i, j, k, n) : index(c[0] + i, c[1] + j, c[2] + k, n);
            for (uint32_t s = g.head[at]; s != kNone; s = next_[s]) {
              const double r = 0.5 * (d_[t] + d_[type_[s]]);
              const double dx = min_image(p.x - pos_[s].x, box_), dy = min_image(p.y - pos_[s].y, box_),
                           dz = min_image(p.z - pos_[s].z, box_);
              if (dx * dx + dy * dy + dz * dz < r * r) return false;
            }
          }
    }
    return true;
  }

  void add(const Vec3& p, int t) {
    Group& g = groups_[group_of_type_[t]];
    uint32_t& head = g.head[index(cell(p.x, g.side), cell(p.y, g.side), cell(p.z, g.side), g.side)];
    next_.push_back(head);
    head = static_cast<uint32_t>(pos_.size());
    pos_.push_back(p);
    type_.push_back(t);
  }

 private:
  struct Group {
    double widest = 0.0;  // the largest clearance diameter of its types
    int side = 1;         // cells per box side
    std::vector<uint32_t> head;
  };
  int cell(double x, int n) const { return std::min(n - 1, static_cast<int>(x / box_ * n)); }
  static size_t index(int i, int j, int k, int n) {
    auto w = [n](int a) { return static_cast<size_t>((a % n + n) % n); };
    return (w(i) * n + w(j)) * n + w(k);
  }

  static constexpr uint32_t kNone = 0xffffffffu;
  double box_;
  std::vector<double> d_;
  std::vector<int> group_of_type_;
  std::vector<Group> groups_;
  std::vector<uint32_t> next_;
  std::vector<Vec3> pos_;
  std::vector<int> type_;
};

// Bounding radius of a template about its centre: what "largest first" sorts by.
double bounding_radius(const BodyTemplate& t, const std::vector<double>& d) {
  double r = 0.0;
  for (size_t i = 0; i < t.positions.size(); ++i)
    r = std::max(r, norm(t.positions[i]) + 0.5 * d[t.sphere_types[i]]);
  return r;
}

// Template of each body in placement order: a seeded shuffle, then a stable sort by size, largest first.
std::vector<int> placement_order(const System& s, const RandomStart& start) {
  std::vector<int> order;
  for (size_t t = 0; t < start.counts.size(); ++t) order.insert(order.end(), start.counts[t], static_cast<int>(t));
  for (size_t i = order.size() - 1; i > 0; --i) {
    const size_t j = static_cast<size_t>(start_uniform(start.seed, kStreamRandomOrder, i) * (i + 1));
    std::swap(order[i], order[std::min(j, i)]);
  }
  std::vector<double> radius;
  for (const BodyTemplate& t : s.templates) radius.push_back(bounding_radius(t, start.type_diameters));
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return radius[a] > radius[b]; });
  return order;
}

void check(const System& s, const RandomStart& start) {
  if (start.counts.size() != s.templates.size())
    throw Error("random start: " + std::to_string(start.counts.size()) + " counts for " +
                std::to_string(s.templates.size()) + " templates");
  if (!(start.box > 0.0) || !std::isfinite(start.box)) throw Error("random start: the box side must be > 0");
  if (start.type_diameters.size() != s.types.size())
    throw Error("random start: " + std::to_string(start.type_diameters.size()) + " diameters for " +
                std::to_string(s.types.size()) + " sphere types");
  for (double d : start.type_diameters)
    if (!(d > 0.0) || !std::isfinite(d)) throw Error("random start: every sphere diameter must be > 0");
  if (start.attempts_per_body == 0) throw Error("random start: attempts per body must be >= 1");
  long long total = 0;
  for (int c : start.counts) {
    if (c < 0) throw Error("random start: negative body count");
    total += c;
  }
  if (total == 0) throw Error("random start: no bodies");
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

RandomStartReport place_randomly(System& s, const RandomStart& start) {
  check(s, start);
  const std::vector<int> order = placement_order(s, start);
  const double volume = start.box * start.box * start.box;
  double asked = 0.0;
  for (int t : order) asked += s.templates[t].particle_volume;
  asked /= volume;

  std::vector<size_t> spheres_of_type(s.types.size(), 0);
  for (int t : order)
    for (int type : s.templates[t].sphere_types) ++spheres_of_type[type];
  PlacedSpheres placed(start.box, start.type_diameters, spheres_of_type);
  RandomStartReport report;
  double filled = 0.0;
  uint64_t draw = 0;  // running index of the attempt: every attempt has draws of its own
  s.box = start.box;
  s.bodies.clear();
  s.bodies.reserve(order.size());  // not push_back's doubling: at 10^6 bodies that held 1.5 copies at once
  std::vector<Vec3> trial;
  for (size_t i = 0; i < order.size(); ++i) {
    const BodyTemplate& t = s.templates[order[i]];
    bool done = false;
    for (uint64_t a = 0; a < start.attempts_per_body && !done; ++a, ++draw) {
      auto u = [&](int j) { return start_uniform(start.seed, kStreamRandomPlace, 6 * draw + j); };
      Body b;
      b.templ = order[i];
      b.R = Vec3(start.box * u(0), start.box * u(1), start.box * u(2));
      if (start.random_orientations && t.rotates()) b.q = uniform_quaternion(u(3), u(4), u(5));
      const Mat3 rot = rotation(b.q);
      trial.clear();
      done = true;
      for (size_t k = 0; k < t.positions.size() && done; ++k) {
        const Vec3 r = b.R + rot * t.positions[k];
        trial.emplace_back(wrap(r.x, start.box), wrap(r.y, start.box), wrap(r.z, start.box));
        done = placed.clear(trial.back(), t.sphere_types[k]);
      }
      if (!done) continue;
      for (size_t k = 0; k < trial.size(); ++k) placed.add(trial[k], t.sphere_types[k]);
      b.R = Vec3(wrap(b.R.x, start.box), wrap(b.R.y, start.box), wrap(b.R.z, start.box));
      s.bodies.push_back(b);
      filled += t.particle_volume;
    }
    report.attempts = draw;
    if (!done)
      throw Error("random start: body " + std::to_string(i + 1) + " of " + std::to_string(order.size()) +
                  " (template '" + t.name + "') found no free place in " + std::to_string(start.attempts_per_body) +
                  " attempts: " + std::to_string(i) + " bodies placed, packing fraction " +
                  fixed(filled / volume, 4) + " of the " + fixed(asked, 4) + " asked for (box side " +
                  fixed(start.box, 4) + ", spheres of different bodies at least (d_i + d_j)/2 apart)");
  }
  report.placed = s.bodies.size();
  report.packing_fraction = filled / volume;
  draw_momenta(s, start.kT, start.seed);
  s.step = 0;
  s.eta = 0.0;
  return report;
}

double min_clearance_ratio(const System& s, const std::vector<double>& d) {
  struct At {
    Vec3 p;
    int type;
    size_t body;
  };
  std::vector<At> all;
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    const Body& b = s.bodies[i];
    const BodyTemplate& t = s.templates[b.templ];
    const Mat3 rot = rotation(b.q);
    for (size_t k = 0; k < t.positions.size(); ++k) all.push_back({b.R + rot * t.positions[k], t.sphere_types[k], i});
  }
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < all.size(); ++i)
    for (size_t j = i + 1; j < all.size(); ++j) {
      if (all[i].body == all[j].body) continue;
      const double dx = min_image(all[i].p.x - all[j].p.x, s.box), dy = min_image(all[i].p.y - all[j].p.y, s.box),
                   dz = min_image(all[i].p.z - all[j].p.z, s.box);
      best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz) / (0.5 * (d[all[i].type] + d[all[j].type])));
    }
  return best;
}

}  // namespace fpk
