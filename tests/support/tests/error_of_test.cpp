#include "tests/support/error_of.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace orchard::test_support {
namespace {

TEST(ErrorOf, TheMessageOfTheThrownTypeOrNoError) {
  EXPECT_EQ(error_of([] { throw std::runtime_error("bad.yaml:3: key 'x'"); }),
            "bad.yaml:3: key 'x'");
  EXPECT_EQ(error_of<std::invalid_argument>([] { throw std::invalid_argument("no"); }), "no");
  EXPECT_EQ(error_of([] {}), "(no error)");
  // Another type than the one asked for is not swallowed.
  EXPECT_THROW(error_of<std::invalid_argument>([] { throw std::runtime_error("other"); }),
               std::runtime_error);
}

}  // namespace
}  // namespace orchard::test_support
