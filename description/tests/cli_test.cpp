// The command-line half of the front door: --set and its shorthand flags end up as overrides
// in command-line order (shorthands after --set), and reach the description like --set does.
#include "description/cli.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "description/description.hpp"
#include "tests/support/error_of.hpp"

namespace orchard::description {
namespace {

std::vector<std::string> parse(std::vector<std::string> args) {
  CLI::App cli{"test"};
  std::vector<std::string> overrides;
  add_set_option(cli, overrides, "--set a.b=1");
  add_set_alias(cli, overrides, "--speed", "robot.limits.max_speed_mps", "top speed [m/s]");
  add_set_alias(cli, overrides, "--url,--lcm-url", "lcm.url", "LCM URL");
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments back to front
  cli.parse(args);
  return overrides;
}

TEST(Cli, ShorthandsBecomeSetOverridesAfterTheSetOnes) {
  const auto o = parse({"--speed", "1.5", "--set", "robot.limits.accel_mps2=0.7", "--lcm-url",
                        "udpm://239.255.76.67:7667?ttl=0"});
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0], "robot.limits.accel_mps2=0.7");
  EXPECT_EQ(o[1], "robot.limits.max_speed_mps=1.5");
  EXPECT_EQ(o[2], "lcm.url=udpm://239.255.76.67:7667?ttl=0");
  const Description d = load_description({}, {o[0], o[1]});
  EXPECT_DOUBLE_EQ(d.robot.max_speed_mps, 1.5);
  EXPECT_DOUBLE_EQ(d.robot.accel_mps2, 0.7);
}

TEST(Cli, ShorthandValueIsCheckedWhereTheKeyIs) {
  const auto o = parse({"--speed", "fast"});
  const std::string what =
      test_support::error_of<common::ConfigError>([&] { load_description({}, o); });
  EXPECT_NE(what.find("limits.max_speed_mps"), std::string::npos) << what;
}

TEST(Cli, HelpNamesTheKeyBehindEveryShorthand) {
  CLI::App cli{"test"};
  std::vector<std::string> overrides;
  add_set_alias(cli, overrides, "--rate", "loop.rate_hz", "control rate [Hz]");
  EXPECT_NE(cli.help().find("--set loop.rate_hz="), std::string::npos) << cli.help();
}

}  // namespace
}  // namespace orchard::description
