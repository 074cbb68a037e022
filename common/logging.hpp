#pragma once
/// Logging set-up for executables (spdlog). Libraries' cores never log.

#include <string>

namespace orchard::common {

/// Configures the default spdlog logger: name, level ("trace".."off"), stderr sink with
/// timestamps. Throws std::invalid_argument for an unknown level.
void setup_logging(const std::string& program_name, const std::string& level = "info");

}  // namespace orchard::common
