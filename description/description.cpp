#include "description/description.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <utility>

namespace orchard::description {
namespace {

using common::ConfigReader;

/// Keys the per-program YAMLs used to carry, and where they live now.
constexpr std::array<std::pair<const char*, const char*>, 14> kMoved{{
    {"antenna", "robot.yaml frames.primary_antenna_base_m / frames.heading_offset_deg"},
    {"datum", "site.yaml datum"},
    {"slam.T_base_lidar", "robot.yaml frames.T_base_lidar"},
    {"slam.antenna_base_m", "robot.yaml frames.primary_antenna_base_m"},
    {"rtk.primary_antenna_base_m", "robot.yaml frames.primary_antenna_base_m"},
    {"rtk.secondary_antenna_base_m", "robot.yaml frames.secondary_antenna_base_m"},
    {"gnss.primary_antenna_m", "robot.yaml frames.primary_antenna_base_m"},
    {"gnss.secondary_antenna_m", "robot.yaml frames.secondary_antenna_base_m"},
    {"world.datum", "site.yaml datum"},
    {"lidar.mount_xyz_m", "robot.yaml frames.T_base_lidar"},
    {"lidar.mount_rpy_rad", "robot.yaml frames.T_base_lidar"},
    {"robot", "robot.yaml footprint"},
    {"replay.controller.antenna", "robot.yaml frames.primary_antenna_base_m"},
    {"can", "robot.yaml chassis (can_endpoint, protocol)"},
}};

std::string key_of(const std::string& unused) {
  const auto colon = unused.rfind(": ");
  return colon == std::string::npos ? unused : unused.substr(colon + 2);
}

bool has_prefix(const std::string& key, const std::string& prefix) {
  return key == prefix || (key.size() > prefix.size() && key.compare(0, prefix.size(), prefix) == 0 &&
                           key[prefix.size()] == '.');
}

void read_all(const ConfigReader& r, Description& d, const char* which) {
  if (std::string(which) == "robot") {
    read_robot(r, d.robot);
  } else {
    read_site(r, d.site);
  }
  reject_unknown(r);
}

}  // namespace

void reject_unknown(const ConfigReader& r) {
  const auto unused = r.unused_keys();
  if (unused.empty()) return;
  const std::string key = key_of(unused.front());
  for (const auto& [old_key, home] : kMoved) {
    if (has_prefix(key, old_key)) {
      throw common::ConfigError(unused.front() + ": moved to " + home +
                                " (one robot and one site description for every program)");
    }
  }
  throw common::ConfigError(unused.front() + ": unknown key (typo?)");
}

SplitOverrides split_overrides(const std::vector<std::string>& overrides) {
  SplitOverrides out;
  for (const std::string& o : overrides) {
    if (o.rfind("robot.", 0) == 0) {
      out.robot.push_back(o.substr(6));
    } else if (o.rfind("site.", 0) == 0) {
      out.site.push_back(o.substr(5));
    } else {
      out.own.push_back(o);
    }
  }
  return out;
}

Description load_description(const DescriptionFiles& files,
                             const std::vector<std::string>& overrides) {
  Description d;
  const SplitOverrides split = split_overrides(overrides);
  if (!files.robot.empty()) read_all(ConfigReader::from_file(files.robot), d, "robot");
  if (!split.robot.empty()) {
    read_all(ConfigReader::from_string(overrides_to_yaml(split.robot), "--set robot."), d, "robot");
  }
  if (!files.site.empty()) read_all(ConfigReader::from_file(files.site), d, "site");
  if (!split.site.empty()) {
    read_all(ConfigReader::from_string(overrides_to_yaml(split.site), "--set site."), d, "site");
  }
  try {
    common::validate_datum(d.site.datum);
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError((files.site.empty() ? std::string("site") : files.site) +
                              ": datum: " + e.what());
  }
  return d;
}

std::string overrides_to_yaml(const std::vector<std::string>& overrides) {
  YAML::Node root(YAML::NodeType::Map);
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw common::ConfigError("--set '" + o + "': expected key=value");
    }
    const std::string key = o.substr(0, eq);
    std::size_t start = 0;
    YAML::Node node;
    node.reset(root);
    while (true) {
      const auto dot = key.find('.', start);
      const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
      if (part.empty()) throw common::ConfigError("--set '" + o + "': empty key part");
      if (dot == std::string::npos) {
        try {
          node[part] = YAML::Load(o.substr(eq + 1));
        } catch (const YAML::Exception& e) {
          throw common::ConfigError("--set '" + o + "': " + e.what());
        }
        break;
      }
      if (!node[part] || !node[part].IsMap()) node[part] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[part]);  // re-point (operator= would overwrite the node's content)
      start = dot + 1;
    }
  }
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

}  // namespace orchard::description
