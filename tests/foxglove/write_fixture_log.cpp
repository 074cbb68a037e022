// Test fixture: writes an lcm-logger log with every kind of channel the MCAP export and the
// bridge convert: a closed-loop run of the controller core on the simulator's plant (PATH,
// DRIVE_CMD, TRACKING, CONTROLLER_STATUS, CHASSIS_STATE, GNSS_FIX, SIM_TRUTH), plus a
// GRID_MAP, LIDAR_POINTS, ROBOT_POSE and a channel no converter knows.
//   write_fixture_log OUT.lcmlog
#include <orchard/grid_map_t.hpp>
#include <orchard/point_cloud_t.hpp>
#include <orchard/robot_pose_t.hpp>

#include <cmath>
#include <iostream>

#include "common/atomic_file.hpp"
#include "lcm_adapt/encode.hpp"
#include "lcm_log/event_log.hpp"
#include "tools/replay/tests/synthetic_run.hpp"
#include "tools/sim/test_paths.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_fixture_log OUT.lcmlog\n";
    return 1;
  }
  using namespace orchard;
  replay::ResimConfig cfg;
  cfg.rate_hz = 20.0;
  cfg.noise_seeds = 1;
  const common::Path path = sim::make_smooth_path();
  std::vector<uint8_t> log =
      replay::testing::record_synthetic_run(
          path, replay::pure_pursuit_gains(1.0, 1.0, 0.5, 0.5, 0.0), cfg, 3).log_bytes;
  const lcm_log::EventLog parsed = lcm_log::parse_event_log(log);
  int64_t t_us = parsed.events.back().timestamp_us;
  int64_t n = parsed.events.back().event_number + 1;
  for (int k = 0; k < 5; ++k) {
    t_us += 100'000;
    orchard::grid_map_t g;
    g.utime = t_us;
    g.frame = "map";
    g.resolution_m = 0.2;
    g.origin_x_m = -5.0;
    g.origin_y_m = -5.0;
    g.width = 50;
    g.height = 40;
    g.num_cells = g.width * g.height;
    g.cells.assign(static_cast<std::size_t>(g.num_cells), 0);
    for (int i = 0; i < g.num_cells; i += 7) g.cells[static_cast<std::size_t>(i)] = 100;
    lcm_log::append_event(log, n++, t_us, "GRID_MAP", lcm_adapt::encode_message(g));

    orchard::point_cloud_t c{};
    c.utime = t_us;
    c.scan_id = k;
    c.sensor = "os1-64";
    c.num_points = 360;
    for (int i = 0; i < c.num_points; ++i) {
      const double a = i * M_PI / 180.0;
      c.x.push_back(static_cast<float>(5.0 * std::cos(a)));
      c.y.push_back(static_cast<float>(5.0 * std::sin(a)));
      c.z.push_back(0.5f);
      c.intensity.push_back(static_cast<float>(i));
      c.ring.push_back(static_cast<int16_t>(i % 64));
      c.time_offset_s.push_back(static_cast<float>(i) * 1e-4f);
    }
    c.pose_valid = 1;
    c.pose_xyz_m[2] = 1.2;
    c.pose_quat_wxyz[0] = 1.0;
    lcm_log::append_event(log, n++, t_us, "LIDAR_POINTS", lcm_adapt::encode_message(c));

    orchard::robot_pose_t p{};
    p.utime = t_us;
    p.x_m = k;
    p.yaw_rad = 0.1 * k;
    p.source = orchard::robot_pose_t::SOURCE_RTK;
    lcm_log::append_event(log, n++, t_us, "ROBOT_POSE", lcm_adapt::encode_message(p));

    const std::vector<uint8_t> foreign{0xde, 0xad, 0xbe, 0xef};
    lcm_log::append_event(log, n++, t_us, "SOMEONE_ELSES_CHANNEL", foreign);
  }
  common::write_file_atomically(argv[1], std::span<const uint8_t>(log));
  std::cout << "wrote " << argv[1] << ": " << log.size() << " bytes\n";
  return 0;
}
