#include "tools/sim/test_paths.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "common/angles.hpp"

namespace orchard::sim {
namespace {

using common::PathSample;
using common::SegmentKind;

void check(const TwoRowConfig& c) {
  if (!(c.row_length_m > 0.0 && c.row_spacing_m > 0.0 && c.sample_step_m > 0.0 &&
        c.speed_mps > 0.0 && c.comb_headland_m >= 0.0 && c.smooth_ramp_fraction > 0.0 &&
        c.smooth_ramp_fraction <= 1.0)) {
    throw std::invalid_argument("TwoRowConfig: lengths, step and speed must be positive");
  }
}

// Points from a to b (a excluded) every ~step.
void append_line(std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& a,
                 const Eigen::Vector2d& b, double step) {
  const int n = std::max(1, static_cast<int>(std::round((b - a).norm() / step)));
  for (int i = 1; i <= n; ++i) pts.push_back(a + (b - a) * (static_cast<double>(i) / n));
}

// Curvature of the turn at normalised arc length u in [0, 1], for unit peak curvature.
double turn_shape(double u, double ramp) {
  const double half = 0.5 * ramp;  // each ramp spans `half` of the turn
  const double d = std::min(u, 1.0 - u);
  if (d >= half) return 1.0;
  return 0.5 * (1.0 - std::cos(common::kPi * d / half));
}

struct TurnShape {
  double length_m;
  double peak_curvature_radpm;
};

// Heading must turn by pi; the lateral offset then fixes the length (it scales linearly).
TurnShape solve_turn(double spacing_m, double ramp) {
  constexpr int kN = 20000;
  double area = 0.0;  // integral of the unit shape over u in [0, 1]
  for (int i = 0; i < kN; ++i) area += turn_shape((i + 0.5) / kN, ramp) / kN;
  // For length S and peak k: k * S * area = pi. Offset(S) = S * integral sin(theta(u)).
  const double k_times_s = common::kPi / area;
  double theta = 0.0, offset_per_s = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double u = (i + 0.5) / kN;
    const double dtheta = k_times_s * turn_shape(u, ramp) / kN;
    offset_per_s += std::sin(theta + 0.5 * dtheta) / kN;
    theta += dtheta;
  }
  const double s = spacing_m / offset_per_s;
  return {s, k_times_s / s};
}

void push(std::vector<PathSample>& out, double x, double y, double yaw, double k, double v,
          SegmentKind kind) {
  PathSample p;
  p.x_m = x;
  p.y_m = y;
  p.yaw_rad = common::wrap_angle(yaw);
  p.curvature_radpm = k;
  p.speed_mps = v;
  p.kind = kind;
  p.s_m = out.empty() ? 0.0
                      : out.back().s_m + std::hypot(x - out.back().x_m, y - out.back().y_m);
  out.push_back(p);
}

// v <= sqrt(a_lat / |kappa|), then forward and backward passes with the acceleration limit.
void apply_speed_profile(std::vector<PathSample>& s, double a_lat, double accel) {
  if (a_lat <= 0.0 || s.size() < 2) return;
  for (PathSample& p : s) {
    if (std::abs(p.curvature_radpm) > 1e-9) {
      p.speed_mps = std::min(p.speed_mps, std::sqrt(a_lat / std::abs(p.curvature_radpm)));
    }
  }
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double ds = s[i].s_m - s[i - 1].s_m;
    s[i].speed_mps = std::min(s[i].speed_mps, std::sqrt(s[i - 1].speed_mps * s[i - 1].speed_mps + 2 * accel * ds));
  }
  for (std::size_t i = s.size() - 1; i-- > 0;) {
    const double ds = s[i + 1].s_m - s[i].s_m;
    s[i].speed_mps = std::min(s[i].speed_mps, std::sqrt(s[i + 1].speed_mps * s[i + 1].speed_mps + 2 * accel * ds));
  }
}

}  // namespace

