#include "tools/vineyard/world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace orchard::vineyard {
namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
double normal(Rng& rng, double sigma) { return std::normal_distribution<double>(0.0, sigma)(rng); }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("vineyard world config: " + what);
}

void validate(const WorldConfig& c) {
  const FieldConfig& f = c.field;
  common::validate_datum(c.datum);
  require(f.width_m >= f.row_spacing_m && f.width_m <= 2000, "field.width_m out of range");
  require(f.length_m > 2 * f.headland_m + 2 && f.length_m <= 2000, "field.length_m too small");
  require(f.row_spacing_m >= 1.0, "field.row_spacing_m must be >= 1 m");
  require(f.headland_m >= 0.0, "field.headland_m must be >= 0");
  require(f.post_spacing_m >= 1.0, "field.post_spacing_m must be >= 1 m");
  require(f.trunk_spacing_m >= 0.2, "field.trunk_spacing_m must be >= 0.2 m");
  require(f.canopy_top_m > f.canopy_bottom_m && f.canopy_bottom_m >= 0, "canopy heights");
  require(f.canopy_width_m > 0 && f.canopy_width_m < f.row_spacing_m, "field.canopy_width_m");
  require(f.gap_probability >= 0 && f.gap_probability <= 1, "field.gap_probability in [0, 1]");
  require(f.foliage_clusters_per_m >= 0 && f.grass_tufts_per_100m2 >= 0, "densities >= 0");
  require(c.ground.cell_m > 0.01 && c.ground.roughness_m >= 0, "ground.cell_m / roughness_m");
  require(c.ground.roughness_wavelength_m > 4 * c.ground.cell_m, "ground.roughness_wavelength_m");
}

void add_posts_wires_trunks(World& w, const Row& row, Rng& rng) {
  const FieldConfig& f = w.config.field;
  const double x = row.start_m.x();
  std::vector<double> post_y;
  const int spans = std::max(1, static_cast<int>(std::round((row.end_m.y() - row.start_m.y()) /
                                                            f.post_spacing_m)));
  const double step = (row.end_m.y() - row.start_m.y()) / spans;
  for (int i = 0; i <= spans; ++i) {
    const double jitter = (i == 0 || i == spans) ? 0.0 : uniform(rng, -0.15, 0.15);
    post_y.push_back(row.start_m.y() + i * step + jitter);
  }
  for (double y : post_y) {
    const double g = w.ground.height(x, y);
    w.cylinders.push_back({static_cast<float>(x), static_cast<float>(y),
                           static_cast<float>(f.post_radius_m), static_cast<float>(g - 0.3),
                           static_cast<float>(g + f.post_height_m), Material::kPost});
  }
  for (std::size_t i = 0; i + 1 < post_y.size(); ++i) {
    const double g0 = w.ground.height(x, post_y[i]), g1 = w.ground.height(x, post_y[i + 1]);
    for (double h : f.wire_heights_m) {
      // A little sag in the middle is ignored; wires run straight post to post.
      w.segments.push_back({Eigen::Vector3f(x, post_y[i], g0 + h),
                            Eigen::Vector3f(x, post_y[i + 1], g1 + h),
                            static_cast<float>(f.wire_radius_m), Material::kWire});
    }
  }
  for (double y = row.start_m.y() + 0.5 * f.trunk_spacing_m; y < row.end_m.y();
       y += f.trunk_spacing_m) {
    const double ty = y + uniform(rng, -0.1, 0.1);
    const bool near_post = std::any_of(post_y.begin(), post_y.end(),
                                       [&](double py) { return std::abs(py - ty) < 0.2; });
    if (near_post) continue;
    const double tx = x + uniform(rng, -0.03, 0.03);
    const double g = w.ground.height(tx, ty);
    const double r = f.trunk_radius_m * uniform(rng, 0.7, 1.3);
    w.cylinders.push_back({static_cast<float>(tx), static_cast<float>(ty), static_cast<float>(r),
                           static_cast<float>(g - 0.2),
                           static_cast<float>(g + f.trunk_height_m + uniform(rng, -0.1, 0.1)),
                           Material::kTrunk});
  }
}

