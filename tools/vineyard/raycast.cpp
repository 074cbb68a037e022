#include "tools/vineyard/raycast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orchard::vineyard {
namespace {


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

float hit_cylinder(const float* p, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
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

float hit_segment(const float* p, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                  float t_min, float t_max) {
  const Eigen::Vector3f p0(p[0], p[1], p[2]), n(p[3], p[4], p[5]);
  const float len = p[6], r = p[7];
  const Eigen::Vector3f m = o - p0;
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

float hit_ellipsoid(const float* p, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                    float t_min, float t_max) {
  const Eigen::Vector3f inv(p[3], p[4], p[5]);
  const Eigen::Vector3f os = (o - Eigen::Vector3f(p[0], p[1], p[2])).cwiseProduct(inv);
  const Eigen::Vector3f ds = d.cwiseProduct(inv);
  float t_far = 0.0f;
  const float t = first_root(ds.squaredNorm(), os.dot(ds), os.squaredNorm() - 1.0f, t_min, t_far);
  return (t <= 0.0f || t >= t_max) ? -1.0f : t;
}

float hit_box(const float* p, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_min,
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

}  // namespace

float intersect_t(const Prim& p, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                  float t_min, float t_max) {
  switch (p.kind) {
    case Prim::kCylinder: return hit_cylinder(p.d, o, d, t_min, t_max);
    case Prim::kSegment: return hit_segment(p.d, o, d, t_min, t_max);
    case Prim::kEllipsoid: return hit_ellipsoid(p.d, o, d, t_min, t_max);
    case Prim::kBox: return hit_box(p.d, o, d, t_min, t_max);
  }
  return -1.0f;
}

float incidence(const Prim& prim, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t) {
  const float* p = prim.d;
  const Eigen::Vector3f x = o + t * d;
  constexpr float kEps = 1e-4f;
  switch (prim.kind) {
    case Prim::kCylinder: {
      if (std::abs(x.z() - p[4]) < kEps) return std::abs(d.z());  // top cap
      const Eigen::Vector2f n(x.x() - p[0], x.y() - p[1]);
      return std::abs(n.normalized().dot(d.head<2>()));
    }
    case Prim::kSegment: {
      const Eigen::Vector3f p0(p[0], p[1], p[2]), axis(p[3], p[4], p[5]);
      const float s = (x - p0).dot(axis);
      if (s < kEps || s > p[6] - kEps) return std::abs(axis.dot(d));  // end cap
      return std::abs((x - p0 - s * axis).normalized().dot(d));
    }
    case Prim::kEllipsoid: {
      const Eigen::Vector3f inv(p[3], p[4], p[5]);
      const Eigen::Vector3f n = (x - Eigen::Vector3f(p[0], p[1], p[2]))
                                    .cwiseProduct(inv).cwiseProduct(inv);
      return std::abs(n.normalized().dot(d));
    }
    case Prim::kBox: {
      const float rx = x.x() - p[0], ry = x.y() - p[1];
      const float l[3] = {p[6] * rx + p[7] * ry, -p[7] * rx + p[6] * ry, x.z() - p[2]};
      const float dl[3] = {p[6] * d.x() + p[7] * d.y(), -p[7] * d.x() + p[6] * d.y(), d.z()};
      int axis = 0;
      float best = -1.0f;
      for (int i = 0; i < 3; ++i) {
        const float f = std::abs(l[i]) / p[3 + i];
        if (f > best) {
          best = f;
          axis = i;
        }
      }
      return std::abs(dl[axis]);
    }
  }
  return 1.0f;
}

float intersect(const Prim& p, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_min,
                float t_max, float& cosi) {
  const float t = intersect_t(p, o, d, t_min, t_max);
  if (t > 0.0f) cosi = incidence(p, o, d, t);
  return t;
}

std::vector<Prim> flatten(const World& w) {
  std::vector<Prim> out;
  out.reserve(w.cylinders.size() + w.segments.size() + w.ellipsoids.size() + w.boxes.size());
  for (const Cylinder& c : w.cylinders) {
    out.push_back({Prim::kCylinder, c.material, {c.cx, c.cy, c.radius, c.z0, c.z1}});
  }
  for (const Segment& s : w.segments) {
    const Eigen::Vector3f axis = s.p1 - s.p0;
    const float len = axis.norm();
    const Eigen::Vector3f n = axis / std::max(len, 1e-6f);
    out.push_back({Prim::kSegment, s.material,
                   {s.p0.x(), s.p0.y(), s.p0.z(), n.x(), n.y(), n.z(), len, s.radius}});
  }
  for (const Ellipsoid& e : w.ellipsoids) {
    out.push_back({Prim::kEllipsoid, e.material,
                   {e.center.x(), e.center.y(), e.center.z(), 1.0f / e.radii.x(),
                    1.0f / e.radii.y(), 1.0f / e.radii.z()}});
  }
  for (const Box& b : w.boxes) {
    out.push_back({Prim::kBox, b.material,
                   {b.center.x(), b.center.y(), b.center.z(), b.half.x(), b.half.y(), b.half.z(),
                    std::cos(b.yaw), std::sin(b.yaw)}});
  }
  return out;
}

}  // namespace orchard::vineyard
