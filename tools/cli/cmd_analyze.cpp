// `fillerpack analyze SCENE TRAJ.xyz`: structural analysis of a saved body trajectory (SPEC section 6,
// docs/analysis.md). The scene gives the templates (which are cubes, their particle volumes) and the units;
// the trajectory (`run`'s extended XYZ, io/trajectory_xyz.h) gives the frames.
//
//   pass 1: every frame is read and checked (box, template indices against the scene, species, a fixed
//           composition); per frame the packing fraction and, per cube template, <P2> and the cubatic P4.
//           The equilibration cut is the largest MSER-5 cut of those series (or --skip N frames).
//   pass 2: RDFs of body centres per component pair over the kept frames (every --stride'th).
//   pass 3: the demixing measure, with contact distances from the RDFs' first minima (or --contact R).
// The file is read again for each pass, so memory does not grow with the trajectory.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "analysis/block_average.h"
#include "analysis/cube_order.h"
#include "analysis/demixing.h"
#include "analysis/equilibration.h"
#include "analysis/rdf.h"
#include "commands.h"
#include "exit_codes.h"
#include "io/binary_file.h"
#include "io/scene_file.h"
#include "io/trajectory_xyz.h"
#include "math/error.h"
#include "options.h"
#include "units_display.h"
#include "usage.h"

namespace cli {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr uint64_t kBaselineSeed = 2024;  // the seed of docs/analysis.md's baseline table

struct AnalyzeOptions {
  bool help = false;
  std::string scene, trajectory, out;
  double r_max = 0.0;        // 0: half the smallest box of the kept frames
  int bins = 100;
  long long skip = -1;       // -1: MSER
  long long stride = 1;
  double contact = 0.0;      // 0: the RDFs' first minima
  long long baseline_samples = 200;
};

long long parse_integer(const std::string& opt, const std::string& v, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno != 0 || x < lo || x > hi)
    throw UsageError("option " + opt + ": '" + v + "' is not an integer in " + std::to_string(lo) + ".." +
                     std::to_string(hi));
  return x;
}

double parse_length(const std::string& opt, const std::string& v) {
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || errno != 0 || !std::isfinite(x) || x <= 0.0)
    throw UsageError("option " + opt + ": '" + v + "' is not a positive length");
  return x;
}

AnalyzeOptions parse_options(const std::vector<std::string>& args) {
  AnalyzeOptions o;
  std::vector<std::string> positional;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string name = args[i], attached;
    bool has_attached = false;
    const size_t eq = name.find('=');
    if (name.rfind("--", 0) == 0 && eq != std::string::npos) {
      attached = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_attached = true;
    }
    auto value = [&]() -> std::string {
      if (has_attached) return attached;
      if (i + 1 >= args.size()) throw UsageError("option " + name + " needs a value");
      return args[++i];
    };
    if (name == "-h" || name == "--help") o.help = true;
    else if (name == "--rmax") o.r_max = parse_length(name, value());
    else if (name == "--bins") o.bins = static_cast<int>(parse_integer(name, value(), 1, 100000));
    else if (name == "--skip") {
      const std::string v = value();
      o.skip = v == "auto" ? -1 : parse_integer(name, v, 0, 1LL << 40);
    } else if (name == "--stride") o.stride = parse_integer(name, value(), 1, 1LL << 40);
    else if (name == "--contact") {
      const std::string v = value();
      o.contact = v == "auto" ? 0.0 : parse_length(name, v);
    } else if (name == "--baseline-samples") o.baseline_samples = parse_integer(name, value(), 2, 100000);
    else if (name == "-o" || name == "--out") o.out = value();
    else if (name.size() > 1 && name[0] == '-') throw UsageError("unknown option '" + name + "'");
    else positional.push_back(args[i]);
  }
  if (o.help) return o;
  if (positional.size() < 2) throw UsageError("needs SCENE and TRAJ (the scene file and its trajectory)");
  if (positional.size() > 2) throw UsageError("too many arguments ('" + positional[2] + "')");
  o.scene = positional[0];
  o.trajectory = positional[1];
  if (o.out.empty()) {
    const size_t slash = o.trajectory.find_last_of('/');
    std::string base = slash == std::string::npos ? o.trajectory : o.trajectory.substr(slash + 1);
    const size_t dot = base.find_last_of('.');
    if (dot != std::string::npos && dot > 0) base = base.substr(0, dot);
    o.out = base;
  }
  return o;
}

