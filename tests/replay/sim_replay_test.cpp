// Cross-process: orchard-sim and orchard-controller run a two-row path with deliberately poor
// gains while tools/record.sh (lcm-logger) records; then orchard-replay re-scores the log (same
// statistics as measured live), identifies the simulator's plant, and tunes the gains; a fresh
// simulator run with the tuned gains beats the poor ones. Also the bad inputs of the CLI.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <orchard/control_request_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/path_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard_lcm/channels.hpp>
#include <signal.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <mutex>
#include <regex>
#include <thread>

#include "common/atomic_file.hpp"
#include "lcm_adapt/convert.hpp"
#include "tests/support/child.hpp"
#include "tests/support/lcm_wait.hpp"
#include "tests/support/test_dir.hpp"
#include "tests/support/wait.hpp"
#include "lcm_adapt/signing.hpp"
#include "tools/eval/tracking_stats.hpp"
#include "lcm_log/event_log.hpp"
#include "tools/replay/identify.hpp"
#include "tools/replay/lcm_decode.hpp"
#include "tools/replay/resim.hpp"
#include "tools/replay/score.hpp"
#include "tools/sim/test_paths.hpp"

namespace orchard::testing {
namespace {

using test_support::Child;
using test_support::read_text;
using test_support::run_command;
using test_support::wait_until;

using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace ch = orchard::channels;
const std::string kSrc = ORCHARD_SOURCE_DIR;

/// A port of this process's own (runs in several build trees share the machine; a fixed port
/// let two runs' simulators drive each other's controllers): 28500 + pid-derived offset, apart
/// from the hostile tests' 24000-28499 and below the ephemeral range (32768-60999).
int replay_port(int index) { return 28500 + static_cast<int>(::getpid() % 2000) * 2 + index; }

common::Path test_path() {
  sim::TwoRowConfig c;
  c.row_length_m = 6.0;
  return sim::make_smooth_path(c);
}

/// controller.yaml with the given gains put in place of the shipped ones, run by the law they
/// are gains of: pure pursuit (the shipped default is the lateral LQR, which does not use them,
/// so a "poor" run under it would not be poor and no pure-pursuit sweep could improve on it).
std::string controller_yaml_with(const replay::GainSet& g) {
  std::string text = read_text(kSrc + "/config/controller.yaml");
  {
    const std::regex law_re("\\ncontrol_law:[ \\t]*([a-z_]+)");
    std::smatch m;
    EXPECT_TRUE(std::regex_search(text, m, law_re)) << "control_law not in controller.yaml";
    if (!m.empty()) {
      text.replace(static_cast<std::size_t>(m.position(1)), static_cast<std::size_t>(m.length(1)),
                   "pure_pursuit");
    }
  }
  auto put = [&text](const std::string& key, double v) {
    const std::regex re("\\n[ \\t]+" + key + ":[ \\t]*([-0-9.eE+]+)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(text, m, re)) << key << " not in controller.yaml";
    text.replace(static_cast<std::size_t>(m.position(1)), static_cast<std::size_t>(m.length(1)),
                 std::to_string(v));
  };
  put("lookahead_base_m", g.lookahead_base_m);
  put("lookahead_gain_s", g.lookahead_gain_s);
  put("integral_gain", g.integral_gain);
  put("lateral_accel_max_mps2", g.lateral_accel_max_mps2);
  put("lookahead_curvature_ratio", g.lookahead_curvature_ratio);
  // The machine running CI is shared and loaded: tolerate a late NMEA burst.
  put("gnss_timeout_s", 1.0);
  put("heading_timeout_s", 1.0);
  return text;
}

/// The recorder's log of run `tag` in `dir` ("" before lcm-logger has created it).
std::string recorded_log(const fs::path& dir, const std::string& tag) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".lcm" && name.find(tag) != std::string::npos) return e.path().string();
  }
  return "";
}

