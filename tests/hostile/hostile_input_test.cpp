// Hostile packets against the real processes (issue 15): orchard-controller, orchard-planner
// serve and orchard-mapper online each receive the probe's packets (string length 0,
// num_samples -1 / INT_MAX / 10^8 in a 52-byte packet, NaN samples, non-monotonic arc length,
// unknown commands) on their channels, keep running, count every one per channel in their
// status message, and still do their job afterwards. Ports: 24000 + pid-derived offset, below
// the kernel's ephemeral range (32768-60999): up to 45000, a UDP socket the kernel had put on
// the port (any process's LCM send socket) can fail LCM's receive bind ("bind: Address already
// in use", seen once in a loaded run).
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <orchard_lcm/channels.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <mutex>
#include <thread>

#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/encode.hpp"
#include "lcm_adapt/path_chunks.hpp"
#include "lcm_adapt/path_sender.hpp"
#include "tests/controller/chassis_double.hpp"
#include "tests/support/child.hpp"
#include "tests/support/test_dir.hpp"
#include "tests/support/test_key.hpp"
#include "tests/support/wait.hpp"

namespace orchard::testing {
namespace {

using namespace std::chrono_literals;
namespace ch = orchard::channels;
namespace la = orchard::lcm_adapt;
using Bytes = std::vector<uint8_t>;

int lcm_port(int offset) { return 24000 + (static_cast<int>(::getpid()) % 1500) * 3 + offset; }
std::string url_for(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

template <class Msg>
Bytes encode(const Msg& m) {
  return la::encode_message(m);
}
void put_be_int32(Bytes& b, std::size_t at, int32_t v) {
  if (at + 4 > b.size()) throw std::out_of_range("put_be_int32 past the packet");
  const auto u = static_cast<uint32_t>(v);
  for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<unsigned char>(u >> (24 - 8 * i));
}

common::Path straight(int n, double y = 0.0) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(0.05 * i, y);
  return common::Path::from_points(pts, 0.5);
}

/// The PATH probe plus NaN and non-monotonic paths: six packets, each refused. The
/// last two are signed with `key`: they are refused for what they carry, not for a signature.
std::vector<Bytes> hostile_paths(test_support::TestKey& key) {
  std::vector<Bytes> out;
  Bytes good = encode(la::to_message(straight(20), 5, 0));
  Bytes b = good;
  put_be_int32(b, 24, 0);  // frame string length 0
  out.push_back(b);
  for (int32_t n : {-1, INT_MAX, 100'000'000}) {
    b = good;
    b.resize(52 + 65);  // 65: datum_t and signature_t after the frame
    put_be_int32(b, 32 + 65, n);  // num_samples
    out.push_back(b);
  }
  orchard::path_t m = la::to_message(straight(20), 5, 0);
  m.x_m[7] = std::nan("");
  out.push_back(encode(key.sign(ch::kPath, m)));
  m = la::to_message(straight(20), 5, 0);
  m.s_m[9] = 0.0;
  out.push_back(encode(key.sign(ch::kPath, m)));
  return out;
}

/// An LCM endpoint with a handling thread; keeps the latest status of each process.
class Bus {
 public:
  explicit Bus(const std::string& url) : lcm_(url) {
    lcm_.subscribe(ch::kControllerStatus, &Bus::on_controller, this);
    lcm_.subscribe(ch::kPlannerStatus, &Bus::on_planner, this);
    lcm_.subscribe(ch::kMapperStatus, &Bus::on_mapper, this);
    lcm_.subscribe(ch::kPathRequest, &Bus::on_path_request, this);
    thread_ = std::thread([this] {
      while (!stop_) lcm_.handleTimeout(10);
    });
  }
  ~Bus() {
    stop_ = true;
    thread_.join();
  }
  void raw(const char* channel, const Bytes& b) {
    lcm_.publish(channel, b.data(), static_cast<unsigned int>(b.size()));
  }
  template <class Msg>
  void send(const char* channel, const Msg& m) {
    raw(channel, encode(m));
  }
  bool wait(const std::function<bool()>& pred, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (pred()) return true;
      }
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }
  lcm::LCM& lcm() { return lcm_; }
  std::mutex mu_;
  std::optional<orchard::controller_status_t> controller;
  std::optional<orchard::planner_status_t> planner;
  std::optional<orchard::mapper_status_t> mapper;
  /// Called on the bus thread for every PATH_REQUEST (nullptr: none).
  void set_path_request(std::function<void(const lcm::ReceiveBuffer*)> fn) {
    std::lock_guard<std::mutex> lock(cb_mu_);
    path_request_ = std::move(fn);
  }
  int64_t path_requests = 0;

