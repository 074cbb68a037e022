#pragma once
/// The command-line half of every program's config front door: `--set key=value` (any key of
/// the program's own YAML, or robot./site. for the descriptions), and shorthand flags that are
/// a --set under another name (`--rate 100` is `--set loop.rate_hz=100`), so every value reaches
/// the config through load_<x>_config and is checked, ranged and named there.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace orchard::description {

/// Adds the repeatable `--set key=value`, collected into `overrides`; `examples` shows keys of
/// the program (e.g. "--set loop.rate_hz=100").
inline CLI::Option* add_set_option(CLI::App& cli, std::vector<std::string>& overrides,
                                   const std::string& examples) {
  return cli.add_option("--set", overrides, "override any key of the config: " + examples);
}

/// Adds `flag VALUE` as a shorthand for `--set key=VALUE` (appended after the --set values, so
/// the shorthand wins when both name the key). `help` says what the value is.
inline CLI::Option* add_set_alias(CLI::App& cli, std::vector<std::string>& overrides,
                                  const std::string& flag, const std::string& key,
                                  const std::string& help) {
  return cli.add_option_function<std::string>(
      flag, [&overrides, key](const std::string& v) { overrides.push_back(key + "=" + v); },
      help + " (= --set " + key + "=..)");
}

}  // namespace orchard::description