/// The newest SIM_TRUTH stamp in the recorder's log so far [us] (lcm-logger flushes every
/// 100 ms; a cut-off last event is left out); -1 when it holds none yet.
int64_t last_recorded_truth_us(const fs::path& dir, const std::string& tag) {
  const std::string file = recorded_log(dir, tag);
  if (file.empty()) return -1;
  int64_t last = -1;
  for (const auto& e : replay::read_event_log(file).events) {
    if (e.channel != ch::kSimTruth) continue;
    orchard::robot_pose_t p;
    if (p.decode(e.data.data(), 0, static_cast<int>(e.data.size())) >= 0) last = std::max(last, p.utime);
  }
  return last;
}

/// One live run: simulator + controller (+ recorder), the path driven to FINISHED.
struct LiveRun {
  std::vector<eval::TrajectorySample> truth;  ///< SIM_TRUTH as heard live
  bool finished = false;
  std::string end_state;                      ///< last CONTROLLER_STATUS state / fault
  std::string log_file;                       ///< "" when not recorded
};

LiveRun drive(const fs::path& dir, const std::string& tag, const std::string& controller_yaml,
              int port, int seed, bool record) {
  LiveRun run;
  std::mutex m;
  std::atomic<int> state{-1};
  std::string fault;
  int64_t last_truth_us = -1;  // under m
  test_support::LcmListener lcm(test_support::lcm_url(port));
  const std::string url = lcm.url();
  test_support::Latest<orchard::robot_pose_t> truth(lcm, ch::kSimTruth, [&](const auto& p) {
    std::lock_guard<std::mutex> lock(m);
    run.truth.push_back({p.utime * 1e-6, p.x_m, p.y_m, p.yaw_rad, p.v_mps});
    last_truth_us = p.utime;
  });
  test_support::Latest<orchard::controller_status_t> status(
      lcm, ch::kControllerStatus, [&](const auto& s) {
        std::lock_guard<std::mutex> lock(m);
        state = s.state;
        fault = s.fault_text;
      });
  std::unique_ptr<Child> recorder;
  if (record) {
    recorder = std::make_unique<Child>(
        std::vector<std::string>{kSrc + "/tools/record.sh", "-u", url, "-d", dir.string(), "-n",
                                 tag},
        (dir / (tag + "_record.txt")).string(), /*ignore_sigint=*/false);
  }
  // A key of this run's own: the controller verifies PATH and START with it.
  const std::string key_file = (dir / (tag + "_lcm.key")).string();
  fs::remove(key_file);
  EXPECT_EQ(lcm_adapt::write_key_file(key_file), "");
  lcm_adapt::Signer signer(*lcm_adapt::load_key_file(key_file).key, lcm_adapt::kLinkTest);
  const fs::path yaml = dir / (tag + "_controller.yaml");
  { std::ofstream(yaml) << controller_yaml; }
  const fs::path pty = dir / (tag + "_pty");
  Child simulator({ORCHARD_SIM_EXE, "--config", kSrc + "/config/sim.yaml", "--can",
                          "unix:" + (dir / (tag + "_can.sock")).string(), "--pty-link",
                          pty.string(), "--lcm-url", url, "--seed", std::to_string(seed),
                          "--log-level", "warn"},
                         (dir / (tag + "_sim.txt")).string());
  // The simulator writes the pty's path (atomically) once it has opened it.
  wait_until([&] { return fs::exists(pty) || !simulator.running(); }, 60s);
  const fs::path controller_log = dir / (tag + "_controller.txt");
  Child controller({ORCHARD_CONTROLLER_EXE, "--config", yaml.string(), "--gnss-device",
                           read_text(pty.string()).substr(0, read_text(pty.string()).find('\n')),
                           "--can", "unix:" + (dir / (tag + "_can.sock")).string(), "--lcm-url",
                           url, "--set", "loop.lock_memory=false",
                           // info: the "PATH 42 accepted" line waited for below
                           "--set", "log_level=info", "--key", key_file},
                          controller_log.string());
  using S = orchard::controller_status_t;
  // IDLE with RTK and chassis feedback flowing (a START before that faults: no fix).
  EXPECT_TRUE(status.wait([](const S& s) {
    return s.state == S::STATE_IDLE && s.gnss_sentences_ok > 20 && s.can_frames_rx > 20;
  }, 60s)) << "controller not ready: " << read_text(controller_log.string());
  // The recorder is subscribed once it has logged the simulator's truth: the log must hold
  // the whole run, from before START.
  if (record) {
    EXPECT_TRUE(wait_until([&] { return last_recorded_truth_us(dir, tag) >= 0; }, 60s))
        << "the recorder logged no SIM_TRUTH: " << read_text((dir / (tag + "_record.txt")).string());
  }
  // The path, until the controller has accepted it (a START before that faults), then START.
  orchard::path_t msg = lcm_adapt::to_message(test_path(), 42, 0);
  bool accepted = false;
  for (int i = 0; i < 6 && !accepted; ++i) {
    signer.sign(ch::kPath, msg);  // fresh timestamps each attempt
    lcm.publish(ch::kPath, msg);
    accepted = test_support::wait_for_log_text(controller, controller_log, "PATH 42 accepted", 10s);
  }
  EXPECT_TRUE(accepted) << read_text(controller_log.string());
  orchard::control_request_t req{};
  req.command = orchard::control_request_t::CMD_START;
  req.path_id = 42;
  signer.sign(ch::kControlRequest, req);
  lcm.publish(ch::kControlRequest, req);
  status.wait([](const S& s) { return s.state == S::STATE_FINISHED || s.state == S::STATE_FAULT; },
              180s);
  run.finished = state == S::STATE_FINISHED;
  {
    std::lock_guard<std::mutex> lock(m);
    run.end_state = replay::controller_state_name(state) + std::string(" ") + fault;
  }
  // The live truth until the robot stands (slower samples are not evaluated), and the
  // recorder's log up to that sample: live and replayed statistics cover the same samples.
  int64_t standing_us = -1;
  EXPECT_TRUE(wait_until([&] {
    std::lock_guard<std::mutex> lock(m);
    if (!run.truth.empty() && std::abs(run.truth.back().v_mps) < 0.05) standing_us = last_truth_us;
    return standing_us >= 0;
  }, 30s)) << "the robot did not stop";
  if (record) {
    EXPECT_TRUE(wait_until([&] { return last_recorded_truth_us(dir, tag) >= standing_us; }, 30s))
        << "the recorder's log ends before the robot stood";
  }
  if (recorder) recorder->stop(std::chrono::milliseconds(3000), SIGINT);
  controller.stop();
  simulator.stop();
  if (record) run.log_file = recorded_log(dir, tag);
  return run;
}

