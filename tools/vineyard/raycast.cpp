#include "tools/vineyard/raycast.hpp"

#include <Eigen/Geometry>

#include "tools/vineyard/intersect_inl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orchard::vineyard {

float intersect_t(const Prim& p, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                  float t_min, float t_max) {
  return detail::intersect_t(p, o, d, t_min, t_max);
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
