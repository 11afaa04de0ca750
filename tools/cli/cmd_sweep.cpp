// `fillerpack sweep`: one scene, one parameter, many values. Each point is a scene file and a
// `fillerpack run` of its own, in its own directory and process (fork/exec of this binary), up to --jobs at
// once. A point is done when its results file exists (written atomically at the end of its run); a point
// with a checkpoint but no results is resumed by `run --resume`, which continues bitwise. So a sweep
// that is interrupted, killed or rerun with --resume never redoes a completed point and finishes the
// others exactly as an uninterrupted sweep would.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "commands.h"
#include "exit_codes.h"
#include "io/binary_file.h"
#include "io/scene_file.h"
#include "math/error.h"
#include "options.h"
#include "progress.h"
#include "run_plan.h"
#include "sweep_param.h"
#include "sweep_table.h"

namespace cli {

namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_sweep_signal = 0;
extern "C" void on_sweep_signal(int sig) { g_sweep_signal = sig; }

// The handlers for the sweep's lifetime; the children run in process groups of their own, so a terminal's
// Ctrl-C reaches only the sweep, which passes one signal on to each run (a run's second signal would abort
// it without a checkpoint).
class SweepSignals {
 public:
  SweepSignals() {
    g_sweep_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_sweep_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SweepSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

struct Point {
  std::string value;
  fs::path dir, scene, results, checkpoint, log, wall, lock;
  std::string scene_text;
  enum class State { Pending, Running, Done, Failed, Stopped } state = State::Pending;
  pid_t pid = 0;
  std::chrono::steady_clock::time_point started;
  double wall_before = 0.0;  // seconds of earlier runs of this point
};

std::string sanitized(const std::string& param) {
  std::string s = param;
  for (char& c : s)
    if (c == '/' || c == ':') c = '_';
  return s;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream t;
  t << in.rdbuf();
  return t.str();
}

double read_wall(const fs::path& p) {
  std::ifstream in(p);
  double s = 0.0;
  return in >> s ? s : 0.0;
}

// The path of this binary, for the children (Linux: /proc/self/exe).
std::string self_binary() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw fpk::Error("sweep: cannot find this program's own binary (/proc/self/exe): " + ec.message());
  return p.string();
}

// An exclusive lock on the point's lock file, held by the run that works on it: the child inherits the
// descriptor, so the lock lasts as long as the run, even if the sweep itself is killed. A second sweep (or
// --resume while an orphaned run goes on) then cannot start the same point twice. Returns the descriptor,
// or -1 if another process holds the lock.
int lock_point(const Point& p) {
  const int fd = open(p.lock.c_str(), O_RDWR | O_CREAT, 0644);
  if (fd < 0) throw fpk::IoError("sweep: cannot open " + p.lock.string() + ": " + std::strerror(errno));
  if (flock(fd, LOCK_EX | LOCK_NB) == 0) return fd;
  close(fd);
  return -1;
}

[[noreturn]] void busy(const SweepOptions& o, const Point& p) {
  throw fpk::Error("sweep: point " + o.param + " = " + p.value + " is being run by another process (it holds " +
                   p.lock.string() + "); wait for it to finish or stop it, then --resume");
}

pid_t launch(const std::string& binary, const Point& p, const SweepOptions& o) {
  std::vector<std::string> args = {binary, "run", p.scene.string(), "-o", (p.dir / "run").string(), "--results",
                                   p.results.string(), "-q"};
  if (o.threads > 0) args.insert(args.end(), {"--threads", std::to_string(o.threads)});
  const bool resume = fs::exists(p.checkpoint);
  if (resume) args.push_back("--resume");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int lock = lock_point(p);
  if (lock < 0) busy(o, p);
  const pid_t pid = fork();
  if (pid < 0) {
    close(lock);
    throw fpk::Error(std::string("sweep: fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    setpgid(0, 0);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    const int fd = open(p.log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    execv(argv[0], argv.data());
    std::fprintf(stderr, "fillerpack sweep: cannot run %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  setpgid(pid, pid);  // also here, so the group exists before any signal is passed on
  close(lock);        // the child's copy keeps the lock
  return pid;
}

// The last non-empty line of a run's log: what went wrong, for the sweep's own message.
std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

class Sweep {
 public:
  Sweep(const SweepOptions& o, std::vector<Point> points, fs::path dir)
      : o_(o), points_(std::move(points)), dir_(std::move(dir)), table_(dir_ / "sweep.csv"),
        unit_(sweep_param_unit(o.param)) {}

  int run() {
    const std::string binary = self_binary();
    for (Point& p : points_)
      if (fs::exists(p.results)) {
        p.state = Point::State::Done;
        say(p, "already done, not rerun");
      }
    write_table();
    SweepSignals signals;
    bool forwarded = false;
    for (;;) {
      const int sig = g_sweep_signal;
      if (sig != 0 && !forwarded) {
        forwarded = true;
        for (Point& p : points_)
          if (p.state == Point::State::Running) kill(-p.pid, sig);
        std::fprintf(stderr, "fillerpack sweep: %s received: the running points checkpoint and stop\n",
                     sig == SIGINT ? "SIGINT" : "SIGTERM");
      }
      if (sig == 0) launch_due(binary);
      if (running() == 0) break;
      reap();
    }
    return finish();
  }

 private:
  size_t running() const { return count(Point::State::Running); }
  size_t count(Point::State s) const {
    size_t n = 0;
    for (const Point& p : points_) n += p.state == s;
    return n;
  }

  void say(const Point& p, const std::string& what) const {
    if (o_.quiet) return;
    std::fprintf(stderr, "sweep [%zu/%zu done, %zu running]: %s = %s: %s\n", count(Point::State::Done),
                 points_.size(), running(), o_.param.c_str(), p.value.c_str(), what.c_str());
  }

  void launch_due(const std::string& binary) {
    for (Point& p : points_) {
      if (running() >= o_.jobs) return;
      if (p.state != Point::State::Pending) continue;
      const bool resume = fs::exists(p.checkpoint);
      p.wall_before = read_wall(p.wall);
      p.pid = launch(binary, p, o_);
      p.started = std::chrono::steady_clock::now();
      p.state = Point::State::Running;
      say(p, resume ? "resumed from its checkpoint (log " + p.log.string() + ")" : "started (log " + p.log.string() + ")");
    }
  }

  // Waits for a child; polls so that a signal to the sweep is handled within a tenth of a second.
  void reap() {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      return;
    }
    for (Point& p : points_) {
      if (p.state != Point::State::Running || p.pid != pid) continue;
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - p.started).count();
      fpk::write_text_atomically(p.wall.string(), std::to_string(p.wall_before + secs) + "\n");
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      // A forwarded signal that lands after the run wrote its (atomic) results, while it exits, kills it
      // with the default action: the point is finished all the same.
      const bool signalled = code == 128 + SIGINT || code == 128 + SIGTERM;
      if ((code == kExitOk || signalled) && fs::exists(p.results)) {
        p.state = Point::State::Done;
        write_table();
        const RunResults r = read_results(p.results.string());
        char buf[256];
        std::snprintf(buf, sizeof buf, "done in %s: xi = %.4f +- %.4f", format_duration(secs).c_str(),
                      r.at("packing_fraction").value, r.at("packing_fraction").error);
        std::string what = buf;
        if (r.count("P2_cubes")) {
          std::snprintf(buf, sizeof buf, ", <P2> = %.4f +- %.4f (isotropic %.4f)", r.at("P2_cubes").value,
                        r.at("P2_cubes").error, r.at("P2_isotropic").value);
          what += buf;
        }
        say(p, what);
      } else if (signalled) {
        p.state = Point::State::Stopped;
        say(p, "stopped by the signal, checkpointed");
      } else {
        p.state = Point::State::Failed;
        say(p, "FAILED (exit status " + std::to_string(code) + "): " + last_line(p.log));
      }
    }
  }

  void write_table() const {
    std::vector<SweepRow> rows;
    for (const Point& p : points_)
      if (p.state == Point::State::Done) rows.push_back({p.value, read_results(p.results.string()), read_wall(p.wall)});
    fpk::write_text_atomically(table_.string(), sweep_table_csv(o_.param, unit_, rows));
  }

  int finish() const {
    const size_t done = count(Point::State::Done), failed = count(Point::State::Failed);
    const int sig = g_sweep_signal;
    std::fprintf(stderr, "fillerpack sweep: %zu of %zu points done, table %s\n", done, points_.size(),
                 table_.string().c_str());
    for (const Point& p : points_)
      if (p.state == Point::State::Failed)
        std::fprintf(stderr, "fillerpack sweep: %s = %s failed; see %s\n", o_.param.c_str(), p.value.c_str(),
                     p.log.string().c_str());
    if (sig != 0) {
      std::fprintf(stderr, "fillerpack sweep: interrupted; continue with the same command and --resume\n");
      return 128 + sig;
    }
    if (!o_.quiet) std::printf("%s", read_text(table_).c_str());
    return failed > 0 ? kExitError : kExitOk;
  }

  SweepOptions o_;
  std::vector<Point> points_;
  fs::path dir_, table_;
  std::string unit_;
};

// Every point's scene, checked by the scene parser before anything runs, and its files.
std::vector<Point> plan_points(const SweepOptions& o, const fs::path& dir) {
  std::ifstream in(o.scene);
  if (!in) throw fpk::IoError("scene '" + o.scene + "': cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  std::vector<Point> points;
  for (const std::string& v : o.values) {
    Point p;
    p.value = v;
    p.dir = dir / (sanitized(o.param) + "=" + v);
    p.scene = p.dir / "point.scene";
    p.results = p.dir / "run.results.csv";
    p.checkpoint = p.dir / "run.ckpt";
    p.log = p.dir / "run.log";
    p.wall = p.dir / "wall_time";
    p.lock = p.dir / "run.lock";
    p.scene_text = point_scene_text(text.str(), o.scene, o.param, v, o.steps);
    try {
      fpk::parse_scene(p.scene_text, p.scene.string());
    } catch (const fpk::Error& e) {
      throw fpk::Error("sweep point " + o.param + " = " + v + ": " + e.what());
    }
    points.push_back(p);
  }
  return points;
}

// A fresh sweep refuses a directory that holds one; --resume checks that each point is the same point.
void prepare(const SweepOptions& o, const fs::path& dir, std::vector<Point>& points) {
  fs::create_directories(dir);
  for (Point& p : points) {
    const bool exists = fs::exists(p.scene);
    if (exists && !o.resume)
      throw fpk::Error("sweep: " + p.dir.string() + " holds an earlier run of this point; give --resume to continue "
                       "the sweep, or -o another directory");
    if (exists && read_text(p.scene) != p.scene_text)
      throw fpk::Error("sweep --resume: " + p.scene.string() + " is not the scene this sweep makes for " + o.param +
                       " = " + p.value + " (was the scene or --steps changed?); remove " + p.dir.string() +
                       " to redo that point");
    if (!exists) {
      fs::create_directories(p.dir);
      fpk::write_text_atomically(p.scene.string(), p.scene_text);
    }
    const int lock = lock_point(p);  // checked for every point before any starts
    if (lock < 0) busy(o, p);
    close(lock);
  }
}

}  // namespace

int cmd_sweep(const std::vector<std::string>& args) {
  const SweepOptions o = parse_sweep_options(args);
  check_sweep_param(o.param);
  const fs::path dir = o.dir.empty() ? fs::path(scene_base_name(o.scene) + "_sweep_" + sanitized(o.param)) : fs::path(o.dir);
  std::vector<Point> points = plan_points(o, dir);
  prepare(o, dir, points);
  if (!o.quiet)
    std::fprintf(stderr, "fillerpack sweep: %s over %zu values of %s, %u at a time, in %s\n", o.scene.c_str(),
                 points.size(), o.param.c_str(), o.jobs, dir.string().c_str());
  return Sweep(o, std::move(points), dir).run();
}

}  // namespace cli
