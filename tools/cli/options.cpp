#include "options.h"

#include <cerrno>
#include <cstdlib>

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
  return static_cast<int>(parse_number(a.name(), a.value("a thread count"), 1, 1024, "a thread count in 1..1024"));
}
void take_scene(std::string& scene, const std::string& arg) {
  if (!scene.empty()) throw UsageError("more than one scene given ('" + scene + "' and '" + arg + "')");
  scene = arg;
}
[[noreturn]] void unknown(const std::string& name) { throw UsageError("unknown option '" + name + "'"); }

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
    if (n == "-h" || n == "--help") { a.no_value(); o.help = true; }
    else if (n == "--threads") o.threads = threads(a);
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
  if (o.help) return o;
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
    if (n == "-h" || n == "--help") { a.no_value(); o.help = true; }
    else if (n == "--threads") o.threads = threads(a);
    else if (a.is_option()) unknown(n);
    else take_scene(o.scene, n);
  }
  if (!o.help && o.scene.empty()) throw UsageError("missing SCENE (the scene file to check)");
  return o;
}

SweepOptions parse_sweep_options(const std::vector<std::string>& args) {
  SweepOptions o;
  Args a(args);
  bool have_values = false;
  while (a.next()) {
    const std::string n = a.name();
    if (n == "-h" || n == "--help") { a.no_value(); o.help = true; }
    else if (n == "--param") o.param = a.value("a parameter name");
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
  if (o.help) return o;
  if (o.scene.empty()) throw UsageError("missing SCENE (the scene file to sweep)");
  if (o.param.empty()) throw UsageError("missing --param NAME (the parameter to sweep)");
  if (!have_values) throw UsageError("missing --values v1,v2,... (the parameter's values)");
  return o;
}

}  // namespace cli
