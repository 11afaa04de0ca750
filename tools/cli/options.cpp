#include "options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "model/params.h"

namespace cli {

namespace {

// Walks the arguments; an option's value may follow it or be attached with '='.
class Args {
 public:
  explicit Args(const std::vector<std::string>& a) : a_(a) {}
  bool next() {
    if (i_ >= a_.size()) return false;
    const std::string& s = a_[i_++];
    const size_t eq = s.find('=');
    inline_value_ = s.size() > 2 && s[0] == '-' && s[1] == '-' && eq != std::string::npos;
    name_ = inline_value_ ? s.substr(0, eq) : s;
    value_ = inline_value_ ? s.substr(eq + 1) : "";
    raw_ = {s};
    return true;
  }
  const std::string& name() const { return name_; }
  bool is_option() const { return name_.size() > 1 && name_[0] == '-'; }
  const std::vector<std::string>& raw() const { return raw_; }
  std::string value(const char* what) {
    if (inline_value_) return value_;
    if (i_ >= a_.size()) throw UsageError("option " + name_ + " needs " + what);
    raw_.push_back(a_[i_]);
    return a_[i_++];
  }
  void no_value() const {
    if (inline_value_) throw UsageError("option " + name_ + " takes no value");
  }

 private:
  const std::vector<std::string>& a_;
  size_t i_ = 0;
  bool inline_value_ = false;
  std::string name_, value_;
  std::vector<std::string> raw_;
};


constexpr unsigned long long kMaxSteps = 1ULL << 62;

uint64_t interval(Args& a) {
  return parse_number(a.name(), a.value("a step interval"), 1, kMaxSteps, "a step interval >= 1");
}
int threads(Args& a) {
  static const std::string what = "a thread count in 1.." + std::to_string(fpk::kMaxThreads);
  return static_cast<int>(parse_number(a.name(), a.value("a thread count"), 1, fpk::kMaxThreads, what.c_str()));
}
void take_scene(std::string& scene, const std::string& arg) {
  if (!scene.empty()) throw UsageError("more than one scene given ('" + scene + "' and '" + arg + "')");
  scene = arg;
}
[[noreturn]] void unknown(const std::string& name) { throw UsageError("unknown option '" + name + "'"); }

long long integer_in(Args& a, long long lo, long long hi) {
  const std::string v = a.value("an integer");
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno != 0 || x < lo || x > hi)
    throw UsageError("option " + a.name() + ": '" + v + "' is not an integer in " + std::to_string(lo) + ".." +
                     std::to_string(hi));
  return x;
}

double length_from(const Args& a, const std::string& v) {
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || errno != 0 || !std::isfinite(x) || x <= 0.0)
    throw UsageError("option " + a.name() + ": '" + v + "' is not a positive length");
  return x;
}

}  // namespace

unsigned long long parse_number(const std::string& option, const std::string& text, unsigned long long min,
                                unsigned long long max, const char* what) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || text[0] == '+' || *end != '\0' || errno != 0 || v < min || v > max)
    throw UsageError("option " + option + ": '" + text + "' is not " + what);
  return v;
}

RunOptions parse_run_options(const std::vector<std::string>& args) {
  RunOptions o;
  Args a(args);
  while (a.next()) {
    const std::string n = a.name();
    bool repeat = true;  // whether the resume hint repeats this argument
    if (n == "--threads") o.threads = threads(a);
    else if (n == "--steps") o.steps = static_cast<long long>(parse_number(n, a.value("a step count"), 0, kMaxSteps, "a step count >= 0"));
    else if (n == "-o" || n == "--output") o.output = a.value("a file prefix");
    else if (n == "--thermo") o.thermo = a.value("a file name");
    else if (n == "--trajectory") o.trajectory = a.value("a file name");
    else if (n == "--spheres-file") { o.spheres = a.value("a file name"); o.write_spheres = true; }
    else if (n == "--checkpoint") o.checkpoint = a.value("a file name");
    else if (n == "--thermo-every") o.thermo_every = interval(a);
    else if (n == "--trajectory-every") o.trajectory_every = interval(a);
    else if (n == "--checkpoint-every") o.checkpoint_every = interval(a);
    else if (n == "--report-every") o.report_every = interval(a);
    else if (n == "--order-every") o.order_every = interval(a);
    else if (n == "--results") o.results = a.value("a file name");
    else if (n == "--no-thermo") { a.no_value(); o.no_thermo = true; }
    else if (n == "--no-trajectory") { a.no_value(); o.no_trajectory = true; }
    else if (n == "--no-checkpoint") { a.no_value(); o.no_checkpoint = true; }
    else if (n == "--spheres") { a.no_value(); o.write_spheres = true; }
    else if (n == "-q" || n == "--quiet") { a.no_value(); o.quiet = true; }
    else if (n == "--initial-state") {
      o.initial_state = a.value("a checkpoint file");
      if (o.initial_state.empty()) throw UsageError("option --initial-state needs a checkpoint file, got ''");
    }
    else if (n == "--resume") { a.no_value(); o.resume = true; repeat = false; }
    else if (n == "--stop-after") {
      o.stop_after = parse_number(n, a.value("a step number"), 1, kMaxSteps, "a step number >= 1");
      repeat = false;
    }
    else if (a.is_option()) unknown(n);
    else take_scene(o.scene, n);
    if (repeat) o.resume_args.insert(o.resume_args.end(), a.raw().begin(), a.raw().end());
  }
  if (o.scene.empty()) throw UsageError("missing SCENE (the scene file to run)");
  if (o.resume && o.no_checkpoint) throw UsageError("options --resume and --no-checkpoint exclude each other");
  if (o.no_thermo && !o.thermo.empty()) throw UsageError("options --thermo and --no-thermo exclude each other");
  if (o.no_trajectory && !o.trajectory.empty())
    throw UsageError("options --trajectory and --no-trajectory exclude each other");
  if (o.no_checkpoint && !o.checkpoint.empty())
    throw UsageError("options --checkpoint and --no-checkpoint exclude each other");
  return o;
}