// One body frame, checked against the scene.
struct Frame {
  size_t index = 0;  // 0-based position in the file
  uint64_t step = 0;
  double time = 0.0, box = 0.0;  // file units
  std::vector<fpk::Vec3> pos;    // file units
  std::vector<fpk::Quat> q;      // unit, body -> space; empty when the file has none
  std::vector<int> templ;
};

// Reads frames of a body trajectory and checks each against the scene: a positive box, template indices
// in range, species that match the scene's templates, orientations where there are cubes, and the same
// composition in every frame. Every error names the file and the frame.
class FrameSource {
 public:
  FrameSource(const std::string& path, const fpk::System& scene, const std::string& scene_path,
              const std::vector<bool>& is_cube)
      : path_(path), scene_path_(scene_path), reader_(path), species_(fpk::template_species(scene)),
        is_cube_(is_cube) {}

  bool next(Frame& f) {
    fpk::XyzFrame x;
    try {
      if (!reader_.next(x)) return false;
    } catch (const fpk::Error& e) {
      throw fpk::Error(std::string(e.what()) + " (frame " + std::to_string(index_) + ")");
    }
    f.index = index_++;
    f.step = x.step;
    f.time = x.time;
    f.box = x.box;
    if (!(x.box > 0.0) || !std::isfinite(x.box)) fail(f, "no positive box side (Lattice=)");
    const size_t n = x.size();
    if (n == 0) fail(f, "no bodies");
    const int nt = static_cast<int>(species_.size());
    f.templ.assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
      if (!x.templ.empty()) {
        const int k = x.templ[i];
        if (k < 0 || k >= nt)
          fail(f, "body " + std::to_string(i) + ": template index " + std::to_string(k) + " is out of range (the scene '" +
                      scene_path_ + "' has " + std::to_string(nt) + " template(s))");
        if (!x.species.empty() && x.species[i] != species_[k])
          fail(f, "body " + std::to_string(i) + ": species '" + x.species[i] + "' but template " + std::to_string(k) +
                      " of the scene '" + scene_path_ + "' is '" + species_[k] + "' (is it this run's scene?)");
        f.templ[i] = k;
      } else {
        const std::string s = x.species.empty() ? std::string() : x.species[i];
        const auto it = std::find(species_.begin(), species_.end(), s);
        if (it == species_.end())
          fail(f, "body " + std::to_string(i) + ": species '" + s + "' is no template of the scene '" + scene_path_ +
                      "' and the frame has no template column (a sphere trajectory? analyze the body trajectory)");
        f.templ[i] = static_cast<int>(it - species_.begin());
      }
    }
    f.pos = x.pos;
    f.q.clear();
    if (!x.orientation.empty()) {
      f.q.reserve(n);
      for (size_t i = 0; i < n; ++i) {
        const double len = fpk::norm(x.orientation[i]);
        if (!(len > 0.5 && len < 2.0)) fail(f, "body " + std::to_string(i) + ": orientation is not a unit quaternion");
        f.q.push_back(fpk::normalized(x.orientation[i]));
      }
    }
    std::vector<size_t> count(species_.size(), 0);
    for (int k : f.templ) ++count[k];
    for (size_t k = 0; k < count.size(); ++k)
      if (count[k] > 0 && is_cube_[k] && f.q.empty())
        fail(f, "no orientation column, needed for the cubes' order parameters");
    if (f.index == 0) composition_ = count;
    else if (count != composition_) fail(f, "the composition (bodies per template) differs from frame 0's");
    return true;
  }

  const std::vector<size_t>& composition() const { return composition_; }

  [[noreturn]] void fail(const Frame& f, const std::string& what) const {
    throw fpk::Error("trajectory '" + path_ + "': frame " + std::to_string(f.index) + " (step " +
                     std::to_string(f.step) + "): " + what);
  }

 private:
  std::string path_, scene_path_;
  fpk::XyzReader reader_;
  std::vector<std::string> species_;
  std::vector<bool> is_cube_;
  std::vector<size_t> composition_;
  size_t index_ = 0;
};

struct FrameInfo {
  uint64_t step = 0;
  double time = 0.0, box = 0.0, xi = kNan;
  std::vector<double> p2, p4;  // per cube template (index into Analysis::cubes)
};

