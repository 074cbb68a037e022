#include "tools/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace orchard::sim;

TEST(Scenario, ParsesEventsAndAnswersActivity) {
  const SimEvent f = parse_event("rtk_float@20+5");
  EXPECT_EQ(f.kind, EventKind::kRtkFloat);
  EXPECT_DOUBLE_EQ(f.start_s, 20.0);
  EXPECT_DOUBLE_EQ(f.duration_s, 5.0);
  const SimEvent e = parse_event("estop@12.5");
  EXPECT_TRUE(std::isinf(e.duration_s));
  Scenario s({f, e});
  EXPECT_FALSE(s.active(EventKind::kRtkFloat, 19.99));
  EXPECT_TRUE(s.active(EventKind::kRtkFloat, 20.0));
  EXPECT_FALSE(s.active(EventKind::kRtkFloat, 25.0));
  EXPECT_TRUE(s.active(EventKind::kEstop, 1e6));
  EXPECT_FALSE(s.active(EventKind::kRtkSilence, 21.0));
}

TEST(Scenario, NamesRoundTrip) {
  for (EventKind k : {EventKind::kRtkFloat, EventKind::kRtkNoFix, EventKind::kRtkSilence,
                      EventKind::kRtkGarbage, EventKind::kEstop, EventKind::kChassisLinkLoss}) {
    EXPECT_EQ(event_kind_from_string(to_string(k)), k);
  }
}

TEST(Scenario, RejectsMalformedEvents) {
  EXPECT_THROW(parse_event("rtk_float"), std::invalid_argument);
  EXPECT_THROW(parse_event("meteor@3"), std::invalid_argument);
  EXPECT_THROW(parse_event("estop@-1"), std::invalid_argument);
  EXPECT_THROW(parse_event("estop@3+x"), std::invalid_argument);
}
