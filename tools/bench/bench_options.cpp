#include "bench_options.h"

#include <cerrno>
#include <cstdlib>

namespace bench {

const char* const kBenchUsage =
    "usage: fillerpack_bench SCENE [--threads N] [--warmup STEPS] [--steps STEPS] [--label NAME] [--csv]\n"
    "       fillerpack_bench --csv-header [SCENE [OPTIONS]]\n"
    "\n"
    "Times a scene: builds its simulation, runs --warmup steps untimed (the start relaxes and equilibrates),\n"
    "then --steps timed steps, and reports the speed and where the time went.\n"
    "\n"
    "  --threads N      worker threads, 1..1024 (default: the scene's 'threads')\n"
    "  --warmup STEPS   untimed steps before the timing, >= 0 (default 1000)\n"
    "  --steps STEPS    timed steps, >= 1 (default 1000)\n"
    "  --label NAME     row name (letters, digits, '.', '_', '-', '+'; default: the scene's base name)\n"
    "  --csv            one CSV row instead of the report\n"
    "  --csv-header     the CSV header line, then the row; without a SCENE only the header\n"
    "  -h, --help       this text\n"
    "\n"
    "Report: spheres, threads, steps, wall time (s), steps/s, sphere-steps/s, microseconds per step in the\n"
    "pair loop, neighbour search, loads (sphere update and body reduction), guards and the integrator\n"
    "(the rest of the step), neighbour-list rebuilds per 1000 steps, the final packing fraction and\n"
    "temperature, and the peak resident memory (VmHWM, MiB and bytes per sphere).\n"
    "\n"
    "Exit status: 0 done, 1 the simulation failed while running, 2 bad command line or bad scene.\n";

namespace {

// Labels land in CSV rows and markdown tables: keep them to characters that need no quoting there.
bool label_is_plain(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-' || c == '+';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

uint64_t parse_count(const std::string& option, const std::string& text, uint64_t min, uint64_t max) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  const bool digits = !text.empty() && text[0] >= '0' && text[0] <= '9';
  if (!digits || *end != '\0' || errno != 0 || v < min || v > max)
    throw BenchUsageError("option " + option + ": '" + text + "' is not a whole number in " + std::to_string(min) +
                          ".." + std::to_string(max));
  return v;
}

std::string file_name(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string scene_label(const std::string& path) {
  std::string base = file_name(path);
  const size_t dot = base.find_last_of('.');
  if (dot != std::string::npos && dot > 0) base.erase(dot);
  return base;
}

BenchOptions parse_bench_options(const std::vector<std::string>& args) {
  constexpr uint64_t kMaxSteps = 1ULL << 40;
  BenchOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* what) -> const std::string& {
      if (i + 1 >= args.size()) throw BenchUsageError("option " + a + " needs " + what);
      return args[++i];
    };
    if (a == "-h" || a == "--help") o.help = true;
    else if (a == "--threads") o.threads = static_cast<int>(parse_count(a, value("a thread count"), 1, 1024));
    else if (a == "--warmup") o.warmup = parse_count(a, value("a step count"), 0, kMaxSteps);
    else if (a == "--steps") o.steps = parse_count(a, value("a step count"), 1, kMaxSteps);
    else if (a == "--label") {
      o.label = value("a name");
      if (!label_is_plain(o.label))
        throw BenchUsageError("option --label: '" + o.label +
                              "' is not 1..64 letters, digits, '.', '_', '-' or '+'");
    } else if (a == "--csv") o.csv = true;
    else if (a == "--csv-header") o.csv = o.csv_header = true;
    else if (a.size() > 1 && a[0] == '-') throw BenchUsageError("unknown option '" + a + "'");
    else if (!o.scene.empty()) throw BenchUsageError("more than one scene given ('" + o.scene + "' and '" + a + "')");
    else o.scene = a;
  }
  if (!o.help && o.scene.empty() && !o.csv_header) throw BenchUsageError("no scene given");
  if (o.label.empty() && !o.scene.empty()) {
    o.label = scene_label(o.scene);
    if (!label_is_plain(o.label)) o.label = "scene";  // an odd file name still gives a parseable row
  }
  return o;
}

}  // namespace bench
