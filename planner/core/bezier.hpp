#pragma once
/// Cubic Bezier curves and the G2 corner: two mirrored cubic Bezier spirals replacing a
/// polyline corner, curvature zero where they meet the straights and continuous (G2) at their
/// junction (after Yang & Sukkarieh's G2CBS construction).

#include <Eigen/Core>
#include <array>
#include <optional>

namespace orchard::planner {

struct CubicBezier {
  std::array<Eigen::Vector2d, 4> p;  ///< control points [m]

  Eigen::Vector2d point(double t) const;
  Eigen::Vector2d d1(double t) const;  ///< dB/dt [m]
  Eigen::Vector2d d2(double t) const;  ///< d2B/dt2 [m]
  /// Signed curvature from the analytic derivatives (left positive) [1/m].
  double curvature(double t) const;
  /// Tangent direction [rad].
  double yaw(double t) const;
  /// Arc length by 16-point Gauss-Legendre quadrature over [t0, t1] [m].
  double length(double t0 = 0.0, double t1 = 1.0) const;
  /// Largest |curvature| found by dense sampling [1/m].
  double max_abs_curvature(int samples = 128) const;
};

/// The two halves of a G2 corner, in travel order (incoming spiral, then outgoing spiral).
struct G2Corner {
  CubicBezier in;
  CubicBezier out;
  double tangent_length_m = 0.0;  ///< distance from the vertex to where each spiral starts [m]
};

/// The G2 corner at `vertex` for travel along unit `dir_in` then unit `dir_out`, starting
/// `tangent_length_m` before the vertex on the incoming line and ending as far after it.
G2Corner make_g2_corner(const Eigen::Vector2d& vertex, const Eigen::Vector2d& dir_in,
                        const Eigen::Vector2d& dir_out, double tangent_length_m);

/// Largest |dkappa/ds| of the G2 corner with tangent length 1 m (it scales as 1/d^2) [1/m^2].
double g2_unit_sharpness(double deflection_rad);

/// The smallest tangent length whose G2 corner keeps |kappa| <= kappa_max and, when
/// sharpness_max > 0, |dkappa/ds| <= sharpness_max, for a heading change `deflection_rad` in
/// [0, pi) (0 for a straight joint); nullopt for near-reversals.
std::optional<double> g2_min_tangent_length(double deflection_rad, double kappa_max_radpm,
                                            double sharpness_max_radpm2 = 0.0);

}  // namespace orchard::planner
