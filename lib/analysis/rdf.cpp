#include "analysis/rdf.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "analysis/block_average.h"
#include "math/error.h"

namespace fpk {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr size_t kMaxChunks = 128;  // even, so a full set merges into kMaxChunks / 2

double min_image(double d, double box) { return d - box * std::nearbyint(d / box); }

}  // namespace

const RdfCurve& RdfResult::curve(int a, int b) const {
  if (a > b) std::swap(a, b);
  for (const RdfCurve& c : curves)
    if (c.a == a && c.b == b) return c;
  throw Error("rdf: no curve for components " + std::to_string(a) + ", " + std::to_string(b));
}

RdfAccumulator::RdfAccumulator(int components, double r_max, int bins)
    : components_(components), bins_(bins), r_max_(r_max) {
  if (components < 1) throw Error("rdf: needs at least one component");
  if (!(r_max > 0.0) || !std::isfinite(r_max)) throw Error("rdf: r_max must be > 0");
  if (bins < 1) throw Error("rdf: needs at least one bin");
  const size_t pairs = static_cast<size_t>(components) * (components + 1) / 2;
  width_ = pairs * 3 * static_cast<size_t>(bins);
  total_.assign(width_, 0.0);
  open_.assign(width_, 0.0);
}

int RdfAccumulator::pair_index(int a, int b) const {
  if (a > b) std::swap(a, b);
  // Pairs (a, b), a <= b, in row order: row a starts after sum_{k<a} (C - k) pairs.
  return a * components_ - a * (a - 1) / 2 + (b - a);
}

void RdfAccumulator::add_frame(const System& s) {
  if (static_cast<int>(s.templates.size()) > components_)
    throw Error("rdf: the system has " + std::to_string(s.templates.size()) + " templates but the accumulator " +
                std::to_string(components_) + " components");
  std::vector<Vec3> pos;
  std::vector<int> comp;
  pos.reserve(s.bodies.size());
  comp.reserve(s.bodies.size());
  for (const Body& b : s.bodies) {
    pos.push_back(b.R);
    comp.push_back(b.templ);
  }
  add_frame(pos, comp, s.box);
}

void RdfAccumulator::add_frame(const std::vector<Vec3>& pos, const std::vector<int>& component, double box) {
  if (pos.size() != component.size())
    throw Error("rdf: " + std::to_string(pos.size()) + " positions but " + std::to_string(component.size()) +
                " component labels");
  if (!(box > 0.0) || !std::isfinite(box)) throw Error("rdf: box side must be > 0");
  if (r_max_ > 0.5 * box)
    throw Error("rdf: r_max = " + std::to_string(r_max_) + " exceeds half the box side (" + std::to_string(0.5 * box) +
                ") in frame " + std::to_string(frames_) + "; choose r_max <= half the smallest box");
  std::vector<size_t> counts(components_, 0);
  for (int c : component) {
    if (c < 0 || c >= components_) throw Error("rdf: component label " + std::to_string(c) + " out of range");
    ++counts[c];
  }
  if (frames_ > 0 && counts != counts_) throw Error("rdf: the composition changed between frames");
  counts_ = counts;

  const size_t pairs = static_cast<size_t>(components_) * (components_ + 1) / 2;
  const size_t nb = static_cast<size_t>(bins_);
  std::vector<uint64_t> hist(pairs * nb, 0);
  const double dr = r_max_ / bins_, r2max = r_max_ * r_max_;
  for (size_t i = 0; i < pos.size(); ++i)
    for (size_t j = i + 1; j < pos.size(); ++j) {
      const double dx = min_image(pos[j].x - pos[i].x, box), dy = min_image(pos[j].y - pos[i].y, box),
                   dz = min_image(pos[j].z - pos[i].z, box);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= r2max) continue;
      const size_t k = std::min(nb - 1, static_cast<size_t>(std::sqrt(r2) / dr));
      ++hist[pair_index(component[i], component[j]) * nb + k];
    }

  const double vol = box * box * box;
  std::vector<double> v(width_, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int a = 0; a < components_; ++a)
    for (int b = a; b < components_; ++b) {
      const size_t p = pair_index(a, b);
      const double na = static_cast<double>(counts[a]), nbb = static_cast<double>(counts[b]);
      const double pair_count = a == b ? 0.5 * na * (na - 1.0) : na * nbb;  // pairs in the box
      double* g = &v[p * 3 * nb];
      double* nab = g + nb;
      double* nba = nab + nb;
      uint64_t cum = 0;
      for (size_t k = 0; k < nb; ++k) {
        const double lo = k * dr, hi = (k + 1) * dr;
        const double shell = (4.0 * kPi / 3.0) * (hi * hi * hi - lo * lo * lo);
        const uint64_t h = hist[p * nb + k];
        cum += h;
        g[k] = pair_count > 0.0 ? h / (pair_count * shell / vol) : nan;
        if (a == b) {
          nab[k] = na > 0.0 ? 2.0 * cum / na : nan;
          nba[k] = nab[k];
        } else {
          nab[k] = na > 0.0 ? cum / na : nan;
          nba[k] = nbb > 0.0 ? cum / nbb : nan;
        }
      }
    }
  add_values(v);
}