 private:
  void on_controller(const lcm::ReceiveBuffer* rb, const std::string&) {
    auto d = la::decode_controller_status(rb->data, rb->data_size, {});
    std::lock_guard<std::mutex> lock(mu_);
    if (d) controller = std::move(*d.value);
  }
  void on_planner(const lcm::ReceiveBuffer* rb, const std::string&) {
    auto d = la::decode_planner_status(rb->data, rb->data_size, {});
    std::lock_guard<std::mutex> lock(mu_);
    if (d) planner = std::move(*d.value);
  }
  void on_mapper(const lcm::ReceiveBuffer* rb, const std::string&) {
    auto d = la::decode_mapper_status(rb->data, rb->data_size, {});
    std::lock_guard<std::mutex> lock(mu_);
    if (d) mapper = std::move(*d.value);
  }
  void on_path_request(const lcm::ReceiveBuffer* rb, const std::string&) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      ++path_requests;
    }
    std::lock_guard<std::mutex> lock(cb_mu_);
    if (path_request_) path_request_(rb);
  }
  std::mutex cb_mu_;
  std::function<void(const lcm::ReceiveBuffer*)> path_request_;
  lcm::LCM lcm_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

template <class Status>
int64_t rejects_on(const Status& s, const std::string& channel) {
  for (std::size_t i = 0; i < s.reject_channel.size(); ++i) {
    if (s.reject_channel[i] == channel) return s.reject_count[i];
  }
  return 0;
}

using Status = orchard::controller_status_t;

/// A controller on the test's chassis double and pseudo-terminal receiver, verifying with a
/// key of the test's own; request() and sender() sign.
struct ControllerRig {
  explicit ControllerRig(int port, std::vector<std::string> extra = {})
      : key(dir),
        world(world_config(dir)),
        bus(url_for(port)),
        child([&] {
          std::vector<std::string> a = {ORCHARD_CONTROLLER_EXE, "--config",
                                        std::string(ORCHARD_SOURCE_DIR) + "/config/controller.yaml",
                                        "--gnss-device", world.gnss_device(), "--can", "unix:" + world.bus_path(),
                                        "--lcm-url", url_for(port), "--set", "loop.lock_memory=false",
                                        "--set", "log_level=warn", "--key", key.path()};
          a.insert(a.end(), extra.begin(), extra.end());
          return a;
        }(), dir.file("controller.log")) {}
  bool ready() {
    return bus.wait([&] {
      return bus.controller && bus.controller->state == Status::STATE_IDLE &&
             bus.controller->gnss_sentences_ok > 20 && bus.controller->can_frames_rx > 20;
    }, 30s);
  }
  Status status() {
    std::lock_guard<std::mutex> lock(bus.mu_);
    return *bus.controller;
  }
  void request(int8_t cmd, int64_t id) {
    orchard::control_request_t r{};
    r.command = cmd;
    r.path_id = id;
    bus.send(ch::kControlRequest, key.sign(ch::kControlRequest, r));
  }
  /// A path sender that signs each chunk as it goes out.
  la::PathSender sender() { return la::PathSender(bus.lcm(), {}, &key.signer()); }
  test_support::TestDir dir;
  test_support::TestKey key;
  World world;
  Bus bus;
  test_support::Child child;
};

