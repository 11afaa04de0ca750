// The thermodynamics CSV: header with units, rows that read back, and the
// prefix a resumed run keeps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/thermo_csv.h"
#include "math/error.h"

namespace {

std::string temp_path(const std::string& tag) {
  return (std::filesystem::temp_directory_path() / ("fpk_thermo_" + tag + "_" + std::to_string(::getpid()) + ".csv"))
      .string();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

fpk::ThermoRow row(uint64_t step) {
  fpk::Observables o;
  o.step = step;
  o.time = 0.005 * static_cast<double>(step);
  o.box = 10.0 + 1e-3 * static_cast<double>(step);
  o.volume = o.box * o.box * o.box;
  o.packing_fraction = 0.3 + 1e-4 * static_cast<double>(step);
  o.pressure = 0.2;
  o.temperature_trans = 1.01;
  o.temperature_rot = 0.99;
  o.eta = -1.5e-3;
  return fpk::make_thermo_row(o, 2.0, 28.5, fpk::reduced_units());
}

TEST(ThermoCsv, HeaderNamesElevenColumnsWithUnits) {
  const std::string h = fpk::thermo_csv_header(fpk::reduced_units());
  ASSERT_FALSE(h.empty());
  EXPECT_EQ(h.back(), '\n');
  EXPECT_EQ(std::count(h.begin(), h.end(), ','), 10);
  EXPECT_EQ(h, "step,time [t],volume [l^3],box [l],packing_fraction [1],p [e/l^3],beta_p [l^-3],p_star [1],"
               "T_trans [e],T_rot [e],eta [1/t]\n");
}

TEST(ThermoCsv, RealUnitsSceneWritesRealUnits) {
  const fpk::UnitSystem u = fpk::real_units(1.0022696, 5.0, 1e-10, 0.0324, 12);
  const std::string h = fpk::thermo_csv_header(u);
  for (const char* col : {"time [ps]", "volume [A^3]", "box [A]", "p [kcal/mol/A^3]", "beta_p [A^-3]", "T_trans [K]",
                          "eta [1/ps]"})
    EXPECT_NE(h.find(col), std::string::npos) << col << " in " << h;
  fpk::Observables o;
  o.box = 10.0;
  o.volume = 1000.0;
  o.pressure = 0.7;
  o.temperature_trans = 1.0;
  o.time = 2.0;
  const fpk::ThermoRow r = fpk::make_thermo_row(o, 1.0, 28.5, u);
  EXPECT_NEAR(r.box, 10.0 * u.length, 1e-12);
  EXPECT_NEAR(r.volume, 1000.0 * u.length * u.length * u.length, 1e-9);
  EXPECT_NEAR(r.pressure, 0.7 * u.pressure, 1e-15);
  EXPECT_NEAR(r.beta_p * r.volume, 0.7 * 1000.0, 1e-9);  // beta p V is dimensionless
  EXPECT_NEAR(r.p_star, 0.7 * 28.5, 1e-12);               // and so is p*
  EXPECT_NEAR(r.t_trans, 1.0022696, 1e-6);                // internal kT = 1 is the scene's temperature
  EXPECT_NEAR(r.time, 2.0 * u.time, 1e-12);
  // A header in other units is still ours.
  const std::string path = temp_path("real");
  write_file(path, h + fpk::format_thermo_row(r));
  EXPECT_EQ(fpk::read_thermo_csv(path).size(), 1u);
  std::filesystem::remove(path);
}

TEST(ThermoCsv, RowDerivesBetaPAndPStar) {
  const fpk::ThermoRow r = row(10);
  EXPECT_DOUBLE_EQ(r.beta_p, 0.1);       // p / kT
  EXPECT_DOUBLE_EQ(r.p_star, 0.1 * 28.5);  // beta p <s>
  const std::string text = fpk::format_thermo_row(r);
  EXPECT_EQ(std::count(text.begin(), text.end(), ','), 10);
}

TEST(ThermoCsv, RowsReadBack) {
  const std::string path = temp_path("readback");
  fpk::ThermoRow nan_rot = row(20);
  nan_rot.t_rot = std::nan("");  // no rotating bodies
  write_file(path, fpk::thermo_csv_header(fpk::reduced_units()) + fpk::format_thermo_row(row(0)) + fpk::format_thermo_row(row(10)) +
                       fpk::format_thermo_row(nan_rot));
  const std::vector<fpk::ThermoRow> rows = fpk::read_thermo_csv(path);
  std::filesystem::remove(path);
  ASSERT_EQ(rows.size(), 3u);
  const fpk::ThermoRow want = row(10);
  EXPECT_EQ(rows[1].step, 10u);
  EXPECT_NEAR(rows[1].time, want.time, 1e-12);
  EXPECT_NEAR(rows[1].volume, want.volume, 1e-9 * want.volume);
  EXPECT_NEAR(rows[1].box, want.box, 1e-9 * want.box);
  EXPECT_NEAR(rows[1].packing_fraction, want.packing_fraction, 1e-10);
  EXPECT_NEAR(rows[1].pressure, want.pressure, 1e-10);
  EXPECT_NEAR(rows[1].beta_p, want.beta_p, 1e-10);
  EXPECT_NEAR(rows[1].p_star, want.p_star, 1e-9);
  EXPECT_NEAR(rows[1].t_trans, want.t_trans, 1e-10);
  EXPECT_NEAR(rows[1].t_rot, want.t_rot, 1e-10);
  EXPECT_NEAR(rows[1].eta, want.eta, 1e-13);
  EXPECT_TRUE(std::isnan(rows[2].t_rot));
}

TEST(ThermoCsv, PrefixKeepsHeaderAndRowsUpToStep) {
  const std::string path = temp_path("prefix");
  const std::string h = fpk::thermo_csv_header(fpk::reduced_units()), r0 = fpk::format_thermo_row(row(0)),
                    r10 = fpk::format_thermo_row(row(10)), r20 = fpk::format_thermo_row(row(20));
  // The last row is cut short, as by a run killed mid-write.
  write_file(path, h + r0 + r10 + r20 + r20.substr(0, 7));
  EXPECT_EQ(fpk::thermo_csv_prefix_through_step(path, 0), h.size() + r0.size());
  EXPECT_EQ(fpk::thermo_csv_prefix_through_step(path, 19), h.size() + r0.size() + r10.size());
  EXPECT_EQ(fpk::thermo_csv_prefix_through_step(path, 500), h.size() + r0.size() + r10.size() + r20.size());
  EXPECT_EQ(fpk::read_thermo_csv(path).size(), 3u);
  write_file(path, h);
  EXPECT_EQ(fpk::thermo_csv_prefix_through_step(path, 5), h.size());
  std::filesystem::remove(path);
  EXPECT_EQ(fpk::thermo_csv_prefix_through_step(path, 5), 0u);
}

TEST(ThermoCsv, ForeignFileIsNeitherReadNorCut) {
  const std::string path = temp_path("foreign");
  write_file(path, "a,b,c\n1,2,3\n");
  EXPECT_THROW(fpk::thermo_csv_prefix_through_step(path, 5), fpk::Error);
  EXPECT_THROW(fpk::read_thermo_csv(path), fpk::Error);
  std::filesystem::remove(path);
  EXPECT_THROW(fpk::read_thermo_csv(path), fpk::IoError);
}

TEST(ThermoCsv, MalformedRowNamesTheLine) {
  const std::string path = temp_path("bad");
  write_file(path, fpk::thermo_csv_header(fpk::reduced_units()) + fpk::format_thermo_row(row(0)) + "10,1,2\n");
  try {
    fpk::read_thermo_csv(path);
    ADD_FAILURE() << "no error";
  } catch (const fpk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// Scenes with cubes add <P2> as a 12th column (nan in rows between its steps); files of either width read
// back and are cut for a resume by the columns their own header names.
TEST(ThermoCsv, OrderColumnOfScenesWithCubes) {
  const std::string h = fpk::thermo_csv_header(fpk::reduced_units(), true);
  EXPECT_NE(h.find(",eta [1/t],P2_cubes [1]\n"), std::string::npos) << h;
  fpk::ThermoRow with = row(10), between = row(20);
  with.has_p2 = between.has_p2 = true;
  with.p2 = 0.8125;
  between.p2 = std::nan("");
  const std::string r10 = fpk::format_thermo_row(with), r20 = fpk::format_thermo_row(between);
  EXPECT_EQ(std::count(r10.begin(), r10.end(), ','), 11);
  EXPECT_EQ(r20.substr(r20.size() - 5), ",nan\n");
  const std::string path = temp_path("order");
  write_file(path, h + r10 + r20);
  const std::vector<fpk::ThermoRow> rows = fpk::read_thermo_csv(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[0].has_p2);
  EXPECT_EQ(rows[0].p2, 0.8125);
  EXPECT_TRUE(std::isnan(rows[1].p2));
  EXPECT_EQ(fpk::thermo_csv_prefix_through_step(path, 15), h.size() + r10.size());
  // An 11-column row under a 12-column header (or the reverse) is malformed.
  write_file(path, h + fpk::format_thermo_row(row(0)));
  EXPECT_THROW(fpk::read_thermo_csv(path), fpk::Error);
  write_file(path, fpk::thermo_csv_header(fpk::reduced_units()) + r10);
  EXPECT_THROW(fpk::read_thermo_csv(path), fpk::Error);
  // A 13th column is not ours.
  write_file(path, h.substr(0, h.size() - 1) + ",extra\n");
  EXPECT_THROW(fpk::read_thermo_csv(path), fpk::Error);
  std::filesystem::remove(path);
}

}  // namespace