void RdfAccumulator::add_values(const std::vector<double>& v) {
  for (size_t i = 0; i < width_; ++i) {
    total_[i] += v[i];
    open_[i] += v[i];
  }
  ++frames_;
  if (++open_count_ < chunk_len_) return;
  chunks_.push_back(open_);
  std::fill(open_.begin(), open_.end(), 0.0);
  open_count_ = 0;
  if (chunks_.size() == kMaxChunks) {
    for (size_t c = 0; c < kMaxChunks / 2; ++c) {
      std::vector<double> merged = chunks_[2 * c];
      for (size_t i = 0; i < width_; ++i) merged[i] += chunks_[2 * c + 1][i];
      chunks_[c] = merged;
    }
    chunks_.resize(kMaxChunks / 2);
    chunk_len_ *= 2;
  }
}

RdfResult RdfAccumulator::result(size_t blocks) const {
  RdfResult r;
  const size_t nb = static_cast<size_t>(bins_);
  const double dr = r_max_ / bins_;
  for (size_t k = 0; k < nb; ++k) {
    r.r_lo.push_back(k * dr);
    r.r_hi.push_back((k + 1) * dr);
    r.r.push_back((k + 0.5) * dr);
  }
  r.counts = counts_;
  r.frames = frames_;
  const size_t nblocks = std::min(blocks, chunks_.size());
  r.blocks = nblocks;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> series(chunks_.size());
  auto mean_err = [&](size_t idx, double* mean, double* err) {
    *mean = frames_ > 0 ? total_[idx] / frames_ : nan;
    if (nblocks < 2) {
      *err = nan;
      return;
    }
    for (size_t c = 0; c < chunks_.size(); ++c) series[c] = chunks_[c][idx] / chunk_len_;
    *err = block_average(series, nblocks).error;
  };
  for (int a = 0; a < components_; ++a)
    for (int b = a; b < components_; ++b) {
      RdfCurve c;
      c.a = a;
      c.b = b;
      c.g.resize(nb);
      c.g_err.resize(nb);
      c.n_ab.resize(nb);
      c.n_ab_err.resize(nb);
      c.n_ba.resize(nb);
      c.n_ba_err.resize(nb);
      const size_t base = pair_index(a, b) * 3 * nb;
      for (size_t k = 0; k < nb; ++k) {
        mean_err(base + k, &c.g[k], &c.g_err[k]);
        mean_err(base + nb + k, &c.n_ab[k], &c.n_ab_err[k]);
        mean_err(base + 2 * nb + k, &c.n_ba[k], &c.n_ba_err[k]);
      }
      r.curves.push_back(c);
    }
  return r;
}

RdfShell rdf_first_shell(const RdfResult& rdf, const RdfCurve& curve, int smooth) {
  const int n = static_cast<int>(curve.g.size());
  RdfShell out;
  out.r_min = std::numeric_limits<double>::quiet_NaN();
  if (rdf.r.size() != curve.g.size()) return out;
  smooth = std::max(0, smooth);
  std::vector<double> s(n, out.r_min), thr(n, 1e-6);
  for (int k = 0; k < n; ++k) {
    double sum = 0.0, err = 0.0;
    int cnt = 0;
    for (int j = std::max(0, k - smooth); j <= std::min(n - 1, k + smooth); ++j)
      if (std::isfinite(curve.g[j])) {
        sum += curve.g[j];
        if (std::isfinite(curve.g_err[j])) err += curve.g_err[j];
        ++cnt;
      }
    if (cnt == 0) continue;
    s[k] = sum / cnt;
    thr[k] = std::max(1e-6, 2.0 * err / cnt / std::sqrt(static_cast<double>(cnt)));
  }
  int top = -1, low = -1;
  for (int k = 0; k < n; ++k) {
    if (!std::isfinite(s[k])) continue;
    if (low < 0) {  // on the first peak
      if (top < 0) {
        if (s[k] > 1.0) top = k;
      } else if (s[k] > s[top]) {
        top = k;
      } else if (s[k] < s[top] - thr[top]) {
        low = k;
      }
    } else if (s[k] < s[low]) {
      low = k;
    } else if (s[k] > s[low] + thr[low]) {
      out.min_bin = low;
      out.r_min = rdf.r[low];
      break;
    }
  }
  if (top < 0) return out;
  const int stop = out.min_bin >= 0 ? out.min_bin : n;
  for (int k = 0; k < stop; ++k)
    if (std::isfinite(curve.g[k]) && (out.peak < 0 || curve.g[k] > curve.g[out.peak])) out.peak = k;
  return out;
}

double value_at_edges(const RdfResult& rdf, const std::vector<double>& per_edge, double r) {
  const size_t n = per_edge.size();
  if (n == 0 || rdf.r_hi.size() != n) return std::numeric_limits<double>::quiet_NaN();
  if (r <= 0.0) return 0.0;
  if (r >= rdf.r_hi[n - 1]) return per_edge[n - 1];
  // per_edge[k] is the value within r_hi[k]; 0 at r = 0.
  size_t k = 0;
  while (k < n && rdf.r_hi[k] < r) ++k;
  const double x0 = k == 0 ? 0.0 : rdf.r_hi[k - 1], y0 = k == 0 ? 0.0 : per_edge[k - 1];
  const double x1 = rdf.r_hi[k], y1 = per_edge[k];
  return y0 + (y1 - y0) * (r - x0) / (x1 - x0);
}

}  // namespace fpk
