#include "model/cluster_file.h"

#include <cmath>
#include <fstream>
#include <locale>
#include <sstream>

#include "math/error.h"

namespace fpk {

namespace {

// The scene files' number rule: digits, sign, point and exponent only, finite.
bool parse_number(const std::string& text, double* out) {
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  double v = 0.0;
  char rest;
  if (!(in >> v) || (in >> rest) || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

}  // namespace

Cluster parse_cluster(const std::string& text, const std::string& name, const std::vector<std::string>& type_names) {
  Cluster c;
  std::istringstream in(text);
  std::string raw;
  int number = 0;
  const int max_spheres = 1000000;
  while (std::getline(in, raw)) {
    ++number;
    const std::string content = raw.substr(0, raw.find('#'));
    std::istringstream words(content);
    std::vector<std::string> w;
    std::string s;
    while (words >> s) w.push_back(s);
    if (w.empty()) continue;
    const std::string where = name + ":" + std::to_string(number) + ": ";
    if (w.size() != 4) {
      std::string shown;
      for (size_t i = 0; i < w.size(); ++i) shown += (i ? " " : "") + w[i];
      throw Error(where + "expected 'TYPE X Y Z', got '" + shown + "'");
    }
    int type = -1;
    for (size_t i = 0; i < type_names.size(); ++i)
      if (type_names[i] == w[0]) type = static_cast<int>(i);
    if (type < 0) throw Error(where + "unknown sphere type '" + w[0] + "'");
    double x[3];
    for (int k = 0; k < 3; ++k)
      if (!parse_number(w[k + 1], &x[k]))
        throw Error(where + std::string(1, "xyz"[k]) + " '" + w[k + 1] + "' is not a finite number");
    if (static_cast<int>(c.types.size()) >= max_spheres) throw Error(where + "more than 1000000 spheres");
    c.types.push_back(type);
    c.positions.emplace_back(x[0], x[1], x[2]);
  }
  if (c.types.empty()) throw Error(name + ": no spheres (expected lines 'TYPE X Y Z')");
  return c;
}

Cluster load_cluster_file(const std::string& path, const std::vector<std::string>& type_names) {
  std::ifstream in(path);
  if (!in) throw IoError("cluster file '" + path + "': cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_cluster(text.str(), path, type_names);
}

}  // namespace fpk
