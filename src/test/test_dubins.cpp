// Dubins Hallway: sizes, dynamics, wall contact, sub-step goal checks, determinism, and the map's
// chaining property (a goal after a junction is reachable only when the turn is prepared).
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <unordered_set>

#include "gcp_core/env/dubins_hallway.h"
#include "gcp_core/env/registry.h"
#include "gcp_core/planner/planner.h"

using namespace gcp::core;

namespace {
DubinsHallway makeDubins() { return DubinsHallway(loadEnvConfig("dubins_hallway")); }
Vector v(std::initializer_list<float> x) {
  Vector r(static_cast<Eigen::Index>(x.size()));
  int i = 0;
  for (float f : x) r[i++] = f;
  return r;
}

/// Breadth-first search over action sequences (5 turn rates) with poses rounded to 0.01 / 0.01 rad:
/// true if some sequence of at most max_steps passes the goals in order without touching a wall.
bool reachableInOrder(const DubinsHallway& base, const Vector& start, const std::vector<Vector>& goals, int max_steps) {
  struct Node {
    Vector pose;  // x y theta
    std::size_t next;
    int depth;
  };
  DubinsHallway env = base;
  std::deque<Node> open{{start, 0, 0}};
  std::unordered_set<long long> seen;
  const float actions[] = {-1.f, -0.5f, 0.f, 0.5f, 1.f};
  while (!open.empty()) {
    const Node n = open.front();
    open.pop_front();
    if (n.depth >= max_steps) continue;
    for (float a : actions) {
      try {
        env.resetTo(n.pose, goals.back());
      } catch (const UsageError&) {
        continue;  // a pose rounded onto a wall's edge
      }
      const StepResult r = env.step(v({a}));
      if (env.stuck()) continue;
      Node c{n.pose, n.next, n.depth + 1};
      if (env.reached(r.achieved_path, goals[c.next])) ++c.next;
      if (c.next == goals.size()) return true;
      const Vector o = env.observation();
      c.pose = v({o[0], o[1], std::atan2(o[3], o[2])});
      const long long key = ((std::llround(o[0] * 100) * 1000 + std::llround(o[1] * 100)) * 1000 + std::llround(c.pose[2] * 100) + 500) * 10 +
                            static_cast<long long>(c.next);
      if (seen.insert(key).second) open.push_back(c);
    }
  }
  return false;
}
}  // namespace

TEST(DubinsHallway, SizesAndConventions) {
  const DubinsHallway env = makeDubins();
  EXPECT_EQ(env.obsDim(), 4);
  EXPECT_EQ(env.goalDim(), 2);
  EXPECT_EQ(env.actionDim(), 1);
  EXPECT_EQ(env.startDim(), 3);
  EXPECT_TRUE(env.goalsTerminal());
  ASSERT_EQ(env.evalCases().size(), 5u);
  int up = 0, down = 0;
  for (const auto& c : env.evalCases()) {
    up += c.goal[1] > 4.0f;
    down += c.goal[1] < 3.0f;
  }
  EXPECT_GE(up, 2);
  EXPECT_GE(down, 2);
  // turn diameter larger than the corridor width (1 cell): turns need preparing
  EXPECT_GT(2 * env.speed() / env.maxTurnRate(), env.map().cellSize());
}

TEST(DubinsHallway, StraightAndTurningMotion) {
  DubinsHallway env = makeDubins();
  env.resetTo(v({1.5f, 3.5f, 0.f}), v({10.5f, 3.5f}));
  StepResult r = env.step(v({0.f}));
  EXPECT_NEAR(r.obs[0], 1.75f, 1e-5);
  EXPECT_NEAR(r.obs[1], 3.5f, 1e-5);
  EXPECT_EQ(r.achieved_path.cols(), 5);
  r = env.step(v({1.f}));
  EXPECT_NEAR(std::atan2(r.obs[3], r.obs[2]), env.maxTurnRate(), 1e-5);
  r = env.step(v({5.f}));  // clipped to +1
  EXPECT_NEAR(std::atan2(r.obs[3], r.obs[2]), 2 * env.maxTurnRate(), 1e-5);
}

