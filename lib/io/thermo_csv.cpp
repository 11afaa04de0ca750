#include "io/thermo_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "math/error.h"
#include "model/reduced_pressure.h"

namespace fpk {

namespace {

const char* const kNames[] = {"step", "time", "volume", "box", "packing_fraction", "p", "beta_p", "p_star",
                              "T_trans", "T_rot", "eta", "P2_cubes"};
constexpr int kColumns = 11;  // without P2_cubes, which scenes with cubes add as a 12th

// Reads the file line by line and remembers where each complete line ends, so
// that a prefix can be cut at a line boundary. A last line without '\n' is a
// partial write and is reported as absent.
class Lines {
 public:
  explicit Lines(const std::string& path) : in_(path, std::ios::binary) {}
  bool is_open() const { return static_cast<bool>(in_); }
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    if (in_.eof()) return false;  // no terminating newline: incomplete
    end_ += line.size() + 1;
    ++number_;
    return true;
  }
  uint64_t end() const { return end_; }
  int number() const { return number_; }

 private:
  std::ifstream in_;
  uint64_t end_ = 0;
  int number_ = 0;
};

// A header line of ours: the column names in order, each with any unit in brackets. Returns the number of
// columns (11, or 12 with P2_cubes), 0 if it is not ours.
int header_columns(const std::string& line) {
  size_t pos = 0;
  for (int c = 0; c <= kColumns; ++c) {
    size_t comma = line.find(',', pos);
    if (comma == std::string::npos) comma = line.size();
    std::string field = line.substr(pos, comma - pos);
    const size_t bracket = field.find(" [");
    if (bracket != std::string::npos && !field.empty() && field.back() == ']') field.erase(bracket);
    if (field != kNames[c]) return 0;
    if (comma == line.size()) return c + 1 >= kColumns ? c + 1 : 0;
    pos = comma + 1;
  }
  return 0;  // more columns than ours
}

bool parse_row(const std::string& line, ThermoRow& r, int columns) {
  const char* p = line.c_str();
  char* end = nullptr;
  errno = 0;
  const unsigned long long step = std::strtoull(p, &end, 10);
  if (end == p || *end != ',' || errno != 0 || *p == '-') return false;
  r.step = step;
  double* fields[kColumns - 1] = {&r.time, &r.volume, &r.box, &r.packing_fraction, &r.pressure, &r.beta_p,
                                  &r.p_star, &r.t_trans, &r.t_rot, &r.eta};
  for (double* f : fields) {
    if (*end != ',') return false;
    p = end + 1;
    *f = std::strtod(p, &end);
    if (end == p) return false;
  }
  r.has_p2 = columns > kColumns;
  if (r.has_p2) {
    if (*end != ',') return false;
    p = end + 1;
    r.p2 = std::strtod(p, &end);
    if (end == p) return false;
  }
  return *end == '\0' || *end == '\r';
}

}  // namespace

double temperature_in(const UnitSystem& u, double kT_internal) {
  return u.real() ? u.kelvin(kT_internal) : kT_internal * u.energy;
}

std::string temperature_unit(const UnitSystem& u) { return u.real() ? "K" : u.energy_unit; }

ThermoRow make_thermo_row(const Observables& o, double kT, double size_volume_mean, const UnitSystem& u) {
  const double l3 = u.length * u.length * u.length;
  ThermoRow r;
  r.step = o.step;
  r.time = o.time * u.time;
  r.volume = o.volume * l3;
  r.box = o.box * u.length;
  r.packing_fraction = o.packing_fraction;
  r.pressure = o.pressure * u.pressure;
  const PressureValues p = convert_pressure(PressureKey::Pressure, o.pressure, size_volume_mean, kT);
  r.beta_p = p.beta_p / l3;
  r.p_star = p.p_star;  // dimensionless: the same in every unit system
  r.t_trans = temperature_in(u, o.temperature_trans);
  r.t_rot = temperature_in(u, o.temperature_rot);
  r.eta = o.eta / u.time;
  return r;
}

std::string thermo_csv_header(const UnitSystem& u, bool with_p2) {
  const std::string l = u.length_unit, t = u.time_unit, temp = temperature_unit(u);
  const std::string units[kColumns + 1] = {"", t, l + "^3", l, "1", u.pressure_unit, l + "^-3", "1", temp, temp, "1/" + t, "1"};
  std::string h;
  for (int c = 0; c < kColumns + (with_p2 ? 1 : 0); ++c) {
    if (c) h += ',';
    h += kNames[c];
    if (!units[c].empty()) h += " [" + units[c] + "]";
  }
  return h + "\n";
}

std::string format_thermo_row(const ThermoRow& r) {
  char buf[512];
  const int n = std::snprintf(buf, sizeof buf, "%llu,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g",
                              static_cast<unsigned long long>(r.step), r.time, r.volume, r.box, r.packing_fraction,
                              r.pressure, r.beta_p, r.p_star, r.t_trans, r.t_rot, r.eta);
  if (r.has_p2) std::snprintf(buf + n, sizeof buf - n, ",%.10g", r.p2);
  return std::string(buf) + "\n";
}

std::vector<ThermoRow> read_thermo_csv(const std::string& path) {
  Lines lines(path);
  if (!lines.is_open()) throw IoError("thermo file '" + path + "': cannot open for reading");
  std::vector<ThermoRow> rows;
  std::string line;
  int columns = 0;
  while (lines.next(line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (lines.number() == 1) {
      columns = header_columns(line);
      if (columns == 0) throw Error("thermo file '" + path + "': line 1 is not the fillerpack thermo header");
      continue;
    }
    ThermoRow r;
    if (!parse_row(line, r, columns))
      throw Error("thermo file '" + path + "': line " + std::to_string(lines.number()) + " is not a row of " +
                  std::to_string(columns) + " numbers");
    rows.push_back(r);
  }
  return rows;
}

uint64_t thermo_csv_prefix_through_step(const std::string& path, uint64_t last_step) {
  Lines lines(path);
  if (!lines.is_open()) return 0;
  std::string line;
  uint64_t keep = 0;
  int columns = 0;
  while (lines.next(line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (lines.number() == 1) {
      // Refuse to cut a file this program did not write: the caller would destroy it.
      columns = header_columns(line);
      if (columns == 0) throw Error("thermo file '" + path + "': line 1 is not the fillerpack thermo header");
      keep = lines.end();
      continue;
    }
    ThermoRow r;
    if (!parse_row(line, r, columns) || r.step > last_step) break;
    keep = lines.end();
  }
  return keep;
}

}  // namespace fpk
