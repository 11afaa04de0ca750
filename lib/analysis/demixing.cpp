#include "analysis/demixing.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "math/error.h"

namespace fpk {

namespace {

double min_image(double d, double box) { return d - box * std::nearbyint(d / box); }

int pair_index(int a, int b, int c) {
  if (a > b) std::swap(a, b);
  return a * c - a * (a - 1) / 2 + (b - a);
}

std::vector<double> full_cutoffs(int components, const std::vector<double>& cutoff) {
  const size_t c = static_cast<size_t>(components);
  if (cutoff.size() == 1) return std::vector<double>(c * c, cutoff[0]);
  if (cutoff.size() != c * c)
    throw Error("demixing: expected 1 or " + std::to_string(c * c) + " cutoffs, got " + std::to_string(cutoff.size()));
  for (size_t a = 0; a < c; ++a)
    for (size_t b = 0; b < c; ++b)
      if (cutoff[a * c + b] != cutoff[b * c + a]) throw Error("demixing: the cutoff matrix must be symmetric");
  return cutoff;
}

}  // namespace

DemixingFrame demixing_frame(const std::vector<Vec3>& pos, const std::vector<int>& component, double box,
                             int components, const std::vector<double>& cutoff_in) {
  if (components < 1) throw Error("demixing: needs at least one component");
  const std::vector<double> cutoff = full_cutoffs(components, cutoff_in);
  if (pos.size() != component.size())
    throw Error("demixing: " + std::to_string(pos.size()) + " positions but " + std::to_string(component.size()) +
                " component labels");
  if (!(box > 0.0) || !std::isfinite(box)) throw Error("demixing: box side must be > 0");
  for (double rc : cutoff) {
    if (!(rc > 0.0)) throw Error("demixing: contact cutoffs must be > 0");
    if (rc > 0.5 * box) throw Error("demixing: a contact cutoff exceeds half the box side");
  }
  std::vector<size_t> counts(components, 0);
  for (int c : component) {
    if (c < 0 || c >= components) throw Error("demixing: component label " + std::to_string(c) + " out of range");
    ++counts[c];
  }
  DemixingFrame f;
  f.contacts.assign(static_cast<size_t>(components) * (components + 1) / 2, 0);
  for (size_t i = 0; i < pos.size(); ++i)
    for (size_t j = i + 1; j < pos.size(); ++j) {
      const int a = component[i], b = component[j];
      const double rc = cutoff[static_cast<size_t>(a) * components + b];
      const double dx = min_image(pos[j].x - pos[i].x, box), dy = min_image(pos[j].y - pos[i].y, box),
                   dz = min_image(pos[j].z - pos[i].z, box);
      if (dx * dx + dy * dy + dz * dz < rc * rc) ++f.contacts[pair_index(a, b, components)];
    }
  uint64_t like = 0;
  for (int a = 0; a < components; ++a) like += f.contacts[pair_index(a, a, components)];
  for (uint64_t m : f.contacts) f.total += m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  f.like_fraction = f.total > 0 ? static_cast<double>(like) / f.total : nan;
  const double n = static_cast<double>(pos.size());
  if (pos.size() >= 2) {
    double s = 0.0;
    for (size_t c : counts) s += static_cast<double>(c) * (static_cast<double>(c) - 1.0);
    f.mixed_reference = s / (n * (n - 1.0));
  } else {
    f.mixed_reference = nan;
  }
  f.index = (std::isfinite(f.like_fraction) && std::isfinite(f.mixed_reference) && f.mixed_reference < 1.0)
                ? (f.like_fraction - f.mixed_reference) / (1.0 - f.mixed_reference)
                : nan;
  return f;
}

DemixingAccumulator::DemixingAccumulator(int components, std::vector<double> cutoff)
    : components_(components), cutoff_(std::move(cutoff)) {
  if (components < 1) throw Error("demixing: needs at least one component");
  cutoff_ = full_cutoffs(components, cutoff_);
  const size_t pairs = static_cast<size_t>(components) * (components + 1) / 2;
  z_ab_.resize(pairs);
  z_ba_.resize(pairs);
}

DemixingFrame DemixingAccumulator::add_frame(const System& s) {
  std::vector<Vec3> pos;
  std::vector<int> comp;
  for (const Body& b : s.bodies) {
    pos.push_back(b.R);
    comp.push_back(b.templ);
  }
  return add_frame(pos, comp, s.box);
}

DemixingFrame DemixingAccumulator::add_frame(const std::vector<Vec3>& pos, const std::vector<int>& component,
                                             double box) {
  DemixingFrame f = demixing_frame(pos, component, box, components_, cutoff_);
  std::vector<size_t> counts(components_, 0);
  for (int c : component) ++counts[c];
  if (!f_.empty() && counts != counts_) throw Error("demixing: the composition changed between frames");
  counts_ = counts;
  f_.push_back(f.like_fraction);
  d_.push_back(f.index);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int a = 0; a < components_; ++a)
    for (int b = a; b < components_; ++b) {
      const int p = pair_index(a, b, components_);
      const double m = static_cast<double>(f.contacts[p]);
      const double na = static_cast<double>(counts[a]), nb = static_cast<double>(counts[b]);
      if (a == b) {
        z_ab_[p].push_back(na > 0.0 ? 2.0 * m / na : nan);
        z_ba_[p].push_back(z_ab_[p].back());
      } else {
        z_ab_[p].push_back(na > 0.0 ? m / na : nan);
        z_ba_[p].push_back(nb > 0.0 ? m / nb : nan);
      }
    }
  return f;
}

DemixingResult DemixingAccumulator::result(size_t blocks) const {
  DemixingResult r;
  r.frames = f_.size();
  r.like_fraction = block_average(f_, blocks);
  r.index = block_average(d_, blocks);
  double n = 0.0, s = 0.0, x2 = 0.0;
  for (size_t c : counts_) n += static_cast<double>(c);
  for (size_t c : counts_) s += static_cast<double>(c) * (static_cast<double>(c) - 1.0);
  for (size_t c : counts_) x2 += (c / n) * (c / n);
  r.mixed_reference = n >= 2.0 ? s / (n * (n - 1.0)) : std::numeric_limits<double>::quiet_NaN();
  r.mixed_reference_large_n = n > 0.0 ? x2 : std::numeric_limits<double>::quiet_NaN();
  for (size_t p = 0; p < z_ab_.size(); ++p) {
    r.contacts_per_body.push_back(block_average(z_ab_[p], blocks));
    r.contacts_per_body_ba.push_back(block_average(z_ba_[p], blocks));
  }
  return r;
}

}  // namespace fpk
