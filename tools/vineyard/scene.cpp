// Scene: the acceleration grids and the traversal (raycast.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "tools/vineyard/intersect_inl.hpp"
#include "tools/vineyard/raycast.hpp"

namespace orchard::vineyard {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

/// Axis-aligned bounds of a primitive: xmin, ymin, zmin, xmax, ymax, zmax.
std::array<float, 6> bounds(const Prim& p) {
  const float* d = p.d;
  switch (p.kind) {
    case Prim::kCylinder: return {d[0] - d[2], d[1] - d[2], d[3], d[0] + d[2], d[1] + d[2], d[4]};
    case Prim::kSegment: {
      const Eigen::Vector3f a(d[0], d[1], d[2]);
      const Eigen::Vector3f b = a + d[6] * Eigen::Vector3f(d[3], d[4], d[5]);
      const Eigen::Vector3f lo = a.cwiseMin(b).array() - d[7];
      const Eigen::Vector3f hi = a.cwiseMax(b).array() + d[7];
      return {lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()};
    }
    case Prim::kEllipsoid: {
      const float rx = 1 / d[3], ry = 1 / d[4], rz = 1 / d[5];
      return {d[0] - rx, d[1] - ry, d[2] - rz, d[0] + rx, d[1] + ry, d[2] + rz};
    }
    case Prim::kBox: {
      const float ex = std::abs(d[6]) * d[3] + std::abs(d[7]) * d[4];
      const float ey = std::abs(d[7]) * d[3] + std::abs(d[6]) * d[4];
      return {d[0] - ex, d[1] - ey, d[2] - d[5], d[0] + ex, d[1] + ey, d[2] + d[5]};
    }
  }
  return {};
}

/// t-interval where a + b t lies in [lo, hi], intersected with [t0, t1]; false if empty.
bool clip_linear(float a, float b, float lo, float hi, float& t0, float& t1) {
  if (std::abs(b) < 1e-9f) return a >= lo && a <= hi && t0 <= t1;
  float ta = (lo - a) / b, tb = (hi - a) / b;
  if (ta > tb) std::swap(ta, tb);
  t0 = std::max(t0, ta);
  t1 = std::min(t1, tb);
  return t0 <= t1;
}

}  // namespace

Scene::Scene(const World& world, const SceneConfig& config)
    : ground_(&world.ground), config_(config) {
  sx_ = static_cast<float>(world.ground.slope_x());
  sy_ = static_cast<float>(world.ground.slope_y());
  prims_ = flatten(world);
  std::vector<uint32_t> low, tall;
  for (auto& v : prim_xy_) v.resize(prims_.size());
  for (auto& v : prim_zrel_) v.resize(prims_.size());
  for (uint32_t i = 0; i < prims_.size(); ++i) {
    const auto b = bounds(prims_[i]);
    prim_xy_[0][i] = b[0];
    prim_xy_[1][i] = b[1];
    prim_xy_[2][i] = b[3];
    prim_xy_[3][i] = b[4];
    // Conservative band relative to the mean plane over the footprint.
    float plo = kInf, phi = -kInf;
    for (float x : {b[0], b[3]}) {
      for (float y : {b[1], b[4]}) {
        plo = std::min(plo, sx_ * x + sy_ * y);
        phi = std::max(phi, sx_ * x + sy_ * y);
      }
    }
    prim_zrel_[0][i] = b[2] - phi;
    prim_zrel_[1][i] = b[5] - plo;
    (prim_zrel_[1][i] > config_.tall_above_plane_m ? tall : low).push_back(i);
  }
  build_grid(low_, low, config_.low_cell_m);
  build_grid(tall_, tall, config_.tall_cell_m);
  // Nothing below the ground surface can be seen: rays stop searching primitives once they
  // are below the lowest ground (post and trunk feet are buried).
  const float floor_m = -static_cast<float>(world.ground.roughness_bound_m()) - 0.01f;
  for (Grid* g : {&low_, &tall_}) {
    if (config_.include_ground) g->zlo_all = std::max(g->zlo_all, floor_m);
  }
}

