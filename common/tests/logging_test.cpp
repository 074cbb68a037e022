#include "common/logging.hpp"

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <stdexcept>
#include <utility>

namespace orchard::common {
namespace {

TEST(Logging, SetsTheDefaultLoggerNameAndLevelAgainAndAgain) {
  setup_logging("orchard-test", "warn");
  EXPECT_EQ(spdlog::default_logger()->name(), "orchard-test");
  EXPECT_EQ(spdlog::default_logger()->level(), spdlog::level::warn);
  const std::pair<const char*, spdlog::level::level_enum> levels[] = {
      {"trace", spdlog::level::trace}, {"debug", spdlog::level::debug},
      {"info", spdlog::level::info},   {"error", spdlog::level::err},
      {"off", spdlog::level::off}};
  for (const auto& [text, level] : levels) {
    setup_logging("orchard-test", text);
    EXPECT_EQ(spdlog::default_logger()->level(), level) << text;
  }
}

TEST(Logging, UnknownLevelIsRefusedByName) {
  try {
    setup_logging("orchard-test", "loud");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("loud"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace orchard::common
