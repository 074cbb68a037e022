#pragma once
/// What an error says: the what() of the exception a call throws, for the tests that check that
/// a message names the file, the line and the key.

#include <exception>
#include <string>
#include <utility>

namespace orchard::test_support {

/// Calls `f()`; the what() of the `E` it throws, or "(no error)" when it returns (so a test
/// looking for a phrase fails and prints why). An exception of another type is not caught:
/// gtest reports it.
template <class E = std::exception, class F>
std::string error_of(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const E& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace orchard::test_support