void add_canopy(World& w, const Row& row, Rng& rng) {
  const FieldConfig& f = w.config.field;
  const double x = row.start_m.x();
  const double half_w = 0.5 * f.canopy_width_m;
  for (double y = row.start_m.y(); y + 1.0 <= row.end_m.y() + 1e-9; y += 1.0) {
    if (uniform(rng, 0, 1) < f.gap_probability) continue;  // a missing vine: a gap in the row
    std::poisson_distribution<int> count(f.foliage_clusters_per_m);
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3f radii(uniform(rng, 0.4, 1.0) * half_w, uniform(rng, 0.15, 0.4),
                                  uniform(rng, 0.12, 0.3));
      const double cy = y + uniform(rng, 0.0, 1.0);
      const double cx = x + std::clamp(normal(rng, 0.35 * half_w), -half_w, half_w);
      const double lo = f.canopy_bottom_m + radii.z(), hi = f.canopy_top_m - radii.z();
      const double cz = w.ground.height(cx, cy) + uniform(rng, lo, std::max(lo, hi));
      w.ellipsoids.push_back({Eigen::Vector3f(cx, cy, cz), radii, Material::kFoliage});
    }
  }
}

void add_grass(World& w, Rng& rng) {
  const FieldConfig& f = w.config.field;
  const int n = static_cast<int>(f.width_m * f.length_m / 100.0 * f.grass_tufts_per_100m2);
  for (int i = 0; i < n; ++i) {
    const double x = uniform(rng, 0, f.width_m), y = uniform(rng, 0, f.length_m);
    const Eigen::Vector3f radii(uniform(rng, 0.08, 0.2), uniform(rng, 0.08, 0.2),
                                uniform(rng, 0.08, 0.2));
    const double z = w.ground.height(x, y) + 0.2 * radii.z();
    w.ellipsoids.push_back({Eigen::Vector3f(x, y, z), radii, Material::kGrass});
  }
}

void add_box(World& w, double x, double y, double yaw, Eigen::Vector3d size, double z_base,
             Material m) {
  const double g = w.ground.height(x, y);
  w.boxes.push_back({Eigen::Vector3f(x, y, g + z_base + 0.5 * size.z()),
                     (0.5 * size).cast<float>(), static_cast<float>(yaw), m});
}

void add_obstacles(World& w, Rng& rng) {
  const FieldConfig& f = w.config.field;
  for (int i = 0; i < f.bins; ++i) {
    // Bins stand near the outer edge of the headlands, clear of the turning robot.
    const bool south = i % 2 == 0;
    const double x = uniform(rng, 0.1, 0.9) * f.width_m;
    const double y = south ? uniform(rng, 0.8, std::max(0.9, 0.3 * f.headland_m))
                           : f.length_m - uniform(rng, 0.8, std::max(0.9, 0.3 * f.headland_m));
    add_box(w, x, y, uniform(rng, -0.3, 0.3), {1.2, 1.0, 0.8}, 0.0, Material::kBin);
  }
  if (f.tractor) {
    const double x = 0.35 * f.width_m, y = f.length_m - std::min(2.5, 0.3 * f.headland_m);
    add_box(w, x, y, 0.0, {3.0, 1.4, 0.9}, 0.6, Material::kTractor);          // body
    add_box(w, x - 0.7, y, 0.0, {1.2, 1.2, 1.1}, 1.5, Material::kTractor);    // cab
    const double g = w.ground.height(x, y);
    for (double sx : {-0.9, 1.1}) {  // rear and front axles: wheels as short horizontal cylinders
      const float r = sx < 0 ? 0.65f : 0.42f;
      for (double side : {-1.0, 1.0}) {
        const Eigen::Vector3f c(x + sx, y + side * 0.85, g + r);
        w.segments.push_back({c - Eigen::Vector3f(0, 0.2f, 0), c + Eigen::Vector3f(0, 0.2f, 0),
                              r, Material::kTractor});
      }
    }
  }
}

void add_boundary(World& w, Rng& rng) {
  const FieldConfig& f = w.config.field;
  if (f.building) {
    add_box(w, -14.0, 0.7 * f.length_m, 0.05, {10.0, 16.0, 5.0}, -0.2, Material::kBuilding);
  }
  if (!f.tree_line) return;
  for (double y = -10.0; y < f.length_m + 10.0; y += uniform(rng, 5.0, 7.5)) {
    const double x = f.width_m + 7.0 + uniform(rng, -1.0, 1.0);
    const double g = w.ground.height(x, y);
    const double h = uniform(rng, 2.5, 3.5);
    w.cylinders.push_back({static_cast<float>(x), static_cast<float>(y),
                           static_cast<float>(uniform(rng, 0.15, 0.25)), static_cast<float>(g - 0.3),
                           static_cast<float>(g + h + 0.5), Material::kTreeTrunk});
    const Eigen::Vector3f radii(uniform(rng, 2.0, 3.0), uniform(rng, 2.0, 3.0),
                                uniform(rng, 1.8, 2.6));
    w.ellipsoids.push_back(
        {Eigen::Vector3f(x, y, g + h + radii.z() * 0.8), radii, Material::kTreeCrown});
  }
}

}  // namespace

