#include "common/config.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/test_dir.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace orchard::common {
namespace {

using test_support::error_of;

const char* kYaml =
    "rate_hz: 50\n"
    "pure_pursuit:\n"
    "  lookahead_base_m: 1.0\n"
    "  gain_kv: fast\n"
    "  enabled: true\n"
    "rows:\n"
    "  - name: a\n"
    "    spacing_m: 3.0\n"
    "typo_key: 1\n";

TEST(Config, ReadsValuesAndKeepsDefaultsForAbsentKeys) {
  const auto cfg = ConfigReader::from_string(kYaml, "controller.yaml");
  double ld0 = 0.0, missing = 7.5;
  int rate = 0;
  bool enabled = false;
  cfg.read("pure_pursuit.lookahead_base_m", ld0);
  cfg.read("pure_pursuit.not_there", missing);
  cfg.read("rate_hz", rate, 1, 200);
  cfg.read("pure_pursuit.enabled", enabled);
  EXPECT_DOUBLE_EQ(ld0, 1.0);
  EXPECT_DOUBLE_EQ(missing, 7.5);
  EXPECT_EQ(rate, 50);
  EXPECT_TRUE(enabled);
  const auto rows = cfg.children("rows");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].require<std::string>("name"), "a");
  EXPECT_DOUBLE_EQ(rows[0].require<double>("spacing_m"), 3.0);
}

TEST(Config, WrongTypeNamesFileLineKeyAndExpectation) {
  const auto cfg = ConfigReader::from_string(kYaml, "controller.yaml");
  double kv = 0.0;
  EXPECT_EQ(error_of<ConfigError>([&] { cfg.read("pure_pursuit.gain_kv", kv); }),
            "controller.yaml:4: key 'pure_pursuit.gain_kv': expected a number, got 'fast'");
  int i = 0;
  EXPECT_EQ(error_of<ConfigError>([&] { cfg.read("pure_pursuit.lookahead_base_m", i); }),
            "controller.yaml:3: key 'pure_pursuit.lookahead_base_m': expected an integer, got '1.0'");
  EXPECT_EQ(error_of<ConfigError>([&] { cfg.read("pure_pursuit", kv); }),
            "controller.yaml:3: key 'pure_pursuit': expected a number, got a map");
}

TEST(Config, MissingRequiredAndOutOfRange) {
  const auto cfg = ConfigReader::from_string(kYaml, "controller.yaml");
  EXPECT_EQ(error_of<ConfigError>([&] { cfg.require<double>("datum.latitude_deg"); }),
            "controller.yaml: key 'datum.latitude_deg' is missing (expected a number)");
  int rate = 0;
  EXPECT_EQ(error_of<ConfigError>([&] { cfg.read("rate_hz", rate, 1, 20); }),
            "controller.yaml:1: key 'rate_hz': value 50 is outside [1, 20]");
  EXPECT_EQ(error_of<ConfigError>([&] { cfg.section("rows"); }),
            "controller.yaml:7: key 'rows': expected a map of keys");
}

TEST(Config, SyntaxErrorsAndUnreadableFiles) {
  EXPECT_EQ(error_of<ConfigError>([] { ConfigReader::from_file("/nonexistent/controller.yaml"); }),
            "/nonexistent/controller.yaml: cannot open config file: No such file or directory");
  const std::string msg = error_of<ConfigError>(
      [] { ConfigReader::from_string("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml"); });
  EXPECT_EQ(msg.rfind("bad.yaml:", 0), 0u) << msg;
  EXPECT_NE(msg.find("YAML syntax error"), std::string::npos) << msg;
  EXPECT_EQ(error_of<ConfigError>([] { ConfigReader::from_string("- 1\n- 2\n", "list.yaml"); }),
            "list.yaml:1: expected a map of keys at the top level");
}

TEST(Config, ReportsKeysNobodyRead) {
  const auto cfg = ConfigReader::from_string(kYaml, "controller.yaml");
  double d = 0;
  int rate = 0;
  bool b = false;
  std::string s;
  cfg.read("rate_hz", rate);
  cfg.read("pure_pursuit.lookahead_base_m", d);
  cfg.read("pure_pursuit.enabled", b);
  cfg.children("rows");
  auto unused = cfg.unused_keys();
  ASSERT_EQ(unused.size(), 4u);
  EXPECT_EQ(unused[0], "controller.yaml:4: pure_pursuit.gain_kv");
  EXPECT_EQ(unused[1], "controller.yaml:7: rows[0].name");  // keys inside list items count too
  EXPECT_EQ(unused[2], "controller.yaml:8: rows[0].spacing_m");
  EXPECT_EQ(unused[3], "controller.yaml:9: typo_key");
  cfg.children("rows")[0].read("name", s);
  cfg.children("rows")[0].read("spacing_m", d);
  unused = cfg.unused_keys();
  ASSERT_EQ(unused.size(), 2u);
  std::vector<double> whole;
  const auto lists = ConfigReader::from_string("origin: [1, 2, 3]\n", "l.yaml");
  lists.read_list("origin", whole);
  EXPECT_TRUE(lists.unused_keys().empty());
}

