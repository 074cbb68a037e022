#include "common/enum_names.hpp"

#include <gtest/gtest.h>

#include <string>

#include "common/path.hpp"

namespace orchard::common {
namespace {

enum class Colour { kRed, kGreen };

std::string to_string(Colour c) {
  switch (c) {
    case Colour::kRed: return "red";
    case Colour::kGreen: return "green";
  }
  return "?";
}

TEST(EnumNames, FindsTheValueByItsToStringName) {
  EXPECT_EQ(value_named("green", {Colour::kRed, Colour::kGreen}), Colour::kGreen);
  EXPECT_EQ(value_named("red", {Colour::kRed, Colour::kGreen}), Colour::kRed);
  EXPECT_EQ(value_named("Red", {Colour::kRed, Colour::kGreen}), std::nullopt);  // exact
  EXPECT_EQ(value_named("green", {Colour::kRed}), std::nullopt);  // only among those listed
}

// segment_kind_from_string is value_named over the kinds: every to_string name parses back.
TEST(EnumNames, SegmentKindsRoundTrip) {
  for (SegmentKind k : {SegmentKind::kRow, SegmentKind::kHeadlandTurn, SegmentKind::kTransit}) {
    EXPECT_EQ(segment_kind_from_string(to_string(k)), k) << to_string(k);
  }
  EXPECT_EQ(segment_kind_from_string("unknown"), std::nullopt);
  EXPECT_EQ(segment_kind_from_string(""), std::nullopt);
}

}  // namespace
}  // namespace orchard::common
