#include "io/trajectory_xyz.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "math/error.h"
#include "math/mat3.h"

namespace fpk {

namespace {

std::string frame_header(size_t n, double box, const char* properties, uint64_t step, double time) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%zu\nLattice=\"%.10g 0 0 0 %.10g 0 0 0 %.10g\" Origin=\"0 0 0\" Properties=%s Step=%llu "
                "Time=%.10g pbc=\"T T T\"\n",
                n, box, box, box, properties, static_cast<unsigned long long>(step), time);
  return buf;
}

// key=value and key="quoted value" pairs of an extended XYZ comment line.
std::map<std::string, std::string> comment_pairs(const std::string& c) {
  std::map<std::string, std::string> kv;
  size_t i = 0;
  while (i < c.size()) {
    while (i < c.size() && (c[i] == ' ' || c[i] == '\t')) ++i;
    const size_t k0 = i;
    while (i < c.size() && c[i] != '=' && c[i] != ' ' && c[i] != '\t') ++i;
    const std::string key = c.substr(k0, i - k0);
    if (i >= c.size() || c[i] != '=') continue;  // a bare word: not a pair
    ++i;
    std::string value;
    if (i < c.size() && c[i] == '"') {
      const size_t close = c.find('"', i + 1);
      const size_t stop = close == std::string::npos ? c.size() : close;
      value = c.substr(i + 1, stop - i - 1);
      i = stop == c.size() ? stop : stop + 1;
    } else {
      const size_t v0 = i;
      while (i < c.size() && c[i] != ' ' && c[i] != '\t') ++i;
      value = c.substr(v0, i - v0);
    }
    if (!key.empty()) kv[key] = value;
  }
  return kv;
}

struct Column {
  std::string name;
  char type;
  int width;
};

std::vector<std::string> split_ws(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  std::string t;
  while (in >> t) w.push_back(t);
  return w;
}

}  // namespace

std::vector<std::string> template_species(const System& s) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (size_t k = 0; k < s.templates.size(); ++k) {
    std::string n = s.templates[k].name.empty() ? "body" : s.templates[k].name;
    for (char& ch : n)
      if (ch == ' ' || ch == '\t' || ch == '"') ch = '_';  // a species is one whitespace-free token
    if (used.count(n)) n += "_" + std::to_string(k);
    used.insert(n);
    names.push_back(n);
  }
  return names;
}

std::string format_body_frame(const System& s, const std::vector<std::string>& species, double time, double length) {
  std::string out = frame_header(s.bodies.size(), s.box * length, "species:S:1:pos:R:3:orientation:R:4:template:I:1",
                                 s.step, time);
  char buf[512];
  for (const Body& b : s.bodies) {
    std::snprintf(buf, sizeof buf, "%s %.10g %.10g %.10g %.10g %.10g %.10g %.10g %d\n", species[b.templ].c_str(),
                  b.R.x * length, b.R.y * length, b.R.z * length, b.q.x, b.q.y, b.q.z, b.q.w, b.templ);
    out += buf;
  }
  return out;
}

std::string format_sphere_frame(const System& s, const std::vector<double>& radius_of_type, double time,
                                double length) {
  std::string out =
      frame_header(s.sphere_count(), s.box * length, "species:S:1:pos:R:3:radius:R:1:body:I:1", s.step, time);
  char buf[512];
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    const Body& b = s.bodies[i];
    const BodyTemplate& t = s.templates[b.templ];
    const Mat3 a = rotation(b.q);
    for (size_t k = 0; k < t.positions.size(); ++k) {
      const Vec3 r = b.R + a * t.positions[k];
      const int ty = t.sphere_types[k];
      std::snprintf(buf, sizeof buf, "%s %.10g %.10g %.10g %.10g %zu\n", s.types[ty].name.c_str(), r.x * length,
                    r.y * length, r.z * length, radius_of_type[ty] * length, i);
      out += buf;
    }
  }
  return out;
}

XyzReader::XyzReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw IoError("trajectory '" + path + "': cannot open for reading");
}

bool XyzReader::line(std::string& out) {
  if (!std::getline(in_, out)) return false;
  if (in_.eof()) return false;  // no terminating newline: a partial write
  pos_ += out.size() + 1;
  ++line_;
  if (!out.empty() && out.back() == '\r') out.pop_back();
  return true;
}

