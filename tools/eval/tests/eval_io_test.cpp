#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <orchard/path_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>

#include "common/image.hpp"
#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/encode.hpp"
#include "tools/eval/lcm_run_log.hpp"
#include "tools/eval/tracking_plots.hpp"
#include "tests/support/test_dir.hpp"

using namespace orchard::eval;
namespace fs = std::filesystem;

namespace {

orchard::common::Path straight(double length, double y = 0.0) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= static_cast<int>(length * 10); ++i) pts.emplace_back(0.1 * i, y);
  return orchard::common::Path::from_points(pts, 1.0);
}

void write_bytes(lcm::LogFile& log, int64_t t, const std::string& ch, std::vector<uint8_t> b) {
  lcm::LogEvent ev{};
  ev.timestamp = t;
  ev.channel = ch;
  ev.datalen = static_cast<int32_t>(b.size());
  ev.data = b.data();
  log.writeEvent(&ev);
}

void write_event(lcm::LogFile& log, int64_t t, const std::string& ch, const auto& msg) {
  write_bytes(log, t, ch, orchard::lcm_adapt::encode_message(msg));
}

/// Writes the LCM log `f` with liblcm's writer (`events` fills it) and returns `f`.
fs::path write_log(const fs::path& f, const std::function<void(lcm::LogFile&)>& events) {
  lcm::LogFile log(f, "w");
  if (!log.good()) throw std::runtime_error("cannot write " + f.string());
  events(log);
  return f;
}

/// The i-th SIM_TRUTH pose of the test runs: 1 m/s along y = 0.03 from t = 1 s, at 10 Hz.
orchard::robot_pose_t truth_pose(int i) {
  orchard::robot_pose_t t{};
  t.utime = 1'000'000 + i * 100'000;
  t.x_m = 0.1 * i;
  t.y_m = 0.03;
  t.v_mps = 1.0;
  t.source = orchard::robot_pose_t::SOURCE_SIM_TRUTH;
  return t;
}

}  // namespace

TEST(RunLog, ReadsPathAndTruthFromAnLcmLog) {
  const orchard::test_support::TestDir test_dir;
  const fs::path f = write_log(test_dir / "run.lcmlog", [](lcm::LogFile& log) {
    orchard::robot_pose_t before{};
    before.utime = 1;
    write_event(log, 1, "SIM_TRUTH", before);  // before the PATH: ignored
    const orchard::path_t m = orchard::lcm_adapt::to_message(straight(5.0), 42, 0);
    write_event(log, 10, "PATH", m);
    for (int i = 0; i < 40; ++i) {
      write_event(log, 20 + i, "SIM_TRUTH", truth_pose(i));
      if (i == 10) write_event(log, 30, "PATH", m);  // the planner's periodic re-publication
    }
  });
  const RunLog run = read_run_log(f);
  EXPECT_EQ(run.path_id, 42);
  EXPECT_EQ(run.truth.size(), 40u);
  EXPECT_NEAR(run.truth.back().t_s, 3.9, 1e-9);
  const TrackingStats st = evaluate_tracking(run.path, run.truth);
  ASSERT_TRUE(st.ok) << st.message;
  // Also guards against the LCM type-punning miscompile (doubles decoding as zero).
  EXPECT_NEAR(run.truth[3].x_m, 0.3, 1e-12);
  EXPECT_NEAR(st.row.mean_abs_lateral_m, 0.03, 1e-9);

  const fs::path png = test_dir / "lat.png", xy = test_dir / "xy.png";
  plot_lateral_deviation(png, st, "test");
  plot_trajectory(xy, run.path, run.truth, "test");
  EXPECT_EQ(orchard::common::read_png(png).width(), 900);
  EXPECT_GT(orchard::common::read_png(xy).width(), 0);
  fs::remove(f);
  fs::remove(png);
  fs::remove(xy);
  EXPECT_THROW(read_run_log("/nonexistent.lcmlog"), std::runtime_error);
}