struct CubeTemplate {
  int templ = 0;
  fpk::CubeAxes axes;
};

std::vector<fpk::CubeAxes> axes_of(const Frame& f, const CubeTemplate& c) {
  std::vector<fpk::Quat> q;
  for (size_t i = 0; i < f.templ.size(); ++i)
    if (f.templ[i] == c.templ) q.push_back(f.q[i]);
  return fpk::cube_axes(q, c.axes);
}

std::string pair_name(const std::vector<std::string>& species, int a, int b) { return species[a] + ":" + species[b]; }

// The error of a linear interpolation of per-edge values (n_ab_err) at r, as coordination_at does for n_ab.
double interpolate_at_edges(const fpk::RdfResult& g, const std::vector<double>& v, double r) {
  const size_t n = v.size();
  if (n == 0 || !(r > 0.0)) return 0.0;
  if (r >= g.r_hi[n - 1]) return v[n - 1];
  size_t k = 0;
  while (k < n && g.r_hi[k] < r) ++k;
  const double x0 = k == 0 ? 0.0 : g.r_hi[k - 1], y0 = k == 0 ? 0.0 : v[k - 1];
  return y0 + (v[k] - y0) * (r - x0) / (g.r_hi[k] - x0);
}

struct Shell {
  int peak = -1;        // bin of the first peak (highest raw g of the first shell)
  int min_bin = -1;     // bin of the first minimum
  double r_min = kNan;  // first minimum (bin centre)
};

// The first coordination shell of a noisy g(r), with hysteresis so that noise is not taken for structure.
// g is smoothed by a running mean over +-smooth bins; a change counts when it exceeds twice the standard
// error of the smoothed value (the bins' block errors / sqrt(window)), or 1e-6 where the errors are zero or
// unknown. The first peak is the highest smoothed g, from where it first exceeds 1, until it has dropped
// significantly; the first minimum is the lowest smoothed g after that until it has risen significantly.
// No minimum (NaN) when g does not rise again significantly below r_max. (fpk::rdf_first_minimum takes the
// first local minimum of the smoothed g, which in a small sample is often a noise dip inside the peak.)
Shell first_shell(const fpk::RdfResult& g, const fpk::RdfCurve& c, int smooth) {
  const int n = static_cast<int>(c.g.size());
  std::vector<double> s(n, kNan), thr(n, 1e-6);
  for (int k = 0; k < n; ++k) {
    double sum = 0.0, err = 0.0;
    int cnt = 0;
    for (int j = std::max(0, k - smooth); j <= std::min(n - 1, k + smooth); ++j)
      if (std::isfinite(c.g[j])) {
        sum += c.g[j];
        if (std::isfinite(c.g_err[j])) err += c.g_err[j];
        ++cnt;
      }
    if (cnt == 0) continue;
    s[k] = sum / cnt;
    thr[k] = std::max(1e-6, 2.0 * err / cnt / std::sqrt(static_cast<double>(cnt)));
  }
  Shell out;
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
      out.r_min = g.r[low];
      break;
    }
  }
  if (top < 0) return out;
  // The peak: the highest raw g below the first minimum (or r_max).
  const int stop = out.min_bin >= 0 ? out.min_bin : n;
  for (int k = 0; k < stop; ++k)
    if (std::isfinite(c.g[k]) && (out.peak < 0 || c.g[k] > c.g[out.peak])) out.peak = k;
  return out;
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.8g", v);
  return buf;
}

}  // namespace

