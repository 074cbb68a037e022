#pragma once
/// runtime_error_of: test_support::error_of<std::runtime_error> under its old name, left only for
/// lcm_log_source_test.cpp (another engineer's file this round); the other mapping io tests call
/// test_support::error_of. Delete this header when that test does too.

#include <stdexcept>
#include <string>
#include <utility>

#include "tests/support/error_of.hpp"

namespace orchard::mapping::io::testing {

template <class F>
std::string runtime_error_of(F&& f) {
  return test_support::error_of<std::runtime_error>(std::forward<F>(f));
}

}  // namespace orchard::mapping::io::testing
