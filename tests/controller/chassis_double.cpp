#include "tests/controller/chassis_double.hpp"

#include <pthread.h>
#include <sched.h>

#include <chrono>

#include "common/clock.hpp"
#include "firmware_host/drivers/agilex_protocol.hpp"
#include "tools/sim/nmea_writer.hpp"

namespace orchard::testing {
namespace {

// A plant that is the first-order lag alone (no delay, no slip, no roughness): the controller
// is under test here, the plant models are tested in tools/sim.
sim::VehiclePlantConfig plant_config(const WorldConfig& c) {
  sim::VehiclePlantConfig p;
  p.speed_lag_s = c.lag_s;
  p.yaw_rate_lag_s = c.lag_s;
  p.delay_s = 0.0;
  p.surface = sim::surface_preset("ideal");
  return p;
}

sim::RtkReceiverConfig receiver_config(const WorldConfig& c) {
  sim::RtkReceiverConfig r;
  r.rate_hz = c.gnss_rate_hz;
  r.primary_antenna_base_m = Eigen::Vector3d(c.antenna_x_m, 0.0, 0.0);
  r.secondary_antenna_base_m = Eigen::Vector3d(c.antenna_x_m + 1.0, 0.0, 0.0);
  r.ground_height_m = c.datum.height_m;
  return r;
}

constexpr int64_t kUtcStartUs = 1'797'000'000'000'000;  // 2026-12-12, a whole second

}  // namespace

World::World(const WorldConfig& config)
    : cfg_(config),
      bus_("unix:" + config.bus_path),
      chassis_(sim::ChassisSimConfig{}),
      receiver_(receiver_config(config), config.datum),
      plant_(plant_config(config), config.start) {
  thread_ = std::thread([this] { loop(); });
}

World::~World() {
  stop_ = true;
  thread_.join();
}

common::Se2 World::pose() const {
  std::lock_guard<std::mutex> lock(mu_);
  return plant_.state().pose;
}
double World::speed_mps() const {
  std::lock_guard<std::mutex> lock(mu_);
  return plant_.state().v_mps;
}
double World::last_cmd_v() const {
  std::lock_guard<std::mutex> lock(mu_);
  return cmd_v_;
}

void World::loop() {
  // The double plays hardware, which load never stalls: where the controller's loop gets
  // SCHED_FIFO (tests run as root), so does this thread (above the controller's input threads,
  // below its loop). Otherwise a burst of load stalled it while the loop ran on, and the
  // controller faulted in IDLE (CAN write failed / chassis feedback lost) before the test began.
  sched_param sp{};
  sp.sched_priority = 75;
  (void)pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);  // refused: ordinary priority
  // The simulated time is the wall time since start, stepped every 2 ms.
  common::SteadyClock clock;
  const int64_t t0_ns = clock.now_ns();
  const double epoch_period_s = 1.0 / cfg_.gnss_rate_hz;
  double t_s = 0.0, next_epoch_s = epoch_period_s;
  while (!stop_) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const double now_s = static_cast<double>(clock.now_ns() - t0_ns) * 1e-9;
    bus_.poll([&](const can_frame& f) {
      if (const auto m = firmware::decode_motion_command(f)) {
        std::lock_guard<std::mutex> lock(mu_);
        cmd_v_ = m->linear_mps;
        ++commands_;
      }
      chassis_.on_frame(f, now_s);
    });
    can_mode_ = chassis_.can_mode();
    chassis_.set_estop(estop);
    sim::PlantState truth;
    {
      std::lock_guard<std::mutex> lock(mu_);
      chassis_.drive(plant_, t_s);
      if (now_s > t_s) plant_.step(now_s - t_s);
      t_s = now_s;
      truth = plant_.state();
    }
    for (const can_frame& f : chassis_.feedback(plant_, t_s)) {
      if (!feedback_cut) bus_.send(f);
    }
    if (t_s < next_epoch_s) continue;
    next_epoch_s += epoch_period_s;
    const sim::RtkEpoch e = receiver_.sample(
        t_s, {truth.pose, truth.v_mps, truth.v_lateral_mps, truth.omega_radps}, sim::FixMode::kFixed);
    if (gnss_cut) continue;
    for (const std::string& s : sim::nmea_sentences(e, kUtcStartUs + static_cast<int64_t>(t_s * 1e6))) {
      pty_.write(s);
    }
  }
}

}  // namespace orchard::testing