// Every message is decoded by lcm_adapt (validated before any allocation); refusals are
// counted per channel. A PATH claiming 2e6 samples in a short packet, a PATH with a NaN
// sample and a cut SIM_TRUTH are skipped, and the good PATH and poses are still read.
TEST(RunLog, UndecodableMessagesAreCountedPerChannel) {
  const orchard::test_support::TestDir test_dir;
  const fs::path f = write_log(test_dir / "rejects.lcmlog", [](lcm::LogFile& log) {
    orchard::path_t hostile{};
    hostile.path_id = 9;
    // No samples: num_samples is the last field.
    std::vector<uint8_t> b = orchard::lcm_adapt::encode_message(hostile);
    const uint32_t claimed = 2'000'000;  // more than Limits::max_path_samples, in ~120 bytes
    for (int k = 0; k < 4; ++k) b[b.size() - 4 + k] = static_cast<uint8_t>(claimed >> (24 - 8 * k));
    write_bytes(log, 5, "PATH", b);
    const orchard::path_t m = orchard::lcm_adapt::to_message(straight(5.0), 42, 0);
    write_event(log, 10, "PATH", m);
    orchard::path_t nan_path = m;
    nan_path.path_id = 43;
    nan_path.y_m[3] = std::nan("");
    write_event(log, 11, "PATH", nan_path);
    for (int i = 0; i < 10; ++i) {
      b = orchard::lcm_adapt::encode_message(truth_pose(i));
      if (i == 4) b.resize(b.size() - 3);
      write_bytes(log, 20 + i, "SIM_TRUTH", b);
    }
  });
  const RunLog run = read_run_log(f);
  EXPECT_EQ(run.path_id, 42);
  EXPECT_EQ(run.paths_seen, 1);
  EXPECT_EQ(run.truth.size(), 9u);
  EXPECT_EQ(run.decode_errors, 3);
  EXPECT_EQ(run.rejects_by_channel.at("PATH"), 2);
  EXPECT_EQ(run.rejects_by_channel.at("SIM_TRUTH"), 1);
  EXPECT_EQ(run.last_reject.rfind("SIM_TRUTH: ", 0), 0u) << run.last_reject;
  EXPECT_FALSE(run.damaged());  // the log itself is intact
}

namespace {

/// A small run log (PATH then 40 SIM_TRUTH) written by liblcm's writer; returns the bytes and
/// the byte offset of every event.
std::vector<char> run_log_bytes(const fs::path& f, std::vector<std::size_t>& offsets) {
  write_log(f, [](lcm::LogFile& log) {
    write_event(log, 10, "PATH", orchard::lcm_adapt::to_message(straight(5.0), 7, 0));
    for (int i = 0; i < 40; ++i) write_event(log, 20 + i, "SIM_TRUTH", truth_pose(i));
  });
  std::ifstream in(f, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t pos = 0; pos + 28 <= bytes.size();) {  // walk the well-formed log
    offsets.push_back(pos);
    auto be32 = [&](std::size_t at) {
      uint32_t v = 0;
      for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<uint8_t>(bytes[at + k]);
      return v;
    };
    pos += 28 + be32(pos + 20) + be32(pos + 24);
  }
  return bytes;
}

void save(const fs::path& f, const std::vector<char>& bytes) {
  std::ofstream(f, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

int eval_exit_code(const fs::path& log, const std::string& extra = "") {
  const std::string cmd = std::string(ORCHARD_EVAL_EXE) + " " + log.string() + extra + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

// The probes: a corrupted header segfaulted orchard-eval inside liblcm (calloc(INT_MIN));
// a truncated log gave exit 0 and half a score with no warning.
TEST(RunLog, ACorruptedHeaderIsReportedWithItsByteAndTheRestIsRead) {
  const orchard::test_support::TestDir test_dir;
  const fs::path f = test_dir / "corrupt.lcmlog";
  std::vector<std::size_t> offsets;
  std::vector<char> bytes = run_log_bytes(f, offsets);
  ASSERT_EQ(offsets.size(), 41u);
  bytes[offsets[5] + 24] = static_cast<char>(0x80);  // data length := INT_MIN
  for (int k = 25; k < 28; ++k) bytes[offsets[5] + k] = 0;
  save(f, bytes);
  const RunLog run = read_run_log(f);
  ASSERT_EQ(run.log_errors.size(), 1u);
  EXPECT_NE(run.log_errors[0].find("at byte " + std::to_string(offsets[5]) +
                                   ": implausible data length -2147483648"),
            std::string::npos) << run.log_errors[0];
  EXPECT_FALSE(run.truncated);
  EXPECT_EQ(run.truth.size(), 39u);  // one SIM_TRUTH lost, the rest after resynchronisation
  EXPECT_EQ(run.path_id, 7);
  EXPECT_EQ(eval_exit_code(f), 2);
  EXPECT_EQ(eval_exit_code(f, " --accept-damaged-log"), 0);
  fs::remove(f);
}

TEST(RunLog, ATruncatedLogIsFlaggedAndEvalExitsNonZero) {
  const orchard::test_support::TestDir test_dir;
  const fs::path f = test_dir / "truncated.lcmlog";
  std::vector<std::size_t> offsets;
  std::vector<char> bytes = run_log_bytes(f, offsets);
  EXPECT_EQ(eval_exit_code(f), 0);  // the intact log scores cleanly
  bytes.resize(offsets[20] + 40);
  save(f, bytes);
  const RunLog run = read_run_log(f);
  EXPECT_TRUE(run.truncated);
  ASSERT_EQ(run.log_errors.size(), 1u);
  EXPECT_NE(run.log_errors[0].find("at byte " + std::to_string(offsets[20])), std::string::npos);
  EXPECT_EQ(run.truth.size(), 19u);
  EXPECT_EQ(eval_exit_code(f), 2);
  fs::remove(f);
}
