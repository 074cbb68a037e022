#include "planner/core/smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "planner/core/reasons.hpp"

namespace orchard::planner {
namespace {

using common::SegmentKind;

int rank(SegmentKind k) {
  switch (k) {
    case SegmentKind::kHeadlandTurn: return 2;
    case SegmentKind::kTransit: return 1;
    default: return 0;
  }
}

double deflection(const Eigen::Vector2d& in, const Eigen::Vector2d& out) {
  return std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
}

Primitive line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, SegmentKind kind) {
  Primitive p;
  p.a_m = a;
  p.b_m = b;
  p.kind = kind;
  p.length_m = (b - a).norm();
  return p;
}

Primitive curve(const CubicBezier& c, SegmentKind kind) {
  Primitive p;
  p.is_curve = true;
  p.curve = c;
  p.kind = kind;
  p.length_m = c.length();
  return p;
}

// Samples one Bezier primitive at local arc lengths s0, s0+ds, ... < length.
void sample_curve(const Primitive& prim, double s_offset, double first_local, double ds,
                  std::vector<common::PathSample>& out) {
  constexpr int kTable = 64;
  double cum[kTable + 1];
  cum[0] = 0.0;
  for (int i = 0; i < kTable; ++i) {
    cum[i + 1] = cum[i] + prim.curve.length(static_cast<double>(i) / kTable,
                                             static_cast<double>(i + 1) / kTable);
  }
  const double total = cum[kTable];
  int seg = 0;
  for (double s = first_local; s < total - 1e-9; s += ds) {
    while (seg < kTable - 1 && cum[seg + 1] < s) ++seg;
    double t = (seg + (s - cum[seg]) / std::max(1e-12, cum[seg + 1] - cum[seg])) / kTable;
    for (int it = 0; it < 2; ++it) {  // Newton on arc length
      const double err = prim.curve.length(static_cast<double>(seg) / kTable, t) + cum[seg] - s;
      t = std::clamp(t - err / std::max(1e-9, prim.curve.d1(t).norm()), 0.0, 1.0);
    }
    common::PathSample p;
    const Eigen::Vector2d xy = prim.curve.point(t);
    p.x_m = xy.x();
    p.y_m = xy.y();
    p.yaw_rad = prim.curve.yaw(t);
    p.curvature_radpm = prim.curve.curvature(t);
    p.s_m = s_offset + s;
    p.kind = prim.kind;
    out.push_back(p);
  }
}

}  // namespace

SegmentKind stronger_kind(SegmentKind a, SegmentKind b) { return rank(a) >= rank(b) ? a : b; }

double corner_tangent_m(double deflection_rad, const SmoothingConfig& config) {
  const auto d = g2_min_tangent_length(deflection_rad, 1.0 / config.r_min_m, config.max_sharpness_radpm2);
  return d ? *d * std::max(1.0, config.corner_slack) : 1e9;
}

std::vector<Waypoint> simplify_polyline(const std::vector<Waypoint>& polyline) {
  std::vector<Waypoint> out;
  for (const Waypoint& w : polyline) {
    if (!out.empty() && (w.p_m - out.back().p_m).norm() < 1e-6) {
      out.back().kind = w.kind;  // the merged vertex leaves along the later one's segment
      out.back().fixed = out.back().fixed || w.fixed;
      continue;
    }
    if (out.size() >= 2) {
      const Eigen::Vector2d in = (out.back().p_m - out[out.size() - 2].p_m).normalized();
      const Eigen::Vector2d next = (w.p_m - out.back().p_m).normalized();
      if (std::abs(deflection(in, next)) < 1e-9 && out[out.size() - 2].kind == out.back().kind &&
          !out.back().fixed) {
        out.pop_back();
      }
    }
    out.push_back(w);
  }
  return out;
}

SmoothResult sharp_polyline(const std::vector<Waypoint>& polyline) {
  SmoothResult r;
  const std::vector<Waypoint> w = simplify_polyline(polyline);
  if (w.size() < 2) {
    r.reason = "path needs at least two distinct points";
    return r;
  }
  for (std::size_t i = 0; i + 1 < w.size(); ++i) r.primitives.push_back(line(w[i].p_m, w[i + 1].p_m, w[i].kind));
  r.ok = true;
  return r;
}