const replay::GainSet kPoor = replay::pure_pursuit_gains(2.0, 1.5, 0.0, 0.5, 0.0);  // the paper's unregulated Ld

void ReplayGivesTheLiveRunsTrackingStatistics(const fs::path& dir,
                                              const LiveRun& poor) {
  ASSERT_TRUE(poor.finished) << poor.end_state << " in " << dir;
  ASSERT_FALSE(poor.log_file.empty());
  const replay::EventLog log = replay::read_event_log(poor.log_file);
  EXPECT_TRUE(log.ok());
  const replay::RunLog run = replay::decode_run(log);
  EXPECT_TRUE(replay::missing_channels(run, replay::Task::kTune).empty());
  const replay::RunScore replayed = replay::score_run(run);
  const eval::TrackingStats live = eval::evaluate_tracking(test_path(), poor.truth);
  ASSERT_TRUE(replayed.stats.ok && live.ok);
  EXPECT_EQ(replayed.stats.overall.samples, live.overall.samples);
  EXPECT_NEAR(replayed.stats.row.mean_abs_lateral_m, live.row.mean_abs_lateral_m, 1e-9);
  EXPECT_NEAR(replayed.stats.row.max_abs_lateral_m, live.row.max_abs_lateral_m, 1e-9);
  EXPECT_NEAR(replayed.stats.turn.mean_abs_lateral_m, live.turn.mean_abs_lateral_m, 1e-9);
  EXPECT_NEAR(replayed.stats.turn.max_abs_lateral_m, live.turn.max_abs_lateral_m, 1e-9);
  EXPECT_TRUE(replayed.timing.ok);
  EXPECT_DOUBLE_EQ(replayed.timing.loop.rate_hz, 50.0);
  // And the executable prints and writes the same.
  const fs::path out = dir / "score";
  EXPECT_EQ(run_command({ORCHARD_REPLAY_EXE, "score", poor.log_file, "--out", out.string()},
                        (dir / "score.txt").string(), 60s),
            0);
  EXPECT_TRUE(fs::exists(out / "score.md"));
  EXPECT_TRUE(fs::exists(out / "lateral_recorded.png"));
}

