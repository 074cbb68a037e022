#pragma once
/// YAML configuration reading whose errors name the file, the key, the line and what was
/// expected. Defaults come from the caller's config struct: a key that is absent leaves the
/// value untouched; a key that is present but malformed or out of range throws ConfigError.

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace orchard::common {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
template <class T>
constexpr const char* expected_name() {
  if constexpr (std::is_same_v<T, bool>) return "a boolean (true/false)";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else return "a value of the right type";
}
}  // namespace detail

class ConfigReader {
 public:
  /// Loads a YAML file; throws ConfigError naming the file (and line for syntax errors), and
  /// when the path is missing, a directory or unreadable.
  static ConfigReader from_file(const std::string& path);
  /// Parses YAML text; `source_name` stands in for the file name in errors.
  static ConfigReader from_string(const std::string& text, const std::string& source_name);

  const std::string& source() const { return state_->source; }
  /// True when the dotted key (e.g. "pure_pursuit.lookahead_base_m") is present.
  bool has(const std::string& key) const;

  /// Reads an optional scalar: absent keeps `value`; wrong type throws ConfigError.
  template <class T>
  void read(const std::string& key, T& value) const {
    const YAML::Node n = find(key);
    if (!n) return;
    value = convert<T>(key, n);
  }
  /// As read(), then checks min <= value <= max.
  template <class T>
  void read(const std::string& key, T& value, T min, T max) const {
    read(key, value);
    if (has(key) && (value < min || value > max)) {
      fail(key, "value " + to_text(value) + " is outside [" + to_text(min) + ", " +
                    to_text(max) + "]");
    }
  }
  /// Reads a required scalar: absent throws ConfigError.
  template <class T>
  T require(const std::string& key) const {
    const YAML::Node n = find(key);
    if (!n) fail_missing(key, detail::expected_name<T>());
    return convert<T>(key, n);
  }
  /// Reads an optional sequence of scalars (absent keeps `values`).
  template <class T>
  void read_list(const std::string& key, std::vector<T>& values) const {
    const YAML::Node n = find(key);
    if (!n) return;
    if (!n.IsSequence()) fail(key, std::string("expected a list of ") + detail::expected_name<T>());
    state_->whole_lists.insert(full_key(key));
    std::vector<T> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      out.push_back(convert<T>(key + "[" + std::to_string(i) + "]", n[i]));
    }
    values = std::move(out);
  }
  /// Items of a sequence of maps, each a reader whose keys are relative to the item.
  std::vector<ConfigReader> children(const std::string& key) const;
  /// The map under `key` as a reader with keys relative to it (absent: an empty reader).
  ConfigReader section(const std::string& key) const;

  /// Keys present in the document that no read has asked for ("file:line: key").
  std::vector<std::string> unused_keys() const;
  /// Throws ConfigError listing every unused key ("file:line: key: unknown key (misspelt?)"):
  /// call once after all reads, so a misspelt safety key cannot silently fall back to a default.
  void reject_unknown_keys() const;

  /// Throws ConfigError "<file>:<line>: key '<key>': <what>".
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  struct State {
    std::string source;
    YAML::Node root;
    std::set<std::string> used;
    std::set<std::string> whole_lists;  ///< lists read as a whole by read_list()
  };
  ConfigReader(std::shared_ptr<State> state, YAML::Node node, std::string prefix);

  YAML::Node find(const std::string& key) const;
  std::string full_key(const std::string& key) const;
  [[noreturn]] void fail_missing(const std::string& key, const char* expected) const;
  [[noreturn]] void fail_type(const std::string& key, const YAML::Node& n,
                              const char* expected) const;

  template <class T>
  T convert(const std::string& key, const YAML::Node& n) const {
    if (!n.IsScalar()) fail_type(key, n, detail::expected_name<T>());
    try {
      if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
        // yaml-cpp accepts "1.5" as an int on some versions: insist on an integer literal.
        const std::string text = n.Scalar();
        if (text.find_first_of(".eE") != std::string::npos && text.rfind("0x", 0) != 0) {
          fail_type(key, n, detail::expected_name<T>());
        }
      }
      const T value = n.as<T>();
      if constexpr (std::is_floating_point_v<T>) {
        // NaN passes every `value < min || value > max` range check: refuse it (and +-inf,
        // spelt .nan/.inf/-.inf in YAML) for every key, before any range check can be fooled.
        if (!std::isfinite(value)) fail_type(key, n, "a finite number");
      }
      return value;
    } catch (const YAML::Exception&) {
      fail_type(key, n, detail::expected_name<T>());
    }
  }
  template <class T>
  static std::string to_text(const T& v) {
    if constexpr (std::is_arithmetic_v<T>) {
      std::ostringstream os;
      os << v;
      return os.str();
    } else {
      return std::string(v);
    }
  }

  std::shared_ptr<State> state_;
  YAML::Node node_;
  std::string prefix_;
};

}  // namespace orchard::common
