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
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "analysis/block_average.h"
#include "analysis/cube_order.h"
#include "analysis/demixing.h"
#include "analysis/equilibration.h"
#include "analysis/rdf.h"
#include "analyze_frames.h"
#include "commands.h"
#include "exit_codes.h"
#include "io/binary_file.h"
#include "io/scene_file.h"
#include "math/error.h"
#include "options.h"
#include "units_display.h"

namespace cli {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr uint64_t kBaselineSeed = 2024;  // the seed of docs/analysis.md's baseline table

struct FrameInfo {
  uint64_t step = 0;
  double time = 0.0, box = 0.0, xi = kNan;
  std::vector<double> p2, p4;  // per cube template with bodies (Analysis::cubes_)
};

struct CubeTemplate {
  int templ = 0;
  fpk::CubeAxes axes;
};

struct SeriesCut {
  std::string name;
  fpk::EquilibrationCut cut;
};

std::vector<fpk::CubeAxes> axes_of(const Frame& f, const CubeTemplate& c) {
  std::vector<fpk::Quat> q;
  for (size_t i = 0; i < f.templ.size(); ++i)
    if (f.templ[i] == c.templ) q.push_back(f.q[i]);
  return fpk::cube_axes(q, c.axes);
}

std::string pair_name(const std::vector<std::string>& species, int a, int b) { return species[a] + ":" + species[b]; }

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

// One trajectory's analysis, in the order its steps run: the per-frame series (pass 1), the equilibration
// cut, the RDFs (pass 2), the demixing measure (pass 3), then the tables and the summary.
class Analysis {
 public:
  Analysis(const AnalyzeOptions& o, const fpk::Scene& sc)
      : opt_(o), sc_(sc), sys_(sc.system), u_(sc.units), species_(fpk::template_species(sys_)),
        nt_(static_cast<int>(sys_.templates.size())), is_cube_(nt_, false) {
    for (int k = 0; k < nt_; ++k) {
      fpk::CubeAxes axes;
      if (fpk::template_edge_axes(sys_.templates[k], &axes)) {
        is_cube_[k] = true;
        cubes_all_.push_back({k, axes});
      }
    }
  }

  void read_series();
  void choose_frames();
  void measure_rdfs();
  void measure_demixing();
  void write_tables() const;
  void print_summary() const;

 private:
  FrameSource frames_of_trajectory() const { return FrameSource(opt_.trajectory, sys_, opt_.scene, is_cube_); }
  // Each used frame of the trajectory, to add(frame); an error of add names the frame.
  template <class Add>
  void for_each_used_frame(Add add) const {
    FrameSource src = frames_of_trajectory();
    Frame f;
    while (src.next(f) && f.index < frames_)
      if (used_[f.index]) {
        try {
          add(f);
        } catch (const fpk::Error& e) {
          src.fail(f, e.what());
        }
      }
  }
  [[noreturn]] void fail_at_smallest_box(const std::string& what) const {
    throw fpk::Error("trajectory '" + opt_.trajectory + "': frame " + std::to_string(smallest_) + " (step " +
                     std::to_string(info_[smallest_].step) + "): " + what);
  }
  std::vector<double> contact_distances();
  // The block average of value(frame info) over the used frames, with the mean of them all.
  template <class Value>
  fpk::MeanError average(Value value) const {
    std::vector<double> x;
    for (size_t i : used_index_) x.push_back(value(info_[i]));
    fpk::MeanError r = fpk::block_average(x, blocks_);  // its mean leaves out x.size() % blocks frames
    double sum = 0.0;
    for (double v : x) sum += v;
    r.mean = sum / static_cast<double>(x.size());
    return r;
  }
  bool pair_counted(int a, int b) const {
    return composition_[a] > 0 && composition_[b] > 0 && !(a == b && composition_[a] < 2);
  }
  void print_frames() const;
  void print_order() const;
  void print_rdfs() const;
  void print_demixing() const;