void IdentificationRecoversTheSimulatorsLagAndSlipWithinTenPercent(const LiveRun& poor) {
  const replay::RunLog run = replay::decode_run(replay::read_event_log(poor.log_file));
  const replay::PlantIdentification id = replay::identify_plant(run, {});
  // config/sim.yaml: lags 0.10 s, delay 0.04 s, grass: slip 0.01, ICR 1.05 + 0.30 |w|.
  ASSERT_TRUE(id.ok());
  EXPECT_NEAR(id.speed.lag_s, 0.10, 0.010);
  EXPECT_NEAR(id.yaw_rate.lag_s, 0.10, 0.010);
  ASSERT_TRUE(id.slip.ok) << id.slip.message;
  EXPECT_NEAR(id.slip.longitudinal_slip, 0.01, 0.001);
  const double w_turn = 1.0 / 1.5;  // the U-turn's yaw rate at 1 m/s
  EXPECT_NEAR(id.slip.icr_expansion_base + id.slip.icr_expansion_per_radps * w_turn,
              1.05 + 0.30 * w_turn, 0.1 * (1.05 + 0.30 * w_turn));
  // The delay (plant 40 ms plus the CAN and feedback path) trades against the lag in a
  // closed-loop log; only a sanity range is asserted.
  EXPECT_GT(id.yaw_rate.delay_s, 0.02);
  EXPECT_LT(id.yaw_rate.delay_s, 0.10);
}

