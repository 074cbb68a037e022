// The field YAML the generator writes is read by the planner's own reader (the contract
// between the two), rows and datum intact.
#include <gtest/gtest.h>

#include <filesystem>

#include "planner/io/field_io.hpp"
#include "tests/support/test_dir.hpp"
#include "tools/vineyard/outputs.hpp"
#include "tools/vineyard/tests/test_util.hpp"

namespace orchard::vineyard {
namespace {

TEST(PlannerContract, PlannerReadsTheGeneratedField) {
  const World w = build_world(testing::small_world_config());
  const orchard::test_support::TestDir dir;
  const std::string path = dir.file("field.yaml");
  write_field_yaml(path, w);
  const planner::io::FieldFile f = planner::io::read_field_yaml(path);
  ASSERT_EQ(f.rows.size(), w.rows.size());
  for (std::size_t i = 0; i < w.rows.size(); ++i) {
    ASSERT_EQ(f.rows[i].points_m.size(), 2u);
    EXPECT_TRUE(f.rows[i].points_m[0].isApprox(w.rows[i].start_m));
    EXPECT_TRUE(f.rows[i].points_m[1].isApprox(w.rows[i].end_m));
  }
  EXPECT_DOUBLE_EQ(f.datum.latitude_deg, w.config.datum.latitude_deg);
  EXPECT_DOUBLE_EQ(f.datum.longitude_deg, w.config.datum.longitude_deg);
  EXPECT_FALSE(f.latlon);
}

}  // namespace
}  // namespace orchard::vineyard
