// The drive through the simulator's tracked-vehicle plant, steered along the route by pure
// pursuit, so that the true trajectory carries the plant's delay, lag, slip and roughness.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/angles.hpp"
#include "tools/sim/vehicle_plant.hpp"
#include "tools/vineyard/drive.hpp"

namespace orchard::vineyard {

Trajectory drive_route_plant(const World& world, const common::Path& route,
                             const DriveConfig& c) {
  if (!(c.lookahead_m > 0.1)) throw std::invalid_argument("drive.lookahead_m must be > 0.1 m");
  sim::VehiclePlantConfig pc;
  pc.surface = sim::surface_preset(c.surface);
  pc.seed = c.plant_seed;
  pc.max_accel_mps2 = std::max(pc.max_accel_mps2, c.accel_mps2);
  const common::PathSample first = route.at(0.0);
  sim::VehiclePlant plant(pc, common::Se2{first.x_m, first.y_m, first.yaw_rad});
  const double length = route.length_m(), dt = 1.0 / c.rate_hz;
  const double limit_s = c.max_duration_s > 0 ? c.max_duration_s : 3.0 * length / c.speed_mps + 60;
  std::vector<TrajectorySample> out;
  double s_hint = 0.0, v_cmd = 0.0;
  for (int i = 0;; ++i) {
    const sim::PlantState& st = plant.state();
    const Eigen::Vector2d p(st.pose.x_m, st.pose.y_m);
    const common::PathProjection proj = route.project_near(p, s_hint, 1.0, 3.0);
    s_hint = proj.s_m;
    TrajectorySample s;
    s.t_s = i * dt;
    s.p_map_m = {p.x(), p.y(), 0.0};
    s.yaw_rad = st.pose.yaw_rad;
    s.v_mps = st.v_mps;
    s.omega_radps = st.omega_radps;
    s.s_m = proj.s_m;
    place_on_terrain(world, s);
    out.push_back(s);
    const double remaining = length - proj.s_m;
    const bool arrived = remaining < 0.05 && std::abs(st.v_mps) < 0.02;
    if (arrived || s.t_s >= limit_s) break;
    // Speed: ramp up at accel_mps2, brake to stop at the route's end.
    const double v_stop = std::sqrt(2.0 * c.accel_mps2 * std::max(0.0, remaining - 0.02));
    v_cmd = std::min({c.speed_mps, v_cmd + c.accel_mps2 * dt, v_stop});
    // Pure pursuit on the look-ahead point: omega = 2 v sin(alpha) / Ld.
    const common::PathSample target = route.at(proj.s_m + c.lookahead_m);
    const double alpha = common::wrap_angle(
        std::atan2(target.y_m - p.y(), target.x_m - p.x()) - st.pose.yaw_rad);
    const double ld = std::max(std::hypot(target.x_m - p.x(), target.y_m - p.y()), 0.2);
    plant.command(v_cmd, 2.0 * std::max(v_cmd, 0.05) * std::sin(alpha) / ld);
    plant.step(dt);
  }
  return Trajectory(std::move(out), c.rate_hz);
}

}  // namespace orchard::vineyard