// NaN passes `v < min || v > max`; +-inf passes "v > 0". Every YAML spelling is refused for
// every way of reading a number, before a range check can be fooled.
TEST(Config, NonFiniteNumbersAreRefusedForEveryKeyWithFileLineAndKey) {
  for (const char* spelling : {".nan", ".NaN", ".NAN", ".inf", ".Inf", "+.inf", "-.inf", "-.INF"}) {
    const std::string yaml = std::string("loop:\n  rate_hz: 50\n  timeout_s: ") + spelling +
                             "\nlist: [1, " + spelling + "]\nrows:\n  - {w: " + spelling + "}\n";
    const auto cfg = ConfigReader::from_string(yaml, "c.yaml");
    double v = 1.0;
    float f = 1.0f;
    const std::string expected =
        std::string("c.yaml:3: key 'loop.timeout_s': expected a finite number, got '") + spelling + "'";
    EXPECT_EQ(error_of<ConfigError>([&] { cfg.read("loop.timeout_s", v); }), expected);
    EXPECT_EQ(error_of<ConfigError>([&] { cfg.read("loop.timeout_s", v, 0.0, 10.0); }), expected);
    EXPECT_EQ(error_of<ConfigError>([&] { cfg.read("loop.timeout_s", f); }), expected);
    EXPECT_EQ(error_of<ConfigError>([&] { cfg.require<double>("loop.timeout_s"); }), expected);
    EXPECT_EQ(error_of<ConfigError>([&] { cfg.section("loop").read("timeout_s", v); }), expected);
    std::vector<double> list;
    EXPECT_EQ(error_of<ConfigError>([&] { cfg.read_list("list", list); }),
              std::string("c.yaml:4: key 'list[1]': expected a finite number, got '") + spelling + "'");
    EXPECT_EQ(error_of<ConfigError>([&] { cfg.children("rows")[0].require<double>("w"); }),
              std::string("c.yaml:6: key 'rows[0].w': expected a finite number, got '") + spelling + "'");
    EXPECT_DOUBLE_EQ(v, 1.0);  // the default is untouched
    std::string text;
    cfg.read("loop.timeout_s", text);  // a string key may say "nan": it is not a number
    EXPECT_EQ(text, spelling);
  }
  double huge = 0.0;
  const auto overflow = ConfigReader::from_string("x: 1e999\n", "o.yaml");
  EXPECT_EQ(error_of<ConfigError>([&] { overflow.read("x", huge); }),
            "o.yaml:1: key 'x': expected a number, got '1e999'");
}

TEST(Config, ADirectoryOrUnreadablePathIsAnError) {
  const std::string dir = testing::TempDir() + "/orchard_config_dir_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  EXPECT_EQ(error_of<ConfigError>([&] { ConfigReader::from_file(dir); }),
            dir + ": cannot read config file: it is a directory");
  const std::string file = dir + "/plain.yaml";
  std::ofstream(file) << "a: 1\n";
  EXPECT_EQ(error_of<ConfigError>([&] { ConfigReader::from_file(file + "/below_a_file.yaml"); }),
            file + "/below_a_file.yaml: cannot open config file: Not a directory");
  if (::geteuid() != 0) {  // root reads a mode-000 file anyway
    std::filesystem::permissions(file, std::filesystem::perms::none);
    EXPECT_EQ(error_of<ConfigError>([&] { ConfigReader::from_file(file); }),
              file + ": cannot open config file: Permission denied");
  }
  std::filesystem::remove_all(dir);
}

TEST(Config, RejectUnknownKeysListsEveryOneWithFileAndLine) {
  const auto cfg = ConfigReader::from_string(kYaml, "controller.yaml");
  int rate = 0;
  cfg.read("rate_hz", rate);
  EXPECT_NE(error_of<ConfigError>([&] { cfg.reject_unknown_keys(); }).find("typo_key"),
            std::string::npos);
  double d = 0;
  bool b = false;
  cfg.read("pure_pursuit.lookahead_base_m", d);
  cfg.read("pure_pursuit.enabled", b);
  std::string name;
  cfg.children("rows")[0].read("name", name);
  cfg.children("rows")[0].read("spacing_m", d);
  EXPECT_EQ(error_of<ConfigError>([&] { cfg.reject_unknown_keys(); }),
            "controller.yaml:4: pure_pursuit.gain_kv; controller.yaml:9: typo_key: unknown keys "
            "(misspelt?)");
  std::string kv;
  cfg.read("pure_pursuit.gain_kv", kv);
  cfg.read("typo_key", rate);
  EXPECT_EQ(error_of<ConfigError>([&] { cfg.reject_unknown_keys(); }), "(no error)");
}

TEST(Config, ReadsFromFile) {
  const test_support::TestDir test_dir;
  const std::string path = test_dir.file("config_test.yaml");
  {
    std::ofstream out(path);
    out << "datum:\n  latitude_deg: 37.0742\n";
  }
  const auto cfg = ConfigReader::from_file(path);
  EXPECT_DOUBLE_EQ(cfg.section("datum").require<double>("latitude_deg"), 37.0742);
  std::vector<double> list{1.0};
  cfg.read_list("nothing", list);
  EXPECT_EQ(list.size(), 1u);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace orchard::common
