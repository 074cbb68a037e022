// Bounded minimisation: every method stays in the box, finds a minimum on the boundary
// (where the old clamped simplex flattens), holds fixed dimensions and reports its trace.
#include "tools/replay/bounded_minimize.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orchard::replay {
namespace {

using Vec = std::vector<double>;

class Bounded : public ::testing::TestWithParam<BoundedMethod> {};

TEST_P(Bounded, FindsTheConstrainedMinimumWithoutLeavingTheBox) {
  // Unconstrained minimum (2, -1, 0.3) lies outside [0, 1] x [0, 1] x [0, 1] in x and y: the
  // constrained minimum is (1, 0, 0.3) with cost 1 + 1 = 2.
  const Vec lo{0, 0, 0}, hi{1, 1, 1};
  bool outside = false;
  auto f = [&](const Vec& x) {
    for (std::size_t i = 0; i < x.size(); ++i) outside = outside || x[i] < lo[i] || x[i] > hi[i];
    return std::pow(x[0] - 2, 2) + std::pow(x[1] + 1, 2) + 4 * std::pow(x[2] - 0.3, 2);
  };
  BoundedMinimizeConfig c;
  c.method = GetParam();
  c.max_evaluations = 200;
  const BoundedMinimizeResult r = bounded_minimize(f, {0.5, 0.5, 0.5}, lo, hi, c);
  EXPECT_FALSE(outside);
  EXPECT_NEAR(r.cost, 2.0, 1e-3);
  EXPECT_NEAR(r.x[0], 1.0, 1e-2);
  EXPECT_NEAR(r.x[1], 0.0, 1e-2);
  EXPECT_NEAR(r.x[2], 0.3, 3e-2);
  EXPECT_LE(r.evaluations, 200 + 4);  // Nelder-Mead may finish its iteration
  ASSERT_EQ(r.best_so_far.size(), static_cast<std::size_t>(r.evaluations));
  for (std::size_t i = 1; i < r.best_so_far.size(); ++i) {
    EXPECT_LE(r.best_so_far[i], r.best_so_far[i - 1]);
  }
  EXPECT_DOUBLE_EQ(r.best_so_far.back(), r.cost);
}

TEST_P(Bounded, HoldsDimensionsWithEqualBoundsAndSurvivesNonFiniteCosts) {
  const Vec lo{0, 0.5, -1}, hi{2, 0.5, 1};
  auto f = [](const Vec& x) {
    EXPECT_DOUBLE_EQ(x[1], 0.5);
    if (x[2] > 0.9) return std::nan("");
    return std::pow(x[0] - 1.2, 2) + std::pow(x[2] + 0.4, 2);
  };
  BoundedMinimizeConfig c;
  c.method = GetParam();
  c.max_evaluations = 150;
  const BoundedMinimizeResult r = bounded_minimize(f, {0.1, 7.0, 0.5}, lo, hi, c);
  EXPECT_NEAR(r.x[0], 1.2, 2e-2);
  EXPECT_NEAR(r.x[2], -0.4, 2e-2);
  EXPECT_TRUE(std::isfinite(r.cost));
}

INSTANTIATE_TEST_SUITE_P(Methods, Bounded,
                         ::testing::Values(BoundedMethod::kNelderMead, BoundedMethod::kBobyqa,
                                           BoundedMethod::kSbplx));

TEST(BoundedMinimize, RejectsBadBoxesAndNames) {
  auto f = [](const Vec&) { return 0.0; };
  EXPECT_THROW(bounded_minimize(f, {0.0}, {1.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(bounded_minimize(f, {0.0, 1.0}, {0.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(parse_method("newton"), std::invalid_argument);
  EXPECT_EQ(parse_method("sbplx"), BoundedMethod::kSbplx);
}

}  // namespace
}  // namespace orchard::replay
