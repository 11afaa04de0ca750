#include "sweep_table.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "math/error.h"

namespace cli {

RunResults read_results(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw fpk::IoError("results file '" + path + "': cannot open for reading");
  RunResults r;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line != "quantity,value,error,unit") throw fpk::Error("results file '" + path + "': line 1 is not its header");
      continue;
    }
    std::vector<std::string> f;
    size_t pos = 0;
    for (size_t comma; (comma = line.find(',', pos)) != std::string::npos; pos = comma + 1) f.push_back(line.substr(pos, comma - pos));
    f.push_back(line.substr(pos));
    if (f.size() != 4 || f[0].empty())
      throw fpk::Error("results file '" + path + "':" + std::to_string(number) + ": expected quantity,value,error,unit");
    ResultValue v;
    v.text = f[1];
    v.value = std::strtod(f[1].c_str(), nullptr);
    v.error = std::strtod(f[2].c_str(), nullptr);
    v.unit = f[3];
    r[f[0]] = v;
  }
  if (!r.count("packing_fraction")) throw fpk::Error("results file '" + path + "': no packing_fraction");
  return r;
}

std::string sweep_table_csv(const std::string& param, const std::string& param_unit, const std::vector<SweepRow>& rows) {
  bool order = false;
  std::string beta_unit = "1/length^3", temp_unit = "kT";
  for (const SweepRow& r : rows) {
    order = order || r.results.count("P2_cubes");
    if (r.results.count("beta_p")) beta_unit = r.results.at("beta_p").unit;
    if (r.results.count("T_trans")) temp_unit = r.results.at("T_trans").unit;
  }
  std::string csv = param + " [" + param_unit + "],xi [1],xi_err [1],p_star_measured [1],p_star_measured_err [1],beta_p [" + beta_unit +
                    "],T_trans [" + temp_unit + "],T_trans_err [" + temp_unit + "],T_rot [" + temp_unit +
                    "],T_rot_err [" + temp_unit + "]";
  if (order) csv += ",P2_cubes [1],P2_cubes_err [1],P2_isotropic [1]";
  csv += ",wall_time [s],steps,state_hash\n";
  auto num = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return std::string(buf);
  };
  for (const SweepRow& r : rows) {
    auto get = [&](const char* q, bool error) {
      auto it = r.results.find(q);
      return it == r.results.end() ? std::string("nan") : num(error ? it->second.error : it->second.value);
    };
    csv += r.value + "," + get("packing_fraction", false) + "," + get("packing_fraction", true) + "," +
           get("p_star", false) + "," + get("p_star", true) + "," + get("beta_p", false) + "," + get("T_trans", false) +
           "," + get("T_trans", true) + "," + get("T_rot", false) + "," + get("T_rot", true);
    if (order) csv += "," + get("P2_cubes", false) + "," + get("P2_cubes", true) + "," + get("P2_isotropic", false);
    auto hash = r.results.find("state_hash");
    csv += "," + num(r.wall_seconds) + "," + get("step", false) + "," +
           (hash == r.results.end() ? std::string("") : hash->second.text) + "\n";
  }
  return csv;
}

}  // namespace cli
