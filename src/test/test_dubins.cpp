// Dubins Hallway: sizes, dynamics, wall contact, sub-step goal checks, determinism, and the map's
// chaining property (a goal after a junction is reachable only when the turn is prepared).
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <unordered_set>

#include "dubins_fixture.h"

using namespace gcp::core;

namespace {
using Fixture = test::DubinsFixture;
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
  const Fixture f;
  const DubinsHallway& env = f.env;
  EXPECT_EQ(env.obsDim(), 4);
  EXPECT_EQ(env.goalDim(), 2);
  EXPECT_EQ(env.actionDim(), 1);
  EXPECT_EQ(env.startDim(), 3);
  EXPECT_TRUE(env.goalsTerminal());
  EXPECT_FLOAT_EQ(env.goalRadius(), 0.1f);
  ASSERT_EQ(env.evalCases().size(), 5u);
  int up = 0, down = 0;
  for (const auto& c : env.evalCases()) {
    up += c.goal[1] > 4.0f * f.cell;
    down += c.goal[1] < 3.0f * f.cell;
  }
  EXPECT_GE(up, 2);
  EXPECT_GE(down, 2);
  // turn diameter larger than the corridor width (1 cell): turns need preparing
  EXPECT_GT(2 * env.speed() / env.maxTurnRate(), env.map().cellSize());
  // the farthest evaluation goal is about 40 steps away along its plan
  double longest = 0;
  for (const auto& c : env.evalCases()) {
    const PlanResult p = f.planner->plan(c.start.head(2), c.goal);
    double len = (p.goals.col(0) - c.start.head(2)).norm();
    for (Eigen::Index k = 1; k < p.goals.cols(); ++k) len += (p.goals.col(k) - p.goals.col(k - 1)).norm();
    longest = std::max(longest, len / env.speed());
  }
  EXPECT_NEAR(longest, 40.0, 4.0);
}

TEST(DubinsHallway, StraightAndTurningMotion) {
  Fixture f;
  DubinsHallway& env = f.env;
  env.resetTo(f.pose(1.5f, 3.5f, 0.f), f.at(10.5f, 3.5f));
  StepResult r = env.step(v({0.f}));
  EXPECT_NEAR(r.obs[0], 1.5f * f.cell + env.speed(), 1e-5);
  EXPECT_NEAR(r.obs[1], 3.5f * f.cell, 1e-5);
  EXPECT_EQ(r.achieved_path.cols(), 5);
  r = env.step(v({1.f}));
  EXPECT_NEAR(std::atan2(r.obs[3], r.obs[2]), env.maxTurnRate(), 1e-5);
  r = env.step(v({5.f}));  // clipped to +1
  EXPECT_NEAR(std::atan2(r.obs[3], r.obs[2]), 2 * env.maxTurnRate(), 1e-5);
}

TEST(DubinsHallway, AGoalMoreThan120DegreesFromTheHeadingIsNotAhead) {
  const Fixture f;
  // facing +x at (1.0, 1.75): ahead, across (90 degrees), 119 and 121 degrees, straight behind, and the car's own spot
  const Vector car = v({1.0f, 1.75f, 1.f, 0.f});
  EXPECT_TRUE(f.env.goalAhead(car, v({2.0f, 1.75f})));
  EXPECT_TRUE(f.env.goalAhead(car, v({1.0f, 2.6f})));
  const auto at_angle = [](float deg) {
    const float r = deg * static_cast<float>(M_PI) / 180.f;
    return v({1.0f + std::cos(r), 1.75f + std::sin(r)});
  };
  EXPECT_TRUE(f.env.goalAhead(car, at_angle(119.f)));
  EXPECT_FALSE(f.env.goalAhead(car, at_angle(121.f)));
  EXPECT_FALSE(f.env.goalAhead(car, v({0.25f, 1.75f})));
  EXPECT_TRUE(f.env.goalAhead(car, v({1.0f, 1.75f})));
  // any heading: the rotated car agrees
  const Vector up = v({1.0f, 1.75f, 0.f, 1.f});
  EXPECT_TRUE(f.env.goalAhead(up, v({1.0f, 2.6f})));
  EXPECT_FALSE(f.env.goalAhead(up, v({1.0f, 0.9f})));
}