void Scene::build_grid(Grid& g, const std::vector<uint32_t>& members, float cell) const {
  g.cell = cell;
  if (members.empty()) return;
  float x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  g.zlo_all = kInf;
  g.zhi_all = -kInf;
  for (uint32_t i : members) {
    x0 = std::min(x0, prim_xy_[0][i]);
    y0 = std::min(y0, prim_xy_[1][i]);
    x1 = std::max(x1, prim_xy_[2][i]);
    y1 = std::max(y1, prim_xy_[3][i]);
    g.zlo_all = std::min(g.zlo_all, prim_zrel_[0][i]);
    g.zhi_all = std::max(g.zhi_all, prim_zrel_[1][i]);
  }
  g.x0 = x0;
  g.y0 = y0;
  g.nx = std::max(1, static_cast<int>(std::ceil((x1 - x0) / cell)));
  g.ny = std::max(1, static_cast<int>(std::ceil((y1 - y0) / cell)));
  const std::size_t n = static_cast<std::size_t>(g.nx) * g.ny;
  std::vector<uint32_t> count(n + 1, 0);
  g.cells.assign(n, Grid::Cell{0, 0, kInf, -kInf});
  auto for_cells = [&](uint32_t i, auto&& fn) {
    const int cx0 = std::clamp(static_cast<int>((prim_xy_[0][i] - x0) / cell), 0, g.nx - 1);
    const int cy0 = std::clamp(static_cast<int>((prim_xy_[1][i] - y0) / cell), 0, g.ny - 1);
    const int cx1 = std::clamp(static_cast<int>((prim_xy_[2][i] - x0) / cell), 0, g.nx - 1);
    const int cy1 = std::clamp(static_cast<int>((prim_xy_[3][i] - y0) / cell), 0, g.ny - 1);
    for (int cy = cy0; cy <= cy1; ++cy) {
      for (int cx = cx0; cx <= cx1; ++cx) fn(static_cast<std::size_t>(cy) * g.nx + cx);
    }
  };
  for (uint32_t i : members) for_cells(i, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c < n; ++c) count[c + 1] += count[c];
  for (std::size_t c = 0; c < n; ++c) {
    g.cells[c].begin = count[c];
    g.cells[c].end = count[c + 1];
  }
  g.prims.resize(count[n]);
  for (uint32_t i : members) {
    for_cells(i, [&](std::size_t c) {
      g.prims[count[c]++] = prims_[i];
      g.cells[c].zlo = std::min(g.cells[c].zlo, prim_zrel_[0][i]);
      g.cells[c].zhi = std::max(g.cells[c].zhi, prim_zrel_[1][i]);
    });
  }
}

