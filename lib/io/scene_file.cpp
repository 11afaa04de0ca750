#include "io/scene_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <locale>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "io/text_words.h"
#include "math/error.h"
#include "model/cluster_file.h"
#include "model/recommended_dt.h"
#include "model/reduced_pressure.h"
#include "model/setup_builder.h"
#include "model/shapes.h"

namespace fpk {

namespace {

struct Line {
  int number = 0;
  std::string key, value;
};

// Physical dimension of a scalar key: decides which unit word may follow its number.
enum class Dim { None, Length, Time, Friction, InverseVolume, Temperature };

struct BodySpec {
  int line = 0;
  TemplateSpec templ;     // its spacing and cluster positions in the scene's length units until converted
  int count = 0;
  double fraction = 0.0;  // mole fraction when the line gives 'x=F' instead of a count (0: a count)
  std::string file;       // cluster: the file as resolved
};

// A size distribution as the file gives it, in the file's length unit until converted.
struct PsdSpec {
  int line = 0;
  std::string name, form;     // form: lognormal, rosin_rammler, power_law, quantiles, table
  std::vector<double> sizes;  // lengths: median | d' | d_min d_max | d10 d50 d90 | (table: edges)
  double shape = 0.0;         // gsd | spread | exponent
  SizeDistribution::Form fit = SizeDistribution::Form::LogNormal;  // quantiles: the form fitted
  std::vector<double> percent;  // table: per bin
  int last_bin_line = 0;        // table: where its last bin stands (its bad bins are reported there)
  std::string unit;  // the unit word its sizes were given in ("" = the scene's length unit)
};

struct ComponentLine {
  int line = 0;
  std::string name, psd;
  TemplateSpec templ;  // as BodySpec::templ
  double volume = 0.0, mass = 0.0, density = 0.0;
};

const char* const kComponentForms =
    "expected 'NAME SHAPE psd=PSD [volume=F | mass=F density=RHO]' with SHAPE one of 'sphere TYPE', 'cube K "
    "hollow|filled TYPE [A]', 'rod|tetrahedron|octahedron K TYPE [A]', 'platelet square|hex K TYPE [A]', "
    "'cluster FILE'";

const char* const kBodyForms =
    "expected 'sphere TYPE COUNT' or 'cube K hollow|filled TYPE COUNT [A]', 'rod|tetrahedron|octahedron K TYPE "
    "COUNT [A]', 'platelet square K TYPE COUNT [A]', 'platelet hex RINGS TYPE COUNT [A]' or 'cluster FILE COUNT' "
    "(COUNT may be a mole fraction 'x=F' with 'bodies = N')";

// The keys a scene may contain; sphere_type, body and n_pair repeat, every other key appears once.
const std::set<std::string>& known_keys() {
  static const std::set<std::string> keys = {
      "units", "sphere_type", "body", "n", "n_pair", "kT", "temperature", "kappa", "dt", "ensemble",
      "p_star", "beta_p", "pressure", "tau_p", "cutoff", "skin", "integrator", "threads", "seed",
      "lattice_spacing", "box", "orientations", "steps", "report_every", "volume",
      "start", "start_packing_fraction", "start_attempts", "bodies", "compression", "psd", "psd_bin", "component",
      "size_classes", "size_tails", "fine_tail"};
  return keys;
}

bool repeatable(const std::string& key) {
  return key == "sphere_type" || key == "body" || key == "n_pair" || key == "psd" || key == "psd_bin" ||
         key == "component";
}

// Levenshtein distance, for "did you mean" hints on misspelt keys.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string unknown_key_message(const std::string& key) {
  std::string best;
  size_t best_d = 3;  // suggest only close matches
  for (const std::string& k : known_keys()) {
    const size_t d = edit_distance(key, k);
    if (d < best_d) best_d = d, best = k;
  }
  return best.empty() ? "unknown key" : "unknown key (did you mean '" + best + "'?)";
}

// The unit words a real-units scene accepts after a number of each dimension.
std::vector<std::string> real_unit_words(Dim dim) {
  switch (dim) {
    case Dim::Length: return {"A", "Angstrom"};
    case Dim::Time: return {"ps"};
    case Dim::Friction: return {"amu/ps"};
    case Dim::InverseVolume: return {"A^-3", "1/A^3"};
    case Dim::Temperature: return {"K"};
    case Dim::None: break;
  }
  return {};
}

// Reads the file's lines, checks their syntax, then builds the Scene in three steps: interpret each
// line in the file's units, convert to internal units once, then hand the description to build_setup
// (model/setup_builder.h), which sizes the templates, places the bodies and converts the pressure.
class SceneReader {
 public:
  explicit SceneReader(const std::string& name) : name_(name) {}

  Scene read(const std::string& text) {
    split_lines(text);
    choose_units();
    for (const Line& l : lines_) interpret(l);
    check_whole_file();
    if (sc_.units.real()) convert_real_to_internal();
    build();
    return std::move(sc_);
  }

 private:
  // ---- errors and value parsing ----

  [[noreturn]] void fail(const Line& l, const std::string& what) const {
    throw Error(name_ + ":" + std::to_string(l.number) + ": key '" + l.key + "': " + what);
  }
  [[noreturn]] void fail_file(const std::string& what) const { throw Error(name_ + ": " + what); }

  // A finite decimal number. Only digits, sign, point and exponent are allowed, so "nan", "inf",
  // hex floats and "1,5" are rejected whatever the C library would accept; the classic locale makes
  // the decimal point '.' everywhere.
  double number(const Line& l, const std::string& text, const std::string& what = "") const {
    const std::string label = what.empty() ? "" : what + " ";
    const bool chars_ok = !text.empty() && text.find_first_not_of("0123456789+-.eE") == std::string::npos;
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    double v = 0.0;
    char rest;
    if (!chars_ok || !(in >> v) || (in >> rest) || !std::isfinite(v))
      fail(l, label + "'" + text + "' is not a finite number");
    return v;
  }