CheckOptions parse_check_options(const std::vector<std::string>& args) {
  CheckOptions o;
  Args a(args);
  while (a.next()) {
    const std::string n = a.name();
    if (n == "--threads") o.threads = threads(a);
    else if (n == "--plan-csv") o.plan_csv = a.value("a file for the blend's plan");
    else if (a.is_option()) unknown(n);
    else take_scene(o.scene, n);
  }
  if (o.scene.empty()) throw UsageError("missing SCENE (the scene file to check)");
  return o;
}

SweepOptions parse_sweep_options(const std::vector<std::string>& args) {
  SweepOptions o;
  Args a(args);
  bool have_values = false;
  while (a.next()) {
    const std::string n = a.name();
    if (n == "--param") o.param = a.value("a parameter name");
    else if (n == "--values") {
      const std::string list = a.value("a comma-separated list of values");
      have_values = true;
      size_t pos = 0;
      for (;;) {
        const size_t comma = list.find(',', pos);
        const std::string v = list.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
        if (v.empty()) throw UsageError("option --values: empty value in '" + list + "'");
        if (v.find_first_of(" \t/#=") != std::string::npos)
          throw UsageError("option --values: '" + v + "' is not a value (no spaces, '/', '#' or '=')");
        for (const std::string& seen : o.values)
          if (seen == v) throw UsageError("option --values: '" + v + "' is given twice");
        o.values.push_back(v);
        if (comma == std::string::npos) break;
        pos = comma + 1;
      }
    }
    else if (n == "--jobs" || n == "-j")
      o.jobs = static_cast<unsigned>(parse_number(n, a.value("a job count"), 1, 256, "a job count in 1..256"));
    else if (n == "--threads") o.threads = threads(a);
    else if (n == "--steps") o.steps = static_cast<long long>(parse_number(n, a.value("a step count"), 1, kMaxSteps, "a step count >= 1"));
    else if (n == "-o" || n == "--output") o.dir = a.value("a directory");
    else if (n == "--resume") { a.no_value(); o.resume = true; }
    else if (n == "-q" || n == "--quiet") { a.no_value(); o.quiet = true; }
    else if (a.is_option()) unknown(n);
    else take_scene(o.scene, n);
  }
  if (o.scene.empty()) throw UsageError("missing SCENE (the scene file to sweep)");
  if (o.param.empty()) throw UsageError("missing --param NAME (the parameter to sweep)");
  if (!have_values) throw UsageError("missing --values v1,v2,... (the parameter's values)");
  return o;
}

AnalyzeOptions parse_analyze_options(const std::vector<std::string>& args) {
  AnalyzeOptions o;
  Args a(args);
  std::vector<std::string> positional;
  while (a.next()) {
    const std::string n = a.name();
    if (n == "--rmax") o.r_max = length_from(a, a.value("a length"));
    else if (n == "--bins") o.bins = static_cast<int>(integer_in(a, 1, 100000));
    else if (n == "--skip") {
      const std::string v = a.value("a frame count or auto");
      o.skip = v == "auto" ? -1 : static_cast<long long>(parse_number(n, v, 0, 1ULL << 40, "a frame count or auto"));
    } else if (n == "--stride") o.stride = integer_in(a, 1, 1LL << 40);
    else if (n == "--contact") {
      const std::string v = a.value("a length or auto");
      o.contact = v == "auto" ? 0.0 : length_from(a, v);
    } else if (n == "--baseline-samples") o.baseline_samples = integer_in(a, 2, 100000);
    else if (n == "-o" || n == "--out") o.out = a.value("an output prefix");
    else if (a.is_option()) unknown(n);
    else positional.push_back(n);
  }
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

ValidateOptions parse_validate_options(const std::vector<std::string>& args) {
  ValidateOptions o;
  Args a(args);
  while (a.next()) {
    const std::string n = a.name();
    if (n == "--quick") { a.no_value(); o.full = false; }
    else if (n == "--full") { a.no_value(); o.full = true; }
    else if (n == "--threads") o.threads = threads(a);
    else if (n == "--seed") o.seed = parse_number(n, a.value("a seed"), 0, 1ULL << 62, "a seed in 0..2^62");
    else if (n == "--csv") o.csv = a.value("a file name");
    else if (n == "--section") {
      const std::string s = a.value("a section name");
      if (s != "eos" && s != "virial" && s != "lammps" && s != "binary" && s != "polydisperse")
        throw UsageError("option --section must be eos, virial, lammps, binary or polydisperse, got '" + s + "'");
      o.sections.push_back(s);
    } else unknown(n);
  }
  return o;
}

}  // namespace cli
