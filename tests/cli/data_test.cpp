// `gfxlab render --data FILE` (issue 31): module 10 writes its run's trajectory, module 08 its pose
// track, as CSV or JSON, so a student checks a simulation in their own tools; the numbers are the
// run's own (the last row is the state the picture shows), and a module with no data says so.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/build_paths.h"
#include "support/gfxlab_command.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::gfxlab;
using testing::show;

fs::path data_dir() {
  const fs::path dir = fs::path(testing::test_tmp()) / "cli" / "data";
  fs::create_directories(dir);
  return dir;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// The damped oscillator's trajectory to t = 2 s: a header, one row a particle a sample, time rising
// to the run's end, every number finite, and the energy falling (the damping takes it out).
TEST(CliData, ParticlesWriteTheirTrajectoryAsCsv) {
  const fs::path csv = data_dir() / "oscillator.csv";
  const auto r = gfxlab({"render", "10", "data/scenes/10_particles/damped_oscillator.json", "--set", "time=2",
                         "--out", (data_dir() / "oscillator.png").string(), "--data", csv.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_TRUE(contains(r.out, "rows (trajectory of")) << r.out;
  const auto rows = read_csv(csv);
  ASSERT_GT(rows.size(), 10u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"t", "step", "particle", "x", "y", "z", "vx", "vy", "vz", "energy"}));
  double last_t = -1, first_energy = 0, last_energy = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 10u) << "row " << i;
    for (const std::string& cell : rows[i]) EXPECT_TRUE(std::isfinite(std::stod(cell))) << "row " << i;
    const double t = std::stod(rows[i][0]);
    EXPECT_GE(t, last_t) << "row " << i;
    last_t = t;
    (i == 1 ? first_energy : last_energy) = std::stod(rows[i][9]);
  }
  EXPECT_NEAR(last_t, 2.0, 1e-6) << "the run's end (steps times h)";
  EXPECT_LT(last_energy, first_energy) << "damping";
}

// The robot arm's pose track as JSON: every node at every sample of the clip, unit rotations.
TEST(CliData, KeyframingWritesItsPoseTrackAsJsonAndAModuleWithoutDataSaysSo) {
  const fs::path json_file = data_dir() / "robot_arm.json";
  const auto r = gfxlab({"render", "08", "data/scenes/08_keyframing/robot_arm.json", "--out",
                         (data_dir() / "robot_arm.png").string(), "--data", json_file.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  std::ifstream in(json_file);
  const nlohmann::json table = nlohmann::json::parse(in);
  EXPECT_EQ(table["columns"][1], "node");
  const std::size_t nodes = 6;
  ASSERT_EQ(table["rows"].size() % nodes, 0u);
  EXPECT_EQ(table["rows"].size() / nodes, 241u) << "0 to 4 s at a 60th of a second";
  for (const nlohmann::json& row : table["rows"]) {
    const double qx = row[5], qy = row[6], qz = row[7], qw = row[8];
    EXPECT_NEAR(qx * qx + qy * qy + qz * qz + qw * qw, 1.0, 1e-5) << row.dump();
  }
  EXPECT_EQ(table["rows"].back()[1], "finger_b");
  EXPECT_DOUBLE_EQ(table["rows"].back()[0].get<double>(), 4.0);

  const auto none = gfxlab({"render", "05", "--out", (data_dir() / "shading.png").string(), "--data",
                            (data_dir() / "shading.csv").string()});
  EXPECT_EQ(none.exit_code, 2) << show(none);
  EXPECT_TRUE(contains(none.err, "--data: module 05 writes no data")) << none.err;
}

}  // namespace
}  // namespace gfxlab