TEST(DubinsHallway, StuckOnWallContactUntilTheEnd) {
  DubinsHallway env = makeDubins();
  env.resetTo(v({9.5f, 3.5f, 0.f}), v({3.5f, 5.2f}));
  StepResult r;
  int steps = 0;
  while (!env.stuck() && steps < 20) {
    r = env.step(v({0.f}));
    ++steps;
  }
  ASSERT_TRUE(env.stuck());
  EXPECT_LT(r.obs[0], 11.0f);
  EXPECT_GT(r.obs[0], 10.7f);
  const Vector at = env.observation();
  for (int i = 0; i < 3; ++i) r = env.step(v({-1.f}));
  EXPECT_EQ((env.observation() - at).norm(), 0.0f);
  EXPECT_FALSE(r.terminal);
  while (!r.truncated) r = env.step(v({0.f}));
  EXPECT_TRUE(r.truncated);
}

TEST(DubinsHallway, GoalCheckedAtEverySubStep) {
  DubinsHallway env = makeDubins();
  // the goal sits half a step ahead: the end of the step is 0.125 away (outside radius 0.1)
  env.resetTo(v({1.5f, 3.5f, 0.f}), v({1.625f, 3.5f}));
  const StepResult r = env.step(v({0.f}));
  EXPECT_GT((r.achieved_path.col(4) - env.envGoal()).norm(), env.goalRadius());
  EXPECT_TRUE(r.terminal);
  EXPECT_EQ(r.reward, 1.0f);
}

TEST(DubinsHallway, SameSeedSameEpisodes) {
  DubinsHallway a = makeDubins(), b = makeDubins();
  Rng ra(42), rb(42);
  for (int ep = 0; ep < 20; ++ep) {
    a.reset(ra);
    b.reset(rb);
    EXPECT_EQ((a.observation() - b.observation()).norm(), 0.0f);
    EXPECT_EQ((a.envGoal() - b.envGoal()).norm(), 0.0f);
    EXPECT_TRUE(a.map().freeWithMargin(a.observation()[0], a.observation()[1], 0.1));
    EXPECT_TRUE(a.map().free(a.envGoal()[0], a.envGoal()[1]));
  }
}

TEST(DubinsHallway, RefusesStartsAndGoalsInWalls) {
  DubinsHallway env = makeDubins();
  EXPECT_THROW(env.resetTo(v({0.5f, 0.5f, 0.f}), v({3.5f, 5.2f})), UsageError);
  EXPECT_THROW(env.resetTo(v({1.5f, 3.5f, 0.f}), v({2.5f, 5.5f})), UsageError);
  EXPECT_THROW(env.resetTo(v({1.5f, 3.5f}), v({3.5f, 5.2f})), UsageError);
  EXPECT_THROW(env.resetTo(v({1.5f, 3.5f, 0.f}), v({-1.f, 3.5f})), UsageError);
}

TEST(DubinsHallway, EveryEvaluationGoalIsReachableAlongItsPlan) {
  const YAML::Node cfg = loadEnvConfig("dubins_hallway");
  const DubinsHallway env(cfg);
  const auto planner = makePlanner(cfg, env);
  for (const auto& c : env.evalCases()) {
    const PlanResult p = planner->plan(c.start.head(2), c.goal);
    ASSERT_TRUE(p.ok) << p.message;
    std::vector<Vector> goals;
    for (Eigen::Index k = 0; k < p.goals.cols(); ++k) goals.push_back(p.goals.col(k));
    EXPECT_TRUE(reachableInOrder(env, c.start, goals, env.maxEpisodeSteps())) << "goal " << c.goal.transpose();
  }
}

TEST(DubinsHallway, AJunctionReachedHeadingAlongTheHallwayTrapsTheCar) {
  // The myopic failure: the centre waypoint of junction A reached heading +x (the quickest way to it)
  // leaves no way into either branch.
  const DubinsHallway env = makeDubins();
  for (float y : {3.45f, 3.5f, 3.55f}) {
    EXPECT_FALSE(reachableInOrder(env, v({3.41f, y, 0.f}), {v({3.5f, 5.2f})}, 20)) << "y " << y;
    EXPECT_FALSE(reachableInOrder(env, v({3.41f, y, 0.f}), {v({3.5f, 1.8f})}, 20)) << "y " << y;
  }
  // prepared on the opposite side and already turning, the same waypoint leads into the branch
  EXPECT_TRUE(reachableInOrder(env, v({2.3f, 3.2f, 0.f}), {v({3.5f, 3.5f}), v({3.5f, 5.2f})}, 20));
}
