#include "tools/vineyard/truth_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orchard::vineyard {
namespace {

using common::OccupancyGrid;

/// Marks the cells in [x0,x1] x [y0,y1] for which `inside(cell centre, half cell)` holds.
template <class Pred>
void mark(OccupancyGrid& g, double x0, double y0, double x1, double y1, Pred inside) {
  const Eigen::Vector2i a = g.world_to_cell_unchecked(x0, y0);
  const Eigen::Vector2i b = g.world_to_cell_unchecked(x1, y1);
  const double half = 0.5 * g.resolution_m;
  for (int cy = std::max(0, a.y()); cy <= std::min(g.height - 1, b.y()); ++cy) {
    for (int cx = std::max(0, a.x()); cx <= std::min(g.width - 1, b.x()); ++cx) {
      if (inside(g.cell_center(cx, cy), half)) g.at(cx, cy) = OccupancyGrid::kOccupied;
    }
  }
}

/// Distance from p to the cell square of half size h centred at c (0 inside).
double square_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double h) {
  const double dx = std::max(0.0, std::abs(p.x() - c.x()) - h);
  const double dy = std::max(0.0, std::abs(p.y() - c.y()) - h);
  return std::hypot(dx, dy);
}

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

struct Band {
  double lo, hi;
  bool overlaps(double z0, double z1) const { return z1 >= lo && z0 <= hi; }
};

/// Rasterises every obstacle primitive of a world whose extent overlaps the height band.
class Rasteriser {
 public:
  Rasteriser(const World& w, const TruthGridConfig& c, OccupancyGrid& g) : w_(w), c_(c), g_(g) {}

  Band band_at(double x, double y) const {
    const double z = w_.ground.height(x, y);
    return Band{z + c_.band_low_m, z + c_.band_high_m};
  }

  void add(const Cylinder& cy) {
    if (!is_obstacle(cy.material) || !band_at(cy.cx, cy.cy).overlaps(cy.z0, cy.z1)) return;
    const Eigen::Vector2d p(cy.cx, cy.cy);
    mark(g_, cy.cx - cy.radius, cy.cy - cy.radius, cy.cx + cy.radius, cy.cy + cy.radius,
         [&](const Eigen::Vector2d& cc, double h) { return square_distance(p, cc, h) <= cy.radius; });
  }

  void add(const Segment& s) {
    const Eigen::Vector3f mid = 0.5f * (s.p0 + s.p1);
    const float zlo = std::min(s.p0.z(), s.p1.z()) - s.radius;
    const float zhi = std::max(s.p0.z(), s.p1.z()) + s.radius;
    if (!is_obstacle(s.material) || !band_at(mid.x(), mid.y()).overlaps(zlo, zhi)) return;
    const Eigen::Vector2d a = s.p0.head<2>().cast<double>(), b = s.p1.head<2>().cast<double>();
    mark(g_, std::min(a.x(), b.x()) - s.radius, std::min(a.y(), b.y()) - s.radius,
         std::max(a.x(), b.x()) + s.radius, std::max(a.y(), b.y()) + s.radius,
         [&](const Eigen::Vector2d& cc, double h) {
           return segment_distance(cc, a, b) <= s.radius + h;
         });
  }

  void add(const Ellipsoid& e) {
    const Band band = band_at(e.center.x(), e.center.y());
    if (!is_obstacle(e.material) ||
        !band.overlaps(e.center.z() - e.radii.z(), e.center.z() + e.radii.z())) {
      return;
    }
    // Largest horizontal cross-section inside the band.
    const double dz = std::max({0.0, band.lo - e.center.z(), e.center.z() - band.hi});
    const double scale = std::sqrt(std::max(0.0, 1.0 - std::pow(dz / e.radii.z(), 2)));
    const double ax = e.radii.x() * scale, ay = e.radii.y() * scale;
    const Eigen::Vector2d ce(e.center.x(), e.center.y());
    mark(g_, ce.x() - ax, ce.y() - ay, ce.x() + ax, ce.y() + ay,
         [&](const Eigen::Vector2d& cc, double h) {
           // The point of the cell nearest to the centre, tested against the ellipse.
           const double px = std::clamp(ce.x(), cc.x() - h, cc.x() + h) - ce.x();
           const double py = std::clamp(ce.y(), cc.y() - h, cc.y() + h) - ce.y();
           return (px * px) / (ax * ax) + (py * py) / (ay * ay) <= 1.0;
         });
  }

  void add(const Box& b) {
    const Band band = band_at(b.center.x(), b.center.y());
    if (!is_obstacle(b.material) ||
        !band.overlaps(b.center.z() - b.half.z(), b.center.z() + b.half.z())) {
      return;
    }
    const double co = std::cos(b.yaw), si = std::sin(b.yaw);
    const double ex = std::abs(co) * b.half.x() + std::abs(si) * b.half.y();
    const double ey = std::abs(si) * b.half.x() + std::abs(co) * b.half.y();
    mark(g_, b.center.x() - ex, b.center.y() - ey, b.center.x() + ex, b.center.y() + ey,
         [&](const Eigen::Vector2d& cc, double h) {
           const double rx = cc.x() - b.center.x(), ry = cc.y() - b.center.y();
           const double lx = co * rx + si * ry, ly = -si * rx + co * ry;
           return std::abs(lx) <= b.half.x() + h && std::abs(ly) <= b.half.y() + h;
         });
  }

 private:
  const World& w_;
  const TruthGridConfig& c_;
  OccupancyGrid& g_;
};

}  // namespace

OccupancyGrid make_truth_grid(const World& w, const TruthGridConfig& c) {
  if (!(c.resolution_m > 0 && c.margin_m >= 0 && c.band_high_m > c.band_low_m)) {
    throw std::invalid_argument("truth grid: resolution_m > 0, margin_m >= 0, band_low < high");
  }
  const FieldConfig& f = w.config.field;
  const int width = static_cast<int>(std::ceil((f.width_m + 2 * c.margin_m) / c.resolution_m));
  const int height = static_cast<int>(std::ceil((f.length_m + 2 * c.margin_m) / c.resolution_m));
  OccupancyGrid g(width, height, c.resolution_m, -c.margin_m, -c.margin_m, OccupancyGrid::kFree);
  Rasteriser r(w, c, g);
  for (const Cylinder& x : w.cylinders) r.add(x);
  for (const Segment& x : w.segments) r.add(x);
  for (const Ellipsoid& x : w.ellipsoids) r.add(x);
  for (const Box& x : w.boxes) r.add(x);
  return g;
}

}  // namespace orchard::vineyard
