#pragma once
/// The shipped configuration (config/ of the source tree) as a program's front door takes it:
/// the program's own YAML with the shipped robot and site descriptions. For tests that check
/// that the built-in defaults equal the shipped files, or that run on the shipped set-up.

#include <string>

#include "description/description.hpp"

namespace orchard::test_support {

/// config/<program_yaml> with config/robot.yaml and config/site.yaml (ORCHARD_SOURCE_DIR is a
/// compile definition of every gtest binary).
inline description::ConfigFiles shipped_config(const std::string& program_yaml) {
  const std::string dir = std::string(ORCHARD_SOURCE_DIR) + "/config/";
  return {dir + program_yaml, {dir + "robot.yaml", dir + "site.yaml"}};
}

}  // namespace orchard::test_support
