#pragma once
/// The vineyard world: ground height field, trellis posts and wires, vine trunks, canopy,
/// grass, obstacles and boundary structures, all as primitives in the map frame (ENU at the
/// datum, x east, y north, z up; the plot's south-west corner at the origin). Seeded and
/// deterministic: the same config gives the same world, bit for bit.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "common/geodesy.hpp"

namespace orchard::vineyard {

/// Surface classes; each has a reflectivity (intensity) and a grid role.
enum class Material : uint8_t {
  kGround = 0, kGrass, kPost, kWire, kTrunk, kFoliage, kBin, kTractor, kBuilding, kTreeTrunk,
  kTreeCrown, kCount
};

/// Diffuse reflectivity of a material, 0..1.
double reflectivity(Material m);
/// True for materials that are obstacles in the true 2D grid (everything standing).
bool is_obstacle(Material m);

struct GroundConfig {
  double slope_east = 0.004;          ///< dz/dx of the mean plane [m/m]
  double slope_north = -0.002;        ///< dz/dy of the mean plane [m/m]
  double roughness_m = 0.04;          ///< amplitude of the rolling roughness [m]
  double roughness_wavelength_m = 7.0;///< dominant wavelength of the roughness [m]
  double cell_m = 0.25;               ///< height-field sample spacing [m]
};

struct FieldConfig {
  double width_m = 132.0;             ///< plot extent east [m]
  double length_m = 144.0;            ///< plot extent north [m]
  double row_spacing_m = 3.0;         ///< distance between vine rows [m]
  double headland_m = 8.0;            ///< free strip at the north and south ends [m]
  double post_spacing_m = 5.5;        ///< trellis post spacing along a row [m]
  double post_radius_m = 0.05;
  double post_height_m = 2.1;
  std::vector<double> wire_heights_m{0.7, 1.1, 1.5, 1.9};
  double wire_radius_m = 0.006;       ///< effective radius (wire plus beam footprint) [m]
  double trunk_spacing_m = 1.0;
  double trunk_radius_m = 0.04;
  double trunk_height_m = 0.7;
  double canopy_bottom_m = 0.6;
  double canopy_top_m = 2.0;
  double canopy_width_m = 0.6;        ///< across the row [m]
  double foliage_clusters_per_m = 7.0;
  double gap_probability = 0.12;      ///< chance that a 1 m stretch of canopy is missing
  double grass_tufts_per_100m2 = 12.0;
  int bins = 6;                       ///< harvest bins in the headlands
  bool tractor = true;                ///< a parked tractor in the north headland
  bool building = true;               ///< a shed west of the plot
  bool tree_line = true;              ///< trees along the east boundary
  double boundary_margin_m = 25.0;    ///< world extent beyond the plot [m]
};

struct WorldConfig {
  common::Datum datum;                ///< ENU origin, the plot's south-west corner
  FieldConfig field;
  GroundConfig ground;
  uint64_t seed = 20260706;
};

/// A vertical cylinder (post, trunk, tree trunk).
struct Cylinder {
  float cx, cy, radius, z0, z1;
  Material material;
};
/// A cylinder of any orientation between two points (wires, cordon arms).
struct Segment {
  Eigen::Vector3f p0, p1;
  float radius;
  Material material;
};
/// An axis-aligned ellipsoid (foliage clusters, grass tufts, tree crowns).
struct Ellipsoid {
  Eigen::Vector3f center, radii;
  Material material;
};
/// A box rotated about z (bins, tractor parts, building).
struct Box {
  Eigen::Vector3f center, half;
  float yaw;
  Material material;
};

/// A vine row: its centreline (south end first) [m].
struct Row {
  int id = 0;
  Eigen::Vector2d start_m, end_m;
};

/// Smooth ground as a bilinear height field over the world's extent.
class HeightField {
 public:
  HeightField() = default;
  HeightField(const GroundConfig& config, double x0_m, double y0_m, double x1_m, double y1_m,
              uint64_t seed);
  /// Ground height at (x, y) [m]; outside the sampled area the mean plane.
  double height(double x_m, double y_m) const;
  /// Height relative to the mean plane at (x, y) [m] (the roughness term).
  float roughness(double x_m, double y_m) const;
  /// Mean plane z = a + bx*x + by*y.
  double plane(double x_m, double y_m) const { return slope_x_ * x_m + slope_y_ * y_m; }
  double slope_x() const { return slope_x_; }
  double slope_y() const { return slope_y_; }
  /// Bound on |roughness| [m].
  double roughness_bound_m() const { return bound_m_; }

 private:
  double slope_x_ = 0.0, slope_y_ = 0.0, bound_m_ = 0.0;
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<float> r_;  ///< roughness samples, row-major
};

struct World {
  WorldConfig config;
  HeightField ground;
  std::vector<Row> rows;
  std::vector<Cylinder> cylinders;
  std::vector<Segment> segments;
  std::vector<Ellipsoid> ellipsoids;
  std::vector<Box> boxes;
  Eigen::Vector2d min_m{0, 0}, max_m{0, 0};  ///< world extent in x, y [m]

  /// Lane centre between row k and k+1 (k = -1 is west of the first row) [m].
  double lane_x_m(int k) const;
  double row_y0_m() const { return config.field.headland_m; }
  double row_y1_m() const { return config.field.length_m - config.field.headland_m; }
};

/// Builds the world from its config (validated: throws std::invalid_argument on nonsense).
World build_world(const WorldConfig& config);

}  // namespace orchard::vineyard