common::Path make_comb_path(const TwoRowConfig& c) {
  check(c);
  const Eigen::Vector2d o(c.start_x_m, c.start_y_m);
  const Eigen::Vector2d row_end = o + Eigen::Vector2d(c.row_length_m, 0.0);
  const Eigen::Vector2d c1 = row_end + Eigen::Vector2d(c.comb_headland_m, 0.0);
  const Eigen::Vector2d c2 = c1 + Eigen::Vector2d(0.0, c.row_spacing_m);
  const Eigen::Vector2d row2_start = row_end + Eigen::Vector2d(0.0, c.row_spacing_m);
  const Eigen::Vector2d row2_end = o + Eigen::Vector2d(0.0, c.row_spacing_m);
  std::vector<Eigen::Vector2d> pts{o};
  append_line(pts, o, row_end, c.sample_step_m);
  const std::size_t turn_first = pts.size();
  append_line(pts, row_end, c1, c.sample_step_m);
  append_line(pts, c1, c2, c.sample_step_m);
  append_line(pts, c2, row2_start, c.sample_step_m);
  const std::size_t turn_last = pts.size() - 1;
  append_line(pts, row2_start, row2_end, c.sample_step_m);
  common::Path path = common::Path::from_points(pts, c.speed_mps, SegmentKind::kRow);
  for (std::size_t i = turn_first; i < turn_last; ++i) {
    path.mutable_samples()[i].kind = SegmentKind::kHeadlandTurn;
  }
  return path;
}

common::Path make_smooth_path(const TwoRowConfig& c) {
  check(c);
  const TurnShape turn = solve_turn(c.row_spacing_m, c.smooth_ramp_fraction);
  std::vector<PathSample> out;
  const double x0 = c.start_x_m, y0 = c.start_y_m;
  const int n_row = std::max(1, static_cast<int>(std::round(c.row_length_m / c.sample_step_m)));
  for (int i = 0; i <= n_row; ++i) {
    push(out, x0 + c.row_length_m * i / n_row, y0, 0.0, 0.0, c.speed_mps, SegmentKind::kRow);
  }
  // Integrate the curvature profile finely; keep a sample every sample_step_m.
  const int n_turn = std::max(2, static_cast<int>(std::round(turn.length_m / c.sample_step_m)));
  constexpr int kSub = 50;
  const double h = turn.length_m / (n_turn * kSub);
  double x = x0 + c.row_length_m, y = y0, theta = 0.0;
  for (int i = 0; i < n_turn; ++i) {
    for (int j = 0; j < kSub; ++j) {
      const double u = (i * kSub + j + 0.5) / (n_turn * kSub);
      const double dtheta = turn.peak_curvature_radpm * turn_shape(u, c.smooth_ramp_fraction) * h;
      x += std::cos(theta + 0.5 * dtheta) * h;
      y += std::sin(theta + 0.5 * dtheta) * h;
      theta += dtheta;
    }
    const double u = static_cast<double>(i + 1) / n_turn;
    const SegmentKind kind = (i + 1 == n_turn) ? SegmentKind::kRow : SegmentKind::kHeadlandTurn;
    push(out, x, y, theta, turn.peak_curvature_radpm * turn_shape(u, c.smooth_ramp_fraction),
         c.speed_mps, kind);
  }
  // Remove the integration's tiny closure error so the second row is exactly straight.
  const double row2_y = y0 + c.row_spacing_m;
  out.back().y_m = row2_y;
  out.back().x_m = x0 + c.row_length_m;
  out.back().yaw_rad = common::kPi;
  for (int i = 1; i <= n_row; ++i) {
    push(out, x0 + c.row_length_m * (1.0 - static_cast<double>(i) / n_row), row2_y, common::kPi,
         0.0, c.speed_mps, SegmentKind::kRow);
  }
  apply_speed_profile(out, c.turn_lateral_accel_mps2, c.profile_accel_mps2);
  return common::Path(std::move(out));
}

}  // namespace orchard::sim
