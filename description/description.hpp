#pragma once
/// One front door for the robot and site descriptions and for the `--set key=value` overrides
/// every executable takes: `--set robot.max_speed_mps=1.2` and `--set site.datum.latitude_deg=..`
/// go to the descriptions, any other key to the program's own config.

#include <string>
#include <vector>

#include "description/robot.hpp"
#include "description/site.hpp"

namespace orchard::description {

/// Where the descriptions come from ("" = the built-in defaults, which equal the shipped files).
struct DescriptionFiles {
  std::string robot;  ///< robot.yaml (installed: /etc/orchard/robot.yaml)
  std::string site;   ///< site.yaml (installed: /etc/orchard/site.yaml)
};

struct Description {
  RobotDescription robot;
  SiteDescription site;
};

/// What every program's front door `load_<x>_config(files, overrides)` reads: its own YAML
/// (its tuning only) and the two descriptions. Empty paths mean the built-in defaults.
struct ConfigFiles {
  std::string config;
  DescriptionFiles description;
};

/// Overrides split by prefix: "robot.x=1" -> robot ("x=1"), "site.x=1" -> site, else own.
struct SplitOverrides {
  std::vector<std::string> robot, site, own;
};
SplitOverrides split_overrides(const std::vector<std::string>& overrides);

/// Loads both files (empty path: defaults), applies the robot./site. overrides, rejects
/// unknown keys (naming file and line) and validates. Throws common::ConfigError.
Description load_description(const DescriptionFiles& files,
                             const std::vector<std::string>& overrides = {});

/// Builds a YAML document from "a.b=value" lines (the --set syntax); throws ConfigError.
std::string overrides_to_yaml(const std::vector<std::string>& overrides);

/// Reads `path` (if not empty) and then the overrides into `cfg` with `read(reader, cfg)`,
/// rejecting keys neither asked for: the shape of every program's load_<x>_config.
template <class Config, class Read>
void read_file_and_overrides(const std::string& path, const std::vector<std::string>& overrides,
                             Config& cfg, Read&& read);

/// The body of every program's front door `load_<x>_config(files, overrides)`: `cfg` (holding
/// its defaults) takes the descriptions through `apply(description, cfg)`, then its own file
/// and its own (non robot./site.) overrides through `read(reader, cfg)`.
template <class Config, class Read>
void load_config_files(const ConfigFiles& files, const std::vector<std::string>& overrides,
                       Config& cfg, void (*apply)(const Description&, Config&), Read&& read) {
  apply(load_description(files.description, overrides), cfg);
  read_file_and_overrides(files.config, split_overrides(overrides).own, cfg, read);
}

/// Throws ConfigError for the first key the reader has that nobody read; for a key that now
/// lives in robot.yaml or site.yaml (antenna, datum, T_base_lidar, ...) the error says where.
void reject_unknown(const common::ConfigReader& reader);

template <class Config, class Read>
void read_file_and_overrides(const std::string& path, const std::vector<std::string>& overrides,
                             Config& cfg, Read&& read) {
  if (!path.empty()) {
    const common::ConfigReader file = common::ConfigReader::from_file(path);
    read(file, cfg);
    reject_unknown(file);
  }
  if (!overrides.empty()) {
    const common::ConfigReader set =
        common::ConfigReader::from_string(overrides_to_yaml(overrides), "--set");
    read(set, cfg);
    reject_unknown(set);
  }
}

}  // namespace orchard::description
