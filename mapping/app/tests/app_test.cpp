// orchard-mapper end to end on the real recordings and on bad input (separate processes).
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <signal.h>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <set>
#include <thread>
#include "tests/support/test_dir.hpp"

namespace {

namespace fs = std::filesystem;
const std::string kMapper = std::string(ORCHARD_BINARY_DIR) + "/mapping/app/orchard-mapper";
const std::string kData = std::string(ORCHARD_TEST_DATA_DIR) + "/lidar/";

struct RunResult {
  int code = -1;
  std::string output;
};

RunResult run(const std::string& args) {
  RunResult r;
  const std::string cmd = kMapper + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = p ? pclose(p) : -1;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string slurp(const fs::path& p);

fs::path fresh(const orchard::test_support::TestDir& dir, const std::string& name) { return dir / name; }

/// The KITTI car for the mapper: HDL-64E at 1,800 columns, its LiDAR (and the grid's sensor
/// height) 1.73 m up; "-c CONFIG --robot ROBOT" of files written in `dir`.
std::string kitti_car_args(const orchard::test_support::TestDir& dir) {
  const fs::path cfg = dir / "kitti.yaml";
  std::ofstream(cfg) << "sensor:\n  model: kitti-hdl64e\n  columns: 1800\n"
                        "grid:\n  sensor_height_m: 1.73\n";
  const fs::path robot = dir / "kitti_robot.yaml";
  std::ofstream(robot) << "frames:\n  T_base_lidar:\n    xyz_m: [0, 0, 1.73]\n";
  return "-c " + cfg.string() + " --robot " + robot.string();
}

nlohmann::json summary(const fs::path& out) {
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

TEST(OrchardMapper, HelpListsTheInputs) {
  const RunResult r = run("map --help");
  EXPECT_EQ(r.code, 0);
  for (const char* opt : {"--kitti", "--pcap", "--meta", "--lcm-log", "--pcd", "--out"}) {
    EXPECT_NE(r.output.find(opt), std::string::npos) << opt;
  }
}

TEST(OrchardMapper, MapsTheRealOusterFrame) {
  const orchard::test_support::TestDir test_dir;
  if (!fs::exists(kData + "ouster")) GTEST_SKIP() << "no Ouster captures";
  const fs::path out = fresh(test_dir, "ouster");
  const RunResult r = run("map --pcap " + kData + "ouster/OS-1-64_1024x10_fw20.pcap --meta " + kData +
                    "ouster/OS-1-64_sensor_config_reduced.json --out " + out.string() + " -q");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = summary(out);
  EXPECT_EQ(s["frames"], 1);
  EXPECT_EQ(s["frames_incomplete"], 0);
  for (const char* f : {"map.pcd", "trajectory_kitti.txt", "trajectory_tum.txt", "grid.yaml",
                        "grid.pgm", "grid.gridmap", "summary.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  fs::remove_all(out);
}

TEST(OrchardMapper, MapsKittiFramesAndWritesEveryProduct) {
  const orchard::test_support::TestDir test_dir;
  if (!fs::exists(kData + "kitti00/000000.bin")) GTEST_SKIP() << "no KITTI frames";
  const fs::path out = fresh(test_dir, "kitti");
  const fs::path site = test_dir / "site.yaml";  // the outputs name this datum
  std::ofstream(site) << "datum: {latitude_deg: 48.1, longitude_deg: 11.5, height_m: 520.25}\n";
  const RunResult r = run(kitti_car_args(test_dir) + " --site " +
                          site.string() + " map --kitti " + kData + "kitti00 --out " +
                          out.string() + " -q");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = summary(out);
  EXPECT_EQ(s["frames"], 6);
  EXPECT_EQ(s["datum"]["latitude_deg"].get<double>(), 48.1);
  EXPECT_EQ(s["datum"]["height_m"].get<double>(), 520.25);
  EXPECT_EQ(s["datum"]["source"], "site.yaml");  // KITTI frames carry no datum
  const std::string line = "datum latitude_deg=48.100000000 longitude_deg=11.500000000 height_m=520.2500";
  EXPECT_NE(slurp(out / "map.pcd").find("\n# " + line + "\n"), std::string::npos);
  EXPECT_EQ(slurp(out / "trajectory_tum.txt").rfind("# " + line + "\n", 0), 0u);
  EXPECT_EQ(slurp(out / "trajectory_kitti.txt.datum"), line + "\n");
  EXPECT_NE(slurp(out / "grid.yaml").find("datum: {latitude_deg: 48.1, longitude_deg: 11.5, "
                                          "height_m: 520.25}"), std::string::npos);
  EXPECT_GT(s["keyframes"].get<int>(), 0);
  EXPECT_GT(s["frame_time_ms"]["p50"].get<double>(), 0.0);
  EXPECT_GT(s["map_points"].get<long>(), 1000);
  std::ifstream k(out / "trajectory_kitti.txt");
  int lines = 0;
  for (std::string l; std::getline(k, l);) ++lines;
  EXPECT_EQ(lines, s["frames_processed"].get<int>());
  EXPECT_GT(s["grid"]["obstacle_points"].get<long>(), 0);
  fs::remove_all(out);
}

// The offline run is the same whether the back end runs on its own thread or inline: each
// keyframe's result is applied at the same frame (summary.json's timings differ, not poses).
TEST(OrchardMapper, ThreadedBackEndWritesTheSameTrajectoryAsInline) {
  const orchard::test_support::TestDir test_dir;
  if (!fs::exists(kData + "kitti00/000000.bin")) GTEST_SKIP() << "no KITTI frames";
  const fs::path cfg = test_dir / "kitti.yaml";
  std::ofstream(cfg) << "sensor:\n  model: kitti-hdl64e\n  columns: 1800\n"
                        "slam:\n  mapping:\n    keyframe_distance_m: 0.3\n";
  std::string trajectories[2];
  for (int threaded = 0; threaded < 2; ++threaded) {
    const fs::path out = fresh(test_dir, threaded ? "threaded" : "inline");
    const RunResult r = run("-c " + cfg.string() + " --set slam.backend.threaded=" +
                            (threaded ? "true" : "false") + " map --kitti " + kData +
                            "kitti00 --out " + out.string() + " -q");
    ASSERT_EQ(r.code, 0) << r.output;
    const auto s = summary(out);
    EXPECT_EQ(s["backend"]["threaded"].get<bool>(), threaded == 1);
    EXPECT_GT(s["keyframes"].get<int>(), 1);
    trajectories[threaded] = slurp(out / "trajectory_kitti.txt");
  }
  EXPECT_FALSE(trajectories[0].empty());
  EXPECT_EQ(trajectories[0], trajectories[1]);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::set<std::string> listing(const fs::path& d) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(d)) names.insert(fs::relative(e.path(), d).string());
  return names;
}

// The probe: a SIGKILLed mapper left a folder mixing two runs. Run A completes; run B
// (other frames) is killed at increasing moments; after every kill the folder is exactly A's,
// and once B completes it is exactly B's.
TEST(OrchardMapper, AKilledRunNeverLeavesAFolderMixingTwoRuns) {
  const orchard::test_support::TestDir test_dir;
  if (!fs::exists(kData + "kitti00/000000.bin")) GTEST_SKIP() << "no KITTI frames";
  const fs::path out = fresh(test_dir, "killed");
  const std::string args = kitti_car_args(test_dir) + " map --kitti " + kData + "kitti00 --out " +
                           out.string() + " -q --max-frames ";
  ASSERT_EQ(run(args + "3").code, 0);
  const std::string summary_a = slurp(out / "summary.json");
  const std::string trajectory_a = slurp(out / "trajectory_kitti.txt");
  const std::set<std::string> files_a = listing(out);
  bool b_finished = false;
  for (int delay_ms = 20; !b_finished && delay_ms < 20000; delay_ms = delay_ms * 3 / 2) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::execl("/bin/sh", "sh", "-c", ("exec " + kMapper + " " + args + "6 >/dev/null 2>&1").c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    b_finished = WIFEXITED(status);
    if (b_finished) break;
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(slurp(out / "summary.json"), summary_a) << "after a kill at " << delay_ms << " ms";
    EXPECT_EQ(slurp(out / "trajectory_kitti.txt"), trajectory_a) << delay_ms << " ms";
    EXPECT_EQ(listing(out), files_a) << delay_ms << " ms";
  }
  ASSERT_TRUE(b_finished);
  const auto s = summary(out);
  EXPECT_EQ(s["frames"], 6);
  std::ifstream k(out / "trajectory_kitti.txt");
  int lines = 0;
  for (std::string l; std::getline(k, l);) ++lines;
  EXPECT_EQ(lines, s["frames_processed"].get<int>());
  EXPECT_EQ(s["outputs"]["map"], (out / "map.pcd").string());  // final names, not .partial
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  fs::remove_all(out);
}

TEST(OrchardMapper, TruncatedPcapStillMapsThePartialFrame) {
  const orchard::test_support::TestDir test_dir;
  if (!fs::exists(kData + "ouster")) GTEST_SKIP() << "no Ouster captures";
  const fs::path cut = test_dir / "cut.pcap";
  {
    std::ifstream in(kData + "ouster/OS-1-64_1024x10_fw20.pcap", std::ios::binary);
    std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(cut, std::ios::binary) << all.substr(0, all.size() * 2 / 3);
  }
  const fs::path out = fresh(test_dir, "cut");
  const RunResult r = run("map --pcap " + cut.string() + " --meta " + kData +
                    "ouster/OS-1-64_sensor_config_reduced.json --out " + out.string() + " -q");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
  EXPECT_EQ(summary(out)["frames_incomplete"], 1);
  fs::remove_all(out);
}

TEST(OrchardMapper, BadInputsAreClearErrors) {
  const orchard::test_support::TestDir test_dir;
  const fs::path out = fresh(test_dir, "bad");
  if (fs::exists(kData + "ouster")) {
    const RunResult mismatch = run("map --pcap " + kData + "ouster/OS-1-64_1024x10_fw20.pcap --meta " +
                             kData + "ouster/OS-1-32-G_v2.1.1_1024x10.json --out " + out.string());
    EXPECT_EQ(mismatch.code, 1);
    EXPECT_NE(mismatch.output.find("does not match"), std::string::npos) << mismatch.output;
  }
  const fs::path log = test_dir / "nolidar.lcmlog";
  {
    lcm::LogFile f(log.string(), "w");
    std::vector<std::uint8_t> data(8, 0);
    lcm::LogEvent ev{};
    ev.channel = "GNSS_FIX";
    ev.datalen = 8;
    ev.data = data.data();
    f.writeEvent(&ev);
  }
  const RunResult nolidar = run("map --lcm-log " + log.string() + " --out " + out.string());
  EXPECT_EQ(nolidar.code, 1);
  EXPECT_NE(nolidar.output.find("no LIDAR_POINTS"), std::string::npos) << nolidar.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  const RunResult none = run("map --out " + out.string());
  EXPECT_NE(none.code, 0);
  fs::remove(log);
  fs::remove_all(out);
}

TEST(OrchardMapper, NothingToMapIsAnErrorWithoutEmptyProducts) {
  // Frames of NaN/Inf points only, and one with too few points: every frame is dropped and
  // counted, and no empty map or trajectory is written.
  const orchard::test_support::TestDir test_dir;
  const fs::path in = fresh(test_dir, "nan_frames");
  const fs::path out = fresh(test_dir, "nan_frames_out");
  fs::create_directories(in / "velodyne");
  for (int k = 0; k < 3; ++k) {
    std::vector<float> xyzi;
    for (int i = 0; i < 2000; ++i) {
      const float bad = (i % 2) ? std::numeric_limits<float>::quiet_NaN()
                                : std::numeric_limits<float>::infinity();
      xyzi.insert(xyzi.end(), {bad, 1.0f, bad, 0.5f});
    }
    if (k == 2) xyzi.assign({5.0f, 0.0f, 0.0f, 0.5f, 0.0f, 5.0f, 0.0f, 0.5f});
    char name[32];
    std::snprintf(name, sizeof name, "%06d.bin", k);
    std::ofstream(in / "velodyne" / name, std::ios::binary)
        .write(reinterpret_cast<const char*>(xyzi.data()),
               static_cast<std::streamsize>(xyzi.size() * sizeof(float)));
  }
  const RunResult r = run("map --kitti " + in.string() + " --out " + out.string() + " -q");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("nothing to map: 3 frames read"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("filter:empty_after_filtering=2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("slam:too_few_points=1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("4000 non-finite points dropped"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "map.pcd"));
  EXPECT_FALSE(fs::exists(out / "trajectory_tum.txt"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  fs::remove_all(in);
  fs::remove_all(out);
}

}  // namespace