  const AnalyzeOptions& opt_;
  const fpk::Scene& sc_;
  const fpk::System& sys_;
  const Shown u_;
  const std::vector<std::string> species_;
  const int nt_;
  std::vector<bool> is_cube_;
  std::vector<CubeTemplate> cubes_all_, cubes_;  // every cube template; those with bodies
  // pass 1
  std::vector<FrameInfo> info_;
  std::vector<size_t> composition_;
  size_t frames_ = 0, bodies_ = 0;
  // the frames used
  std::vector<SeriesCut> cuts_;
  size_t cut_ = 0, blocks_ = 0, smallest_ = 0;
  std::vector<bool> used_;
  std::vector<size_t> used_index_;
  double half_box_ = 0.0, r_max_ = 0.0;
  // pass 2
  fpk::RdfResult g_;
  std::vector<const fpk::RdfCurve*> curves_;  // the defined pairs
  std::vector<fpk::RdfShell> shells_;
  int smooth_ = 1;
  // pass 3
  bool demix_ = false;
  std::string demix_note_;
  std::vector<double> contact_;
  fpk::DemixingResult mix_;
};

// Pass 1: every frame checked; per frame the packing fraction and each cube template's <P2> and P4.
void Analysis::read_series() {
  FrameSource src = frames_of_trajectory();
  Frame f;
  while (src.next(f)) {
    if (f.index == 0) {
      composition_ = src.composition();
      for (const CubeTemplate& c : cubes_all_)
        if (composition_[c.templ] > 0) cubes_.push_back(c);
    }
    FrameInfo fi;
    fi.step = f.step;
    fi.time = f.time;
    fi.box = f.box;
    double vp = 0.0;
    bool known = true;
    for (int k = 0; k < nt_; ++k)
      if (composition_[k] > 0) {
        if (!(sys_.templates[k].particle_volume > 0)) known = false;
        vp += static_cast<double>(composition_[k]) * u_.volume(sys_.templates[k].particle_volume);
      }
    fi.xi = known ? vp / (f.box * f.box * f.box) : kNan;
    for (const CubeTemplate& c : cubes_) {
      const std::vector<fpk::CubeAxes> ax = axes_of(f, c);
      fi.p2.push_back(fpk::cube_p2(ax).value);
      fi.p4.push_back(fpk::cubatic_p4(ax).value);
    }
    info_.push_back(fi);
  }
  if (info_.empty()) throw fpk::Error("trajectory '" + opt_.trajectory + "': no complete frame");
  frames_ = info_.size();
  for (size_t c : composition_) bodies_ += c;
}

// The equilibration cut (the largest MSER-5 cut of the packing fraction and of every cube template's <P2>, or
// --skip), the stride, and r_max (at most half the smallest box of the used frames).
void Analysis::choose_frames() {
  if (opt_.skip < 0) {
    std::vector<double> xi;
    for (const FrameInfo& fi : info_) xi.push_back(fi.xi);
    if (std::isfinite(xi[0])) cuts_.push_back({"packing fraction", fpk::mser_cut(xi)});
    for (size_t c = 0; c < cubes_.size(); ++c) {
      std::vector<double> p2;
      for (const FrameInfo& fi : info_) p2.push_back(fi.p2[c]);
      cuts_.push_back({"<P2> " + species_[cubes_[c].templ], fpk::mser_cut(p2)});
    }
    for (const SeriesCut& s : cuts_) cut_ = std::max(cut_, s.cut.discarded);
  } else {
    cut_ = static_cast<size_t>(opt_.skip);
    if (cut_ >= frames_)
      throw fpk::Error("trajectory '" + opt_.trajectory + "': --skip " + std::to_string(cut_) +
                       " leaves no frame (it has " + std::to_string(frames_) + ")");
  }
  used_.assign(frames_, false);
  for (size_t i = cut_; i < frames_; i += static_cast<size_t>(opt_.stride)) {
    used_[i] = true;
    used_index_.push_back(i);
  }
  blocks_ = std::min<size_t>(10, used_index_.size());
  smallest_ = used_index_[0];
  for (size_t i : used_index_)
    if (info_[i].box < info_[smallest_].box) smallest_ = i;
  half_box_ = 0.5 * info_[smallest_].box;
  if (opt_.r_max > half_box_)
    fail_at_smallest_box("--rmax " + fmt("%g", opt_.r_max) + " is more than half its box side " +
                         fmt("%.6g", info_[smallest_].box) + " " + u_.L + " (at most " + fmt("%.6g", half_box_) + ")");
  r_max_ = opt_.r_max > 0 ? opt_.r_max : half_box_;
}

// Pass 2: the RDFs of body centres per component pair over the used frames, and their first shells.
void Analysis::measure_rdfs() {
  fpk::RdfAccumulator rdf(nt_, r_max_, opt_.bins);
  for_each_used_frame([&](const Frame& f) { rdf.add_frame(f.pos, f.templ, f.box); });
  g_ = rdf.result(blocks_);
  for (const fpk::RdfCurve& c : g_.curves)
    if (pair_counted(c.a, c.b)) curves_.push_back(&c);
  // Smoothing over +-bins/40 bins (a window of about 5 % of r_max) keeps noise out of the first minimum.
  smooth_ = std::max(1, opt_.bins / 40);
  for (const fpk::RdfCurve* c : curves_) shells_.push_back(fpk::rdf_first_shell(g_, *c, smooth_));
}

// The contact distance of each component pair (nt x nt), or the one given by --contact; empty where a pair
// has none (demix_note_ says which).
std::vector<double> Analysis::contact_distances() {
  if (opt_.contact > 0) {
    if (opt_.contact > half_box_)
      fail_at_smallest_box("--contact " + fmt("%g", opt_.contact) + " is more than half its box side " +
                           fmt("%.6g", info_[smallest_].box) + " " + u_.L);
    return {opt_.contact};
  }
  // Like pairs: the first minimum of g_aa. Unlike pairs: the mean of the two like minima (additive contact
  // distances; the first minimum of g_ab itself can lie beyond the contacts, e.g. in a demixed sample, where
  // the first unlike neighbours are far apart), or the first minimum of g_ab without them.
  std::vector<double> m(static_cast<size_t>(nt_) * nt_, kNan);
  for (size_t p = 0; p < curves_.size(); ++p) {
    m[curves_[p]->a * nt_ + curves_[p]->b] = shells_[p].r_min;
    m[curves_[p]->b * nt_ + curves_[p]->a] = shells_[p].r_min;
  }
  double smallest_found = kNan;
  bool complete = true;
  for (int a = 0; a < nt_; ++a)
    for (int b = 0; b < nt_; ++b) {
      if (composition_[a] == 0 || composition_[b] == 0) continue;
      double& v = m[a * nt_ + b];
      if (a != b && std::isfinite(m[a * nt_ + a]) && std::isfinite(m[b * nt_ + b]))
        v = 0.5 * (m[a * nt_ + a] + m[b * nt_ + b]);
      if (!std::isfinite(v) && !(a == b && composition_[a] < 2)) {
        complete = false;
        demix_note_ = "g(" + pair_name(species_, std::min(a, b), std::max(a, b)) +
                      ") has no first minimum below r_max: give --contact R";
      }
      if (std::isfinite(v) && !(v >= smallest_found)) smallest_found = v;
    }
  if (!complete) return {};
  for (double& v : m)  // pairs without bodies (never counted) or a lone body's like pair
    if (!std::isfinite(v)) v = std::isfinite(smallest_found) ? smallest_found : r_max_;
  return m;
}

// Pass 3: the demixing measure, when at least two components have bodies.
void Analysis::measure_demixing() {
  int present = 0;
  for (size_t c : composition_) present += c > 0;
  if (present < 2) {
    demix_note_ = "one component";
    return;
  }
  contact_ = contact_distances();
  demix_ = !contact_.empty();
  if (!demix_) return;
  fpk::DemixingAccumulator acc(nt_, contact_);
  for_each_used_frame([&](const Frame& f) { acc.add_frame(f.pos, f.templ, f.box); });
  mix_ = acc.result(blocks_);
}

void Analysis::write_tables() const {
  const std::string rdf_path = opt_.out + "_rdf.csv", order_path = opt_.out + "_order.csv";
  std::string t = "r [" + u_.L + "]";
  for (const fpk::RdfCurve* c : curves_) {
    const std::string p = pair_name(species_, c->a, c->b);
    t += ",g " + p + " [1],g_err " + p + " [1],n_ab " + p + " [1],n_ba " + p + " [1]";
  }
  t += "\n";
  for (size_t k = 0; k < g_.r.size(); ++k) {
    t += csv_number(g_.r[k]);
    for (const fpk::RdfCurve* c : curves_)
      t += "," + csv_number(c->g[k]) + "," + csv_number(c->g_err[k]) + "," + csv_number(c->n_ab[k]) + "," +
           csv_number(c->n_ba[k]);
    t += "\n";
  }
  fpk::write_text_atomically(rdf_path, t);

  t = "frame,step,time [" + u_.t + "],box [" + u_.L + "],packing_fraction [1],used";
  for (const CubeTemplate& c : cubes_) t += ",P2 " + species_[c.templ] + " [1],P4 " + species_[c.templ] + " [1]";
  t += "\n";
  for (size_t i = 0; i < frames_; ++i) {
    const FrameInfo& fi = info_[i];
    t += std::to_string(i) + "," + std::to_string(fi.step) + "," + csv_number(fi.time) + "," + csv_number(fi.box) +
         "," + csv_number(fi.xi) + "," + (used_[i] ? "1" : "0");
    for (size_t c = 0; c < cubes_.size(); ++c) t += "," + csv_number(fi.p2[c]) + "," + csv_number(fi.p4[c]);
    t += "\n";
  }
  fpk::write_text_atomically(order_path, t);
}

void Analysis::print_frames() const {
  std::printf("fillerpack analyze: scene %s (%s units), trajectory %s\n", opt_.scene.c_str(), sc_.units.name.c_str(),
              opt_.trajectory.c_str());
  std::printf("  %zu frames (steps %llu..%llu), %zu bodies:", frames_, static_cast<unsigned long long>(info_.front().step),
              static_cast<unsigned long long>(info_.back().step), bodies_);
  for (int k = 0; k < nt_; ++k)
    if (composition_[k] > 0) std::printf(" %zu %s%s", composition_[k], species_[k].c_str(), is_cube_[k] ? " (cube)" : "");
  std::printf("\n");
  if (opt_.skip < 0) {
    std::printf("  equilibration cut (MSER-5, the largest over the series):");
    for (size_t s = 0; s < cuts_.size(); ++s)
      std::printf("%s %s %zu frames%s", s ? ";" : "", cuts_[s].name.c_str(), cuts_[s].cut.discarded,
                  cuts_[s].cut.at_limit ? " (at the search limit: not equilibrated, run longer)" : "");
    if (cuts_.empty()) std::printf(" no series (no particle volume, no cubes): nothing discarded");
    std::printf("\n");
  } else {
    std::printf("  equilibration cut: --skip %zu frames\n", cut_);
  }
  std::printf("  frames used: %zu (steps %llu..%llu, stride %lld), discarded: %zu\n", used_index_.size(),
              static_cast<unsigned long long>(info_[used_index_.front()].step),
              static_cast<unsigned long long>(info_[used_index_.back()].step), opt_.stride, cut_);
}

void Analysis::print_order() const {
  const fpk::MeanError xi = average([](const FrameInfo& fi) { return fi.xi; });
  const fpk::MeanError box = average([](const FrameInfo& fi) { return fi.box; });
  std::printf("averages over the used frames (+- standard errors from %zu blocks):\n", blocks_);
  std::printf("  packing fraction xi = %.4f +- %.4f (dimensionless; scene's particle volumes / box volume)\n", xi.mean,
              xi.error);
  std::printf("  box side L = %.4f +- %.4f %s\n", box.mean, box.error, u_.L.c_str());
  for (size_t c = 0; c < cubes_.size(); ++c) {
    const int k = cubes_[c].templ;
    const fpk::MeanError p2 = average([c](const FrameInfo& fi) { return fi.p2[c]; });
    const fpk::MeanError p4 = average([c](const FrameInfo& fi) { return fi.p4[c]; });
    const fpk::IsotropicBaseline iso =
        fpk::isotropic_baseline(composition_[k], static_cast<size_t>(opt_.baseline_samples), kBaselineSeed);
    std::printf("  %s (%zu cubes), orientational order (dimensionless); isotropic baseline for N = %zu from %zu random "
                "samples: mean +- error (sd)\n",
                species_[k].c_str(), composition_[k], composition_[k], iso.samples);
    std::printf("    <P2> = %.4f +- %.4f   isotropic %.4f +- %.4f (sd %.4f); excess %+.1f sd\n", p2.mean, p2.error,
                iso.p2_mean, iso.p2_error(), iso.p2_sd, (p2.mean - iso.p2_mean) / iso.p2_sd);
    std::printf("    P4   = %.4f +- %.4f   isotropic %.4f +- %.4f (sd %.4f); excess %+.1f sd\n", p4.mean, p4.error,
                iso.p4_mean, iso.p4_error(), iso.p4_sd, (p4.mean - iso.p4_mean) / iso.p4_sd);
  }
}

void Analysis::print_rdfs() const {
  const double dr = r_max_ / opt_.bins;
  std::printf("RDF of body centres: r_max = %.4f %s, %d bins of %.4f %s (positions +- half a bin; minima of g "
              "smoothed over +-%d bins)\n",
              r_max_, u_.L.c_str(), opt_.bins, dr, u_.L.c_str(), smooth_);
  for (size_t p = 0; p < curves_.size(); ++p) {
    const fpk::RdfCurve& c = *curves_[p];
    const fpk::RdfShell& s = shells_[p];
    std::printf("  %s:", pair_name(species_, c.a, c.b).c_str());
    if (s.peak < 0) std::printf(" no first peak (g never above 1)");
    else
      std::printf(" first peak r = %.4f +- %.4f %s, g = %.3f +- %.3f", g_.r[s.peak], 0.5 * dr, u_.L.c_str(),
                  c.g[s.peak], c.g_err[s.peak]);
    if (!std::isfinite(s.r_min)) {
      std::printf("; no first minimum below r_max\n");
      continue;
    }
    std::printf("; first minimum r = %.4f +- %.4f %s; coordination within it: %.3f +- %.3f %s per %s", s.r_min,
                0.5 * dr, u_.L.c_str(), fpk::value_at_edges(g_, c.n_ab, s.r_min),
                fpk::value_at_edges(g_, c.n_ab_err, s.r_min), species_[c.b].c_str(), species_[c.a].c_str());
    if (c.a != c.b)
      std::printf(", %.3f +- %.3f %s per %s", fpk::value_at_edges(g_, c.n_ba, s.r_min),
                  fpk::value_at_edges(g_, c.n_ba_err, s.r_min), species_[c.a].c_str(), species_[c.b].c_str());
    std::printf("\n");
  }
}

void Analysis::print_demixing() const {
  if (!demix_) {
    std::printf("demixing: not measured (%s)\n", demix_note_.c_str());
    return;
  }
  std::printf("demixing (contact below r_ab: ");
  if (contact_.size() == 1) std::printf("%.4f %s for every pair, given", contact_[0], u_.L.c_str());
  else {
    bool first = true;
    for (int a = 0; a < nt_; ++a)
      for (int b = a; b < nt_; ++b)
        if (pair_counted(a, b)) {
          std::printf("%s%s %.4f", first ? "" : ", ", pair_name(species_, a, b).c_str(), contact_[a * nt_ + b]);
          first = false;
        }
    std::printf(" %s: first minima of the like g(r), their means for unlike pairs", u_.L.c_str());
  }
  std::printf("; dimensionless):\n");
  std::printf("  f_like = %.4f +- %.4f, f_mixed = %.4f (well-mixed reference for these N; sum x^2 = %.4f), "
              "D = %.4f +- %.4f (0 mixed, 1 separated)\n",
              mix_.like_fraction.mean, mix_.like_fraction.error, mix_.mixed_reference, mix_.mixed_reference_large_n,
              mix_.index.mean, mix_.index.error);
  if (contact_.size() > 1)
    std::printf("  (per-pair contact distances: f_mixed is the composition baseline only; compare the contact numbers)\n");
  std::printf("  contacts per body:");
  size_t p = 0;
  for (int a = 0; a < nt_; ++a)
    for (int b = a; b < nt_; ++b, ++p) {
      if (!pair_counted(a, b)) continue;
      std::printf(" %s per %s %.3f +- %.3f;", species_[b].c_str(), species_[a].c_str(), mix_.contacts_per_body[p].mean,
                  mix_.contacts_per_body[p].error);
      if (a != b)
        std::printf(" %s per %s %.3f +- %.3f;", species_[a].c_str(), species_[b].c_str(),
                    mix_.contacts_per_body_ba[p].mean, mix_.contacts_per_body_ba[p].error);
    }
  std::printf("\n");
}

void Analysis::print_summary() const {
  print_frames();
  print_order();
  print_rdfs();
  print_demixing();
  std::printf("outputs: %s_rdf.csv (%zu rows), %s_order.csv (%zu rows)\n", opt_.out.c_str(), g_.r.size(),
              opt_.out.c_str(), frames_);
}

}  // namespace

int cmd_analyze(const std::vector<std::string>& args) {
  const AnalyzeOptions opt = parse_analyze_options(args);
  const fpk::Scene sc = fpk::load_scene_file(opt.scene);
  Analysis a(opt, sc);
  a.read_series();
  a.choose_frames();
  a.measure_rdfs();
  a.measure_demixing();
  a.write_tables();
  a.print_summary();
  return kExitOk;
}

}  // namespace cli
