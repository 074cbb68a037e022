#include "planner/core/speed_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace orchard::planner {

void validate(const SpeedProfileConfig& c) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("SpeedProfileConfig: ") + name + " must be positive");
    }
  };
  positive(c.cruise_speed_mps, "cruise_speed_mps");
  positive(c.turn_speed_mps, "turn_speed_mps");
  positive(c.transit_speed_mps, "transit_speed_mps");
  positive(c.lateral_accel_mps2, "lateral_accel_mps2");
  positive(c.accel_mps2, "accel_mps2");
  positive(c.decel_mps2, "decel_mps2");
  if (!(c.start_speed_mps >= 0.0)) throw std::invalid_argument("SpeedProfileConfig: start_speed_mps must be >= 0");
}

void apply_speed_profile(std::vector<common::PathSample>& samples, const SpeedProfileConfig& c) {
  if (samples.empty()) return;
  for (auto& p : samples) {
    double cap = c.cruise_speed_mps;
    if (p.kind == common::SegmentKind::kHeadlandTurn) cap = std::min(cap, c.turn_speed_mps);
    if (p.kind == common::SegmentKind::kTransit) cap = c.transit_speed_mps;
    const double k = std::abs(p.curvature_radpm);
    if (k > 1e-9) cap = std::min(cap, std::sqrt(c.lateral_accel_mps2 / k));
    p.speed_mps = cap;
  }
  samples.front().speed_mps = std::min(samples.front().speed_mps, c.start_speed_mps);
  samples.back().speed_mps = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) {  // v^2 = v0^2 + 2 a ds
    const double ds = samples[i].s_m - samples[i - 1].s_m;
    const double v0 = samples[i - 1].speed_mps;
    samples[i].speed_mps = std::min(samples[i].speed_mps, std::sqrt(v0 * v0 + 2.0 * c.accel_mps2 * ds));
  }
  for (std::size_t i = samples.size() - 1; i-- > 0;) {
    const double ds = samples[i + 1].s_m - samples[i].s_m;
    const double v1 = samples[i + 1].speed_mps;
    samples[i].speed_mps = std::min(samples[i].speed_mps, std::sqrt(v1 * v1 + 2.0 * c.decel_mps2 * ds));
  }
}

}  // namespace orchard::planner
