#pragma once
// Ray-primitive intersection kernels, inline so that the grid traversal (scene.cpp) and the
// reference functions (raycast.cpp) share them without a call per test.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "tools/vineyard/raycast.hpp"

namespace orchard::vineyard::detail {



/// Smallest root of a t^2 + 2 b t + c = 0 above t_min, or -1.
inline float first_root(float a, float b, float c, float t_min, float& t_far) {
  const float disc = b * b - a * c;
  if (disc < 0.0f || a < 1e-12f) return -1.0f;
  const float s = std::sqrt(disc);
  const float t0 = (-b - s) / a;
  t_far = (-b + s) / a;
  if (t0 > t_min) return t0;
  return t_far > t_min ? t_far : -1.0f;
}

inline float hit_cylinder(const float* p, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                   float t_min, float t_max) {
  const float ox = o.x() - p[0], oy = o.y() - p[1];
  float best = -1.0f;
  float t_far = 0.0f;
  const float t = first_root(d.x() * d.x() + d.y() * d.y(), ox * d.x() + oy * d.y(),
                             ox * ox + oy * oy - p[2] * p[2], t_min, t_far);
  if (t > 0.0f && t < t_max) {
    const float z = o.z() + t * d.z();
    if (z >= p[3] && z <= p[4]) best = t;
  }
  if (d.z() < -1e-6f) {  // the top cap, seen from above
    const float tc = (p[4] - o.z()) / d.z();
    if (tc > t_min && tc < t_max && (best < 0.0f || tc < best)) {
      const float x = ox + tc * d.x(), y = oy + tc * d.y();
      if (x * x + y * y <= p[2] * p[2]) best = tc;
    }
  }
  return best;
}

inline float hit_segment(const float* p, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                  float t_min, float t_max) {
  const Eigen::Vector3f p0(p[0], p[1], p[2]), n(p[3], p[4], p[5]);
  const float len = p[6], r = p[7];
  const Eigen::Vector3f m = o - p0;
  // Quick reject (most tests are wires the ray passes by): the distance between the ray's
  // line and the axis line, |m . (d x n)| / |d x n|, exceeds the radius.
  const Eigen::Vector3f dxn = d.cross(n);
  const float side = m.dot(dxn);
  const float dxn2 = dxn.squaredNorm();
  if (dxn2 > 1e-8f && side * side > r * r * dxn2) return -1.0f;
  const float md = m.dot(n), dd = d.dot(n);
  const Eigen::Vector3f mp = m - md * n, dp = d - dd * n;
  float best = -1.0f;
  float t_far = 0.0f;
  const float t = first_root(dp.squaredNorm(), mp.dot(dp), mp.squaredNorm() - r * r, t_min, t_far);
  if (t > 0.0f && t < t_max) {
    const float s = md + t * dd;
    if (s >= 0.0f && s <= len) best = t;
  }
  if (std::abs(dd) > 1e-6f) {  // end caps (tractor wheels seen from the side)
    for (const float s_cap : {0.0f, len}) {
      const float tc = (s_cap - md) / dd;
      if (tc > t_min && tc < t_max && (best < 0.0f || tc < best) &&
          (mp + tc * dp).squaredNorm() <= r * r) {
        best = tc;
      }
    }
  }
  return best;
}

inline float hit_ellipsoid(const float* p, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                    float t_min, float t_max) {
  const Eigen::Vector3f inv(p[3], p[4], p[5]);
  const Eigen::Vector3f os = (o - Eigen::Vector3f(p[0], p[1], p[2])).cwiseProduct(inv);
  const Eigen::Vector3f ds = d.cwiseProduct(inv);
  float t_far = 0.0f;
  const float t = first_root(ds.squaredNorm(), os.dot(ds), os.squaredNorm() - 1.0f, t_min, t_far);
  return (t <= 0.0f || t >= t_max) ? -1.0f : t;
}

inline float hit_box(const float* p, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_min,
              float t_max) {
  const float c = p[6], s = p[7];
  const float rx = o.x() - p[0], ry = o.y() - p[1];
  const float ol[3] = {c * rx + s * ry, -s * rx + c * ry, o.z() - p[2]};
  const float dl[3] = {c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z()};
  float t0 = t_min, t1 = t_max;
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    const float h = p[3 + i];
    if (std::abs(dl[i]) < 1e-9f) {
      if (ol[i] < -h || ol[i] > h) return -1.0f;
      continue;
    }
    float ta = (-h - ol[i]) / dl[i], tb = (h - ol[i]) / dl[i];
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) {
      t0 = ta;
      axis = i;
    }
    t1 = std::min(t1, tb);
    if (t0 > t1) return -1.0f;
  }
  return axis < 0 ? -1.0f : t0;  // axis < 0: origin inside the box
}


inline float intersect_t(const Prim& p, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                         float t_min, float t_max) {
  switch (p.kind) {
    case Prim::kCylinder: return hit_cylinder(p.d, o, d, t_min, t_max);
    case Prim::kSegment: return hit_segment(p.d, o, d, t_min, t_max);
    case Prim::kEllipsoid: return hit_ellipsoid(p.d, o, d, t_min, t_max);
    case Prim::kBox: return hit_box(p.d, o, d, t_min, t_max);
  }
  return -1.0f;
}

}  // namespace orchard::vineyard::detail
