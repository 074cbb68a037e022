#include "common/config.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace orchard::common {
namespace {

std::vector<std::string> split_dotted(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream is(key);
  while (std::getline(is, part, '.')) parts.push_back(part);
  return parts;
}

std::string line_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? std::to_string(m.line + 1) : "?";
}

void collect_keys(const YAML::Node& n, const std::string& prefix,
                  std::vector<std::pair<std::string, YAML::Node>>& out) {
  if (!n.IsMap()) return;
  for (const auto& kv : n) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap()) {
      collect_keys(kv.second, key, out);
    } else if (kv.second.IsSequence() && kv.second.size() > 0 && kv.second[0].IsMap()) {
      // A list of maps (rows, events): every key of every item must be read too.
      out.emplace_back(key, kv.first);
      for (std::size_t i = 0; i < kv.second.size(); ++i) {
        collect_keys(kv.second[i], key + "[" + std::to_string(i) + "]", out);
      }
    } else {
      out.emplace_back(key, kv.first);
    }
  }
}

}  // namespace

ConfigReader ConfigReader::from_file(const std::string& path) {
  // An ifstream opens a directory without complaint and then reads nothing, which used to turn
  // `-c /etc/orchard/` into "all defaults": refuse anything that is not a readable file.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw ConfigError(path + ": cannot open config file: " +
                      (ec ? ec.message() : std::string("no such file")));
  }
  if (std::filesystem::is_directory(status)) {
    throw ConfigError(path + ": cannot read config file: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open config file: " + std::strerror(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": read error");
  return from_string(ss.str(), path);
}

ConfigReader ConfigReader::from_string(const std::string& text, const std::string& source_name) {
  auto state = std::make_shared<State>();
  state->source = source_name;
  try {
    state->root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source_name + ":" + std::to_string(e.mark.line + 1) +
                      ": YAML syntax error: " + e.msg);
  }
  if (state->root.IsNull()) state->root = YAML::Node(YAML::NodeType::Map);
  if (!state->root.IsMap()) {
    throw ConfigError(source_name + ":" + line_of(state->root) +
                      ": expected a map of keys at the top level");
  }
  YAML::Node root = state->root;
  return ConfigReader(std::move(state), root, "");
}

ConfigReader::ConfigReader(std::shared_ptr<State> state, YAML::Node node, std::string prefix)
    : state_(std::move(state)), node_(std::move(node)), prefix_(std::move(prefix)) {}

std::string ConfigReader::full_key(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

YAML::Node ConfigReader::find(const std::string& key) const {
  YAML::Node cur = node_;  // copies are handles; reset() below never edits the document
  for (const std::string& part : split_dotted(key)) {
    if (!cur.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    YAML::Node next = cur[part];
    if (!next) return YAML::Node(YAML::NodeType::Undefined);
    cur.reset(next);
  }
  state_->used.insert(full_key(key));
  return cur;
}

bool ConfigReader::has(const std::string& key) const {
  YAML::Node cur = node_;
  for (const std::string& part : split_dotted(key)) {
    if (!cur.IsMap()) return false;
    YAML::Node next = cur[part];
    if (!next) return false;
    cur.reset(next);
  }
  return true;
}

std::vector<ConfigReader> ConfigReader::children(const std::string& key) const {
  const YAML::Node n = find(key);
  std::vector<ConfigReader> out;
  if (!n) return out;
  if (!n.IsSequence()) fail(key, "expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item_key = full_key(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) {
      throw ConfigError(state_->source + ":" + line_of(n[i]) + ": key '" + item_key +
                        "': expected a map");
    }
    state_->used.insert(item_key);
    out.push_back(ConfigReader(state_, n[i], item_key));
  }
  return out;
}

ConfigReader ConfigReader::section(const std::string& key) const {
  const YAML::Node n = find(key);
  if (!n) return ConfigReader(state_, YAML::Node(YAML::NodeType::Map), full_key(key));
  if (!n.IsMap()) fail(key, "expected a map of keys");
  return ConfigReader(state_, n, full_key(key));
}

std::vector<std::string> ConfigReader::unused_keys() const {
  std::vector<std::pair<std::string, YAML::Node>> keys;
  collect_keys(node_, prefix_, keys);
  std::vector<std::string> out;
  for (const auto& [key, node] : keys) {
    bool used = state_->used.count(key) > 0;
    for (const std::string& u : state_->whole_lists) {  // read_list covers its items
      if (!used && key.rfind(u + "[", 0) == 0) used = true;
    }
    if (!used) out.push_back(state_->source + ":" + line_of(node) + ": " + key);
  }
  return out;
}

void ConfigReader::reject_unknown_keys() const {
  const std::vector<std::string> unused = unused_keys();
  if (unused.empty()) return;
  std::string text;
  for (const std::string& k : unused) text += (text.empty() ? "" : "; ") + k;
  throw ConfigError(text + ": unknown key" + (unused.size() > 1 ? "s" : "") + " (misspelt?)");
}

void ConfigReader::fail(const std::string& key, const std::string& what) const {
  const YAML::Node n = has(key) ? find(key) : node_;
  throw ConfigError(state_->source + ":" + line_of(n) + ": key '" + full_key(key) + "': " + what);
}

void ConfigReader::fail_missing(const std::string& key, const char* expected) const {
  throw ConfigError(state_->source + ": key '" + full_key(key) + "' is missing (expected " +
                    expected + ")");
}

void ConfigReader::fail_type(const std::string& key, const YAML::Node& n,
                             const char* expected) const {
  std::string got = n.IsScalar() ? "'" + n.Scalar() + "'" : (n.IsSequence() ? "a list" : "a map");
  throw ConfigError(state_->source + ":" + line_of(n) + ": key '" + full_key(key) +
                    "': expected " + expected + ", got " + got);
}

}  // namespace orchard::common