TEST(HostileInput, ControllerSurvivesCountsAndStillFollows) {
  ControllerRig rig(lcm_port(0));
  ASSERT_TRUE(rig.ready());
  const auto paths = hostile_paths(rig.key);
  for (const Bytes& b : paths) rig.bus.raw(ch::kPath, b);
  // PATH_CHUNK: chunk sample count 10^8; CONTROL_REQUEST: unknown command, and 3 bytes.
  Bytes chunk = encode(la::make_chunks(straight(10), 8, 0)[0]);
  put_be_int32(chunk, 8 + 16 + 8 + 65 + 16 + 8, 100'000'000);  // 65: datum, sig
  rig.bus.raw(ch::kPathChunk, chunk);
  orchard::control_request_t bad{};
  bad.command = 99;
  rig.bus.send(ch::kControlRequest, bad);
  rig.bus.raw(ch::kControlRequest, Bytes{1, 2, 3});
  const int64_t cycles0 = rig.status().cycles;
  ASSERT_TRUE(rig.bus.wait([&] {
    return rejects_on(*rig.bus.controller, ch::kPath) == static_cast<int64_t>(paths.size()) &&
           rejects_on(*rig.bus.controller, ch::kPathChunk) == 1 &&
           rejects_on(*rig.bus.controller, ch::kControlRequest) == 2;
  }, 5s)) << "last reject: " << rig.status().last_reject;
  EXPECT_TRUE(rig.child.running());
  EXPECT_GT(rig.status().cycles, cycles0);
  std::printf("controller last reject: %s\n", rig.status().last_reject.c_str());

  // Still in service: a chunked path is assembled and followed.
  la::PathSender sender = rig.sender();
  const common::Path path = straight(120, 0.0);
  sender.send(path, 21, 0);
  ASSERT_TRUE(rig.bus.wait([&] { return rig.bus.controller->rx_path_id == 21 && rig.bus.controller->rx_path_complete; }, 5s));
  EXPECT_EQ(rig.status().rx_path_crc32, la::path_crc32(path.samples()));
  rig.request(orchard::control_request_t::CMD_START, 21);
  EXPECT_TRUE(rig.bus.wait([&] { return rig.bus.controller->state == Status::STATE_FOLLOWING; }, 3s))
      << rig.status().fault_text << " / " << rig.status().request_refused;
}

