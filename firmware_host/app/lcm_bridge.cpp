#include "firmware_host/app/lcm_bridge.hpp"

#include <orchard_lcm/channels.hpp>

#include "common/clock.hpp"

namespace orchard::firmware {

namespace ch = orchard::channels;

LcmBridge::LcmBridge(lcm::LCM& lcm, ControlLoop& loop, const BridgeConfig& config,
                     CountersFn counters, std::function<void(const std::string&)> log)
    : lcm_(lcm),
      loop_(loop),
      config_(config),
      counters_(std::move(counters)),
      log_(std::move(log)),
      wall_(config.wall != nullptr ? *config.wall : default_wall_),
      mono_(config.mono != nullptr ? *config.mono : default_mono_) {
  lcm_.subscribe(ch::kPath, &LcmBridge::on_path, this);
  lcm_.subscribe(ch::kControlRequest, &LcmBridge::on_request, this);
}

ClockPair LcmBridge::clocks() const {
  return {mono_.now_ns(), wall_.now_ns() / 1000};
}

void LcmBridge::on_path(const lcm::ReceiveBuffer*, const std::string&, const orchard::path_t* msg) {
  std::string error;
  auto path = to_core(*msg, error);
  if (path) {
    if (auto why = common::validate_path(*path, config_.path_limits)) error = *why;
  }
  // A rejected path still replaces the held one: following an older path after the operator
  // sent a new one would be wrong; the loop faults (invalid path) if it was following.
  PathSnapshot& slot = loop_.paths().back();
  slot.path_id = msg->path_id;
  slot.present = true;
  slot.valid = error.empty();
  if (path) {
    slot.path = std::move(*path);
  } else {
    slot.path = common::Path();
  }
  loop_.paths().publish();
  if (error.empty()) {
    log_("PATH " + std::to_string(msg->path_id) + " accepted: " +
         std::to_string(msg->num_samples) + " samples, " + std::to_string(slot.path.length_m()) + " m");
  } else {
    log_("PATH " + std::to_string(msg->path_id) + " rejected: " + error);
  }
}

void LcmBridge::on_request(const lcm::ReceiveBuffer*, const std::string&,
                           const orchard::control_request_t* msg) {
  if (msg->command < 1 || msg->command > 6) {
    log_("CONTROL_REQUEST with unknown command " + std::to_string(msg->command) + " ignored");
    return;
  }
  if (!loop_.requests().try_push({static_cast<Request>(msg->command), msg->path_id})) {
    log_("CONTROL_REQUEST dropped: request queue full");
    return;
  }
  log_("CONTROL_REQUEST command " + std::to_string(msg->command) + " path " +
       std::to_string(msg->path_id));
}

void LcmBridge::flush_telemetry() {
  const ClockPair c = clocks();
  while (auto rec = loop_.telemetry().try_pop()) {
    if (rec->gnss_present) {
      const orchard::gnss_fix_t fix = to_gnss_fix(rec->gnss, c);
      lcm_.publish(ch::kGnssFix, &fix);
    }
    if (rec->out.pose_valid) {
      const orchard::robot_pose_t pose = to_robot_pose(*rec);
      lcm_.publish(ch::kRobotPose, &pose);
    }
    const orchard::drive_cmd_t cmd = to_drive_cmd(*rec);
    lcm_.publish(ch::kDriveCmd, &cmd);
    const orchard::tracking_t trk = to_tracking(*rec);
    lcm_.publish(ch::kTracking, &trk);
  }
}

void LcmBridge::publish_status() {
  const auto s = loop_.status().read();
  if (!s) return;
  const orchard::controller_status_t m = to_status(*s, counters_(), wall_.now_ns() / 1000);
  lcm_.publish(ch::kControllerStatus, &m);
}

void LcmBridge::run(const std::atomic<bool>& stop) {
  const common::Clock& clock = mono_;
  const auto status_period_ns = static_cast<int64_t>(1e9 / config_.status_rate_hz);
  int64_t next_status = clock.now_ns();
  while (!stop.load(std::memory_order_acquire)) {
    lcm_.handleTimeout(2);
    flush_telemetry();
    if (loop_.chassis().version() != chassis_version_) {
      chassis_version_ = loop_.chassis().version();
      if (auto fb = loop_.chassis().read()) {
        const orchard::chassis_state_t m = to_chassis_state(*fb, wall_.now_ns() / 1000);
        lcm_.publish(ch::kChassisState, &m);
      }
    }
    const int64_t now = clock.now_ns();
    if (now >= next_status) {
      publish_status();
      next_status = now + status_period_ns;
    }
  }
  flush_telemetry();
  publish_status();
}

}  // namespace orchard::firmware