  // A decimal integer in lo..hi (digits and an optional sign only: "1e3" and "2.0" are not integers).
  long long integer(const Line& l, const std::string& text, long long lo, long long hi, const std::string& what = "") const {
    const std::string label = what.empty() ? "" : what + " ";
    const size_t start = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
    const bool digits_ok = text.size() > start && text.find_first_not_of("0123456789", start) == std::string::npos;
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    long long v = 0;
    if (!digits_ok || !(in >> v)) fail(l, label + "'" + text + "' is not an integer (or is too large)");
    if (v < lo || v > hi)
      fail(l, label + "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + text);
    return v;
  }

  uint64_t unsigned64(const Line& l, const std::string& text) const {
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    unsigned long long v = 0;
    if (text.find_first_not_of("0123456789") != std::string::npos || !(in >> v))
      fail(l, "'" + text + "' is not an integer in 0..18446744073709551615");
    return static_cast<uint64_t>(v);
  }

  // A number with an optional unit word after it. Units are only allowed in a real-units scene and
  // must be the key's unit there: a unit that does not belong is a mix-up, never silently converted.
  double quantity(const Line& l, Dim dim) const {
    const std::vector<std::string> w = words(l.value);
    if (w.size() > 2) fail(l, "expected a number and at most one unit, got '" + l.value + "'");
    const double v = number(l, w[0]);
    if (w.size() == 2) check_unit(l, dim, w[1]);
    return v;
  }

  void check_unit(const Line& l, Dim dim, const std::string& unit) const {
    const std::vector<std::string> ok = real_unit_words(dim);
    if (dim == Dim::None) fail(l, "is dimensionless: unit '" + unit + "' does not belong");
    if (!sc_.units.real())
      fail(l, "unit '" + unit + "' in a reduced-units scene (values are in the scene's own units; " +
                  "set 'units = real' to give them in " + ok[0] + ")");
    if (std::find(ok.begin(), ok.end(), unit) == ok.end())
      fail(l, "unit '" + unit + "' does not belong: in real units this key is in " + ok[0]);
  }

  double positive(const Line& l, Dim dim = Dim::None) const {
    const double v = quantity(l, dim);
    if (!(v > 0.0)) fail(l, "must be > 0, got " + l.value);
    return v;
  }
  double non_negative(const Line& l, Dim dim = Dim::None) const {
    const double v = quantity(l, dim);
    if (v < 0.0) fail(l, "must be >= 0, got " + l.value);
    return v;
  }
  // One of a fixed set of words; what lists them for the message.
  void expect_word(const Line& l, bool ok, const std::string& what) const {
    if (!ok) fail(l, "must be " + what + ", got '" + l.value + "'");
  }

  // ---- step 1: lines ----

  void split_lines(const std::string& text) {
    std::istringstream in(text);
    std::string raw;
    std::map<std::string, int> first_line;
    int number = 0;
    while (std::getline(in, raw)) {
      ++number;
      const std::string content = trim(raw.substr(0, raw.find('#')));
      if (content.empty()) continue;
      const size_t eq = content.find('=');
      if (eq == std::string::npos)
        throw Error(name_ + ":" + std::to_string(number) + ": expected 'key = value', got '" + content + "'");
      Line l{number, trim(content.substr(0, eq)), trim(content.substr(eq + 1))};
      if (l.key.empty())
        throw Error(name_ + ":" + std::to_string(number) + ": expected 'key = value', got '" + content + "'");
      if (!known_keys().count(l.key)) fail(l, unknown_key_message(l.key));
      if (l.value.empty()) fail(l, "has no value");
      if (!repeatable(l.key)) {
        auto seen = first_line.find(l.key);
        if (seen != first_line.end()) fail(l, "is given twice (first on line " + std::to_string(seen->second) + ")");
        first_line[l.key] = number;
      }
      lines_.push_back(l);
    }
  }

  // The unit system decides how every other line reads, so it is settled first, wherever it stands.
  void choose_units() {
    for (const Line& l : lines_) {
      if (l.key != "units") continue;
      expect_word(l, l.value == "reduced" || l.value == "real", "'reduced' or 'real'");
      if (l.value == "real") sc_.units.name = "real";
    }
  }

  // ---- step 2: each line, in the file's units ----

  void interpret(const Line& l) {
    Params& p = sc_.params;
    const std::string& k = l.key;
    if (k == "units") return;  // done in choose_units
    if (k == "sphere_type") return sphere_type(l);
    if (k == "body") return body(l);
    if (k == "n_pair") return n_pair(l);
    if (k == "psd") return psd(l);
    if (k == "psd_bin") return psd_bin(l);
    if (k == "component") return component(l);
    if (k == "size_classes" || k == "size_tails" || k == "fine_tail") return sampling(l);
    if (k == "n") p.n = static_cast<int>(integer(l, l.value, 6, 400));
    else if (k == "kT") kT(l);
    else if (k == "temperature") temperature(l);
    else if (k == "kappa") p.kappa = non_negative(l, Dim::Friction);
    else if (k == "dt") {
      // dt = auto: the recommended step of the hardest pair (sim/guards.h), set once the system is built.
      dt_auto_ = l.value == "auto";
      dt_given_ = true;
      if (!dt_auto_) p.dt = positive(l, Dim::Time);
    }
    else if (k == "tau_p") p.tau_p = positive(l, Dim::Time);
    else if (k == "skin") {
      skin_given_ = true;
      if (l.value == "auto") p.skin = kAutoSkin;
      else if (l.value.find_first_of("0123456789") == std::string::npos) fail(l, "must be 'auto' or a length, got '" + l.value + "'");
      else p.skin = non_negative(l, Dim::Length);
    }
    else if (k == "seed") p.seed = unsigned64(l, l.value);
    else if (k == "threads") p.threads = static_cast<int>(integer(l, l.value, 1, kMaxThreads));
    else if (k == "steps") sc_.steps = static_cast<uint64_t>(integer(l, l.value, 0, std::numeric_limits<long long>::max()));
    else if (k == "report_every") sc_.report_every = static_cast<uint64_t>(integer(l, l.value, 1, std::numeric_limits<long long>::max()));
    else if (k == "p_star" || k == "beta_p" || k == "pressure") pressure(l);
    else if (k == "ensemble") ensemble(l);
    else if (k == "integrator") integrator(l);
    else if (k == "compression") compression(l);
    else if (k == "cutoff") cutoff(l);
    else if (k == "lattice_spacing" || k == "box") start_size(l);
    else if (k == "orientations") orientations(l);
    else if (k == "start" || k == "start_packing_fraction" || k == "start_attempts") start_key(l);
    else if (k == "bodies") bodies_total(l);
    else if (k == "volume") {
      expect_word(l, l.value == "hull" || l.value == "union", "'hull' or 'union'");
      volume_ = l.value == "union" ? VolumeConvention::Union : VolumeConvention::Hull;
    }
  }

  void kT(const Line& l) {
    if (sc_.units.real()) fail(l, "kT is for reduced units; a real-units scene gives 'temperature' in kelvin");
    sc_.params.kT = positive(l);
  }

  void temperature(const Line& l) {
    if (!sc_.units.real()) fail(l, "temperature (kelvin) needs 'units = real'; a reduced-units scene gives kT");
    kelvin_ = positive(l, Dim::Temperature);
    have_temperature_ = true;
  }

  // p_star (dimensionless), beta_p (1/length^3) or pressure (energy/length^3; in real units with a unit word).
  void pressure(const Line& l) {
    if (pressure_line_)
      fail(l, "the pressure is already given by '" + pressure_line_->key + "' on line " +
                  std::to_string(pressure_line_->number) + "; give one of p_star, beta_p, pressure");
    pressure_line_ = &l;
    if (l.key == "p_star") pressure_value_ = positive(l);
    else if (l.key == "beta_p") pressure_value_ = positive(l, Dim::InverseVolume);
    else pressure_value_ = pressure_quantity(l);
  }

  double pressure_quantity(const Line& l) const {
    const std::vector<std::string> w = words(l.value);
    if (w.size() > 2) fail(l, "expected a number and at most one unit, got '" + l.value + "'");
    const double v = number(l, w[0]);
    if (!(v > 0.0)) fail(l, "must be > 0, got " + l.value);
    if (!sc_.units.real()) {
      if (w.size() == 2)
        fail(l, "unit '" + w[1] + "' in a reduced-units scene (the pressure is in the scene's energy/length^3; " +
                    "set 'units = real' to give it in " + pressure_unit_names() + ")");
      return v;
    }
    if (w.size() == 1) fail(l, std::string("needs a unit in a real-units scene: ") + pressure_unit_names());
    double out = 0.0;
    if (!pressure_to_kcal_mol_a3(v, w[1], &out))
      fail(l, "unit '" + w[1] + "' does not belong: a pressure is in " + pressure_unit_names());
    return out;
  }

  void ensemble(const Line& l) {
    expect_word(l, l.value == "npt" || l.value == "nvt", "'npt' (constant pressure) or 'nvt' (constant volume)");
    ensemble_line_ = &l;
    sc_.params.constant_pressure = l.value == "npt";
  }

  // compression = off | auto | ramp [STEPS]: the barostat's target-pressure ramp (sim/compression.h).
  void compression(const Line& l) {
    const std::vector<std::string> w = words(l.value);
    CompressionMode m = CompressionMode::Auto;
    if (w.empty() || w.size() > 2 || !parse_compression_mode(w[0], m))
      fail(l, "must be 'off', 'auto' or 'ramp', optionally followed by the ramp length in steps, got '" + l.value + "'");
    if (m == CompressionMode::Off && w.size() == 2) fail(l, "'off' takes no ramp length, got '" + l.value + "'");
    sc_.params.compression = m;
    sc_.params.compression_steps =
        w.size() == 2 ? static_cast<uint64_t>(integer(l, w[1], 1, 1000000000000000LL, "ramp length")) : 0;
  }

  void integrator(const Line& l) {
    expect_word(l, l.value == "no_squish" || l.value == "fincham", "'no_squish' or 'fincham'");
    sc_.params.integrator = l.value == "fincham" ? Integrator::FinchamLeapfrog : Integrator::NoSquishVerlet;
  }

  void cutoff(const Line& l) {
    Params& p = sc_.params;
    cutoff_given_ = true;
    if (l.value == "auto") p.cutoff_mode = CutoffMode::Global;
    else if (l.value == "per_pair") p.cutoff_mode = CutoffMode::PerPair;
    else if (l.value.find_first_of("0123456789") == std::string::npos)
      fail(l, "must be 'auto', 'per_pair' or a length, got '" + l.value + "'");
    else p.r_cut = positive(l, Dim::Length);
  }

  void start_size(const Line& l) {
    if (start_line_)
      fail(l, "the start is already sized by '" + start_line_->key + "' on line " +
                  std::to_string(start_line_->number) + "; give either lattice_spacing or box");
    start_line_ = &l;
    start_value_ = positive(l, Dim::Length);
  }

  void orientations(const Line& l) {
    expect_word(l, l.value == "aligned" || l.value == "random", "'aligned' or 'random'");
    sc_.random_orientations = l.value == "random";
  }

  int type_of(const Line& l, const std::string& type_name) const {
    auto it = type_index_.find(type_name);
    if (it == type_index_.end()) fail(l, "unknown sphere type '" + type_name + "' (define it with sphere_type first)");
    return it->second;
  }

  void sphere_type(const Line& l) {
    const std::vector<std::string> w = words(l.value);
    if (w.size() != 4) fail(l, "expected 'NAME SIGMA EPSILON MASS', got '" + l.value + "'");
    if (type_index_.count(w[0])) fail(l, "type '" + w[0] + "' is defined twice");
    SphereType t;
    t.name = w[0];
    t.sigma = number(l, w[1], "sigma");
    t.epsilon = number(l, w[2], "epsilon");
    t.mass = number(l, w[3], "mass");
    if (!(t.sigma > 0 && t.epsilon > 0 && t.mass > 0)) fail(l, "sigma, epsilon and mass must be > 0, got '" + l.value + "'");
    type_index_[t.name] = static_cast<int>(sc_.system.types.size());
    sc_.system.types.push_back(t);
  }

  // The directory a cluster FILE is relative to: the scene file's.
  std::string scene_directory() const {
    const size_t slash = name_.find_last_of('/');
    return slash == std::string::npos ? "" : name_.substr(0, slash + 1);
  }

  // rod|tetrahedron|octahedron K TYPE [A] | platelet square|hex K TYPE [A], from w[at] = K on.
  void shape_template(const Line& l, const std::vector<std::string>& w, size_t at, TemplateSpec& t) const {
    const std::string k_label = t.shape == Shape::PlateletHex ? "RINGS" : "K (spheres per edge)";
    t.kind = TemplateSpec::Kind::Shape;
    t.k = static_cast<int>(integer(l, w[at], shape_min_k(t.shape), shape_max_k(t.shape), k_label));
    t.type = type_of(l, w[at + 1]);
    if (w.size() == at + 3) {
      t.spacing = number(l, w[at + 2], "spacing A");
      if (!(t.spacing > 0)) fail(l, "spacing A must be > 0, got " + w[at + 2]);
    }
  }

  void cluster_template(const Line& l, const std::string& file_word, BodySpec& b) const {
    b.templ.kind = TemplateSpec::Kind::Cluster;
    b.file = !file_word.empty() && file_word[0] == '/' ? file_word : scene_directory() + file_word;
    const size_t slash = b.file.find_last_of('/');
    b.templ.name = "cluster " + b.file.substr(slash == std::string::npos ? 0 : slash + 1);
    std::vector<std::string> names;
    for (const SphereType& t : sc_.system.types) names.push_back(t.name);
    Cluster c;
    try {
      c = load_cluster_file(b.file, names);
    } catch (const Error& e) {
      fail(l, e.what());
    }
    b.templ.sphere_types = c.types;
    b.templ.positions = c.positions;
  }

  // The particle of a body or component line, its words without the count: 'sphere TYPE', 'cube K
  // hollow|filled TYPE [A]', a shape, or 'cluster FILE'. False if w is none of these forms.
  bool particle(const Line& l, const std::vector<std::string>& w, BodySpec& b) const {
    TemplateSpec& t = b.templ;
    Shape kind;
    if ((w.size() == 3 || w.size() == 4) && shape_from_name(w[0], &kind) && kind != Shape::PlateletSquare &&
        kind != Shape::PlateletHex) {
      t.shape = kind;
      shape_template(l, w, 1, t);
    } else if ((w.size() == 4 || w.size() == 5) && w[0] == "platelet") {
      if (w[1] != "square" && w[1] != "hex") fail(l, "platelet must be 'square' or 'hex', got '" + w[1] + "'");
      t.shape = w[1] == "square" ? Shape::PlateletSquare : Shape::PlateletHex;
      shape_template(l, w, 2, t);
    } else if (w.size() == 2 && w[0] == "cluster") {
      cluster_template(l, w[1], b);
    } else if (w.size() == 2 && w[0] == "sphere") {
      t.kind = TemplateSpec::Kind::Sphere;
      t.type = type_of(l, w[1]);
    } else if ((w.size() == 4 || w.size() == 5) && w[0] == "cube") {
      t.kind = TemplateSpec::Kind::Cube;
      t.k = static_cast<int>(integer(l, w[1], 2, 100, "K (spheres per edge)"));
      if (w[2] != "hollow" && w[2] != "filled") fail(l, "cube fill must be 'hollow' or 'filled', got '" + w[2] + "'");
      t.hollow = w[2] == "hollow";
      t.type = type_of(l, w[3]);
      if (w.size() == 5) t.spacing = number(l, w[4], "cube spacing A");
      if (w.size() == 5 && !(t.spacing > 0)) fail(l, "cube spacing A must be > 0, got " + w[4]);
    } else {
      return false;
    }
    return true;
  }

  // Where a body line's COUNT stands: after the particle's fixed words, before an optional spacing A.
  static size_t count_position(const std::vector<std::string>& w) {
    Shape kind;
    if (w.empty()) return 0;
    if (w[0] == "sphere" || w[0] == "cluster") return w.size() == 3 ? 2 : 0;
    if (w[0] == "cube" || w[0] == "platelet") return w.size() == 5 || w.size() == 6 ? 4 : 0;
    if (shape_from_name(w[0], &kind)) return w.size() == 4 || w.size() == 5 ? 3 : 0;
    return 0;
  }

  // body = PARTICLE COUNT [A]: the particle forms above with COUNT after their fixed words.
  void body(const Line& l) {
    std::vector<std::string> w = words(l.value);
    BodySpec b;
    b.line = l.number;
    const size_t at = count_position(w);
    if (at == 0) fail(l, std::string(kBodyForms) + ", got '" + l.value + "'");
    const std::string count = w[at];
    w.erase(w.begin() + static_cast<long>(at));
    if (!particle(l, w, b)) fail(l, std::string(kBodyForms) + ", got '" + l.value + "'");
    body_count(l, count, b);
    total_bodies_ += b.count;
    if (total_bodies_ > 100000000) fail(l, "more than 100000000 bodies in all");
    bodies_.push_back(b);
  }

  // ---- size distributions and components ----

  // A length of a size distribution: a number, in a real-units scene with an optional unit word (A, nm, um)
  // after the line's last number; kept in Angstrom there until converted.
  std::vector<double> psd_lengths(const Line& l, const std::vector<std::string>& w, size_t from, size_t n,
                                  const std::string& unit) const {
    double factor = 1.0;
    if (!unit.empty()) {
      if (!sc_.units.real())
        fail(l, "unit '" + unit + "' in a reduced-units scene (sizes are in the scene's own length unit)");
      if (unit == "A" || unit == "Angstrom") factor = 1.0;
      else if (unit == "nm") factor = 10.0;
      else if (unit == "um") factor = 1.0e4;
      else fail(l, "unit '" + unit + "' does not belong: a size is in A, nm or um");
    }
    std::vector<double> out;
    for (size_t k = from; k < from + n; ++k) {
      const double v = number(l, w[k], "size");
      if (!(v > 0.0)) fail(l, "size " + w[k] + " must be > 0");
      out.push_back(v * factor);
    }
    return out;
  }

  static bool is_length_unit_word(const std::string& w) {
    return w == "A" || w == "Angstrom" || w == "nm" || w == "um";
  }

  // psd = NAME lognormal MEDIAN GSD | rosin_rammler D' N | power_law D_MIN D_MAX Q |
  //       quantiles D10 D50 D90 lognormal|rosin_rammler | table (then psd_bin lines); sizes may end in a unit.
  void psd(const Line& l) {
    std::vector<std::string> w = words(l.value);
    std::string unit;
    if (w.size() > 2 && is_length_unit_word(w.back())) {
      unit = w.back();
      w.pop_back();
    }
    if (w.size() < 2)
      fail(l, "expected 'NAME lognormal MEDIAN GSD', 'NAME rosin_rammler D_PRIME SPREAD', 'NAME power_law D_MIN "
              "D_MAX EXPONENT', 'NAME quantiles D10 D50 D90 lognormal|rosin_rammler' or 'NAME table', got '" +
                  l.value + "'");
    if (const PsdSpec* first = psd_named(w[0]))
      fail(l, "size distribution '" + w[0] + "' is defined twice (first on line " + std::to_string(first->line) + ")");
    PsdSpec p;
    p.line = l.number;
    p.name = w[0];
    p.form = w[1];
    p.unit = unit;
    auto expect = [&](size_t n, const char* form) {
      if (w.size() != n) fail(l, std::string("expected 'NAME ") + form + "', got '" + l.value + "'");
    };
    if (p.form == "lognormal") {
      expect(4, "lognormal MEDIAN GSD");
      p.sizes = psd_lengths(l, w, 2, 1, unit);
      p.shape = number(l, w[3], "geometric standard deviation");
      if (!(p.shape > 1.0)) fail(l, "the geometric standard deviation must be > 1 (e^sigma_ln), got " + w[3]);
    } else if (p.form == "rosin_rammler") {
      expect(4, "rosin_rammler D_PRIME SPREAD");
      p.sizes = psd_lengths(l, w, 2, 1, unit);
      p.shape = number(l, w[3], "spread n");
      if (!(p.shape > 0.0)) fail(l, "the spread n must be > 0, got " + w[3]);
    } else if (p.form == "power_law") {
      expect(5, "power_law D_MIN D_MAX EXPONENT");
      p.sizes = psd_lengths(l, w, 2, 2, unit);
      p.shape = number(l, w[4], "exponent q");
      if (!(p.sizes[0] < p.sizes[1])) fail(l, "D_MIN must be < D_MAX, got " + w[2] + " and " + w[3]);
    } else if (p.form == "quantiles") {
      expect(6, "quantiles D10 D50 D90 lognormal|rosin_rammler");
      p.sizes = psd_lengths(l, w, 2, 3, unit);
      if (!(p.sizes[0] < p.sizes[1])) fail(l, "d10 must be < d50, got " + w[2] + " and " + w[3]);
      if (!(p.sizes[1] < p.sizes[2])) fail(l, "d50 must be < d90, got " + w[3] + " and " + w[4]);
      if (w[5] != "lognormal" && w[5] != "rosin_rammler")
        fail(l, "the form fitted to d10/d50/d90 must be 'lognormal' or 'rosin_rammler', got '" + w[5] + "'");
      p.fit = w[5] == "lognormal" ? SizeDistribution::Form::LogNormal : SizeDistribution::Form::RosinRammler;
    } else if (p.form == "table") {
      expect(2, "table' (then one 'psd_bin = NAME D_LO D_HI PERCENT' line per bin");
      if (!unit.empty()) fail(l, "a table's sizes are on its psd_bin lines: give the unit there");
    } else {
      fail(l, "unknown distribution form '" + p.form + "' (lognormal, rosin_rammler, power_law, quantiles, table)");
    }
    psds_.push_back(p);
  }

  // psd_bin = NAME D_LO D_HI PERCENT [unit]: one bin of a table, bins contiguous and in increasing size.
  void psd_bin(const Line& l) {
    std::vector<std::string> w = words(l.value);
    std::string unit;
    if (w.size() == 5 && is_length_unit_word(w.back())) {
      unit = w.back();
      w.pop_back();
    }
    if (w.size() != 4) fail(l, "expected 'NAME D_LO D_HI PERCENT', got '" + l.value + "'");
    PsdSpec* p = psd_named(w[0]);
    if (!p) fail(l, "unknown size distribution '" + w[0] + "' (define it with 'psd = " + w[0] + " table' first)");
    if (p->form != "table") fail(l, "size distribution '" + w[0] + "' (line " + std::to_string(p->line) + ") is not a table");
    const std::vector<double> edge = psd_lengths(l, w, 1, 2, unit);
    const double percent = number(l, w[3], "percent");
    if (percent < 0.0) fail(l, "a bin's percent must be >= 0, got " + w[3]);
    if (!(edge[0] < edge[1])) fail(l, "D_LO must be < D_HI, got " + w[1] + " and " + w[2]);
    if (!p->sizes.empty() && edge[0] != p->sizes.back())
      fail(l, "the bin starts at " + w[1] + " but the previous one ends at " + std::to_string(p->sizes.back()) +
                  ": bins must be contiguous and in increasing size");
    if (p->sizes.empty()) p->sizes.push_back(edge[0]);
    p->sizes.push_back(edge[1]);
    p->percent.push_back(percent);
    p->last_bin_line = l.number;
  }

  // component = NAME PARTICLE psd=PSD [volume=F | mass=F density=RHO]
  void component(const Line& l) {
    const std::vector<std::string> all = words(l.value);
    std::vector<std::string> w;
    ComponentLine c;
    c.line = l.number;
    for (const std::string& x : all) {
      const size_t eq = x.find('=');
      if (eq == std::string::npos) {
        w.push_back(x);
        continue;
      }
      const std::string key = x.substr(0, eq), value = x.substr(eq + 1);
      if (key == "psd") c.psd = value;
      else if (key == "volume") c.volume = number(l, value, "volume fraction");
      else if (key == "mass") c.mass = number(l, value, "mass fraction");
      else if (key == "density") c.density = number(l, value, "density");
      else fail(l, "unknown option '" + key + "=' (psd=, volume=, mass=, density=)");
    }
    if (w.size() < 2) fail(l, std::string(kComponentForms) + ", got '" + l.value + "'");
    c.name = w[0];
    for (const ComponentLine& o : components_)
      if (o.name == c.name) fail(l, "component '" + c.name + "' is defined twice (first on line " + std::to_string(o.line) + ")");
    BodySpec b;
    if (!particle(l, std::vector<std::string>(w.begin() + 1, w.end()), b))
      fail(l, std::string(kComponentForms) + ", got '" + l.value + "'");
    c.templ = b.templ;
    if (c.psd.empty()) fail(l, "needs its size distribution: psd=NAME (a 'psd = NAME ...' line)");
    for (const char* key : {"volume", "mass", "density"}) {
      const double v = std::string(key) == "volume" ? c.volume : std::string(key) == "mass" ? c.mass : c.density;
      if (v < 0.0 || (v == 0.0 && l.value.find(std::string(key) + "=") != std::string::npos))
        fail(l, std::string(key) + "= must be > 0, got " + std::to_string(v));
    }
    if (c.volume > 0.0 && c.mass > 0.0) fail(l, "give volume= or mass=, not both");
    if (c.mass > 0.0 && c.density == 0.0) fail(l, "mass= needs the component's density=");
    if (c.volume > 1.0 || c.mass > 1.0) fail(l, "a fraction must be in (0, 1], got '" + l.value + "'");
    components_.push_back(c);
  }

  // size_classes = auto | N; size_tails = FINE COARSE (volume shares); fine_tail = raise | keep
  void sampling(const Line& l) {
    SizeSampling& s = sampling_;
    if (l.key == "size_classes") {
      s.classes = l.value == "auto" ? 0 : static_cast<int>(integer(l, l.value, 1, 256, "classes"));
    } else if (l.key == "size_tails") {
      const std::vector<std::string> w = words(l.value);
      if (w.size() != 2) fail(l, "expected 'FINE COARSE' (volume shares left out at each end), got '" + l.value + "'");
      s.fine_tail = number(l, w[0], "fine tail");
      s.coarse_tail = number(l, w[1], "coarse tail");
      for (double t : {s.fine_tail, s.coarse_tail})
        if (!(t >= 0.0 && t <= 0.2)) fail(l, "each tail must be in 0..0.2, got '" + l.value + "'");
    } else {
      expect_word(l, l.value == "raise" || l.value == "keep", "'raise' or 'keep'");
      s.keep_fine_tail = l.value == "keep";
    }
  }

  // n_pair = TYPE_A TYPE_B N: the exponent of one pair of types (A A sets a type's own exponent).
  void n_pair(const Line& l) {
    const std::vector<std::string> w = words(l.value);
    if (w.size() != 3) fail(l, "expected 'TYPE_A TYPE_B N', got '" + l.value + "'");
    ExponentOverride o;
    o.type_a = type_of(l, w[0]);
    o.type_b = type_of(l, w[1]);
    o.n = static_cast<int>(integer(l, w[2], 6, 400, "N"));
    for (const ExponentOverride& e : sc_.params.n_overrides)
      if ((e.type_a == o.type_a && e.type_b == o.type_b) || (e.type_a == o.type_b && e.type_b == o.type_a))
        fail(l, "pair '" + w[0] + " " + w[1] + "' is given twice");
    sc_.params.n_overrides.push_back(o);
  }

  // ---- the start: lattice or random, counts or mole fractions ----

  // start = lattice|random, start_packing_fraction = X (0 < X < 1), start_attempts = N.
  void start_key(const Line& l) {
    if (l.key == "start") {
      expect_word(l, l.value == "lattice" || l.value == "random", "'lattice' or 'random'");
      start_kind_line_ = &l;
      sc_.start = l.value;
    } else if (l.key == "start_packing_fraction") {
      start_fraction_line_ = &l;
      start_fraction_ = positive(l);
      if (!(start_fraction_ < 1.0)) fail(l, "must be < 1, got " + l.value);
    } else {
      start_attempts_line_ = &l;
      start_attempts_ = static_cast<uint64_t>(integer(l, l.value, 1, 1000000000));
    }
  }

  // bodies = N: the total that body lines giving mole fractions (x=F) share.
  void bodies_total(const Line& l) {
    bodies_line_ = &l;
    bodies_total_ = integer(l, l.value, 1, 100000000);
  }

  // A body line's COUNT: a positive integer, or a mole fraction 'x=F' (0 < F <= 1) of 'bodies = N'.
  void body_count(const Line& l, const std::string& text, BodySpec& b) const {
    if (text.rfind("x=", 0) != 0) {
      b.count = static_cast<int>(integer(l, text, 1, 100000000, "count"));
      return;
    }
    b.fraction = number(l, text.substr(2), "mole fraction");
    if (!(b.fraction > 0.0 && b.fraction <= 1.0)) fail(l, "mole fraction must be in (0, 1], got " + text.substr(2));
  }

  // Counts from mole fractions by the largest-remainder rule: component k first gets floor(x_k N), then
  // the bodies still missing go one each to the largest remainders x_k N - floor(x_k N), ties to the
  // earlier body line. The counts then sum to N exactly and each is within 1 of x_k N. Fractions must sum
  // to 1 within 1e-6 (so 0.333333 three times is fine) and are divided by their sum first.
  void resolve_fractions() {
    const BodySpec* with_count = nullptr;
    const BodySpec* with_fraction = nullptr;
    double sum = 0.0;
    for (const BodySpec& b : bodies_) {
      (b.fraction > 0.0 ? with_fraction : with_count) = &b;
      sum += b.fraction;
    }
    if (!components_.empty()) {
      if (with_fraction)
        fail(line_of(*with_fraction), "gives a mole fraction, but 'bodies' is the number of bodies the components are "
                                      "sampled into; give this body line a count");
      return;
    }
    if (!with_fraction) {
      if (bodies_line_)
        fail(*bodies_line_, "is the total shared by body lines that give mole fractions (x=F); every body line gives a count");
      return;
    }
    if (with_count)
      fail(line_of(*with_count), "gives a count while line " + std::to_string(with_fraction->line) +
                                     " gives a mole fraction; give all body lines as counts or all as x=F");
    if (!bodies_line_) fail_file("body lines give mole fractions (x=F) but no 'bodies = N' gives the total");
    if (std::fabs(sum - 1.0) > 1e-6) fail_file("the mole fractions of the body lines sum to " + std::to_string(sum) + ", not 1");
    std::vector<double> remainder;
    long long given = 0;
    for (BodySpec& b : bodies_) {
      const double exact = b.fraction / sum * static_cast<double>(bodies_total_);
      b.count = static_cast<int>(std::floor(exact));
      remainder.push_back(exact - b.count);
      given += b.count;
    }
    for (; given < bodies_total_; ++given) {
      size_t best = 0;
      for (size_t k = 1; k < remainder.size(); ++k)
        if (remainder[k] > remainder[best]) best = k;
      ++bodies_[best].count;
      remainder[best] = -1.0;
    }
    for (const BodySpec& b : bodies_)
      if (b.count == 0)
        fail(line_of(b), "mole fraction " + std::to_string(b.fraction) + " of " + std::to_string(bodies_total_) +
                             " bodies rounds to no body; raise 'bodies' or the fraction");
    total_bodies_ = bodies_total_;
  }

  const Line& line_of(const BodySpec& b) const { return line_with(b.line); }

  // Which keys go with which start.
  void check_start() {
    const bool random = sc_.start == "random";
    if (random && start_line_ && start_line_->key == "lattice_spacing")
      fail(*start_line_, "start = random (line " + std::to_string(start_kind_line_->number) +
                             ") has no lattice; size it by box or start_packing_fraction");
    for (const Line* l : {start_fraction_line_, start_attempts_line_})
      if (l && !random) fail(*l, "is for 'start = random'; the lattice start is sized by lattice_spacing or box");
    if (start_fraction_line_ && start_line_)
      fail(*start_fraction_line_, "the start is already sized by '" + start_line_->key + "' on line " +
                                      std::to_string(start_line_->number) + "; give either box or start_packing_fraction");
  }

  // ---- whole-file checks ----

  void check_whole_file() {
    if (sc_.system.types.empty()) fail_file("no 'sphere_type = ...' line: the scene has no sphere types");
    if (bodies_.empty() && components_.empty())
      fail_file("no 'body = ...' or 'component = ...' line: the scene has no bodies");
    check_components();
    if (sc_.units.real() && !have_temperature_) fail_file("units = real needs 'temperature' (kelvin)");
    resolve_fractions();
    check_start();
    Params& p = sc_.params;
    if (!ensemble_line_) p.constant_pressure = pressure_line_ != nullptr;
    if (p.constant_pressure && !pressure_line_) fail_file("ensemble npt needs p_star, beta_p or pressure");
    if (!p.constant_pressure && pressure_line_)
      fail(*pressure_line_, "ensemble = nvt (line " + std::to_string(ensemble_line_->number) +
                                ") runs at constant volume, so a pressure would be ignored; remove one of them");
  }

  // Components name defined size distributions, give their amounts one way, and the blend has a body total.
  void check_components() {
    if (components_.empty()) {
      for (const char* key : {"size_classes", "size_tails", "fine_tail"})
        for (const Line& l : lines_)
          if (l.key == key) fail(l, "is for scenes with components (a 'component = ...' line): there is nothing to sample");
      return;
    }
    if (!bodies_line_) fail_file("components need 'bodies = N': the number of bodies their size distributions are sampled into");
    // A lattice spaced by the coarsest particle would start the fine ones far apart: a blend starts random.
    if (!start_kind_line_) sc_.start = "random";
    const ComponentLine* by_volume = nullptr;
    const ComponentLine* by_mass = nullptr;
    double sum = 0.0;
    for (ComponentLine& c : components_) {
      const Line& l = line_with(c.line);
      const PsdSpec* p = psd_named(c.psd);
      if (!p) fail(l, "unknown size distribution '" + c.psd + "' (define it with 'psd = " + c.psd + " ...')");
      if (p->form == "table" && p->percent.empty())
        fail(line_with(p->line), "table '" + p->name + "' has no bins (give 'psd_bin = " + p->name + " D_LO D_HI PERCENT' lines)");
      if (c.volume == 0.0 && c.mass == 0.0) {
        if (components_.size() > 1)
          fail(l, "a blend of several components needs each one's amount: volume=F or mass=F density=RHO");
        c.volume = 1.0;
      }
      (c.volume > 0.0 ? by_volume : by_mass) = &c;
      sum += c.volume > 0.0 ? c.volume : c.mass;
    }
    if (by_volume && by_mass)
      fail(line_with(by_mass->line), "gives a mass fraction while line " + std::to_string(by_volume->line) +
                                         " gives a volume fraction; give every component's amount the same way");
    if (std::fabs(sum - 1.0) > 1e-3)
      fail_file("the components' " + std::string(by_mass ? "mass" : "volume") + " fractions sum to " +
                std::to_string(sum) + ", not 1");
  }

  const PsdSpec* psd_named(const std::string& name) const {
    for (const PsdSpec& p : psds_)
      if (p.name == name) return &p;
    return nullptr;
  }
  PsdSpec* psd_named(const std::string& name) {
    return const_cast<PsdSpec*>(static_cast<const SceneReader*>(this)->psd_named(name));
  }

  const Line& line_with(int number) const {
    for (const Line& l : lines_)
      if (l.number == number) return l;
    return lines_.front();
  }

  // The distribution a psd line describes, in internal units; a table's bad bins are reported at its last bin.
  SizeDistribution distribution(const PsdSpec& p, std::string& origin) const {
    const Line& l = line_with(p.last_bin_line ? p.last_bin_line : p.line);
    try {
      if (p.form == "lognormal") return SizeDistribution::log_normal(p.sizes[0], p.shape);
      if (p.form == "rosin_rammler") return SizeDistribution::rosin_rammler(p.sizes[0], p.shape);
      if (p.form == "power_law") return SizeDistribution::power_law(p.sizes[0], p.sizes[1], p.shape);
      if (p.form == "table") return SizeDistribution::table(p.sizes, p.percent);
      const QuantileFit f = fit_quantiles(p.sizes[0], p.sizes[1], p.sizes[2], p.fit);
      // In the unit the line gave its sizes in.
      const double u = sc_.units.length / (p.unit == "um" ? 1.0e4 : p.unit == "nm" ? 10.0 : 1.0);
      const std::string unit = p.unit.empty() ? length_unit_name() : p.unit;
      char buf[256];
      std::snprintf(buf, sizeof buf, "fitted to d10 %.4g, d50 %.4g, d90 %.4g %s: the fit's are %.4g, %.4g, %.4g (residual %.2f %%)",
                    p.sizes[0] * u, p.sizes[1] * u, p.sizes[2] * u, unit.c_str(), f.d10_fit * u,
                    f.d50_fit * u, f.d90_fit * u, 100.0 * f.residual);
      origin = buf;
      return f.psd;
    } catch (const Error& e) {
      fail(l, "size distribution '" + p.name + "': " + e.what());
    }
  }

  const char* length_unit_name() const { return sc_.units.real() ? "A" : "l"; }

  // ---- step 3: real units -> internal units, once ----

  void convert_real_to_internal() {
    const SphereType& ref = sc_.system.types[0];
    UnitSystem& u = sc_.units;
    u = real_units(kelvin_, ref.sigma, ref.epsilon, ref.mass, sc_.params.n);
    for (SphereType& t : sc_.system.types) {
      t.sigma /= u.length;
      t.epsilon /= u.energy;
      t.mass /= u.mass;
    }
    Params& p = sc_.params;
    p.kT = 1.0;  // the energy unit is k_B T
    p.kappa /= u.friction();
    p.dt /= u.time;
    p.tau_p /= u.time;
    if (p.skin != kAutoSkin) p.skin /= u.length;
    p.r_cut /= u.length;
    start_value_ /= u.length;
    for (BodySpec& b : bodies_) {
      b.templ.spacing /= u.length;
      for (Vec3& q : b.templ.positions) q = (1.0 / u.length) * q;
    }
    for (ComponentLine& c : components_) {
      c.templ.spacing /= u.length;
      for (Vec3& q : c.templ.positions) q = (1.0 / u.length) * q;
    }
    for (PsdSpec& p : psds_)
      for (double& d : p.sizes) d /= u.length;
    if (pressure_line_ && pressure_line_->key == "beta_p") pressure_value_ *= u.length * u.length * u.length;
    if (pressure_line_ && pressure_line_->key == "pressure") pressure_value_ /= u.pressure;
  }

  // ---- step 4: the set-up, built as the C ABI builds it ----

  SetupDescription description() const {
    SetupDescription d;
    d.types = sc_.system.types;
    d.volume = volume_;
    d.params = sc_.params;
    StartSpec& st = d.start;
    for (const BodySpec& b : bodies_) {
      d.templates.push_back(b.templ);
      st.counts.push_back(b.count);
    }
    st.kind = sc_.start == "random" ? StartSpec::Kind::Random : StartSpec::Kind::Lattice;
    if (start_line_ && start_line_->key == "box") st.box = start_value_;
    if (start_line_ && start_line_->key == "lattice_spacing") st.lattice_spacing = start_value_;
    st.packing_fraction = start_fraction_;
    st.attempts_per_body = start_attempts_;
    st.random_orientations = sc_.random_orientations;
    for (const ComponentLine& c : components_) {
      std::string origin;
      SizeDistribution psd = distribution(*psd_named(c.psd), origin);
      d.blend.components.push_back(ComponentSpec{c.name, c.templ, psd, c.volume, c.mass, c.density, origin});
    }
    d.blend.bodies = static_cast<size_t>(bodies_total_);
    d.blend.sampling = sampling_;
    // A blend's sizes span decades: one cutoff sized by the largest sphere would give the smallest ones hundreds
    // of neighbours, so a blend's pairs are cut at their own range unless the scene says otherwise.
    if (!components_.empty() && !cutoff_given_) d.params.cutoff_mode = CutoffMode::PerPair;
    // And the skin is timed (sim/skin_tuner.h): a broad blend's best is twice a fluid's 0.3 l or more.
    if (!components_.empty() && !skin_given_) d.params.skin = kAutoSkin;
    if (pressure_line_) {
      const std::string& key = pressure_line_->key;
      const PressureKey k = key == "p_star" ? PressureKey::PStar : key == "beta_p" ? PressureKey::BetaP : PressureKey::Pressure;
      d.pressure = GivenPressure{k, pressure_value_};
    }
    return d;
  }

  void build() {
    BuiltSetup built;
    const SetupDescription d = description();
    try {
      built = build_setup(d);
    } catch (const RandomStartError& e) {
      fail(start_kind_line_ ? *start_kind_line_ : *bodies_line_,
           std::string(e.what()) + "; lower start_packing_fraction (or enlarge box), raise "
                                  "start_attempts, or use start = lattice");
    } catch (const Error& e) {
      if (components_.empty()) throw;
      fail(*bodies_line_, e.what());  // the blend's sampling and box follow from its number of bodies
    }
    sc_.components = std::move(built.components);
    sc_.sampling = sampling_;
    sc_.blend_solid_side = built.blend_solid_side;
    sc_.blend_largest_cutoff = built.blend_largest_cutoff;
    sc_.system = std::move(built.system);
    sc_.params = std::move(built.params);
    sc_.size_volume_mean = built.size_volume_mean;
    sc_.size_convention = built.sizes_are_d3 ? "d^3" : "particle volume";
    if (pressure_line_) {
      sc_.pressure_key = pressure_line_->key;
      sc_.p_star = built.p_star;
    }
    sc_.lattice_spacing = built.lattice_spacing;
    sc_.start_packing_fraction = built.start_packing_fraction;
    Params& p = sc_.params;
    // A blend's finest class sets its time step: without a dt the scene takes the recommended one.
    if (dt_auto_ || (!components_.empty() && !dt_given_)) p.dt = recommended_dt(sc_.system, p);
    if (sc_.report_every == 0) sc_.report_every = sc_.steps >= 10 ? sc_.steps / 10 : 1;
  }

  std::string name_;
  std::vector<Line> lines_;
  Scene sc_;
  std::map<std::string, int> type_index_;
  std::vector<BodySpec> bodies_;
  std::vector<PsdSpec> psds_;
  std::vector<ComponentLine> components_;
  SizeSampling sampling_;
  bool cutoff_given_ = false;
  bool skin_given_ = false;
  long long total_bodies_ = 0;
  VolumeConvention volume_ = VolumeConvention::Hull;
  bool have_temperature_ = false;
  bool dt_auto_ = false;
  bool dt_given_ = false;
  double kelvin_ = 0.0;
  const Line* pressure_line_ = nullptr;
  double pressure_value_ = 0.0;  // p_star, beta_p or p (real: kcal/mol/A^3 until converted)
  const Line* ensemble_line_ = nullptr;
  const Line* start_line_ = nullptr;
  double start_value_ = 0.0;  // lattice spacing or box side
  const Line* start_kind_line_ = nullptr;      // start = lattice|random
  const Line* start_fraction_line_ = nullptr;  // start_packing_fraction
  const Line* start_attempts_line_ = nullptr;
  double start_fraction_ = 0.1;                // packing fraction of a random start sized by neither box
  uint64_t start_attempts_ = 1000;             // random positions tried per body before giving up
  const Line* bodies_line_ = nullptr;          // bodies = N, the total of mole-fraction body lines
  long long bodies_total_ = 0;
};

}  // namespace

Scene parse_scene(const std::string& text, const std::string& name) { return SceneReader(name).read(text); }

Scene load_scene_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError("scene '" + path + "': cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

}  // namespace fpk
