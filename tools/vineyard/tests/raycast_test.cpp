#include "tools/vineyard/raycast.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tools/vineyard/tests/test_util.hpp"

namespace orchard::vineyard {
namespace {

Prim make_cylinder(float cx, float cy, float r, float z0, float z1) {
  return {Prim::kCylinder, Material::kPost, {cx, cy, r, z0, z1}};
}

TEST(Intersect, CylinderSideAndTopCap) {
  const Prim c = make_cylinder(5, 0, 0.5f, 0, 2);
  float cosi = 0;
  EXPECT_NEAR(intersect(c, {0, 0, 1}, {1, 0, 0}, 0, 100, cosi), 4.5f, 1e-5f);
  EXPECT_NEAR(cosi, 1.0f, 1e-5f);
  // Offset ray: t = 5 - sqrt(r^2 - y^2).
  EXPECT_NEAR(intersect(c, {0, 0.3f, 1}, {1, 0, 0}, 0, 100, cosi), 5 - std::sqrt(0.25f - 0.09f),
              1e-5f);
  EXPECT_LT(intersect(c, {0, 0.6f, 1}, {1, 0, 0}, 0, 100, cosi), 0.0f);   // passes beside
  EXPECT_LT(intersect(c, {0, 0, 2.5f}, {1, 0, 0}, 0, 100, cosi), 0.0f);   // passes above
  EXPECT_LT(intersect(c, {0, 0, 1}, {1, 0, 0}, 0, 4.0f, cosi), 0.0f);     // beyond t_max
  // Straight down onto the top cap from 3 m: t = 1.
  EXPECT_NEAR(intersect(c, {5, 0, 3}, {0, 0, -1}, 0, 100, cosi), 1.0f, 1e-5f);
}

TEST(Intersect, EllipsoidBoxAndSegment) {
  const Prim e{Prim::kEllipsoid, Material::kFoliage, {10, 0, 1, 1 / 2.0f, 1 / 0.5f, 1 / 0.5f}};
  float cosi = 0;
  EXPECT_NEAR(intersect(e, {0, 0, 1}, {1, 0, 0}, 0, 100, cosi), 8.0f, 1e-4f);
  EXPECT_NEAR(intersect(e, {10, -5, 1}, {0, 1, 0}, 0, 100, cosi), 4.5f, 1e-4f);
  // A box rotated by 90 degrees swaps its half sizes.
  const float yaw = static_cast<float>(M_PI / 2);
  const Prim b{Prim::kBox, Material::kBin, {6, 0, 1, 2.0f, 0.5f, 1.0f, std::cos(yaw), std::sin(yaw)}};
  EXPECT_NEAR(intersect(b, {0, 0, 1}, {1, 0, 0}, 0, 100, cosi), 5.5f, 1e-4f);
  EXPECT_NEAR(cosi, 1.0f, 1e-4f);
  EXPECT_LT(intersect(b, {0, 0, 2.5f}, {1, 0, 0}, 0, 100, cosi), 0.0f);
  // A horizontal wire along y at x = 3, z = 1 with radius 0.01.
  const Prim w{Prim::kSegment, Material::kWire, {3, -5, 1, 0, 1, 0, 10, 0.01f}};
  EXPECT_NEAR(intersect(w, {0, 0, 1}, {1, 0, 0}, 0, 100, cosi), 2.99f, 1e-4f);
  EXPECT_LT(intersect(w, {0, 0, 1.02f}, {1, 0, 0}, 0, 100, cosi), 0.0f);
  EXPECT_LT(intersect(w, {0, 6, 1}, {1, 0, 0}, 0, 100, cosi), 0.0f);  // beyond the end
}

TEST(Scene, FlatGroundRangeForEveryElevation) {
  const World w = testing::flat_world();
  const Scene scene(w);
  const Eigen::Vector3f o(1, 2, 1.0f);
  for (double elev_deg = -45; elev_deg < -0.5; elev_deg += 0.37) {
    const double e = elev_deg * M_PI / 180;
    const Eigen::Vector3f d(std::cos(e) * std::cos(0.3), std::cos(e) * std::sin(0.3), std::sin(e));
    const RayHit h = scene.cast(o, d, 200.0f);
    ASSERT_TRUE(h.hit) << elev_deg;
    EXPECT_NEAR(h.range_m, 1.0 / std::sin(-e), 1e-3 / std::sin(-e)) << elev_deg;
    EXPECT_EQ(h.material, Material::kGround);
    EXPECT_NEAR(h.cos_incidence, std::sin(-e), 1e-4);
  }
  EXPECT_FALSE(scene.cast(o, Eigen::Vector3f(1, 0, 0.01f).normalized(), 200.0f).hit);
}

TEST(Scene, RoughGroundHitLiesOnTheHeightField) {
  World w = testing::flat_world();
  w.config.ground.roughness_m = 0.05;
  w.config.ground.slope_east = 0.01;
  w.ground = HeightField(w.config.ground, -50, -50, 50, 50, 3);
  const Scene scene(w);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> az(-3.14f, 3.14f), el(-0.5f, -0.02f);
  for (int i = 0; i < 500; ++i) {
    const float a = az(rng), e = el(rng);
    const Eigen::Vector3f o(0, 0, 1.0f);
    const Eigen::Vector3f d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    const RayHit h = scene.cast(o, d, 60.0f);
    if (!h.hit) continue;
    const Eigen::Vector3f p = o + h.range_m * d;
    EXPECT_NEAR(p.z(), w.ground.height(p.x(), p.y()), 2e-3);
  }
}

// The acceleration grids must find exactly what testing every primitive finds.
TEST(Scene, GridAgreesWithBruteForce) {
  const World w = build_world(testing::small_world_config());
  const Scene scene(w, SceneConfig{.include_ground = false});
  const std::vector<Prim> prims = flatten(w);
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> ux(0, 24), uy(0, 40), ua(-3.14f, 3.14f), ue(-0.3f, 0.3f);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3f o(ux(rng), uy(rng), 1.0f);
    const float a = ua(rng), e = ue(rng);
    const Eigen::Vector3f d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    float best = 80.0f, cosi = 0;
    for (const Prim& p : prims) {
      const float t = intersect(p, o, d, 1e-4f, best, cosi);
      if (t > 0 && t < best) best = t;
    }
    const RayHit h = scene.cast(o, d, 80.0f);
    ASSERT_EQ(h.hit, best < 80.0f) << i;
    if (h.hit) {
      ++hits;
      EXPECT_NEAR(h.range_m, best, 1e-4f) << i;
    }
  }
  EXPECT_GT(hits, 1000);
}

}  // namespace
}  // namespace orchard::vineyard
