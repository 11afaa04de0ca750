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

// Placed spheres in a cell grid of cells at least as wide as the largest clearance, so a trial sphere
// only meets the 27 cells around its own. Too small a box for 3 cells per side: one cell, every pair.
// At most about two cells per sphere: a dilute start in a huge box gets coarser cells, not a huge grid.
// Each cell is a linked list through the spheres (head_, next_): 4 bytes per cell and per sphere, where a vector
// per cell cost about 80 bytes per sphere, the largest transient of a 10^6-sphere start.
class PlacedSpheres {
 public:
  PlacedSpheres(double box, double widest, size_t spheres) : box_(box) {
    const double cells = std::floor(box / widest);
    n_ = cells >= 3.0 ? static_cast<int>(std::min(cells, 1024.0)) : 1;
    while (n_ > 3 && static_cast<double>(n_) * n_ * n_ > 2.0 * static_cast<double>(spheres) + 27.0) --n_;
    head_.assign(static_cast<size_t>(n_) * n_ * n_, kNone);
    next_.reserve(spheres);
    pos_.reserve(spheres);
    type_.reserve(spheres);
  }

  // Whether a sphere of type t at p keeps its clearance from every placed sphere.
  bool clear(const Vec3& p, int t, const std::vector<double>& d) const {
    const int c[3] = {cell(p.x), cell(p.y), cell(p.z)};
    const int reach = n_ >= 3 ? 1 : 0;
    for (int i = -reach; i <= reach; ++i)
      for (int j = -reach; j <= reach; ++j)
        for (int k = -reach; k <= reach; ++k)
          for (uint32_t s = head_[index(c[0] + i, c[1] + j, c[2] + k)]; s != kNone; s = next_[s]) {
            const double r = 0.5 * (d[t] + d[type_[s]]);
            const double dx = min_image(p.x - pos_[s].x, box_), dy = min_image(p.y - pos_[s].y, box_),
                         dz = min_image(p.z - pos_[s].z, box_);
            if (dx * dx + dy * dy + dz * dz < r * r) return false;
          }
    return true;
  }

  void add(const Vec3& p, int t) {
    uint32_t& head = head_[index(cell(p.x), cell(p.y), cell(p.z))];
    next_.push_back(head);
    head = static_cast<uint32_t>(pos_.size());
    pos_.push_back(p);
    type_.push_back(t);
  }

 private:
  int cell(double x) const { return std::min(n_ - 1, static_cast<int>(x / box_ * n_)); }
  size_t index(int i, int j, int k) const {
    auto w = [this](int a) { return static_cast<size_t>((a % n_ + n_) % n_); };
    return (w(i) * n_ + w(j)) * n_ + w(k);
  }

  static constexpr uint32_t kNone = 0xffffffffu;
  double box_;
  int n_ = 1;
  std::vector<uint32_t> head_, next_;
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

  size_t spheres = 0;
  for (int t : order) spheres += s.templates[t].positions.size();
  PlacedSpheres placed(start.box, *std::max_element(start.type_diameters.begin(), start.type_diameters.end()), spheres);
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
        done = placed.clear(trial.back(), t.sphere_types[k], start.type_diameters);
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
