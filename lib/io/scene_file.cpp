#include "io/scene_file.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "io/error.h"
#include "model/initial_config.h"
#include "model/shapes.h"
#include "model/sizes.h"

namespace fpk {

namespace {

struct Line {
  int number;
  std::string key, value;
};

struct BodySpec {
  int line;
  std::string shape;  // sphere | cube
  std::string type;
  int k = 3;
  bool hollow = true;
  double a = 0.0;  // 0 = contact length of the type
  int count = 0;
};

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

class Parser {
 public:
  Parser(const std::string& name) : name_(name) {}

  [[noreturn]] void fail(const Line& l, const std::string& what) const {
    throw Error(name_ + ":" + std::to_string(l.number) + ": key '" + l.key + "': " + what);
  }
  double number(const Line& l, const std::string& text) const {
    std::istringstream in(text);
    double v;
    std::string rest;
    if (!(in >> v) || (in >> rest) || !std::isfinite(v)) fail(l, "'" + text + "' is not a finite number");
    return v;
  }
  double positive(const Line& l) const {
    const double v = number(l, l.value);
    if (!(v > 0.0)) fail(l, "must be > 0, got " + l.value);
    return v;
  }
  long long integer(const Line& l, const std::string& text, long long lo, long long hi) const {
    std::istringstream in(text);
    long long v;
    std::string rest;
    if (!(in >> v) || (in >> rest)) fail(l, "'" + text + "' is not an integer");
    if (v < lo || v > hi) fail(l, "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + text);
    return v;
  }
  std::vector<std::string> words(const std::string& text) const {
    std::istringstream in(text);
    std::vector<std::string> w;
    std::string s;
    while (in >> s) w.push_back(s);
    return w;
  }

 private:
  std::string name_;
};

}  // namespace

Scene parse_scene(const std::string& text, const std::string& name) {
  Parser ps(name);
  Scene sc;
  Params& p = sc.params;
  std::vector<BodySpec> bodies;
  std::map<std::string, int> type_index;
  double spacing = 0.0;
  bool random_orientations = false, have_p_star = false, have_beta_p = false, have_ensemble = false;
  double beta_p = 0.0;
  std::map<std::string, int> seen;

  std::istringstream in(text);
  std::string raw;
  int number = 0;
  while (std::getline(in, raw)) {
    ++number;
    const std::string content = trim(raw.substr(0, raw.find('#')));
    if (content.empty()) continue;
    const size_t eq = content.find('=');
    Line l{number, trim(content.substr(0, eq)), eq == std::string::npos ? "" : trim(content.substr(eq + 1))};
    if (eq == std::string::npos) throw Error(name + ":" + std::to_string(number) + ": expected 'key = value', got '" + content + "'");
    if (l.value.empty()) ps.fail(l, "has no value");
    const bool repeatable = l.key == "sphere_type" || l.key == "body";
    if (!repeatable && seen[l.key]++) ps.fail(l, "is given twice");

    if (l.key == "n") p.n = static_cast<int>(ps.integer(l, l.value, 6, 400));
    else if (l.key == "kT") p.kT = ps.positive(l);
    else if (l.key == "kappa") { p.kappa = ps.number(l, l.value); if (p.kappa < 0) ps.fail(l, "must be >= 0"); }
    else if (l.key == "dt") p.dt = ps.positive(l);
    else if (l.key == "tau_p") p.tau_p = ps.positive(l);
    else if (l.key == "skin") { p.skin = ps.number(l, l.value); if (p.skin < 0) ps.fail(l, "must be >= 0"); }
    else if (l.key == "seed") p.seed = static_cast<uint64_t>(ps.integer(l, l.value, 0, (1LL << 62)));
    else if (l.key == "threads") p.threads = static_cast<int>(ps.integer(l, l.value, 1, 1024));
    else if (l.key == "steps") sc.steps = static_cast<uint64_t>(ps.integer(l, l.value, 0, (1LL << 62)));
    else if (l.key == "report_every") sc.report_every = static_cast<uint64_t>(ps.integer(l, l.value, 1, (1LL << 62)));
    else if (l.key == "p_star") { sc.p_star = ps.positive(l); have_p_star = true; }
    else if (l.key == "beta_p") { beta_p = ps.positive(l); have_beta_p = true; }
    else if (l.key == "ensemble") {
      have_ensemble = true;
      if (l.value == "npt") p.constant_pressure = true;
      else if (l.value == "nvt") p.constant_pressure = false;
      else ps.fail(l, "must be 'npt' (constant pressure) or 'nvt' (constant volume), got '" + l.value + "'");
    } else if (l.key == "integrator") {
      if (l.value == "no_squish") p.integrator = Integrator::NoSquishVerlet;
      else if (l.value == "fincham") p.integrator = Integrator::FinchamLeapfrog;
      else ps.fail(l, "must be 'no_squish' or 'fincham', got '" + l.value + "'");
    } else if (l.key == "cutoff") {
      if (l.value == "auto") p.cutoff_mode = CutoffMode::Global;
      else if (l.value == "per_pair") p.cutoff_mode = CutoffMode::PerPair;
      else p.r_cut = ps.positive(l);
    } else if (l.key == "lattice_spacing") spacing = ps.positive(l);
    else if (l.key == "orientations") {
      if (l.value == "random") random_orientations = true;
      else if (l.value != "aligned") ps.fail(l, "must be 'aligned' or 'random', got '" + l.value + "'");
    } else if (l.key == "sphere_type") {
      const std::vector<std::string> w = ps.words(l.value);
      if (w.size() != 4) ps.fail(l, "expected 'NAME SIGMA EPSILON MASS', got '" + l.value + "'");
      if (type_index.count(w[0])) ps.fail(l, "type '" + w[0] + "' is defined twice");
      SphereType t;
      t.name = w[0];
      t.sigma = ps.number(l, w[1]);
      t.epsilon = ps.number(l, w[2]);
      t.mass = ps.number(l, w[3]);
      if (!(t.sigma > 0 && t.epsilon > 0 && t.mass > 0)) ps.fail(l, "sigma, epsilon and mass must be > 0");
      type_index[t.name] = static_cast<int>(sc.system.types.size());
      sc.system.types.push_back(t);
    } else if (l.key == "body") {
      // body = sphere TYPE COUNT | body = cube K hollow|filled TYPE COUNT [a]
      const std::vector<std::string> w = ps.words(l.value);
      BodySpec b;
      b.line = number;
      if (w.size() == 3 && w[0] == "sphere") {
        b.shape = "sphere";
        b.type = w[1];
        b.count = static_cast<int>(ps.integer(l, w[2], 1, 100000000));
      } else if ((w.size() == 5 || w.size() == 6) && w[0] == "cube") {
        b.shape = "cube";
        b.k = static_cast<int>(ps.integer(l, w[1], 2, 100));
        if (w[2] != "hollow" && w[2] != "filled") ps.fail(l, "cube fill must be 'hollow' or 'filled', got '" + w[2] + "'");
        b.hollow = w[2] == "hollow";
        b.type = w[3];
        b.count = static_cast<int>(ps.integer(l, w[4], 1, 100000000));
        if (w.size() == 6) b.a = ps.number(l, w[5]);
        if (w.size() == 6 && !(b.a > 0)) ps.fail(l, "cube spacing a must be > 0");
      } else {
        ps.fail(l, "expected 'sphere TYPE COUNT' or 'cube K hollow|filled TYPE COUNT [A]', got '" + l.value + "'");
      }
      if (!type_index.count(b.type)) ps.fail(l, "unknown sphere type '" + b.type + "' (define it with sphere_type first)");
      bodies.push_back(b);
    } else {
      ps.fail(l, "unknown key");
    }
  }
  auto fail_at_end = [&](const std::string& what) { throw Error(name + ": " + what); };
  if (bodies.empty()) fail_at_end("no 'body = ...' line: the scene has no bodies");
  if (have_p_star && have_beta_p) fail_at_end("give either p_star or beta_p, not both");
  if (!have_ensemble) p.constant_pressure = have_p_star || have_beta_p;
  if (p.constant_pressure && !have_p_star && !have_beta_p) fail_at_end("ensemble npt needs p_star or beta_p");

  // Templates, one per body line, sized from the BH diameter of their sphere type.
  std::vector<int> counts;
  bool only_spheres = true;
  double largest_side = 0.0, total = 0.0, weighted_s = 0.0;
  for (const BodySpec& b : bodies) {
    const int ty = type_index[b.type];
    const SphereType& t = sc.system.types[ty];
    const double d = bh_diameter(t.sigma, t.epsilon, p.n, p.kT);
    BodyTemplate tpl;
    if (b.shape == "sphere") {
      tpl = make_sphere_template(ty, d, sc.system.types);
      tpl.size_volume = d * d * d;
      largest_side = std::max(largest_side, d);
    } else {
      only_spheres = false;
      const double a = b.a > 0 ? b.a : contact_length(t.sigma, t.epsilon, p.n, p.kT);
      tpl = make_cube_template(ty, b.k, a, b.hollow, d, sc.system.types);
      largest_side = std::max(largest_side, cube_side(b.k, a, d));
    }
    sc.system.templates.push_back(tpl);
    counts.push_back(b.count);
  }
  // SPEC section 3: sphere-only mixtures use s_k = d^3, mixtures with shapes the particle volume.
  for (size_t k = 0; k < bodies.size(); ++k) {
    BodyTemplate& t = sc.system.templates[k];
    if (!only_spheres) t.size_volume = t.particle_volume;
    total += counts[k];
    weighted_s += counts[k] * t.size_volume;
  }
  sc.size_volume_mean = weighted_s / total;
  sc.size_convention = only_spheres ? "d^3" : "particle volume";
  if (have_p_star) beta_p = sc.p_star / sc.size_volume_mean;
  if (have_beta_p) sc.p_star = beta_p * sc.size_volume_mean;
  p.pressure = beta_p * p.kT;

  LatticeStart start;
  start.counts = counts;
  start.spacing = spacing > 0 ? spacing : 2.0 * largest_side;
  start.random_orientations = random_orientations;
  start.kT = p.kT;
  start.seed = p.seed;
  place_on_lattice(sc.system, start);
  if (sc.report_every == 0) sc.report_every = sc.steps >= 10 ? sc.steps / 10 : 1;
  return sc;
}

Scene load_scene_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError("scene '" + path + "': cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

}  // namespace fpk