int cmd_analyze(const std::vector<std::string>& args) {
  const AnalyzeOptions opt = parse_options(args);
  if (opt.help) {
    std::printf("%s", kAnalyzeUsage);
    return kExitOk;
  }
  const fpk::Scene sc = fpk::load_scene_file(opt.scene);
  const fpk::System& sys = sc.system;
  const Shown u(sc.units);
  const std::vector<std::string> species = fpk::template_species(sys);
  const int nt = static_cast<int>(sys.templates.size());

  std::vector<bool> is_cube(nt, false);
  std::vector<CubeTemplate> cubes_all;
  for (int k = 0; k < nt; ++k) {
    fpk::CubeAxes axes;
    if (fpk::template_edge_axes(sys.templates[k], &axes)) {
      is_cube[k] = true;
      cubes_all.push_back({k, axes});
    }
  }

  // Pass 1: check every frame, per-frame scalars.
  std::vector<FrameInfo> info;
  std::vector<size_t> composition;
  std::vector<CubeTemplate> cubes;  // cube templates with bodies
  {
    FrameSource src(opt.trajectory, sys, opt.scene, is_cube);
    Frame f;
    while (src.next(f)) {
      if (f.index == 0) {
        composition = src.composition();
        for (const CubeTemplate& c : cubes_all)
          if (composition[c.templ] > 0) cubes.push_back(c);
      }
      FrameInfo fi;
      fi.step = f.step;
      fi.time = f.time;
      fi.box = f.box;
      double vp = 0.0;
      bool known = true;
      for (int k = 0; k < nt; ++k)
        if (composition[k] > 0) {
          if (!(sys.templates[k].particle_volume > 0)) known = false;
          vp += static_cast<double>(composition[k]) * u.volume(sys.templates[k].particle_volume);
        }
      fi.xi = known ? vp / (f.box * f.box * f.box) : kNan;
      for (const CubeTemplate& c : cubes) {
        const std::vector<fpk::CubeAxes> ax = axes_of(f, c);
        fi.p2.push_back(fpk::cube_p2(ax).value);
        fi.p4.push_back(fpk::cubatic_p4(ax).value);
      }
      info.push_back(fi);
    }
    if (info.empty()) throw fpk::Error("trajectory '" + opt.trajectory + "': no complete frame");
  }
  const size_t frames = info.size();
  size_t bodies = 0;
  for (size_t c : composition) bodies += c;

  // Equilibration cut: the largest MSER-5 cut of the packing fraction and of every cube template's <P2>.
  struct SeriesCut {
    std::string name;
    fpk::EquilibrationCut cut;
  };
  std::vector<SeriesCut> cuts;
  size_t cut = 0;
  if (opt.skip < 0) {
    std::vector<double> xi;
    for (const FrameInfo& fi : info) xi.push_back(fi.xi);
    if (std::isfinite(xi[0])) cuts.push_back({"packing fraction", fpk::mser_cut(xi)});
    for (size_t c = 0; c < cubes.size(); ++c) {
      std::vector<double> p2;
      for (const FrameInfo& fi : info) p2.push_back(fi.p2[c]);
      cuts.push_back({"<P2> " + species[cubes[c].templ], fpk::mser_cut(p2)});
    }
    for (const SeriesCut& s : cuts) cut = std::max(cut, s.cut.discarded);
  } else {
    cut = static_cast<size_t>(opt.skip);
    if (cut >= frames)
      throw fpk::Error("trajectory '" + opt.trajectory + "': --skip " + std::to_string(cut) + " leaves no frame (it has " +
                       std::to_string(frames) + ")");
  }
  std::vector<bool> used(frames, false);
  std::vector<size_t> used_index;
  for (size_t i = cut; i < frames; i += static_cast<size_t>(opt.stride)) {
    used[i] = true;
    used_index.push_back(i);
  }
  const size_t n_used = used_index.size();
  const size_t blocks = std::min<size_t>(10, n_used);

  // r_max: at most half the smallest box of the used frames.
  size_t smallest = used_index[0];
  for (size_t i : used_index)
    if (info[i].box < info[smallest].box) smallest = i;
  const double half_box = 0.5 * info[smallest].box;
  if (opt.r_max > half_box)
    throw fpk::Error("trajectory '" + opt.trajectory + "': frame " + std::to_string(smallest) + " (step " +
                     std::to_string(info[smallest].step) + "): --rmax " + fmt("%g", opt.r_max) +
                     " is more than half its box side " + fmt("%.6g", info[smallest].box) + " " + u.L +
                     " (at most " + fmt("%.6g", half_box) + ")");
  const double r_max = opt.r_max > 0 ? opt.r_max : half_box;

  // Pass 2: RDFs of the used frames.
  fpk::RdfAccumulator rdf(nt, r_max, opt.bins);
  {
    FrameSource src(opt.trajectory, sys, opt.scene, is_cube);
    Frame f;
    while (src.next(f) && f.index < frames)
      if (used[f.index]) {
        try {
          rdf.add_frame(f.pos, f.templ, f.box);
        } catch (const fpk::Error& e) {
          src.fail(f, e.what());
        }
      }
  }
  const fpk::RdfResult g = rdf.result(blocks);
  std::vector<const fpk::RdfCurve*> curves;  // the defined pairs
  for (const fpk::RdfCurve& c : g.curves) {
    const size_t na = composition[c.a], nb = composition[c.b];
    if (c.a == c.b ? na >= 2 : (na > 0 && nb > 0)) curves.push_back(&c);
  }
  // Smoothing over +-bins/40 bins (a window of about 5 % of r_max) keeps noise out of the first minimum.
  const int smooth = std::max(1, opt.bins / 40);
  std::vector<Shell> shells;
  for (const fpk::RdfCurve* c : curves) shells.push_back(first_shell(g, *c, smooth));

  // Pass 3: demixing, when at least two components have bodies.
  int present = 0;
  for (size_t c : composition) present += c > 0;
  std::string demix_note;
  std::vector<double> contact;
  bool demix = present >= 2;
  if (demix) {
    if (opt.contact > 0) {
      if (opt.contact > half_box)
        throw fpk::Error("trajectory '" + opt.trajectory + "': frame " + std::to_string(smallest) + " (step " +
                         std::to_string(info[smallest].step) + "): --contact " + fmt("%g", opt.contact) +
                         " is more than half its box side " + fmt("%.6g", info[smallest].box) + " " + u.L);
      contact = {opt.contact};
    } else {
      // Like pairs: the first minimum of g_aa. Unlike pairs: the mean of the two like minima (additive contact
      // distances; the first minimum of g_ab itself can lie beyond the contacts, e.g. in a demixed sample,
      // where the first unlike neighbours are far apart), or the first minimum of g_ab without them.
      std::vector<double> m(static_cast<size_t>(nt) * nt, kNan);
      for (size_t p = 0; p < curves.size(); ++p) {
        m[curves[p]->a * nt + curves[p]->b] = shells[p].r_min;
        m[curves[p]->b * nt + curves[p]->a] = shells[p].r_min;
      }
      double smallest_found = kNan;
      for (int a = 0; a < nt; ++a)
        for (int b = 0; b < nt; ++b) {
          if (composition[a] == 0 || composition[b] == 0) continue;
          double& v = m[a * nt + b];
          if (a != b && std::isfinite(m[a * nt + a]) && std::isfinite(m[b * nt + b]))
            v = 0.5 * (m[a * nt + a] + m[b * nt + b]);
          if (!std::isfinite(v) && !(a == b && composition[a] < 2)) {
            demix = false;
            demix_note = "g(" + pair_name(species, std::min(a, b), std::max(a, b)) +
                         ") has no first minimum below r_max: give --contact R";
          }
          if (std::isfinite(v) && !(v >= smallest_found)) smallest_found = v;
        }
      for (double& v : m)  // pairs without bodies (never counted) or a lone body's like pair
        if (!std::isfinite(v)) v = std::isfinite(smallest_found) ? smallest_found : r_max;
      contact = m;
    }
  } else {
    demix_note = "one component";
  }
  fpk::DemixingResult mix;
  if (demix) {
    fpk::DemixingAccumulator acc(nt, contact);
    FrameSource src(opt.trajectory, sys, opt.scene, is_cube);
    Frame f;
    while (src.next(f) && f.index < frames)
      if (used[f.index]) {
        try {
          acc.add_frame(f.pos, f.templ, f.box);
        } catch (const fpk::Error& e) {
          src.fail(f, e.what());
        }
      }
    mix = acc.result(blocks);
  }

  // Averages of the per-frame series over the used frames.
  auto average = [&](auto value) {
    std::vector<double> x;
    for (size_t i : used_index) x.push_back(value(info[i]));
    fpk::MeanError r = fpk::block_average(x, blocks);  // its mean leaves out x.size() % blocks frames
    double sum = 0.0;
    for (double v : x) sum += v;
    r.mean = sum / static_cast<double>(x.size());
    return r;
  };
  const fpk::MeanError xi = average([](const FrameInfo& fi) { return fi.xi; });
  const fpk::MeanError box = average([](const FrameInfo& fi) { return fi.box; });

  // Outputs.
  const std::string rdf_path = opt.out + "_rdf.csv", order_path = opt.out + "_order.csv";
  {
    std::string t = "r [" + u.L + "]";
    for (const fpk::RdfCurve* c : curves) {
      const std::string p = pair_name(species, c->a, c->b);
      t += ",g " + p + " [1],g_err " + p + " [1],n_ab " + p + " [1],n_ba " + p + " [1]";
    }
    t += "\n";
    for (size_t k = 0; k < g.r.size(); ++k) {
      t += csv_number(g.r[k]);
      for (const fpk::RdfCurve* c : curves)
        t += "," + csv_number(c->g[k]) + "," + csv_number(c->g_err[k]) + "," + csv_number(c->n_ab[k]) + "," +
             csv_number(c->n_ba[k]);
      t += "\n";
    }
    fpk::write_text_atomically(rdf_path, t);
  }
  {
    std::string t = "frame,step,time [" + u.t + "],box [" + u.L + "],packing_fraction [1],used";
    for (const CubeTemplate& c : cubes) t += ",P2 " + species[c.templ] + " [1],P4 " + species[c.templ] + " [1]";
    t += "\n";
    for (size_t i = 0; i < frames; ++i) {
      const FrameInfo& fi = info[i];
      t += std::to_string(i) + "," + std::to_string(fi.step) + "," + csv_number(fi.time) + "," + csv_number(fi.box) +
           "," + csv_number(fi.xi) + "," + (used[i] ? "1" : "0");
      for (size_t c = 0; c < cubes.size(); ++c) t += "," + csv_number(fi.p2[c]) + "," + csv_number(fi.p4[c]);
      t += "\n";
    }
    fpk::write_text_atomically(order_path, t);
  }

  // Summary.
  std::printf("fillerpack analyze: scene %s (%s units), trajectory %s\n", opt.scene.c_str(), sc.units.name.c_str(),
              opt.trajectory.c_str());
  std::printf("  %zu frames (steps %llu..%llu), %zu bodies:", frames, static_cast<unsigned long long>(info.front().step),
              static_cast<unsigned long long>(info.back().step), bodies);
  for (int k = 0; k < nt; ++k)
    if (composition[k] > 0) std::printf(" %zu %s%s", composition[k], species[k].c_str(), is_cube[k] ? " (cube)" : "");
  std::printf("\n");
  if (opt.skip < 0) {
    std::printf("  equilibration cut (MSER-5, the largest over the series):");
    for (size_t s = 0; s < cuts.size(); ++s)
      std::printf("%s %s %zu frames%s", s ? ";" : "", cuts[s].name.c_str(), cuts[s].cut.discarded,
                  cuts[s].cut.at_limit ? " (at the search limit: not equilibrated, run longer)" : "");
    if (cuts.empty()) std::printf(" no series (no particle volume, no cubes): nothing discarded");
    std::printf("\n");
  } else {
    std::printf("  equilibration cut: --skip %zu frames\n", cut);
  }
  std::printf("  frames used: %zu (steps %llu..%llu, stride %lld), discarded: %zu\n", n_used,
              static_cast<unsigned long long>(info[used_index.front()].step),
              static_cast<unsigned long long>(info[used_index.back()].step), opt.stride, cut);
  std::printf("averages over the used frames (+- standard errors from %zu blocks):\n", blocks);
  std::printf("  packing fraction xi = %.4f +- %.4f (dimensionless; scene's particle volumes / box volume)\n", xi.mean,
              xi.error);
  std::printf("  box side L = %.4f +- %.4f %s\n", box.mean, box.error, u.L.c_str());
  for (size_t c = 0; c < cubes.size(); ++c) {
    const int k = cubes[c].templ;
    const fpk::MeanError p2 = average([c](const FrameInfo& fi) { return fi.p2[c]; });
    const fpk::MeanError p4 = average([c](const FrameInfo& fi) { return fi.p4[c]; });
    const fpk::IsotropicBaseline iso =
        fpk::isotropic_baseline(composition[k], static_cast<size_t>(opt.baseline_samples), kBaselineSeed);
    std::printf("  %s (%zu cubes), orientational order (dimensionless); isotropic baseline for N = %zu from %zu random "
                "samples: mean +- error (sd)\n",
                species[k].c_str(), composition[k], composition[k], iso.samples);
    std::printf("    <P2> = %.4f +- %.4f   isotropic %.4f +- %.4f (sd %.4f); excess %+.1f sd\n", p2.mean, p2.error,
                iso.p2_mean, iso.p2_error(), iso.p2_sd, (p2.mean - iso.p2_mean) / iso.p2_sd);
    std::printf("    P4   = %.4f +- %.4f   isotropic %.4f +- %.4f (sd %.4f); excess %+.1f sd\n", p4.mean, p4.error,
                iso.p4_mean, iso.p4_error(), iso.p4_sd, (p4.mean - iso.p4_mean) / iso.p4_sd);
  }
  const double dr = r_max / opt.bins;
  std::printf("RDF of body centres: r_max = %.4f %s, %d bins of %.4f %s (positions +- half a bin; minima of g "
              "smoothed over +-%d bins)\n",
              r_max, u.L.c_str(), opt.bins, dr, u.L.c_str(), smooth);
  for (size_t p = 0; p < curves.size(); ++p) {
    const fpk::RdfCurve& c = *curves[p];
    const Shell& s = shells[p];
    std::printf("  %s:", pair_name(species, c.a, c.b).c_str());
    if (s.peak < 0) std::printf(" no first peak (g never above 1)");
    else
      std::printf(" first peak r = %.4f +- %.4f %s, g = %.3f +- %.3f", g.r[s.peak], 0.5 * dr, u.L.c_str(), c.g[s.peak],
                  c.g_err[s.peak]);
    if (!std::isfinite(s.r_min)) {
      std::printf("; no first minimum below r_max\n");
      continue;
    }
    const double n_ab = fpk::coordination_at(g, c, s.r_min), n_ab_err = interpolate_at_edges(g, c.n_ab_err, s.r_min);
    std::printf("; first minimum r = %.4f +- %.4f %s; coordination within it: %.3f +- %.3f %s per %s", s.r_min, 0.5 * dr,
                u.L.c_str(), n_ab, n_ab_err, species[c.b].c_str(), species[c.a].c_str());
    if (c.a != c.b) {
      fpk::RdfCurve swapped = c;
      swapped.n_ab = c.n_ba;
      const double n_ba = fpk::coordination_at(g, swapped, s.r_min), n_ba_err = interpolate_at_edges(g, c.n_ba_err, s.r_min);
      std::printf(", %.3f +- %.3f %s per %s", n_ba, n_ba_err, species[c.a].c_str(), species[c.b].c_str());
    }
    std::printf("\n");
  }
  if (!demix) {
    std::printf("demixing: not measured (%s)\n", demix_note.c_str());
  } else {
    std::printf("demixing (contact below r_ab: ");
    if (contact.size() == 1) std::printf("%.4f %s for every pair, given", contact[0], u.L.c_str());
    else {
      bool first = true;
      for (int a = 0; a < nt; ++a)
        for (int b = a; b < nt; ++b)
          if (composition[a] > 0 && composition[b] > 0 && !(a == b && composition[a] < 2)) {
            std::printf("%s%s %.4f", first ? "" : ", ", pair_name(species, a, b).c_str(), contact[a * nt + b]);
            first = false;
          }
      std::printf(" %s: first minima of the like g(r), their means for unlike pairs", u.L.c_str());
    }
    std::printf("; dimensionless):\n");
    std::printf("  f_like = %.4f +- %.4f, f_mixed = %.4f (well-mixed reference for these N; sum x^2 = %.4f), "
                "D = %.4f +- %.4f (0 mixed, 1 separated)\n",
                mix.like_fraction.mean, mix.like_fraction.error, mix.mixed_reference, mix.mixed_reference_large_n,
                mix.index.mean, mix.index.error);
    if (contact.size() > 1)
      std::printf("  (per-pair contact distances: f_mixed is the composition baseline only; compare the contact numbers)\n");
    std::printf("  contacts per body:");
    size_t p = 0;
    for (int a = 0; a < nt; ++a)
      for (int b = a; b < nt; ++b, ++p) {
        if (composition[a] == 0 || composition[b] == 0 || (a == b && composition[a] < 2)) continue;
        std::printf(" %s per %s %.3f +- %.3f;", species[b].c_str(), species[a].c_str(),
                    mix.contacts_per_body[p].mean, mix.contacts_per_body[p].error);
        if (a != b)
          std::printf(" %s per %s %.3f +- %.3f;", species[a].c_str(), species[b].c_str(),
                      mix.contacts_per_body_ba[p].mean, mix.contacts_per_body_ba[p].error);
      }
    std::printf("\n");
  }
  std::printf("outputs: %s (%zu rows), %s (%zu rows)\n", rdf_path.c_str(), g.r.size(), order_path.c_str(), frames);
  return kExitOk;
}

}  // namespace cli
