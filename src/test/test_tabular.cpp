#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "gcp_core/tabular/directed_grid.h"

namespace gcp::core {

/// gtest printer for failure messages (found by ADL; internal linkage so it cannot clash with other tests).
static void PrintTo(const GridCell& c, std::ostream* os) { *os << "(" << c.x << ", " << c.y << ")"; }

namespace {

constexpr double kGamma = 0.72;  // inside the interval (0.68233, 0.75488) derived in directed_grid.h
constexpr double kGammaLo = 0.6823278038280193;  // root of g^3 + g = 1 (GCP-4 takes the long route above it)
constexpr double kGammaHi = 0.7548776662466927;  // root of g^3 + g^2 = 1 (GCP-3 takes the trap below it)
constexpr int kFinal = 4;
constexpr int kSteps = 20;

std::vector<GridCell> cellsOf(const DirectedGrid& g, const std::vector<int>& states) {
  std::vector<GridCell> out;
  for (int s : states) out.push_back(g.cell(s));
  return out;
}

int maxX(const DirectedGrid& g, const std::vector<int>& states) {
  int m = g.cell(states.front()).x;
  for (int s : states) m = std::max(m, g.cell(s).x);
  return m;
}

TabularRollout rollout(const XgcValueTable& t, int n) {
  return rolloutGcp(t, t.grid().stateOf({0, 0}), kFinal, n, kSteps);
}

const std::vector<GridCell> kLongRoute = {{0, 0}, {0, 1}, {0, 2}, {1, 2}, {2, 2}, {3, 2}, {4, 2}};

TEST(DirectedGridA4, PlannerAndEq5GoalTransition) {
  const DirectedGrid g = DirectedGrid::appendixA4();
  EXPECT_EQ(g.numStates(), 9);
  EXPECT_EQ(g.minGoal(), 0);
  EXPECT_EQ(g.maxGoal(), 4);
  EXPECT_EQ(g.plan(g.stateOf({0, 0}), 4), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(g.plan(g.stateOf({2, 1}), 4), (std::vector<int>{3, 4}));
  EXPECT_EQ(g.plan(g.stateOf({3, 2}), 1), (std::vector<int>{2, 1}));
  EXPECT_TRUE(g.plan(g.stateOf({4, 2}), 4).empty());
  // eq. 5: switch to plan(s', fg)[0] only when s' is in S_bg.
  EXPECT_EQ(g.nextGoal(g.stateOf({1, 1}), 1, 4), 2);
  EXPECT_EQ(g.nextGoal(g.stateOf({0, 1}), 1, 4), 1);
  EXPECT_EQ(g.nextGoal(g.stateOf({2, 1}), 2, 4), 3);
  // Directed edges and wait: (2,1) can only wait, (1,1) only waits or moves to (2,1).
  EXPECT_EQ(g.numActions(g.stateOf({2, 1})), 1);
  EXPECT_EQ(g.next(g.stateOf({2, 1}), 0), g.stateOf({2, 1}));
  ASSERT_EQ(g.numActions(g.stateOf({1, 1})), 2);
  EXPECT_EQ(g.next(g.stateOf({1, 1}), 1), g.stateOf({2, 1}));
  EXPECT_THROW(g.next(g.stateOf({1, 1}), 2), std::out_of_range);
  EXPECT_THROW(g.plan(0, 5), std::invalid_argument);
}

TEST(DirectedGridA4, RejectsMalformedGrids) {
  const std::vector<GridCell> cells = {{0, 0}, {1, 0}};
  EXPECT_THROW(DirectedGrid({}, {}), std::invalid_argument);
  EXPECT_THROW(DirectedGrid({{0, 0}, {0, 0}}, {}), std::invalid_argument);
  EXPECT_THROW(DirectedGrid(cells, {{{0, 0}, {0, 0}}}), std::invalid_argument);
  EXPECT_THROW(DirectedGrid(cells, {{{0, 0}, {2, 0}}}), std::invalid_argument);
  EXPECT_THROW(DirectedGrid(cells, {{{0, 0}, {1, 0}}, {{0, 0}, {1, 0}}}), std::invalid_argument);
  EXPECT_THROW(XgcValueTable(DirectedGrid(cells, {}), 1.0), std::invalid_argument);
  EXPECT_THROW(XgcValueTable(DirectedGrid(cells, {}), -0.1), std::invalid_argument);
}

TEST(TabularGcp, Gcp2TakesTheTrapAndStaysAt21) {
  const XgcValueTable t(DirectedGrid::appendixA4(), kGamma);
  const TabularRollout r = rollout(t, 2);
  std::vector<GridCell> expected = {{0, 0}, {0, 1}, {1, 1}, {2, 1}};
  expected.resize(kSteps + 1, GridCell{2, 1});  // trapped: only "wait" from (2,1)
  EXPECT_EQ(cellsOf(t.grid(), r.states), expected);
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(maxX(t.grid(), r.states), 2);
  // Conditioning (bg, plan[min(2, len) - 1]): (1,2) until (1,1), then (2,3), then (3,4) for ever.
  ASSERT_EQ(r.conditioning.size(), static_cast<std::size_t>(kSteps));
  EXPECT_EQ(r.conditioning[0], std::make_pair(1, 2));
  EXPECT_EQ(r.conditioning[1], std::make_pair(1, 2));
  EXPECT_EQ(r.conditioning[2], std::make_pair(2, 3));
  for (int i = 3; i < kSteps; ++i) EXPECT_EQ(r.conditioning[static_cast<std::size_t>(i)], std::make_pair(3, 4));
}

TEST(TabularGcp, Gcp1To3NeverReachX3) {
  const XgcValueTable t(DirectedGrid::appendixA4(), kGamma);
  for (int n : {1, 2, 3}) {
    const TabularRollout r = rollout(t, n);
    EXPECT_FALSE(r.reached) << "GCP-" << n;
    EXPECT_EQ(maxX(t.grid(), r.states), 2) << "GCP-" << n;
    EXPECT_EQ(t.grid().cell(r.states.back()), (GridCell{2, 1})) << "GCP-" << n;
  }
  const TabularRollout r3 = rollout(t, 3);
  EXPECT_EQ(r3.conditioning[0], std::make_pair(1, 3));
  EXPECT_EQ(r3.conditioning[2], std::make_pair(2, 4));
}

TEST(TabularGcp, Gcp4AndFinalReachX4AlongTheLongRoute) {
  const XgcValueTable t(DirectedGrid::appendixA4(), kGamma);
  for (int n : {4, 5, 0}) {  // 0 = GCP-final; N >= 4 conditions on the final goal here
    const TabularRollout r = rollout(t, n);
    EXPECT_TRUE(r.reached) << "GCP-" << n;
    EXPECT_EQ(cellsOf(t.grid(), r.states), kLongRoute) << "GCP-" << n;
    EXPECT_EQ(maxX(t.grid(), r.states), 4) << "GCP-" << n;
    for (const auto& c : r.conditioning) EXPECT_EQ(c.second, 4) << "GCP-" << n;
  }
}

TEST(TabularGcp, StartValuesMatchClosedForms) {
  const XgcValueTable t(DirectedGrid::appendixA4(), kGamma);
  const double g = kGamma;
  const int s0 = t.grid().stateOf({0, 0});
  // Long route: x = 1, 2, 3, 4 reached at t = 3, 4, 5, 6; reward at step t is discounted gamma^(t-1).
  double long_route = 0.0;
  for (int ti : {3, 4, 5, 6}) long_route += std::pow(g, ti - 1);
  EXPECT_NEAR(t.v(s0, 1, 4), long_route, 1e-12);
  EXPECT_NEAR(t.v(s0, 1, 4), g * g + g * g * g + g * g * g * g + g * g * g * g * g, 1e-12);
  // Trap: x = 1, 2 reached at t = 2, 3; optimal for fg = 2 and fg = 3 at this gamma.
  EXPECT_NEAR(t.v(s0, 1, 2), g + g * g, 1e-12);
  EXPECT_NEAR(t.v(s0, 1, 3), g + g * g, 1e-12);
  // The fork (0,1): action 1 = trap (1,1), action 2 = up to (0,2).
  const int fork = t.grid().stateOf({0, 1});
  EXPECT_NEAR(t.q(fork, 1, 4, 1), 1.0 + g, 1e-12);
  EXPECT_NEAR(t.q(fork, 1, 4, 2), 1.0 * g + g * g + g * g * g + g * g * g * g, 1e-12);
  EXPECT_NEAR(t.q(fork, 1, 3, 2), g + g * g + g * g * g, 1e-12);
  EXPECT_NEAR(t.q(fork, 1, 4, 0), g * t.v(fork, 1, 4), 1e-12);  // wait: no reward, same augmented state
  // Once trapped at (2,1) with bg = 3 nothing more can be earned.
  EXPECT_NEAR(t.v(t.grid().stateOf({2, 1}), 3, 4), 0.0, 1e-12);
  EXPECT_LT(t.sweeps(), 1000);
}

TEST(TabularGcp, ValueCountsTheGoalAfterTheEq5Switch) {
  const XgcValueTable t(DirectedGrid::appendixA4(), kGamma);
  const double g = kGamma;
  const int s0 = t.grid().stateOf({0, 0});
  // One reward's worth: x = 1 is reached at t = 2 at the earliest, so a single goal is worth at most gamma.
  // Without the switch of eq. 5 the value would be gamma (bg terminal) or gamma / (1 - gamma) (bg = 1 kept and
  // re-rewarded by waiting at (1,1)); with it, the second goal x = 2 at t = 3 is counted too.
  EXPECT_GT(t.v(s0, 1, 2), g + 1e-6);
  EXPECT_NEAR(t.v(s0, 1, 2), g + g * g, 1e-12);
  EXPECT_LT(t.v(s0, 1, 2), g / (1.0 - g) - 1e-6);
  // At (1,1) after the switch to bg = 2 the step to (2,1) is rewarded and is terminal for fg = 2.
  const int s11 = t.grid().stateOf({1, 1});
  EXPECT_NEAR(t.v(s11, 2, 2), 1.0, 1e-12);
  EXPECT_NEAR(t.q(s11, 2, 2, 0), g * 1.0, 1e-12);
}

TEST(TabularGcp, GammaIntervalIsTight) {
  // The derived bounds are the roots they claim to be.
  EXPECT_NEAR(kGammaLo * kGammaLo * kGammaLo + kGammaLo, 1.0, 1e-12);
  EXPECT_NEAR(kGammaHi * kGammaHi * kGammaHi + kGammaHi * kGammaHi, 1.0, 1e-12);
  const double eps = 2e-3;
  struct Case {
    double gamma;
    bool gcp3_reaches, gcp4_reaches;
  };
  const std::vector<Case> cases = {
      {kGammaLo - eps, false, false}, {kGammaLo + eps, false, true}, {kGamma, false, true},
      {kGammaHi - eps, false, true},  {kGammaHi + eps, true, true},  {0.5, false, false},
      {0.9, true, true},
  };
  for (const Case& c : cases) {
    const XgcValueTable t(DirectedGrid::appendixA4(), c.gamma);
    const TabularRollout r2 = rollout(t, 2), r3 = rollout(t, 3), r4 = rollout(t, 4), rf = rollout(t, 0);
    EXPECT_FALSE(r2.reached) << "gamma " << c.gamma;  // GCP-2 takes the trap for every gamma in (0, 1)
    EXPECT_EQ(maxX(t.grid(), r2.states), 2) << "gamma " << c.gamma;
    EXPECT_EQ(r3.reached, c.gcp3_reaches) << "gamma " << c.gamma;
    EXPECT_EQ(maxX(t.grid(), r3.states), c.gcp3_reaches ? 4 : 2) << "gamma " << c.gamma;
    EXPECT_EQ(r4.reached, c.gcp4_reaches) << "gamma " << c.gamma;
    EXPECT_EQ(rf.reached, c.gcp4_reaches) << "gamma " << c.gamma;
    if (c.gcp4_reaches) {
      EXPECT_EQ(cellsOf(t.grid(), r4.states), kLongRoute) << "gamma " << c.gamma;
    }
  }
  for (double gamma : {0.1, 0.3, 0.6, 0.8, 0.95, 0.99}) {
    const XgcValueTable t(DirectedGrid::appendixA4(), gamma);
    EXPECT_EQ(maxX(t.grid(), rollout(t, 2).states), 2) << "gamma " << gamma;
  }
}

TEST(TabularGcp, RolloutEdgeCases) {
  const XgcValueTable t(DirectedGrid::appendixA4(), kGamma);
  const int goal_cell = t.grid().stateOf({4, 2});
  const TabularRollout at_goal = rolloutGcp(t, goal_cell, 4, 2, kSteps);
  EXPECT_TRUE(at_goal.reached);
  EXPECT_EQ(at_goal.states, std::vector<int>{goal_cell});
  const TabularRollout none = rolloutGcp(t, t.grid().stateOf({0, 0}), 4, 4, 0);
  EXPECT_FALSE(none.reached);
  EXPECT_EQ(none.states.size(), 1u);
  EXPECT_THROW(rolloutGcp(t, 0, 4, -1, kSteps), std::invalid_argument);
  EXPECT_THROW(rolloutGcp(t, 0, 4, 2, -1), std::invalid_argument);
}

}  // namespace
}  // namespace gcp::core
