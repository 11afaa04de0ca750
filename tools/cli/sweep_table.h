// The table of a sweep: one row per completed point, read from the point's results file (the summary
// `fillerpack run --results` writes), in the order of --values, written to a temporary file and renamed
// whenever a point completes, so the table on disk is always whole.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace cli {

struct ResultValue {
  double value = 0.0, error = 0.0;
  std::string text, unit;  // text: the value as written (the state hash is hexadecimal)
};
using RunResults = std::map<std::string, ResultValue>;

// Reads a results file (quantity,value,error,unit). Throws fpk::Error naming the file and line.
RunResults read_results(const std::string& path);

struct SweepRow {
  std::string value;   // the parameter's value as given
  RunResults results;
  double wall_seconds = 0.0;  // every run of the point together (resumed runs add up)
};

// param: the parameter's name and unit for the first column. P2 columns appear when some row has them.
std::string sweep_table_csv(const std::string& param, const std::string& param_unit, const std::vector<SweepRow>& rows);

}  // namespace cli
