// Any YAML as a program's config: every kind of read, ranges, lists, sections, list items and
// the unknown-key check. Only ConfigError may come out, and no NaN may get through.
#include <cmath>

#include "common/config.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using orchard::common::ConfigError;
  using orchard::common::ConfigReader;
  try {
    const ConfigReader r =
        ConfigReader::from_string(std::string(orchard::fuzz::as_text(data, size)), "fuzz.yaml");
    double d = 1.0;
    int i = 0;
    bool b = false;
    std::string s;
    std::vector<double> list;
    auto guarded = [](auto&& f) {
      try {
        f();
      } catch (const ConfigError&) {
      }
    };
    guarded([&] { r.read("safety.gnss_timeout_s", d, 0.01, 10.0); });
    if (!std::isfinite(d)) __builtin_trap();
    guarded([&] { r.read("loop.rate_hz", d); });
    if (!std::isfinite(d)) __builtin_trap();
    guarded([&] { r.read("a", i, -5, 5); });
    guarded([&] { r.read("b", b); });
    guarded([&] { r.read("c", s); });
    guarded([&] { r.read_list("origin", list); });
    for (double v : list) {
      if (!std::isfinite(v)) __builtin_trap();
    }
    guarded([&] { (void)r.require<double>("resolution"); });
    guarded([&] {
      for (const ConfigReader& item : r.children("rows")) {
        (void)item.has("name");
        item.read("name", s);
        for (const ConfigReader& p : item.children("points")) p.read("x", d);
      }
    });
    guarded([&] { r.section("datum").read("latitude_deg", d, -90.0, 90.0); });
    (void)r.unused_keys();
    guarded([&] { r.reject_unknown_keys(); });
  } catch (const ConfigError&) {
  }
  return 0;
}
