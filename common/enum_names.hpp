#pragma once
/// The inverse of an enum's to_string: each name is written once, in the to_string switch
/// (where -Wswitch checks that every value has one), and parsing looks it up there.

#include <initializer_list>
#include <optional>
#include <string_view>

namespace orchard::common {

/// The one of `values` whose to_string(value) (found beside the enum by argument-dependent
/// lookup) equals `name`; nullopt when none does.
template <class Enum>
std::optional<Enum> value_named(std::string_view name, std::initializer_list<Enum> values) {
  for (const Enum v : values) {
    if (name == to_string(v)) return v;
  }
  return std::nullopt;
}

}  // namespace orchard::common