double reflectivity(Material m) {
  switch (m) {
    case Material::kGround: return 0.25;
    case Material::kGrass: return 0.45;
    case Material::kPost: return 0.55;  // galvanised steel / treated wood
    case Material::kWire: return 0.7;
    case Material::kTrunk: return 0.3;
    case Material::kFoliage: return 0.5;  // leaves are bright in the near infrared
    case Material::kBin: return 0.65;
    case Material::kTractor: return 0.4;
    case Material::kBuilding: return 0.6;
    case Material::kTreeTrunk: return 0.3;
    case Material::kTreeCrown: return 0.5;
    case Material::kCount: break;
  }
  return 0.0;
}

bool is_obstacle(Material m) { return m != Material::kGround && m != Material::kGrass; }

HeightField::HeightField(const GroundConfig& c, double x0, double y0, double x1, double y1,
                         uint64_t seed)
    : slope_x_(c.slope_east), slope_y_(c.slope_north), x0_(x0), y0_(y0), cell_(c.cell_m) {
  nx_ = static_cast<int>(std::ceil((x1 - x0) / cell_)) + 2;
  ny_ = static_cast<int>(std::ceil((y1 - y0) / cell_)) + 2;
  // Roughness: a few plane waves around the configured wavelength, random directions and
  // phases, amplitudes summing to roughness_m (so the bound is exact).
  Rng rng(seed ^ 0x9e3779b97f4a7c15ULL);
  struct Wave { double kx, ky, phase, amp; };
  std::vector<Wave> waves;
  const double scales[] = {1.0, 1.9, 0.55, 3.1, 0.8};
  const double weights[] = {0.35, 0.25, 0.15, 0.15, 0.1};
  for (int i = 0; i < 5; ++i) {
    const double dir = uniform(rng, 0, 2 * std::numbers::pi);
    const double k = 2 * std::numbers::pi / (c.roughness_wavelength_m * scales[i]);
    waves.push_back({k * std::cos(dir), k * std::sin(dir), uniform(rng, 0, 2 * std::numbers::pi),
                     weights[i] * c.roughness_m});
  }
  bound_m_ = c.roughness_m;
  r_.assign(static_cast<std::size_t>(nx_) * ny_, 0.0f);
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const double x = x0_ + i * cell_, y = y0_ + j * cell_;
      double r = 0.0;
      for (const Wave& wv : waves) r += wv.amp * std::sin(wv.kx * x + wv.ky * y + wv.phase);
      r_[static_cast<std::size_t>(j) * nx_ + i] = static_cast<float>(r);
    }
  }
}

float HeightField::roughness(double x, double y) const {
  if (r_.empty()) return 0.0f;
  const double fx = (x - x0_) / cell_, fy = (y - y0_) / cell_;
  if (fx < 0 || fy < 0 || fx >= nx_ - 1 || fy >= ny_ - 1) return 0.0f;
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const float ax = static_cast<float>(fx - i), ay = static_cast<float>(fy - j);
  const float* p = &r_[static_cast<std::size_t>(j) * nx_ + i];
  const float bottom = p[0] + ax * (p[1] - p[0]);
  const float top = p[nx_] + ax * (p[nx_ + 1] - p[nx_]);
  return bottom + ay * (top - bottom);
}

double HeightField::height(double x, double y) const { return plane(x, y) + roughness(x, y); }

double World::lane_x_m(int k) const {
  return 0.5 * config.field.row_spacing_m + (k + 0.5) * config.field.row_spacing_m;
}

World build_world(const WorldConfig& config) {
  validate(config);
  World w;
  w.config = config;
  const FieldConfig& f = config.field;
  w.min_m = {-f.boundary_margin_m, -f.boundary_margin_m};
  w.max_m = {f.width_m + f.boundary_margin_m, f.length_m + f.boundary_margin_m};
  w.ground = HeightField(config.ground, w.min_m.x(), w.min_m.y(), w.max_m.x(), w.max_m.y(),
                         config.seed);
  Rng rng(config.seed);
  const int n_rows = static_cast<int>(std::floor(f.width_m / f.row_spacing_m + 1e-9));
  for (int k = 0; k < n_rows; ++k) {
    const double x = 0.5 * f.row_spacing_m + k * f.row_spacing_m;
    w.rows.push_back({k, {x, w.row_y0_m()}, {x, w.row_y1_m()}});
  }
  for (const Row& row : w.rows) {
    add_posts_wires_trunks(w, row, rng);
    add_canopy(w, row, rng);
  }
  add_grass(w, rng);
  add_obstacles(w, rng);
  add_boundary(w, rng);
  return w;
}

}  // namespace orchard::vineyard