TEST(DubinsHallway, StuckOnWallContactUntilTheEnd) {
  Fixture f;
  DubinsHallway& env = f.env;
  env.resetTo(f.pose(9.5f, 3.5f, 0.f), f.at(3.5f, 5.2f));
  StepResult r;
  int steps = 0;
  while (!env.stuck() && steps < 40) {
    r = env.step(v({0.f}));
    EXPECT_EQ(r.absorbing, env.stuck());
    ++steps;
  }
  ASSERT_TRUE(env.stuck());
  EXPECT_TRUE(r.absorbing);
  const float wall = 11.0f * f.cell;  // the hallway's end wall
  EXPECT_LT(r.obs[0], wall);
  EXPECT_GE(r.obs[0], wall - env.speed() / 5 - 1e-5);
  const Vector at = env.observation();
  for (int i = 0; i < 3; ++i) r = env.step(v({-1.f}));
  EXPECT_EQ((env.observation() - at).norm(), 0.0f);
  EXPECT_FALSE(r.terminal);
  while (!r.truncated) r = env.step(v({0.f}));
  EXPECT_TRUE(r.truncated);
}

TEST(DubinsHallway, GoalCheckedAtEverySubStep) {
  Fixture f;
  DubinsHallway& env = f.env;
  // the goal sits just past the first sub-step: the end of the step is outside the goal radius
  const Vector start = f.pose(1.5f, 3.5f, 0.f);
  const Vector goal = start.head(2) + Vector::Unit(2, 0) * static_cast<float>(0.8 * env.speed() / 5);
  env.resetTo(start, goal);
  const StepResult r = env.step(v({0.f}));
  ASSERT_GT((r.achieved_path.col(4) - env.envGoal()).norm(), env.goalRadius());
  EXPECT_TRUE(r.terminal);
  EXPECT_EQ(r.reward, 1.0f);
}

TEST(DubinsHallway, SameSeedSameEpisodes) {
  Fixture fa, fb;
  Rng ra(42), rb(42);
  for (int ep = 0; ep < 20; ++ep) {
    fa.env.reset(ra);
    fb.env.reset(rb);
    EXPECT_EQ((fa.env.observation() - fb.env.observation()).norm(), 0.0f);
    EXPECT_EQ((fa.env.envGoal() - fb.env.envGoal()).norm(), 0.0f);
    EXPECT_TRUE(fa.env.map().freeWithMargin(fa.env.observation()[0], fa.env.observation()[1], 0.05));
    EXPECT_TRUE(fa.env.map().free(fa.env.envGoal()[0], fa.env.envGoal()[1]));
  }
}

TEST(DubinsHallway, RefusesStartsAndGoalsInWalls) {
  Fixture f;
  EXPECT_THROW(f.env.resetTo(f.pose(0.5f, 0.5f, 0.f), f.at(3.5f, 5.2f)), UsageError);
  EXPECT_THROW(f.env.resetTo(f.pose(1.5f, 3.5f, 0.f), f.at(2.5f, 5.5f)), UsageError);
  EXPECT_THROW(f.env.resetTo(f.at(1.5f, 3.5f), f.at(3.5f, 5.2f)), UsageError);
  EXPECT_THROW(f.env.resetTo(f.pose(1.5f, 3.5f, 0.f), f.at(-1.f, 3.5f)), UsageError);
}

TEST(DubinsHallway, EveryEvaluationGoalIsReachableAlongItsPlan) {
  const Fixture f;
  for (const auto& c : f.env.evalCases()) {
    const PlanResult p = f.planner->plan(c.start.head(2), c.goal);
    ASSERT_TRUE(p.ok) << p.message;
    std::vector<Vector> goals;
    for (Eigen::Index k = 0; k < p.goals.cols(); ++k) goals.push_back(p.goals.col(k));
    EXPECT_TRUE(reachableInOrder(f.env, c.start, goals, f.env.maxEpisodeSteps())) << "goal " << c.goal.transpose();
  }
}

TEST(DubinsHallway, AJunctionReachedHeadingAlongTheHallwayTrapsTheCar) {
  // The myopic failure: the centre waypoint of junction A reached heading +x (the quickest way to it)
  // leaves no way into either branch.
  const Fixture f;
  const Vector centre = f.at(3.5f, 3.5f);
  const float r = 0.99f * f.env.goalRadius();
  for (float dy : {-0.05f, 0.f, 0.05f}) {
    const Vector p = v({centre[0] - std::sqrt(r * r - dy * dy), centre[1] + dy, 0.f});  // on the goal circle
    EXPECT_FALSE(reachableInOrder(f.env, p, {f.at(3.5f, 5.2f)}, 24)) << "dy " << dy;
    EXPECT_FALSE(reachableInOrder(f.env, p, {f.at(3.5f, 1.8f)}, 24)) << "dy " << dy;
  }
  // prepared on the opposite side and already turning, the same waypoint leads into the branch
  EXPECT_TRUE(reachableInOrder(f.env, f.pose(2.0f, 3.5f, 0.f), {centre, f.at(3.5f, 5.2f)}, 24));
}
