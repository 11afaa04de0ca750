#include "sweep_param.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "analysis/cube_order.h"
#include "io/scene_file.h"
#include "io/text_words.h"
#include "math/error.h"
#include "model/reduced_pressure.h"
#include "model/sizes.h"
#include "options.h"

namespace cli {

namespace {

using fpk::trim;
using fpk::words;

std::string join(const std::vector<std::string>& w) {
  std::string s;
  for (size_t i = 0; i < w.size(); ++i) s += (i ? " " : "") + w[i];
  return s;
}

std::string format(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

// The scene as lines, each with its key and value (comments dropped only from lines that are rewritten).
class SceneLines {
 public:
  explicit SceneLines(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) raw_.push_back(line);
  }
  static std::string key(const std::string& raw) {
    const std::string c = trim(raw.substr(0, raw.find('#')));
    const size_t eq = c.find('=');
    return eq == std::string::npos ? "" : trim(c.substr(0, eq));
  }
  static std::string value(const std::string& raw) {
    const std::string c = trim(raw.substr(0, raw.find('#')));
    const size_t eq = c.find('=');
    return eq == std::string::npos ? "" : trim(c.substr(eq + 1));
  }
  std::vector<size_t> find(const std::string& k) const {
    std::vector<size_t> at;
    for (size_t i = 0; i < raw_.size(); ++i)
      if (key(raw_[i]) == k) at.push_back(i);
    return at;
  }
  const std::string& at(size_t i) const { return raw_[i]; }
  void set(size_t i, const std::string& k, const std::string& v) { raw_[i] = k + " = " + v; }
  void remove(size_t i) { raw_[i] = "# (removed by fillerpack sweep) " + raw_[i]; }
  // Sets a single-valued key: the line that gives it, or a new line at the end.
  void put(const std::string& k, const std::string& v) {
    const std::vector<size_t> at = find(k);
    if (at.empty()) raw_.push_back(k + " = " + v);
    else set(at.front(), k, v);
  }
  std::string text(const std::string& first_comment) const {
    std::string t = "# " + first_comment + "\n";
    for (const std::string& r : raw_) t += r + "\n";
    return t;
  }

 private:
  std::vector<std::string> raw_;
};

// Where COUNT stands among a body line's words (docs/scene-format.md's forms), or npos if unknown.
size_t count_word(const std::vector<std::string>& w) {
  if (w.empty()) return std::string::npos;
  if (w[0] == "sphere" || w[0] == "cluster") return 2;
  if (w[0] == "cube" || w[0] == "platelet") return 4;
  return 3;  // rod, tetrahedron, octahedron
}

[[noreturn]] void fail(const std::string& param, const std::string& value, const std::string& what) {
  throw fpk::Error("sweep --param " + param + " = " + value + ": " + what);
}

double positive_number(const std::string& param, const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  const bool chars_ok = !value.empty() && value.find_first_not_of("0123456789+-.eE") == std::string::npos;
  if (!chars_ok || *end != '\0' || !std::isfinite(v) || !(v > 0.0)) fail(param, value, "not a number > 0");
  return v;
}

int self_exponent(const fpk::Scene& sc, int type) {
  for (const fpk::ExponentOverride& o : sc.params.n_overrides)
    if (o.type_a == type && o.type_b == type) return o.n;
  return sc.params.n;
}

double type_diameter(const fpk::Scene& sc, int type) {
  const fpk::SphereType& t = sc.system.types[type];
  return fpk::bh_diameter(t.sigma, t.epsilon, self_exponent(sc, type), sc.params.kT);
}

int type_index(const fpk::Scene& sc, const std::string& name, const std::string& param, const std::string& value) {
  for (size_t t = 0; t < sc.system.types.size(); ++t)
    if (sc.system.types[t].name == name) return static_cast<int>(t);
  fail(param, value, "the scene has no sphere type '" + name + "'");
}

// Scales the SIGMA of sphere type `type`'s line by factor (BH diameters are proportional to sigma).
void scale_sigma(SceneLines& lines, const fpk::Scene& sc, int type, double factor) {
  for (size_t i : lines.find("sphere_type")) {
    std::vector<std::string> w = words(SceneLines::value(lines.at(i)));
    if (w.size() != 4 || w[0] != sc.system.types[type].name) continue;
    w[1] = format(std::strtod(w[1].c_str(), nullptr) * factor);
    lines.set(i, "sphere_type", join(w));
    return;
  }
}

// Side l of the scene's one cube template, from its geometry: the extent of its centres along an edge axis
// plus the diameter of its spheres (l = (K - 1) a + d).
double cube_side(const fpk::Scene& sc, const std::string& param, const std::string& value, int* cube_templ) {
  int found = -1, cubes = 0;
  fpk::CubeAxes axes;
  for (size_t t = 0; t < sc.system.templates.size(); ++t) {
    fpk::CubeAxes a;
    if (!fpk::template_edge_axes(sc.system.templates[t], &a)) continue;
    ++cubes;
    found = static_cast<int>(t);
    axes = a;
  }
  if (cubes != 1) fail(param, value, "d/l needs exactly one cube body line, the scene has " + std::to_string(cubes));
  const fpk::BodyTemplate& c = sc.system.templates[found];
  double lo = 0.0, hi = 0.0;
  for (const fpk::Vec3& p : c.positions) {
    lo = std::min(lo, dot(p, axes[0]));
    hi = std::max(hi, dot(p, axes[0]));
  }
  *cube_templ = found;
  return hi - lo + type_diameter(sc, c.sphere_types[0]);
}

void set_d_over_l(SceneLines& lines, const fpk::Scene& sc, const std::string& param, const std::string& value) {
  const double v = positive_number(param, value);
  int cube = -1;
  const double l = cube_side(sc, param, value, &cube);
  int type = -1;
  if (param.size() > 4) {
    type = type_index(sc, param.substr(4), param, value);
  } else {
    int spheres = 0;
    for (const fpk::BodyTemplate& t : sc.system.templates)
      if (fpk::is_free_sphere(t)) ++spheres, type = t.sphere_types[0];
    if (spheres != 1)
      fail(param, value, "the scene has " + std::to_string(spheres) + " free-sphere body lines; say which type: d/l:TYPE");
  }
  for (const fpk::BodyTemplate& t : sc.system.templates)
    if (!fpk::is_free_sphere(t))
      for (int ty : t.sphere_types)
        if (ty == type)
          fail(param, value, "sphere type '" + sc.system.types[type].name + "' is also in the shaped body '" + t.name +
                                 "', which would change size with it");
  scale_sigma(lines, sc, type, v * l / type_diameter(sc, type));
}

void set_size_ratio(SceneLines& lines, const fpk::Scene& sc, const std::string& param, const std::string& value) {
  const double v = positive_number(param, value);
  const size_t colon = param.find(':', 11);
  const int a = type_index(sc, param.substr(11, colon - 11), param, value);
  const int b = type_index(sc, param.substr(colon + 1), param, value);
  if (a == b) fail(param, value, "size_ratio:A:B needs two different sphere types");
  scale_sigma(lines, sc, a, v * type_diameter(sc, b) / type_diameter(sc, a));
}

// Body line K (1-based) among the scene's body lines.
size_t body_line(const SceneLines& lines, const std::string& param, const std::string& value, size_t* count) {
  const std::vector<size_t> bodies = lines.find("body");
  *count = bodies.size();
  const long k = std::strtol(param.c_str() + param.find(':') + 1, nullptr, 10);
  if (k < 1 || static_cast<size_t>(k) > bodies.size())
    fail(param, value, "the scene has " + std::to_string(bodies.size()) + " body lines, so K must be in 1.." +
                           std::to_string(bodies.size()));
  return static_cast<size_t>(k - 1);
}

void set_mole_fraction(SceneLines& lines, const std::string& param, const std::string& value) {
  const double v = positive_number(param, value);
  if (!(v < 1.0)) fail(param, value, "a mole fraction to sweep must be < 1 (the other body lines need bodies)");
  size_t n = 0;
  const size_t k = body_line(lines, param, value, &n);
  if (n < 2) fail(param, value, "the scene has one body line: its mole fraction is 1");
  const std::vector<size_t> at = lines.find("body");
  std::vector<std::vector<std::string>> w;
  std::vector<double> x;
  double total = 0.0;
  bool fractions = false;
  for (size_t i : at) {
    w.push_back(words(SceneLines::value(lines.at(i))));
    const std::string& c = w.back().at(count_word(w.back()));
    fractions = c.rfind("x=", 0) == 0;
    x.push_back(std::strtod(c.c_str() + (fractions ? 2 : 0), nullptr));
    total += x.back();
  }
  if (!fractions) lines.put("bodies", std::to_string(static_cast<long long>(std::llround(total))));
  const double rest = total - x[k];
  for (size_t j = 0; j < at.size(); ++j) {
    const double xj = j == k ? v : (1.0 - v) * x[j] / rest;
    w[j][count_word(w[j])] = "x=" + format(xj);
    lines.set(at[j], "body", join(w[j]));
  }
}

void set_count(SceneLines& lines, const std::string& param, const std::string& value) {
  if (value.empty() || value.find_first_not_of("0123456789") != std::string::npos || std::strtoll(value.c_str(), nullptr, 10) < 1)
    fail(param, value, "a count must be an integer >= 1");
  size_t n = 0;
  const size_t k = body_line(lines, param, value, &n);
  const size_t i = lines.find("body")[k];
  std::vector<std::string> w = words(SceneLines::value(lines.at(i)));
  std::string& c = w.at(count_word(w));
  if (c.rfind("x=", 0) == 0) fail(param, value, "body line " + std::to_string(k + 1) + " gives a mole fraction; sweep x:K");
  c = value;
  lines.set(i, "body", join(w));
}

// A cluster FILE is relative to the scene's directory; the point's scene is elsewhere.
void absolute_clusters(SceneLines& lines, const std::string& scene_path) {
  const std::filesystem::path dir = std::filesystem::absolute(scene_path).parent_path();
  for (size_t i : lines.find("body")) {
    std::vector<std::string> w = words(SceneLines::value(lines.at(i)));
    if (w.size() != 3 || w[0] != "cluster" || (!w[1].empty() && w[1][0] == '/')) continue;
    w[1] = (dir / w[1]).lexically_normal().string();
    lines.set(i, "body", join(w));
  }
}

bool starts(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

std::string sweep_param_unit(const std::string& param) {
  if (param == "p_star" || starts(param, "d/l") || starts(param, "size_ratio:") || starts(param, "x:")) return "1";
  if (starts(param, "count:")) return "bodies";
  return "scene units";
}

void check_sweep_param(const std::string& param) {
  if (param.empty()) throw UsageError("option --param needs a parameter name");
  if (param == "p_star" || param == "d/l" || (starts(param, "d/l:") && param.size() > 4)) return;
  if (starts(param, "size_ratio:")) {
    const size_t colon = param.find(':', 11);
    if (colon == std::string::npos || colon == 11 || colon + 1 == param.size())
      throw UsageError("--param size_ratio:A:B needs two sphere type names, got '" + param + "'");
    return;
  }
  if (starts(param, "x:") || starts(param, "count:")) {
    const std::string k = param.substr(param.find(':') + 1);
    if (k.empty() || k.find_first_not_of("0123456789") != std::string::npos)
      throw UsageError("--param " + param + ": K must be a body line number (1 = the first body line)");
    return;
  }
  if (param == "sphere_type" || param == "body" || param == "n_pair" || param == "units" || param == "beta_p" ||
      param == "pressure")
    throw UsageError("--param " + param + " cannot be swept (see 'fillerpack help sweep' for the parameters)");
  if (param.find_first_of(" =#:/") != std::string::npos)
    throw UsageError("--param '" + param + "' is not a parameter (see 'fillerpack help sweep')");
}

std::string point_scene_text(const std::string& text, const std::string& scene_path, const std::string& param,
                             const std::string& value, long long steps) {
  SceneLines lines(text);
  absolute_clusters(lines, scene_path);
  if (param == "p_star") {
    positive_number(param, value);
    for (const char* k : {"beta_p", "pressure"})
      for (size_t i : lines.find(k)) lines.remove(i);
    lines.put("p_star", value);
  } else if (starts(param, "d/l") || starts(param, "size_ratio:")) {
    const fpk::Scene sc = fpk::parse_scene(text, scene_path);
    if (starts(param, "d/l")) set_d_over_l(lines, sc, param, value);
    else set_size_ratio(lines, sc, param, value);
  } else if (starts(param, "x:")) {
    set_mole_fraction(lines, param, value);
  } else if (starts(param, "count:")) {
    set_count(lines, param, value);
  } else {
    lines.put(param, value);
  }
  if (steps > 0) lines.put("steps", std::to_string(steps));
  return lines.text("fillerpack sweep point: --param " + param + " = " + value + " (scene " + scene_path + ")");
}

}  // namespace cli
