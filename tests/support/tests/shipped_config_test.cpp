#include "tests/support/shipped_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace orchard::test_support {
namespace {

// The three files exist in the source tree and are the ones named.
TEST(ShippedConfig, NamesTheProgramsYamlAndTheShippedDescriptions) {
  const description::ConfigFiles f = shipped_config("controller.yaml");
  const std::filesystem::path dir = std::filesystem::path(ORCHARD_SOURCE_DIR) / "config";
  EXPECT_EQ(std::filesystem::path(f.config), dir / "controller.yaml");
  EXPECT_EQ(std::filesystem::path(f.description.robot), dir / "robot.yaml");
  EXPECT_EQ(std::filesystem::path(f.description.site), dir / "site.yaml");
  for (const std::string& p : {f.config, f.description.robot, f.description.site}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(p)) << p;
  }
}

}  // namespace
}  // namespace orchard::test_support
