#pragma once
/// The orchard-replay subcommands; each returns the process exit code.

#include <string>
#include <vector>

#include "description/description.hpp"

namespace orchard::replay::app {

struct Options {
  std::string log_path;
  std::string config_path;
  std::string controller_config_path;  ///< the recorded run's controller.yaml ("" = none)
  description::DescriptionFiles description;  ///< robot.yaml, site.yaml ("" = built in)
  std::vector<std::string> overrides;  ///< --set key=value
  std::string out_dir;       ///< "" = print only
  unsigned threads = 0;      ///< 0 = all cores
};

/// Exit codes: 0 ok, 2 log damaged (results of the good part still given), 3 channels
/// missing, 1 other errors.
inline constexpr int kExitOk = 0, kExitError = 1, kExitDamaged = 2, kExitMissing = 3;

int run_check(const Options& o);
int run_score(const Options& o);
int run_identify(const Options& o);
int run_tune(const Options& o);

struct ExportMcapOptions {
  std::string log_path;
  std::string out_path;            ///< the .mcap file
  std::string map_yaml_path;       ///< map_server YAML added on GRID_MAP ("" = none)
  std::string compression = "zstd";  ///< zstd, lz4 or none
  std::size_t chunk_size_bytes = 1u << 20;
};
int run_export_mcap(const ExportMcapOptions& o);

}  // namespace orchard::replay::app