// 10^6 samples (about 49 MB in 1000 chunks) from a sender to the real controller, with two
// chunks withheld: the controller reports them missing, refuses START, asks for them on
// PATH_REQUEST, gets them re-sent and holds the whole path with the sender's checksum.
TEST(PathDelivery, MillionSamplesWithLossAndResend) {
  ControllerRig rig(lcm_port(1));
  ASSERT_TRUE(rig.ready());
  const common::Path path = straight(1'000'000, 0.0);
  const auto chunks = la::make_chunks(path, 31, 0);
  ASSERT_EQ(chunks.size(), 1000u);
  std::size_t bytes = 0;
  for (const auto& c : chunks) bytes += static_cast<std::size_t>(c.getEncodedSize());
  // Signed as sent (a re-sent chunk gets a fresh timestamp, as PathSender does).
  const auto send_chunk = [&](std::size_t i) {
    rig.bus.send(ch::kPathChunk, rig.key.sign(ch::kPathChunk, chunks[i]));
  };
  // Answer PATH_REQUEST as the planner does, except for the two "lost" chunks until allowed.
  std::atomic<bool> allow_lost{false};
  rig.bus.set_path_request([&](const lcm::ReceiveBuffer* rb) {
    const auto req = la::decode_path_request(rb->data, rb->data_size, {});
    if (!req || req.value->path_id != 31) return;
    for (const int32_t i : req.value->missing) {
      if ((i == 17 || i == 503) && !allow_lost) continue;
      if (i >= 0 && i < 1000) send_chunk(static_cast<std::size_t>(i));
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    if (i == 17 || i == 503) continue;
    send_chunk(i);
    if (i % 2 == 1) std::this_thread::sleep_for(1ms);  // PathSender's default pacing
  }
  ASSERT_TRUE(rig.bus.wait([&] {
    return rig.bus.controller->rx_path_id == 31 && rig.bus.controller->rx_path_missing_chunks == 2;
  }, 20s)) << "missing " << rig.status().rx_path_missing_chunks << " of path " << rig.status().rx_path_id;
  rig.request(orchard::control_request_t::CMD_START, 31);
  ASSERT_TRUE(rig.bus.wait([&] { return !rig.bus.controller->request_refused.empty(); }, 3s));
  EXPECT_NE(rig.status().request_refused.find("incomplete"), std::string::npos) << rig.status().request_refused;
  EXPECT_NE(rig.status().state, int8_t{Status::STATE_FOLLOWING});
  // The controller asks; we answer with what it names.
  ASSERT_TRUE(rig.bus.wait([&] { return rig.bus.path_requests > 0; }, 3s));
  allow_lost = true;  // the next PATH_REQUEST is answered in full
  ASSERT_TRUE(rig.bus.wait([&] { return rig.bus.controller->rx_path_complete && rig.bus.controller->rx_path_id == 31; }, 10s))
      << "missing " << rig.status().rx_path_missing_chunks;
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Status s = rig.status();
  EXPECT_EQ(s.rx_path_samples, 1'000'000);
  EXPECT_EQ(s.rx_path_crc32, la::path_crc32(path.samples()));
  EXPECT_NEAR(s.rx_path_length_m, path.length_m(), 1e-6);
  EXPECT_GE(s.rx_resend_requests, 1);
  std::printf("delivered 10^6 samples (%zu bytes, 1000 chunks) with 2 withheld and resent on "
              "request in %.2f s (incl. the START refusal check); %lld PATH_REQUESTs\n",
              bytes, dt, static_cast<long long>(s.rx_resend_requests));
  // A chunk of another path while complete starts a new one; while incomplete it is foreign.
  const auto other = la::make_chunks(straight(3000), 32, 0);
  rig.bus.send(ch::kPathChunk, rig.key.sign(ch::kPathChunk, other[0]));
  const auto third = la::make_chunks(straight(3000), 33, 0);
  rig.bus.send(ch::kPathChunk, rig.key.sign(ch::kPathChunk, third[1]));
  EXPECT_TRUE(rig.bus.wait([&] { return rig.bus.controller->rx_chunks_foreign >= 1; }, 3s));
  rig.bus.set_path_request(nullptr);
}

TEST(Heartbeat, ControllerStopsWhenTheCommanderGoesQuiet) {
  ControllerRig rig(lcm_port(2), {"--set", "safety.commander_timeout_s=0.5"});
  ASSERT_TRUE(rig.ready());
  la::PathSender sender = rig.sender();
  sender.send(straight(400), 41, 0);  // 20 m
  ASSERT_TRUE(rig.bus.wait([&] { return rig.bus.controller->rx_path_complete; }, 5s));
  rig.request(orchard::control_request_t::CMD_START, 41);
  ASSERT_TRUE(rig.bus.wait([&] { return rig.bus.controller->state == Status::STATE_FOLLOWING; }, 3s));
  // Heartbeats for 1.5 s keep it following ...
  for (int i = 0; i < 8; ++i) {
    rig.request(orchard::control_request_t::CMD_HEARTBEAT, 41);
    std::this_thread::sleep_for(200ms);
  }
  EXPECT_EQ(rig.status().state, int8_t{Status::STATE_FOLLOWING});
  EXPECT_FALSE(rig.status().commander_lost);
  // ... silence stops it.
  ASSERT_TRUE(rig.bus.wait([&] { return rig.bus.controller->commander_lost; }, 3s));
  EXPECT_TRUE(rig.bus.wait([&] { return rig.bus.controller->state != Status::STATE_FOLLOWING; }, 3s));
  EXPECT_TRUE(rig.bus.wait([&] { return rig.world.speed_mps() < 0.05; }, 5s)) << rig.world.speed_mps();
}

TEST(HostileInput, PlannerServeSurvivesAndCounts) {
  const std::string url = url_for(lcm_port(1));
  const test_support::TestDir dir;
  test_support::TestKey key(dir);
  Bus bus(url);
  test_support::Child planner(
      {ORCHARD_PLANNER_EXE, "serve", "--lcm-url", url, "--key", key.path()}, dir.file("planner.log"));
  // The hostile grids go out once: "serving on" is logged after the planner has subscribed, so
  // from then on its socket queues them. (A fixed 500 ms lost them under a loaded ctest -j2.)
  ASSERT_TRUE(test_support::wait_for_log_text(planner, dir.file("planner.log"), "serving on", 60s))
      << test_support::read_text(dir.file("planner.log"));
  common::OccupancyGrid g(40, 40, 0.5, 0.0, 0.0, 0);
  Bytes grid = encode(la::to_message(g, 0));
  const std::size_t num_cells_at = 8 + 8 + 8 + 65 + 24 + 8;  // 65: datum_t, signature_t
  std::vector<Bytes> hostile;
  for (int32_t n : {-1, INT_MAX, 100'000'000}) {
    Bytes b = grid;
    put_be_int32(b, num_cells_at, n);
    hostile.push_back(b);
  }
  Bytes zero = grid;
  put_be_int32(zero, 16, 0);  // frame string length 0
  hostile.push_back(zero);
  for (const Bytes& b : hostile) bus.raw(ch::kGridMap, b);
  orchard::plan_request_t nan_req{};
  nan_req.mode = orchard::plan_request_t::MODE_COVERAGE;
  nan_req.start_x_m = std::nan("");
  bus.send(ch::kPlanRequest, nan_req);
  orchard::plan_request_t req{};
  req.mode = orchard::plan_request_t::MODE_COVERAGE;
  req.request_id = 5;
  bool answered = false;
  for (int i = 0; i < 20 && !answered; ++i) {
    bus.send(ch::kPlanRequest, key.sign(ch::kPlanRequest, req));
    answered = bus.wait([&] {
      return bus.planner && bus.planner->request_id == 5 &&
             rejects_on(*bus.planner, ch::kGridMap) == static_cast<int64_t>(hostile.size()) &&
             rejects_on(*bus.planner, ch::kPlanRequest) == 1;
    }, 500ms);
  }
  ASSERT_TRUE(answered) << (bus.planner ? bus.planner->last_reject + " / GRID_MAP " + std::to_string(rejects_on(*bus.planner, ch::kGridMap)) + ", PLAN_REQUEST " + std::to_string(rejects_on(*bus.planner, ch::kPlanRequest)) : std::string("no status"));
  EXPECT_TRUE(planner.running());
  EXPECT_FALSE(bus.planner->have_map);  // nothing hostile became a map
}

TEST(HostileInput, MapperOnlineSurvivesAndCounts) {
  const std::string url = url_for(lcm_port(2));
  const test_support::TestDir dir;
  Bus bus(url);
  test_support::Child mapper({ORCHARD_MAPPER_EXE, "online", "--lcm-url", url}, dir.file("mapper.log"));
  ASSERT_TRUE(bus.wait([&] { return bus.mapper.has_value(); }, 30s));
  orchard::point_cloud_t m{};
  m.sensor = "os1";
  m.num_points = 2;
  m.x = m.y = m.z = m.intensity = m.time_offset_s = {1.f, 2.f};
  m.ring = {0, 1};
  const Bytes good = encode(m);
  std::vector<Bytes> hostile;
  for (int32_t n : {-1, INT_MAX, 100'000'000}) {
    Bytes b = good;
    put_be_int32(b, 8 + 16 + 4 + 4 + 8, n);  // num_points
    hostile.push_back(b);
  }
  Bytes zero = good;
  put_be_int32(zero, 24, 0);  // sensor string length 0
  hostile.push_back(zero);
  orchard::gnss_fix_t f{};
  f.east_m = std::nan("");
  hostile.push_back(encode(f));
  for (std::size_t i = 0; i < hostile.size(); ++i) {
    bus.raw(i + 1 == hostile.size() ? ch::kGnssFix : ch::kLidarPoints, hostile[i]);
  }
  ASSERT_TRUE(bus.wait([&] {
    return rejects_on(*bus.mapper, ch::kLidarPoints) == 4 && rejects_on(*bus.mapper, ch::kGnssFix) == 1;
  }, 10s)) << bus.mapper->last_reject;
  EXPECT_TRUE(mapper.running());
}

}  // namespace
}  // namespace orchard::testing
