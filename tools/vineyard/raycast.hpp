#pragma once
/// Ray casting against the vineyard world. Primitives sit in two uniform 2D grids (1 m cells
/// for everything below about 2.4 m above the mean ground plane, 4 m cells for tall
/// structures) walked with a 2D DDA (Amanatides & Woo); each cell keeps the height band of its
/// contents so rays passing above or below skip it. The ground is a height field intersected by
/// bracketing the roughness band and refining the sign change by secant steps.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "tools/vineyard/world.hpp"

namespace orchard::vineyard {

struct RayHit {
  bool hit = false;
  float range_m = 0.0f;         ///< distance along the (unit) ray [m]
  float cos_incidence = 1.0f;   ///< |surface normal . ray direction|
  Material material = Material::kGround;
};

struct SceneConfig {
  float low_cell_m = 1.0f;        ///< cell edge of the grid of low primitives [m]
  float tall_cell_m = 4.0f;       ///< cell edge of the grid of tall primitives [m]
  float tall_above_plane_m = 2.4f;///< a primitive reaching higher than this above the mean
                                  ///< ground plane goes into the tall grid [m]
  bool include_ground = true;     ///< false: only primitives (tests)
};

/// One primitive flattened for the inner loop.
struct Prim {
  enum Kind : uint8_t { kCylinder, kSegment, kEllipsoid, kBox };
  Kind kind;
  Material material;
  float d[11];
};

class Scene {
 public:
  explicit Scene(const World& world, const SceneConfig& config = {});

  /// Nearest surface along origin + t * dir, 0 < t <= max_range_m; `dir` must be unit length.
  RayHit cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float max_range_m) const;

  std::size_t primitive_count() const { return prims_.size(); }

 private:
  struct Grid {
    float x0 = 0, y0 = 0, cell = 1;
    int nx = 0, ny = 0;
    /// One cell: its run in `prims` and the height band of its contents relative to the
    /// mean ground plane [m]; packed so one cache line serves the traversal's test.
    struct Cell {
      uint32_t begin = 0, end = 0;
      float zlo = 0, zhi = 0;
    };
    std::vector<Cell> cells;       ///< nx * ny
    std::vector<Prim> prims;       ///< copies of the primitives, cell by cell (CSR order)
    float zlo_all = 0, zhi_all = 0;
  };
  void build_grid(Grid& g, const std::vector<uint32_t>& members, float cell) const;
  void cast_grid(const Grid& g, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_max,
                 RayHit& best) const;
  void ground_hit(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_max,
                  RayHit& best) const;

  const HeightField* ground_;
  SceneConfig config_;
  float sx_ = 0, sy_ = 0;  ///< mean plane slopes
  std::vector<Prim> prims_;
  std::vector<float> prim_xy_[4];  ///< xmin, ymin, xmax, ymax per primitive
  std::vector<float> prim_zrel_[2];///< band relative to the mean plane per primitive
  Grid low_, tall_;
};

/// Intersection of a ray with one primitive: the entry distance in (t_min, t_max) or a
/// negative value; `cos_incidence` set on a hit. Exposed for tests.
float intersect(const Prim& p, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_min,
                float t_max, float& cos_incidence);

/// As intersect(), without the incidence (the inner loop's version).
float intersect_t(const Prim& p, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_min,
                  float t_max);
/// |normal . dir| at the hit o + t d on the primitive.
float incidence(const Prim& p, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t);

/// Flattened primitives of a world (cylinders, segments, ellipsoids, boxes).
std::vector<Prim> flatten(const World& world);

}  // namespace orchard::vineyard
