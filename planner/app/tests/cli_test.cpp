// Runs the orchard-planner executable on generated files.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/map_server_io.hpp"
#include "common/path_csv.hpp"
#include "planner/io/field_io.hpp"
#include "planner/core/synthetic_vineyard.hpp"
#include "tests/support/child.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::planner::app {
namespace {

namespace fs = std::filesystem;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto v = make_paper_30x30_vineyard();
    common::write_map_server((dir_ / "grid.yaml").string(), v.grid);
    io::write_field_yaml((dir_ / "field.yaml").string(), v.rows);
  }
  int run(const std::string& args, std::string* output = nullptr) {
    const std::string log = (dir_ / "out.txt").string();
    const std::string cmd = std::string(ORCHARD_BINARY_DIR) + "/planner/app/orchard-planner " + args + " > " + log + " 2>&1";
    const int rc = std::system(cmd.c_str());
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    if (output) *output = ss.str();
    return WEXITSTATUS(rc);
  }
  std::string p(const std::string& name) const { return (dir_ / name).string(); }
  const test_support::TestDir test_dir_;  ///< this test's own folder (tests run in parallel)
  const fs::path dir_ = test_dir_.path();
};

TEST_F(Cli, HelpListsCommands) {
  std::string out;
  EXPECT_EQ(run("--help", &out), 0);
  for (const char* c : {"plan", "goal", "rows", "serve"}) EXPECT_NE(out.find(c), std::string::npos) << c;
}

TEST_F(Cli, PlanWritesCsvGeoJsonPngAndSummary) {
  std::string out;
  ASSERT_EQ(run("plan --map " + p("grid.yaml") + " --field " + p("field.yaml") + " --start 1.5,1.5,0 --out " + p("out"), &out), 0) << out;
  EXPECT_NE(out.find("lanes_covered: 10"), std::string::npos) << out;
  EXPECT_NE(out.find("max_abs_curvature_radpm"), std::string::npos);
  EXPECT_NE(out.find("planning_time_s"), std::string::npos);
  for (const char* f : {"out/path.csv", "out/path.geojson", "out/plan.png"}) EXPECT_TRUE(fs::exists(p(f))) << f;
  const common::Path path = common::read_path_csv(p("out/path.csv"));
  EXPECT_GT(path.size(), 1000u);
  // Rows detected from the grid when no field is given; the plain comb mode.
  ASSERT_EQ(run("plan --map " + p("grid.yaml") + " --start 1.5,1.5,0 --comb --out " + p("comb"), &out), 0) << out;
  EXPECT_NE(out.find("turns: sharp"), std::string::npos) << out;
}

TEST_F(Cli, BadInputsFailClearlyWithoutOutputs) {
  std::string out;
  EXPECT_NE(run("plan --map " + p("grid.yaml") + " --field " + p("field.yaml") + " --start 3.5,10.5,0 --out " + p("o1"), &out), 0);
  EXPECT_NE(out.find("inside an obstacle"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(p("o1/path.csv")));
  EXPECT_NE(run("plan --map " + p("grid.yaml") + " --field " + p("field.yaml") + " --start 1,2 --out " + p("o2"), &out), 0);
  EXPECT_NE(out.find("--start"), std::string::npos) << out;
  { std::ofstream(p("grid.pgm"), std::ios::trunc) << "P5\n30 30\n255\nshort"; }
  EXPECT_NE(run("plan --map " + p("grid.yaml") + " --field " + p("field.yaml") + " --start 1.5,1.5,0 --out " + p("o3"), &out), 0);
  EXPECT_NE(out.find("grid.pgm"), std::string::npos) << out;
  EXPECT_NE(out.find("truncated"), std::string::npos) << out;
  { std::ofstream(p("f2.yaml")) << "rows:\n  - points: [{x: 1, y: 2}, {x: 1, y: 3}]\n  - points: [{x: 1}]\n"; }
  common::write_map_server(p("grid.yaml"), make_paper_30x30_vineyard().grid);
  EXPECT_NE(run("plan --map " + p("grid.yaml") + " --field " + p("f2.yaml") + " --start 1.5,1.5,0 --out " + p("o4"), &out), 0);
  EXPECT_NE(out.find("f2.yaml:3"), std::string::npos) << out;
}

TEST_F(Cli, GoalAndRows) {
  std::string out;
  ASSERT_EQ(run("goal --map " + p("grid.yaml") + " --start 1.5,1.5,0 --goal 29,28,1.57 --out " + p("g"), &out), 0) << out;
  EXPECT_TRUE(fs::exists(p("g/path.csv")));
  EXPECT_NE(run("goal --map " + p("grid.yaml") + " --start 1.5,1.5,0 --goal 3.5,10.5,0 --out " + p("g2"), &out), 0);
  EXPECT_NE(out.find("goal"), std::string::npos) << out;
  ASSERT_EQ(run("rows --map " + p("grid.yaml") + " --out " + p("rows.yaml"), &out), 0) << out;
  EXPECT_EQ(io::read_field_yaml(p("rows.yaml")).rows.size(), 9u);
}

TEST_F(Cli, ServeStopsCleanlyOnSigterm) {
  // SIGTERM once the server says it serves: sent earlier (a fixed 1 s under a loaded machine
  // did), it lands before main installs the handler and the default action kills the process,
  // which is not what this test is about.
  const std::string log = p("serve.txt");
  test_support::Child serve({std::string(ORCHARD_BINARY_DIR) + "/planner/app/orchard-planner", "serve",
                             "--map", p("grid.yaml"), "--field", p("field.yaml"), "--lcm-url",
                             "udpm://239.255.76.67:7796?ttl=0"},
                            log);
  ASSERT_TRUE(serve.started());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (test_support::read_text(log).find("serving on") == std::string::npos && serve.running() &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_NE(test_support::read_text(log).find("serving on"), std::string::npos) << test_support::read_text(log);
  EXPECT_EQ(serve.stop(std::chrono::seconds(10), SIGTERM), 0) << test_support::read_text(log);
  EXPECT_NE(test_support::read_text(log).find("stopped"), std::string::npos) << test_support::read_text(log);
}

TEST_F(Cli, SynthThenTwoLaneUTurnForTable2) {
  std::string out;
  ASSERT_EQ(run("synth --rows 3 --spacing 3 --row-length 30 --out " + p("t2"), &out), 0) << out;
  const auto at = out.find("start_first_inner_lane: ");
  ASSERT_NE(at, std::string::npos) << out;
  const std::string start = out.substr(at + 24, out.find('\n', at) - at - 24);
  ASSERT_EQ(run("plan --map " + p("t2/grid.yaml") + " --field " + p("t2/field.yaml") + " --start " + start +
                " --first-lane 1 --last-lane 2 --out " + p("t2/plan"), &out), 0) << out;
  EXPECT_NE(out.find("lanes_covered: 2"), std::string::npos) << out;
  EXPECT_NE(out.find("turns: u_turn"), std::string::npos) << out;
  const common::Path path = common::read_path_csv(p("t2/plan/path.csv"));
  int turns = 0;
  for (const auto& span : path.segments()) turns += span.kind == common::SegmentKind::kHeadlandTurn;
  EXPECT_EQ(turns, 1);
  EXPECT_EQ(path[0].kind, common::SegmentKind::kRow);  // starts on the lane: no transit
  EXPECT_EQ(path.segments().size(), 3u);                // row, headland turn, row
  EXPECT_NEAR(path.length_m(), 2 * 31.6 + 3.0 + 2.0, 4.0);
}

}  // namespace
}  // namespace orchard::planner::app
