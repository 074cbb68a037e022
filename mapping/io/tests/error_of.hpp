#pragma once
/// What a mapping io reader's error says: the message of the std::runtime_error a call throws.

#include <stdexcept>
#include <string>
#include <utility>

namespace orchard::mapping::io::testing {

/// Calls `f()`; the what() of the std::runtime_error it throws, or "(no error)" when it
/// returns (so a test looking for a phrase in it fails, and prints why).
template <class F>
std::string runtime_error_of(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace orchard::mapping::io::testing
