// orchard-controller's bring-up checks as a field engineer runs them, against the simulator's
// pseudo-terminal receiver and unix-CAN chassis (World, as in controller_e2e_test), and a real
// receiver capture replayed through orchard-sim's pty at its recorded pace: check-gnss counts
// exactly what parsing the capture file directly counts.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "firmware_host/drivers/nmea_parser.hpp"
#include "tests/controller/chassis_double.hpp"
#include "tests/support/child.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::testing {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;


/// Runs orchard-controller with `args`; its exit code, its output in `out`.
int run_controller(const std::vector<std::string>& args, const test_support::TestDir& dir,
                   const std::string& name, std::string& out, std::chrono::milliseconds timeout) {
  std::vector<std::string> argv{ORCHARD_CONTROLLER_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  test_support::Child child(argv, dir.file(name + ".log"));
  EXPECT_TRUE(child.started());
  const int rc = child.wait(timeout);
  out = test_support::read_text(dir.file(name + ".log"));
  return rc;
}

/// "  GGA: 12 (" lines of a check-gnss report: type -> count.
std::map<std::string, int64_t> decoded_counts(const std::string& report) {
  std::map<std::string, int64_t> out;
  const std::regex line(R"(\n  ([A-Z]{3}): (\d+) \([0-9.]+ Hz)");
  for (auto it = std::sregex_iterator(report.begin(), report.end(), line); it != std::sregex_iterator(); ++it) {
    out[(*it)[1]] = std::stoll((*it)[2]);
  }
  return out;
}

const std::string kConfig = std::string(ORCHARD_SOURCE_DIR) + "/config/controller.yaml";

TEST(BringupChecks, CheckGnssOnTheSimulatorsReceiverWouldRun) {
  const test_support::TestDir dir;
  World world(world_config(dir));
  std::string out;
  const int rc = run_controller({"check-gnss", "-c", kConfig, "--device", world.gnss_device(),
                                 "--seconds", "2"}, dir, "check_gnss", out, 20s);
  EXPECT_EQ(rc, 0) << out;
  const auto counts = decoded_counts(out);
  ASSERT_TRUE(counts.count("GGA")) << out;
  EXPECT_GE(counts.at("GGA"), 10) << out;  // the simulated receiver runs at 10 Hz or more
  EXPECT_NE(out.find("verdict: the controller would run"), std::string::npos) << out;
  EXPECT_NE(out.find("fix quality: 4="), std::string::npos) << out;
}

TEST(BringupChecks, CheckCanSeesTheChassisFeedbackAndSendsNothing) {
  const test_support::TestDir dir;
  World world(world_config(dir));
  std::string out;
  const int rc = run_controller({"check-can", "-c", kConfig, "--can", "unix:" + world.bus_path(),
                                 "--seconds", "2"}, dir, "check_can", out, 20s);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("0x211: "), std::string::npos) << out;
  EXPECT_NE(out.find("0x221: "), std::string::npos) << out;
  EXPECT_NE(out.find(" 0 sent"), std::string::npos) << out;
  EXPECT_FALSE(world.command_mode());  // no 0x421 reached the chassis
}

TEST(BringupChecks, CheckEstopAndHelp) {
  const test_support::TestDir dir;
  std::string out;
  // estop.chip none: never pressed (the shipped config has no line on a development machine).
  EXPECT_EQ(run_controller({"check-estop", "-c", kConfig, "--set", "estop.chip=none", "--seconds", "0.2"},
                           dir, "check_estop", out, 10s), 0) << out;
  EXPECT_NE(out.find("e-stop none: released"), std::string::npos) << out;
  for (const char* check : {"check-gnss", "check-can", "check-estop"}) {
    EXPECT_EQ(run_controller({check, "--help"}, dir, std::string(check) + "_help", out, 10s), 0);
    EXPECT_NE(out.find("--seconds"), std::string::npos) << out;
  }
}

// A real receiver's capture through orchard-sim's pty at the recorded pace.
TEST(BringupChecks, CheckGnssOnAReplayedCaptureCountsWhatTheFileHolds) {
  const fs::path capture = fs::path(ORCHARD_TEST_DATA_DIR) / "nmea" / "skytraq-PX1172RH_DS.log";
  if (!fs::exists(capture)) GTEST_SKIP() << capture << " not present";
  const test_support::TestDir dir;
  const std::string link = dir.file("pty.link");
  test_support::Child sim({ORCHARD_SIM_EXE, "--gnss-capture", capture.string(), "--pty-link", link,
                           "--capture-wait", "1.5", "--capture-hold", "60"},
                          dir.file("sim.log"));
  ASSERT_TRUE(sim.started());
  for (int i = 0; i < 100 && !fs::exists(link); ++i) std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(fs::exists(link)) << test_support::read_text(dir.file("sim.log"));
  std::string device = test_support::read_text(link);
  device.erase(device.find_last_not_of("\n") + 1);
  const auto t0 = std::chrono::steady_clock::now();
  std::string out;
  const int rc = run_controller({"check-gnss", "-c", kConfig, "--device", device, "--seconds", "11.5",
                                 "--set", "safety.allow_rtk_float=true"},
                                dir, "check_capture", out, 40s);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The sim holds its pty until stopped: a check that re-opens the device after the capture's
  // end must still find this pty, not a pty another test's simulator was given the number of.
  EXPECT_TRUE(sim.running()) << test_support::read_text(dir.file("sim.log"));
  EXPECT_EQ(sim.stop(5s), 0) << test_support::read_text(dir.file("sim.log"));
  // Independent: the file parsed directly.
  firmware::NmeaStreamParser direct;
  direct.feed(test_support::read_text(capture.string()), [](const firmware::NmeaSentence&) {});
  const auto& ok = direct.counters().ok;
  const auto counts = decoded_counts(out);
  const std::pair<const char*, firmware::NmeaType> types[] = {
      {"GGA", firmware::NmeaType::kGga}, {"GNS", firmware::NmeaType::kGns},
      {"RMC", firmware::NmeaType::kRmc}, {"VTG", firmware::NmeaType::kVtg},
      {"GST", firmware::NmeaType::kGst}, {"HDT", firmware::NmeaType::kHdt},
      {"THS", firmware::NmeaType::kThs}};
  int64_t total = 0;
  for (const auto& [name, type] : types) {
    const int64_t want = ok[static_cast<std::size_t>(type)];
    total += want;
    EXPECT_EQ(counts.count(name) ? counts.at(name) : 0, want) << name << "\n" << out;
  }
  EXPECT_GT(total, 40);  // 9 epochs of GGA, RMC, GST, HDT, THS (skytraq: 45)
  std::printf("capture replay: %lld sentences decoded through the pty (file: %lld), check %.1f s, "
              "exit %d\n", static_cast<long long>([&] { int64_t n = 0; for (auto& [k, v] : counts) n += v; return n; }()),
              static_cast<long long>(total), took_s, rc);
  // Recorded at 1 Hz, RTK float, with a dual-antenna heading: even with float allowed, 1 s
  // between epochs is more than the controller's 0.5 s GNSS timeout, and the check says so.
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("fix quality: 5="), std::string::npos) << out;
  EXPECT_NE(out.find("heading: available"), std::string::npos) << out;
  EXPECT_NE(out.find("more than the 0.50 s timeout"), std::string::npos) << out;
}

}  // namespace
}  // namespace orchard::testing