void Scene::cast_grid(const Grid& g, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                      float t_max, RayHit& best) const {
  if (g.prims.empty()) return;
  // Height relative to the mean plane along the ray: h(t) = a + b t.
  const float a = o.z() - (sx_ * o.x() + sy_ * o.y());
  const float b = d.z() - (sx_ * d.x() + sy_ * d.y());
  float t0 = 0.0f, t1 = std::min(t_max, best.hit ? best.range_m : t_max);
  if (!clip_linear(a, b, g.zlo_all, g.zhi_all, t0, t1)) return;
  if (!clip_linear(o.x(), d.x(), g.x0, g.x0 + g.nx * g.cell, t0, t1)) return;
  if (!clip_linear(o.y(), d.y(), g.y0, g.y0 + g.ny * g.cell, t0, t1)) return;
  const float px = o.x() + t0 * d.x() - g.x0, py = o.y() + t0 * d.y() - g.y0;
  int cx = std::clamp(static_cast<int>(px / g.cell), 0, g.nx - 1);
  int cy = std::clamp(static_cast<int>(py / g.cell), 0, g.ny - 1);
  const int step_x = d.x() > 0 ? 1 : -1, step_y = d.y() > 0 ? 1 : -1;
  const float inv_x = std::abs(d.x()) > 1e-9f ? 1.0f / d.x() : kInf;
  const float inv_y = std::abs(d.y()) > 1e-9f ? 1.0f / d.y() : kInf;
  const float dt_x = std::abs(g.cell * inv_x), dt_y = std::abs(g.cell * inv_y);
  float tx = std::isinf(inv_x) ? kInf : t0 + ((cx + (step_x > 0)) * g.cell - px) * inv_x;
  float ty = std::isinf(inv_y) ? kInf : t0 + ((cy + (step_y > 0)) * g.cell - py) * inv_y;
  float t_enter = t0;
  while (true) {
    const float t_exit = std::min({tx, ty, t1});
    const Grid::Cell& cell = g.cells[static_cast<std::size_t>(cy) * g.nx + cx];
    const float ha = a + b * t_enter, hb = a + b * t_exit;
    if (cell.begin != cell.end && std::max(ha, hb) >= cell.zlo && std::min(ha, hb) <= cell.zhi) {
      float t_best = best.hit ? best.range_m : t_max;
      const Prim* hit_prim = nullptr;
      for (const Prim* p = &g.prims[cell.begin], *e = p + (cell.end - cell.begin); p != e; ++p) {
        const float t = detail::intersect_t(*p, o, d, 1e-4f, t_best);
        if (t > 0.0f && t < t_best) {
          t_best = t;
          hit_prim = p;
        }
      }
      if (hit_prim) best = {true, t_best, incidence(*hit_prim, o, d, t_best), hit_prim->material};
    }
    if ((best.hit && best.range_m <= t_exit) || t_exit >= t1) return;
    t_enter = t_exit;
    if (tx < ty) {
      cx += step_x;
      tx += dt_x;
      if (cx < 0 || cx >= g.nx) return;
    } else {
      cy += step_y;
      ty += dt_y;
      if (cy < 0 || cy >= g.ny) return;
    }
  }
}

void Scene::ground_hit(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_max,
                       RayHit& best) const {
  const float a = o.z() - (sx_ * o.x() + sy_ * o.y());
  const float b = d.z() - (sx_ * d.x() + sy_ * d.y());
  if (b > -1e-7f) return;  // level or rising relative to the mean plane
  const float bound = static_cast<float>(ground_->roughness_bound_m());
  float t0 = std::max(0.0f, (bound - a) / b);
  const float t1 = std::min(t_max, (-bound - a) / b);
  if (t0 > t1) return;
  auto f = [&](float t) {
    return a + b * t - ground_->roughness(o.x() + t * d.x(), o.y() + t * d.y());
  };
  float t_hit = -1.0f;
  if (bound <= 0.0f) {
    t_hit = -a / b;
  } else {
    // March in horizontal steps shorter than the roughness features, then refine.
    const float horiz = std::max(std::hypot(d.x(), d.y()), 1e-3f);
    const float step = 0.5f / horiz;
    float ta = t0, fa = f(ta);
    if (fa <= 0.0f) {
      t_hit = ta;
    } else {
      while (ta < t1) {
        float tb = std::min(ta + step, t1);
        float fb = f(tb);
        if (fb <= 0.0f) {
          for (int it = 0; it < 2; ++it) {  // regula falsi
            const float tm = ta + (tb - ta) * fa / (fa - fb);
            const float fm = f(tm);
            if (fm > 0.0f) {
              ta = tm;
              fa = fm;
            } else {
              tb = tm;
              fb = fm;
            }
          }
          t_hit = ta + (tb - ta) * fa / (fa - fb);
          break;
        }
        ta = tb;
        fa = fb;
      }
    }
  }
  if (t_hit <= 0.0f || t_hit > t_max) return;
  const Eigen::Vector3f n = Eigen::Vector3f(-sx_, -sy_, 1.0f).normalized();
  best = {true, t_hit, std::abs(n.dot(d)), Material::kGround};
}

RayHit Scene::cast(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float max_range_m) const {
  RayHit best;
  cast_grid(low_, o, d, max_range_m, best);
  cast_grid(tall_, o, d, best.hit ? best.range_m : max_range_m, best);
  if (config_.include_ground) ground_hit(o, d, best.hit ? best.range_m : max_range_m, best);
  return best;
}

}  // namespace orchard::vineyard
