#pragma once
// Shared by the loop tests: a ControlLoop on a socketpair "bus" with healthy inputs.

#include <sys/socket.h>
#include <unistd.h>

#include <memory>
#include <vector>

#include "firmware_host/drivers/agilex_protocol.hpp"
#include "firmware_host/rt/control_loop.hpp"

namespace orchard::firmware::testing {

inline common::Path straight_path(double length_m) {
  std::vector<Eigen::Vector2d> pts;
  for (double x = 0.0; x <= length_m + 1e-9; x += 0.05) pts.emplace_back(x, 0.0);
  return common::Path::from_points(pts, 1.0);
}

struct LoopFixture {
  explicit LoopFixture(double rate_hz = 50.0, const ControllerConfig& controller = {}) {
    int sv[2];
    ::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK, 0, sv);
    peer = sv[1];
    can = std::make_unique<FdCanTransport>(sv[0], "pair");
    LoopConfig lc;
    lc.rate_hz = rate_hz;
    loop = std::make_unique<ControlLoop>(lc, controller, *can, protocol, estop, wall);
  }
  ~LoopFixture() { ::close(peer); }

  void set_path(int64_t id, double length_m = 30.0) {
    PathSnapshot& s = loop->paths().back();
    s.path = straight_path(length_m);
    s.path_id = id;
    s.valid = true;
    s.present = true;
    loop->paths().publish();
  }
  /// Healthy GNSS at the origin heading east, and chassis feedback, stamped `now_ns`.
  void feed(int64_t now_ns, double x_m = 0.0, uint8_t vehicle_state = 0) {
    GnssFix f;
    f.seq = ++seq;
    f.position_time_ns = f.heading_time_ns = now_ns;
    f.position_valid = f.heading_valid = true;
    f.quality = 4;
    f.east_m = x_m;
    f.heading_true_deg = 90.0;
    loop->gnss().write(f);
    ChassisFeedback c;
    c.system_time_ns = c.motion_time_ns = now_ns;
    c.vehicle_state = vehicle_state;
    loop->chassis().write(c);
  }
  /// The motion commands the "chassis" received so far.
  std::vector<MotionCommand> drain() {
    std::vector<MotionCommand> out;
    can_frame f{};
    while (::recv(peer, &f, sizeof(f), 0) == static_cast<ssize_t>(sizeof(f))) {
      if (auto m = decode_motion_command(f)) out.push_back(*m);
    }
    return out;
  }

  int peer = -1;
  std::unique_ptr<FdCanTransport> can;
  AgilexChassis protocol;
  FakeEstop estop;
  common::WallClock wall;
  std::unique_ptr<ControlLoop> loop;
  int64_t seq = 0;
};

}  // namespace orchard::firmware::testing