bool XyzReader::next(XyzFrame& f) {
  std::string text;
  if (!line(text)) return false;
  const long long first_line = line_;
  auto fail = [&](long long at, const std::string& what) -> Error {
    return Error("trajectory '" + path_ + "': line " + std::to_string(at) + ": " + what);
  };
  const std::vector<std::string> count_words = split_ws(text);
  char* end = nullptr;
  errno = 0;
  const unsigned long long n = count_words.size() == 1 ? std::strtoull(count_words[0].c_str(), &end, 10) : 0;
  if (count_words.size() != 1 || *end != '\0' || errno != 0 || count_words[0][0] == '-')
    throw fail(first_line, "expected the number of particles, got '" + text + "'");
  if (!line(text)) return false;
  const std::map<std::string, std::string> kv = comment_pairs(text);

  f = XyzFrame();
  auto it = kv.find("Step");
  f.step = it != kv.end() ? std::strtoull(it->second.c_str(), nullptr, 10) : 0;
  it = kv.find("Time");
  f.time = it != kv.end() ? std::strtod(it->second.c_str(), nullptr) : 0.0;
  it = kv.find("Lattice");
  if (it != kv.end()) f.box = std::strtod(it->second.c_str(), nullptr);

  std::vector<Column> cols;
  it = kv.find("Properties");
  const std::string props = it != kv.end() ? it->second : "species:S:1:pos:R:3";
  {
    std::vector<std::string> parts;
    std::stringstream ps(props);
    std::string p;
    while (std::getline(ps, p, ':')) parts.push_back(p);
    if (parts.size() % 3 != 0) throw fail(line_, "Properties '" + props + "' is not a list of name:type:count");
    for (size_t i = 0; i < parts.size(); i += 3) {
      const int w = std::atoi(parts[i + 2].c_str());
      if (w < 1 || parts[i + 1].size() != 1) throw fail(line_, "bad Properties entry '" + parts[i] + "'");
      cols.push_back({parts[i], parts[i + 1][0], w});
    }
  }
  size_t width = 0;
  for (const Column& c : cols) width += c.width;

  for (unsigned long long r = 0; r < n; ++r) {
    if (!line(text)) return false;
    const std::vector<std::string> w = split_ws(text);
    if (w.size() != width)
      throw fail(line_, "expected " + std::to_string(width) + " columns, got " + std::to_string(w.size()));
    size_t c0 = 0;
    for (const Column& c : cols) {
      auto num = [&](int k) {
        char* e = nullptr;
        const double v = std::strtod(w[c0 + k].c_str(), &e);
        if (*e != '\0') throw fail(line_, "'" + w[c0 + k] + "' in column " + c.name + " is not a number");
        return v;
      };
      // Integer columns: a whole number that fits an int, or the file is wrong (no cast of 1e300 or nan).
      auto index = [&](const std::string& name, double v) {
        if (!(v >= 0.0 && v <= 2147483647.0 && v == std::floor(v)))
          throw fail(line_, "column " + name + " needs a whole number >= 0, got '" + w[c0] + "'");
        return static_cast<int>(v);
      };
      if (c.name == "species" && c.width == 1) f.species.push_back(w[c0]);
      else if (c.name == "pos" && c.width == 3) f.pos.push_back(Vec3(num(0), num(1), num(2)));
      else if (c.name == "orientation" && c.width == 4) f.orientation.push_back(Quat(num(3), num(0), num(1), num(2)));
      else if (c.name == "template" && c.width == 1) f.templ.push_back(index(c.name, num(0)));
      else if (c.name == "body" && c.width == 1) f.body.push_back(index(c.name, num(0)));
      else if (c.name == "radius" && c.width == 1) f.radius.push_back(num(0));
      c0 += c.width;
    }
  }
  if (f.pos.size() != n) throw fail(first_line, "the frame has no pos:R:3 column");
  end_ = pos_;
  return true;
}

std::vector<XyzFrame> read_xyz_frames(const std::string& path) {
  XyzReader r(path);
  std::vector<XyzFrame> frames;
  XyzFrame f;
  while (r.next(f)) frames.push_back(f);
  return frames;
}

uint64_t xyz_prefix_through_step(const std::string& path, uint64_t last_step) {
  std::ifstream probe(path);
  if (!probe) return 0;
  probe.close();
  XyzReader r(path);
  XyzFrame f;
  uint64_t keep = 0;
  while (r.next(f) && f.step <= last_step) keep = r.end_offset();
  return keep;
}

}  // namespace fpk
