// Thermodynamics log of a run as CSV: one header line that names every column
// with its unit, then one row per sample. Rows are plain text so that any
// spreadsheet or pandas reads them; numbers keep 10 significant digits.
//
// Values are in the scene file's units (Scene::units, io/units.h): a reduced-units
// scene's own l, e, t, e/l^3 (factors 1), a real-units scene's A, ps, kcal/mol/A^3,
// so the numbers read like the scene that made them. Temperatures are k_B T in the
// energy unit, or kelvin in a real-units scene.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/units.h"
#include "model/observables.h"

namespace fpk {

struct ThermoRow {
  uint64_t step = 0;
  double time = 0.0;              // time unit
  double volume = 0.0;            // length^3
  double box = 0.0;               // length
  double packing_fraction = 0.0;  // dimensionless
  double pressure = 0.0;          // pressure unit
  double beta_p = 0.0;            // length^-3
  double p_star = 0.0;            // dimensionless, beta p <s>
  double t_trans = 0.0;           // temperature_unit()
  double t_rot = 0.0;             // temperature_unit(); NaN without rotating bodies
  double eta = 0.0;               // 1 / time unit
  // Only in files of scenes with cubes (a 12th column, P2_cubes): <P2> of the cube edges (SPEC section 6,
  // analysis/cube_order.h), dimensionless; NaN in rows where it was not computed.
  bool has_p2 = false;
  double p2 = 0.0;
};

// Temperature (an internal k_B T) in the file's units, and that unit's name.
double temperature_in(const UnitSystem& u, double kT_internal);
std::string temperature_unit(const UnitSystem& u);

// o and kT are internal; size_volume_mean is <s> = sum_k x_k s_k of SPEC section 3
// (internal length^3), which turns beta p into p*. The row is in u's units.
ThermoRow make_thermo_row(const Observables& o, double kT, double size_volume_mean, const UnitSystem& u);

// Column names with u's units in brackets; ends in '\n'. with_p2 adds the P2_cubes column.
std::string thermo_csv_header(const UnitSystem& u, bool with_p2 = false);
std::string format_thermo_row(const ThermoRow& r);  // ends in '\n'; the P2_cubes field if r.has_p2

// Reads a file written by the functions above (any units: the header's column
// names are checked, their units are not; with or without P2_cubes, every row as the header says). Throws IoError if it cannot be opened and Error naming the line if a row is malformed. An incomplete last
// line (a run killed mid-write) is ignored.
std::vector<ThermoRow> read_thermo_csv(const std::string& path);

// Length in bytes of the file's longest prefix that holds the header and only
// complete rows with step <= last_step: what a resumed run keeps before it
// appends. Returns 0 for a missing or empty file.
uint64_t thermo_csv_prefix_through_step(const std::string& path, uint64_t last_step);

}  // namespace fpk
