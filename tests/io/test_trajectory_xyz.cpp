// Extended-XYZ trajectories: what OVITO needs in each frame, a round trip
// through the reader, and the prefix a resumed run keeps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/trajectory_xyz.h"
#include "math/error.h"
#include "support/test_scenes.h"

namespace {

std::string temp_path(const std::string& tag) {
  // The pid keeps concurrent test runs from different build trees apart.
  return (std::filesystem::temp_directory_path() / ("fpk_xyz_" + tag + "_" + std::to_string(::getpid()) + ".xyz"))
      .string();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

TEST(TrajectoryXyz, BodyFrameHasOvitoHeaderAndScalarLast) {
  auto sim = fpk::test::make_sim(fpk::test::kCubesNpt, "cubes");
  const fpk::System& s = sim->system();
  const std::string f = fpk::format_body_frame(s, fpk::template_species(s), 0.0);
  const std::vector<std::string> lines = lines_of(f);
  ASSERT_EQ(lines.size(), s.bodies.size() + 2);
  EXPECT_EQ(lines[0], std::to_string(s.bodies.size()));
  EXPECT_NE(lines[1].find("Properties=species:S:1:pos:R:3:orientation:R:4:template:I:1 "), std::string::npos);
  EXPECT_NE(lines[1].find("Lattice=\""), std::string::npos);
  EXPECT_NE(lines[1].find("Step=0 "), std::string::npos);
  EXPECT_NE(lines[1].find("pbc=\"T T T\""), std::string::npos);
  // OVITO's Orientation is (X, Y, Z, W): the scalar part is the 4th orientation column.
  std::istringstream row(lines[2]);
  std::string species;
  double x, y, z, qx, qy, qz, qw;
  int templ;
  row >> species >> x >> y >> z >> qx >> qy >> qz >> qw >> templ;
  ASSERT_TRUE(row);
  const fpk::Body& b = s.bodies[0];
  EXPECT_NEAR(qw, b.q.w, 1e-9);
  EXPECT_NEAR(qx, b.q.x, 1e-9);
  EXPECT_NEAR(qz, b.q.z, 1e-9);
  EXPECT_EQ(species, "cube26");
  EXPECT_EQ(templ, 0);
}

TEST(TrajectoryXyz, FramesReadBack) {
  auto sim = fpk::test::make_sim(fpk::test::kCubeSphereNpt, "mix");
  const std::vector<std::string> species = fpk::template_species(sim->system());
  std::string text;
  std::vector<fpk::System> states;
  for (int k = 0; k < 3; ++k) {
    if (k > 0) sim->run(5);
    states.push_back(sim->system());
    text += fpk::format_body_frame(sim->system(), species, sim->observables().time);
  }
  const std::string path = temp_path("readback");
  write_file(path, text);
  const std::vector<fpk::XyzFrame> frames = fpk::read_xyz_frames(path);
  std::filesystem::remove(path);
  ASSERT_EQ(frames.size(), 3u);
  for (size_t k = 0; k < frames.size(); ++k) {
    const fpk::XyzFrame& f = frames[k];
    const fpk::System& s = states[k];
    EXPECT_EQ(f.step, s.step);
    EXPECT_NEAR(f.box, s.box, 1e-9 * s.box);
    EXPECT_NEAR(f.time, static_cast<double>(s.step) * sim->params().dt, 1e-12);
    ASSERT_EQ(f.size(), s.bodies.size());
    ASSERT_EQ(f.orientation.size(), s.bodies.size());
    ASSERT_EQ(f.templ.size(), s.bodies.size());
    for (size_t i = 0; i < s.bodies.size(); ++i) {
      const fpk::Body& b = s.bodies[i];
      EXPECT_EQ(f.species[i], species[b.templ]);
      EXPECT_EQ(f.templ[i], b.templ);
      EXPECT_NEAR(f.pos[i].x, b.R.x, 1e-8 * s.box);
      EXPECT_NEAR(f.pos[i].y, b.R.y, 1e-8 * s.box);
      EXPECT_NEAR(f.pos[i].z, b.R.z, 1e-8 * s.box);
      EXPECT_NEAR(f.orientation[i].w, b.q.w, 1e-9);
      EXPECT_NEAR(f.orientation[i].x, b.q.x, 1e-9);
      EXPECT_NEAR(f.orientation[i].y, b.q.y, 1e-9);
      EXPECT_NEAR(f.orientation[i].z, b.q.z, 1e-9);
    }
  }
  const std::vector<std::string>& sp = frames[0].species;
  EXPECT_NE(std::find(sp.begin(), sp.end(), "cube26"), sp.end());
  EXPECT_NE(std::find(sp.begin(), sp.end(), "sphere"), sp.end());
}

TEST(TrajectoryXyz, SphereFrameKeepsBodiesWhole) {
  auto sim = fpk::test::make_sim(fpk::test::kCubesNpt, "cubes");
  sim->run(3);
  const fpk::System& s = sim->system();
  std::vector<double> radius;
  for (size_t t = 0; t < s.types.size(); ++t) radius.push_back(0.5 * sim->bh_diameter_of(static_cast<int>(t)));
  const std::string path = temp_path("spheres");
  write_file(path, fpk::format_sphere_frame(s, radius, 0.0));
  const std::vector<fpk::XyzFrame> frames = fpk::read_xyz_frames(path);
  std::filesystem::remove(path);
  ASSERT_EQ(frames.size(), 1u);
  const fpk::XyzFrame& f = frames[0];
  ASSERT_EQ(f.size(), s.sphere_count());
  ASSERT_EQ(f.body.size(), s.sphere_count());
  ASSERT_EQ(f.radius.size(), s.sphere_count());
  size_t j = 0;
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    const fpk::BodyTemplate& t = s.templates[s.bodies[i].templ];
    for (size_t k = 0; k < t.positions.size(); ++k, ++j) {
      EXPECT_EQ(f.body[j], static_cast<int>(i));
      EXPECT_EQ(f.species[j], "s");
      EXPECT_NEAR(f.radius[j], radius[0], 1e-9);
      // Unwrapped: each sphere sits at its template distance from the body centre.
      EXPECT_NEAR(norm(f.pos[j] - s.bodies[i].R), norm(t.positions[k]), 1e-7);
    }
  }
}

TEST(TrajectoryXyz, PrefixKeepsWholeFramesUpToStep) {
  auto sim = fpk::test::make_sim(fpk::test::kCubesNpt, "cubes");
  const std::vector<std::string> species = fpk::template_species(sim->system());
  std::vector<std::string> frames;
  for (int k = 0; k < 3; ++k) {
    if (k > 0) sim->run(10);
    frames.push_back(fpk::format_body_frame(sim->system(), species, 0.0));
  }
  const std::string path = temp_path("prefix");
  // A run killed in the middle of a frame leaves half of it behind.
  write_file(path, frames[0] + frames[1] + frames[2] + frames[2].substr(0, frames[2].size() / 2));
  EXPECT_EQ(fpk::xyz_prefix_through_step(path, 0), frames[0].size());
  EXPECT_EQ(fpk::xyz_prefix_through_step(path, 15), frames[0].size() + frames[1].size());
  EXPECT_EQ(fpk::xyz_prefix_through_step(path, 20), frames[0].size() + frames[1].size() + frames[2].size());
  EXPECT_EQ(fpk::xyz_prefix_through_step(path, 1000), frames[0].size() + frames[1].size() + frames[2].size());
  EXPECT_EQ(fpk::read_xyz_frames(path).size(), 3u);
  std::filesystem::remove(path);
  EXPECT_EQ(fpk::xyz_prefix_through_step(path, 10), 0u);  // missing file
}

TEST(TrajectoryXyz, LengthFactorScalesBoxAndPositionsOnly) {
  auto sim = fpk::test::make_sim(fpk::test::kCubesNpt, "cubes");
  const fpk::System& s = sim->system();
  const std::string path = temp_path("scaled");
  write_file(path, fpk::format_body_frame(s, fpk::template_species(s), 3.0, 1.5));
  const std::vector<fpk::XyzFrame> frames = fpk::read_xyz_frames(path);
  std::filesystem::remove(path);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_NEAR(frames[0].box, 1.5 * s.box, 1e-8 * s.box);
  EXPECT_DOUBLE_EQ(frames[0].time, 3.0);
  EXPECT_NEAR(frames[0].pos[4].y, 1.5 * s.bodies[4].R.y, 1e-8 * s.box);
  EXPECT_NEAR(frames[0].orientation[4].w, s.bodies[4].q.w, 1e-9);
}

TEST(TrajectoryXyz, UnknownColumnsAreSkipped) {
  const std::string path = temp_path("extra");
  write_file(path,
             "2\nLattice=\"5 0 0 0 5 0 0 0 5\" Properties=species:S:1:velo:R:3:pos:R:3 Step=7 Time=0.5\n"
             "A 9 9 9 1 2 3\nB 9 9 9 4 5 6\n");
  const std::vector<fpk::XyzFrame> frames = fpk::read_xyz_frames(path);
  std::filesystem::remove(path);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].step, 7u);
  EXPECT_DOUBLE_EQ(frames[0].time, 0.5);
  EXPECT_DOUBLE_EQ(frames[0].box, 5.0);
  ASSERT_EQ(frames[0].size(), 2u);
  EXPECT_EQ(frames[0].species[1], "B");
  EXPECT_DOUBLE_EQ(frames[0].pos[1].z, 6.0);
  EXPECT_TRUE(frames[0].orientation.empty());
}

TEST(TrajectoryXyz, MalformedRowNamesTheLine) {
  const std::string path = temp_path("bad");
  write_file(path, "2\nProperties=species:S:1:pos:R:3 Step=0\nA 1 2 3\nB 1 2\n");
  try {
    fpk::read_xyz_frames(path);
    ADD_FAILURE() << "no error";
  } catch (const fpk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 4"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(fpk::read_xyz_frames(path), fpk::IoError);
}

TEST(TrajectoryXyz, SpeciesAreUniquePerTemplate) {
  fpk::System s;
  fpk::BodyTemplate a, b;
  a.name = "cube26";
  b.name = "cube26";
  s.templates = {a, b};
  const std::vector<std::string> sp = fpk::template_species(s);
  ASSERT_EQ(sp.size(), 2u);
  EXPECT_EQ(sp[0], "cube26");
  EXPECT_NE(sp[1], sp[0]);
}

}  // namespace
