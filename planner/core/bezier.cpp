#include "planner/core/bezier.hpp"

#include <algorithm>
#include <cmath>

namespace orchard::planner {
namespace {

// Shape constants of the cubic Bezier spiral (Yang & Sukkarieh 2010): g = c2*h, h = c3*d.
constexpr double kC2 = 0.58;
constexpr double kC3 = (kC2 + 4.0) / (7.2364 + 6.0);
constexpr double kMaxDeflectionRad = 3.05;  // beyond this the spiral degenerates (d -> inf)

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

Eigen::Vector2d CubicBezier::point(double t) const {
  // Paper P3 (cubic Bezier): B(t) = (1-t)^3 P0 + 3(1-t)^2 t P1 + 3(1-t) t^2 P2 + t^3 P3.
  const double u = 1.0 - t;
  return u * u * u * p[0] + 3.0 * u * u * t * p[1] + 3.0 * u * t * t * p[2] + t * t * t * p[3];
}

Eigen::Vector2d CubicBezier::d1(double t) const {
  const double u = 1.0 - t;
  return 3.0 * u * u * (p[1] - p[0]) + 6.0 * u * t * (p[2] - p[1]) + 3.0 * t * t * (p[3] - p[2]);
}

Eigen::Vector2d CubicBezier::d2(double t) const {
  return 6.0 * (1.0 - t) * (p[2] - 2.0 * p[1] + p[0]) + 6.0 * t * (p[3] - 2.0 * p[2] + p[1]);
}

double CubicBezier::curvature(double t) const {
  // Paper P4 (curvature under the kinematic limit): kappa = (B' x B'') / |B'|^3 <= 1/R_min, and
  // continuous across pieces (continuous second derivative, G2).
  const Eigen::Vector2d a = d1(t);
  const double n = a.norm();
  if (n < 1e-12) return 0.0;
  return cross(a, d2(t)) / (n * n * n);
}

double CubicBezier::yaw(double t) const {
  const Eigen::Vector2d a = d1(t);
  return std::atan2(a.y(), a.x());
}

double CubicBezier::length(double t0, double t1) const {
  static constexpr double kX[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                                   0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                                   0.9445750230732326, 0.9894009349916499};
  static constexpr double kW[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                   0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                   0.0622535239386479, 0.0271524594117541};
  const double half = 0.5 * (t1 - t0), mid = 0.5 * (t1 + t0);
  double sum = 0.0;
  for (int i = 0; i < 8; ++i) {
    sum += kW[i] * (d1(mid + half * kX[i]).norm() + d1(mid - half * kX[i]).norm());
  }
  return sum * half;
}

double CubicBezier::max_abs_curvature(int samples) const {
  double m = 0.0;
  for (int i = 0; i <= samples; ++i) m = std::max(m, std::abs(curvature(static_cast<double>(i) / samples)));
  return m;
}

G2Corner make_g2_corner(const Eigen::Vector2d& vertex, const Eigen::Vector2d& dir_in,
                        const Eigen::Vector2d& dir_out, double tangent_length_m) {
  const double d = tangent_length_m;
  const double h = kC3 * d, g = kC2 * h;
  const Eigen::Vector2d u1 = -dir_in;   // from the vertex back along the incoming line
  const Eigen::Vector2d u2 = dir_out;   // from the vertex along the outgoing line
  G2Corner c;
  c.tangent_length_m = d;
  const Eigen::Vector2d b0 = vertex + d * u1, b1 = b0 - g * u1, b2 = b1 - h * u1;
  const Eigen::Vector2d e0 = vertex + d * u2, e1 = e0 - g * u2, e2 = e1 - h * u2;
  // Paper P4 (curvature continuity): the junction is the midpoint of b2-e2, so both spirals end
  // on that common tangent (G1), and by mirror symmetry about the bisector their end
  // curvatures are equal (G2); at b0 and e0 the curvature is 0, as on the straights.
  const Eigen::Vector2d joint = 0.5 * (b2 + e2);
  c.in.p = {b0, b1, b2, joint};
  c.out.p = {joint, e2, e1, e0};
  return c;
}

double g2_unit_sharpness(double deflection_rad) {
  const double a = std::abs(deflection_rad);
  const G2Corner unit = make_g2_corner(Eigen::Vector2d::Zero(), {1.0, 0.0}, {std::cos(a), std::sin(a)}, 1.0);
  // The two halves are mirror images: the incoming spiral carries the maximum.
  constexpr int kSamples = 96;
  double best = 0.0, k_prev = unit.in.curvature(0.0);
  for (int i = 1; i <= kSamples; ++i) {
    const double t0 = static_cast<double>(i - 1) / kSamples, t1 = static_cast<double>(i) / kSamples;
    const double k = unit.in.curvature(t1);
    const double ds = unit.in.d1(0.5 * (t0 + t1)).norm() * (t1 - t0);
    best = std::max(best, std::abs(k - k_prev) / std::max(ds, 1e-12));
    k_prev = k;
  }
  return 1.05 * best;  // margin for the sampling of the peak
}

std::optional<double> g2_min_tangent_length(double deflection_rad, double kappa_max_radpm,
                                            double sharpness_max_radpm2) {
  const double a = std::abs(deflection_rad);
  if (a < 1e-9) return 0.0;
  if (a > kMaxDeflectionRad || !(kappa_max_radpm > 0.0)) return std::nullopt;
  // Yang & Sukkarieh: the curvature peaks at the junction, kappa_max = K cos^2(b) / (d sin(b))
  // with b half the deflection, K = (c2 + 4)^2 / (54 c3). Solve for d.
  const double b = 0.5 * a;
  const double k = (kC2 + 4.0) * (kC2 + 4.0) / (54.0 * kC3);
  const double d_kappa = (1.0 + 1e-6) * k * std::sin(b) / (kappa_max_radpm * std::cos(b) * std::cos(b));
  if (!(sharpness_max_radpm2 > 0.0)) return d_kappa;
  return std::max(d_kappa, std::sqrt(g2_unit_sharpness(a) / sharpness_max_radpm2));
}

}  // namespace orchard::planner