void TunedGainsImproveInReSimulationAndInAFreshSimulatorRun(const fs::path& dir,
                                                            const LiveRun& poor) {
  const fs::path out = dir / "tune";
  const fs::path cfg = dir / "replay.yaml";
  std::ofstream(cfg) << "replay:\n  resim: {noise_seeds: 2}\n  sweep:\n"
                        "    lookahead_base_m: [0.6, 1.0, 2.0]\n"
                        "    lookahead_gain_s: [0.3, 0.8, 1.5]\n"
                        "    integral_gain: [0.0, 0.5]\n"
                        "    lookahead_curvature_ratio: [0.0, 0.5]\n    refine_evaluations: 10\n";
  const fs::path poor_yaml = dir / "poor_controller.yaml";
  ASSERT_EQ(run_command({ORCHARD_REPLAY_EXE, "tune", poor.log_file, "--config", cfg.string(),
                         "--controller-config", poor_yaml.string(), "--threads", "2", "--out",
                         out.string()},
                        (dir / "tune.txt").string(), 120s),
            0)
      << read_text((dir / "tune.txt").string());
  for (const char* f : {"report.md", "sweep.csv", "best_gains.yaml", "plant.yaml",
                        "lateral_deviation.png", "driven_path.png", "objective_heatmap.png"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const YAML::Node best = YAML::LoadFile((out / "best_gains.yaml").string());
  const replay::GainSet tuned = replay::pure_pursuit_gains(best["pure_pursuit"]["lookahead_base_m"].as<double>(),
                              best["pure_pursuit"]["lookahead_gain_s"].as<double>(),
                              best["pure_pursuit"]["integral_gain"].as<double>(),
                              best["speed"]["lateral_accel_max_mps2"].as<double>(),
                              best["pure_pursuit"]["lookahead_curvature_ratio"].as<double>());
  // Re-simulation ranked it above the recorded gains (sweep.csv: rank 1 vs baseline).
  const std::string csv = read_text((out / "sweep.csv").string());
  auto objective_of = [&csv](const std::string& rank) {
    const auto at = csv.find("\n" + rank + ",");
    std::stringstream row(csv.substr(at + 1, csv.find('\n', at + 1) - at - 1));
    std::string cell;
    for (int i = 0; i < 7; ++i) std::getline(row, cell, ',');
    return std::stod(cell);
  };
  EXPECT_LT(objective_of("1"), 0.8 * objective_of("baseline"));
  // A fresh simulator run (another seed) with the tuned gains.
  const LiveRun fresh = drive(dir, "tuned", controller_yaml_with(tuned), replay_port(1), 5, false);
  ASSERT_TRUE(fresh.finished) << fresh.end_state;
  const replay::ObjectiveWeights w;
  const double j_poor = replay::objective(eval::evaluate_tracking(test_path(), poor.truth),
                                          poor.finished, 0.0, w);
  const double j_tuned =
      replay::objective(eval::evaluate_tracking(test_path(), fresh.truth), fresh.finished, 0.0, w);
  EXPECT_LT(j_tuned, 0.8 * j_poor) << "poor " << j_poor << " tuned " << j_tuned;
}

/// Writes `bytes` as dir/NAME.lcm, runs `orchard-replay COMMAND` on it expecting `exit_code`;
/// its output.
std::string replay_bad_log(const fs::path& dir, const std::string& name, const std::string& command,
                           const std::vector<uint8_t>& bytes, int exit_code) {
  const std::string log = (dir / (name + ".lcm")).string(), out = (dir / (name + ".txt")).string();
  common::write_file_atomically(log, bytes);
  EXPECT_EQ(run_command({ORCHARD_REPLAY_EXE, command, log}, out, 60s), exit_code);
  return read_text(out);
}

void TruncatedLogNamesTheByteAndKeepsTheGoodPart(const fs::path& dir,
                                                 const LiveRun& poor) {
  const std::string all = read_text(poor.log_file);
  std::vector<uint8_t> bytes(all.begin(), all.end());
  bytes.resize(bytes.size() * 2 / 3);
  const std::string text = replay_bad_log(dir, "truncated", "score", bytes, 2);
  EXPECT_NE(text.find("at byte "), std::string::npos) << text;
  EXPECT_NE(text.find("truncated"), std::string::npos) << text;
  EXPECT_NE(text.find("straight row"), std::string::npos) << text;  // the table is still there
}

void LogWithoutTheNeededChannelsSaysWhichAreMissing(const fs::path& dir,
                                                    const LiveRun& poor) {
  const replay::EventLog log = replay::read_event_log(poor.log_file);
  std::vector<uint8_t> bytes;
  for (const auto& e : log.events) {
    if (e.channel == ch::kDriveCmd || e.channel == ch::kPath) continue;
    replay::append_event(bytes, e.event_number, e.timestamp_us, e.channel, e.data);
  }
  const std::string text = replay_bad_log(dir, "no_cmd", "tune", bytes, 3);
  EXPECT_NE(text.find("DRIVE_CMD"), std::string::npos) << text;
  EXPECT_NE(text.find("PATH"), std::string::npos) << text;
}

// One recorded run serves every check (a run takes about 25 s of real time).
TEST(SimReplay, RecordReplayIdentifyTuneAndBadInputs) {
  const test_support::TestDir test_dir;
  const fs::path dir = test_dir.path();
  const LiveRun poor = drive(dir, "poor", controller_yaml_with(kPoor), replay_port(0), 3, true);
  {
    SCOPED_TRACE("replay of the simulator's log gives the live run's statistics");
    ReplayGivesTheLiveRunsTrackingStatistics(dir, poor);
  }
  if (!poor.log_file.empty()) {
    {
      SCOPED_TRACE("identification recovers the simulator's lag and slip within 10 %");
      IdentificationRecoversTheSimulatorsLagAndSlipWithinTenPercent(poor);
    }
    {
      SCOPED_TRACE("truncated log: byte offset named, good part kept");
      TruncatedLogNamesTheByteAndKeepsTheGoodPart(dir, poor);
    }
    {
      SCOPED_TRACE("log without needed channels: they are named");
      LogWithoutTheNeededChannelsSaysWhichAreMissing(dir, poor);
    }
    {
      SCOPED_TRACE("poor gains -> tuned gains better in re-simulation and in a fresh sim run");
      TunedGainsImproveInReSimulationAndInAFreshSimulatorRun(dir, poor);
    }
  }
}

}  // namespace
}  // namespace orchard::testing