SmoothResult smooth_polyline(const std::vector<Waypoint>& polyline, const SmoothingConfig& config,
                             CornerFallback fallback) {
  SmoothResult r;
  const std::vector<Waypoint> w = simplify_polyline(polyline);
  if (w.size() < 2) {
    r.reason = "path needs at least two distinct points";
    return r;
  }
  const std::size_t n = w.size();
  const bool sharpen = fallback == CornerFallback::kSharp;
  std::vector<double> d(n, 0.0);  // tangent length per vertex (0 at the ends and sharp corners)
  std::vector<bool> sharp(n, false);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d in = (w[i].p_m - w[i - 1].p_m).normalized();
    const Eigen::Vector2d out = (w[i + 1].p_m - w[i].p_m).normalized();
    d[i] = corner_tangent_m(deflection(in, out), config);
    if (d[i] >= 1e9) {
      if (!sharpen) {
        r.reason = "corner at " + xy(w[i].p_m) + " reverses direction";
        return r;
      }
      d[i] = 0.0;
      sharp[i] = true;
    }
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double len = (w[i + 1].p_m - w[i].p_m).norm();
    if (d[i] + d[i + 1] <= len + 1e-9) continue;
    if (!sharpen) {
      r.reason = "segment " + xy(w[i].p_m) + " -> " + xy(w[i + 1].p_m) + " is " +
                 std::to_string(len) + " m but its corners need " + std::to_string(d[i] + d[i + 1]) +
                 " m for R_min " + std::to_string(config.r_min_m) + " m";
      return r;
    }
    // The corner needing the longer tangent goes sharp; if the other alone still does not
    // fit, it goes too (a corner never shrinks below its minimal G2 tangent).
    std::size_t k = d[i] >= d[i + 1] ? i : i + 1;
    d[k] = 0.0;
    sharp[k] = true;
    k = k == i ? i + 1 : i;
    if (d[k] > len + 1e-9) {
      d[k] = 0.0;
      sharp[k] = true;
    }
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (sharp[i]) r.sharp_corners_m.push_back(w[i].p_m);
  }
  Eigen::Vector2d cursor = w[0].p_m;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d dir = (w[i + 1].p_m - w[i].p_m).normalized();
    const Eigen::Vector2d line_end = w[i + 1].p_m - d[i + 1] * dir;
    if ((line_end - cursor).norm() > 1e-9) r.primitives.push_back(line(cursor, line_end, w[i].kind));
    cursor = line_end;
    if (i + 2 < n && d[i + 1] > 0.0) {
      const Eigen::Vector2d dir_out = (w[i + 2].p_m - w[i + 1].p_m).normalized();
      const G2Corner c = make_g2_corner(w[i + 1].p_m, dir, dir_out, d[i + 1]);
      const SegmentKind k = stronger_kind(w[i].kind, w[i + 1].kind);
      r.primitives.push_back(curve(c.in, k));
      r.primitives.push_back(curve(c.out, k));
      cursor = c.out.p[3];
    }
  }
  r.ok = true;
  return r;
}

std::vector<common::PathSample> sample_primitives(const std::vector<Primitive>& primitives,
                                                  double ds_m) {
  std::vector<common::PathSample> out;
  double s_start = 0.0;  // arc length at the start of the current primitive
  double next_s = 0.0;   // arc length of the next sample to emit
  for (const Primitive& prim : primitives) {
    const double local0 = next_s - s_start;
    if (prim.is_curve) {
      sample_curve(prim, s_start, local0, ds_m, out);
    } else {
      const Eigen::Vector2d dir = (prim.b_m - prim.a_m) / std::max(1e-12, prim.length_m);
      for (double s = local0; s < prim.length_m - 1e-9; s += ds_m) {
        common::PathSample p;
        p.x_m = prim.a_m.x() + s * dir.x();
        p.y_m = prim.a_m.y() + s * dir.y();
        p.yaw_rad = std::atan2(dir.y(), dir.x());
        p.s_m = s_start + s;
        p.kind = prim.kind;
        out.push_back(p);
      }
    }
    s_start += prim.length_m;
    while (next_s < s_start - 1e-9) next_s += ds_m;
  }
  if (!primitives.empty()) {  // the exact end point
    const Primitive& last = primitives.back();
    common::PathSample p;
    const Eigen::Vector2d end = last.is_curve ? last.curve.point(1.0) : last.b_m;
    p.x_m = end.x();
    p.y_m = end.y();
    p.yaw_rad = last.is_curve ? last.curve.yaw(1.0)
                              : std::atan2(last.b_m.y() - last.a_m.y(), last.b_m.x() - last.a_m.x());
    p.curvature_radpm = last.is_curve ? last.curve.curvature(1.0) : 0.0;
    p.s_m = s_start;
    p.kind = last.kind;
    if (!out.empty() && s_start - out.back().s_m < 1e-6) out.pop_back();
    out.push_back(p);
  }
  return out;
}

std::optional<std::size_t> first_collision(const CostMap& map,
                                           const std::vector<common::PathSample>& samples) {
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!map.footprint_free(samples[i].x_m, samples[i].y_m, samples[i].yaw_rad)) return i;
  }
  return std::nullopt;
}

}  // namespace orchard::planner
