// Scene lifetime: built, ray cast from several threads, copied, moved and destroyed many times
// in one process (the mapping eval reported a free() abort when a Scene was destroyed). Run
// under AddressSanitizer to catch out-of-bounds writes or double frees in the grids.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <utility>

#include "tools/vineyard/lidar.hpp"
#include "tools/vineyard/raycast.hpp"
#include "tools/vineyard/tests/test_util.hpp"

namespace orchard::vineyard {
namespace {

/// One sweep from inside the small field (rows of posts, trunks, wires, canopies in view).
Scan sweep(const Scene& scene, int threads) {
  LidarConfig c;
  c.threads = threads;
  const OusterLidar lidar(nominal_os1_64_metadata(), c);
  return lidar.scan(scene, 3, 0.3, [](double t) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(6.0, 10.0 + t, 1.0);
    return T;
  });
}

bool same_bytes(const Scan& a, const Scan& b) {
  return a.range_m.size() == b.range_m.size() &&
         std::memcmp(a.range_m.data(), b.range_m.data(), a.range_m.size() * sizeof(float)) == 0;
}

TEST(SceneLifetime, DestroyedAfterThreadedCastsRepeatedly) {
  const World w = build_world(testing::small_world_config());
  const Scan reference = sweep(Scene(w), 1);
  ASSERT_GT(reference.returns(), 10000u);
  for (int k = 0; k < 4; ++k) {
    auto scene = std::make_unique<Scene>(w);
    const Scan s = sweep(*scene, 2 + k % 3);
    scene.reset();  // destroyed right after a multi-threaded sweep
    EXPECT_TRUE(same_bytes(s, reference)) << "iteration " << k;
  }
}

TEST(SceneLifetime, CopiesAndMovesOwnTheirGrids) {
  const World w = build_world(testing::small_world_config());
  const Scan reference = sweep(Scene(w), 1);
  std::unique_ptr<Scene> original = std::make_unique<Scene>(w);
  Scene copy(*original);
  original.reset();  // the copy must not share storage with the destroyed original
  EXPECT_TRUE(same_bytes(sweep(copy, 2), reference));
  Scene moved(std::move(copy));
  EXPECT_TRUE(same_bytes(sweep(moved, 3), reference));
  const World flat = testing::flat_world();
  Scene assigned(flat);
  assigned = moved;
  EXPECT_TRUE(same_bytes(sweep(assigned, 2), reference));
}

}  // namespace
}  // namespace orchard::vineyard
