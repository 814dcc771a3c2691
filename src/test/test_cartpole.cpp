// GC-Cartpole and the straight-line planner: sizes, the classic dynamics, failure and goal rules, the
// relative goal input, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "gcp_core/agent/xgc.h"
#include "gcp_core/env/gc_cartpole.h"
#include "gcp_core/env/registry.h"
#include "gcp_core/planner/line_planner.h"

using namespace gcp::core;

namespace {
Vector v(std::initializer_list<float> x) {
  Vector r(static_cast<Eigen::Index>(x.size()));
  int i = 0;
  for (float f : x) r[i++] = f;
  return r;
}
YAML::Node classicConfig() {
  YAML::Node c = loadEnvConfig("gc_cartpole");
  c["physics"]["substeps"] = 1;
  return c;
}
}  // namespace

TEST(GcCartpole, SizesAndConventions) {
  GcCartpole env(loadEnvConfig("gc_cartpole"));
  EXPECT_EQ(env.obsDim(), 3);
  EXPECT_EQ(env.goalDim(), 1);
  EXPECT_EQ(env.actionDim(), 1);
  EXPECT_EQ(env.startDim(), 4);
  EXPECT_EQ(env.maxEpisodeSteps(), 500);
  EXPECT_FALSE(env.goalsTerminal());
  EXPECT_TRUE(env.relativeGoals());
  EXPECT_NEAR(env.thetaThreshold(), 12 * M_PI / 180, 1e-12);
  ASSERT_EQ(env.evalCases().size(), 2u);
  EXPECT_GE(std::abs(env.evalCases()[0].goal[0]), 4.f);
  EXPECT_GE(std::abs(env.evalCases()[1].goal[0]), 4.f);
}

TEST(GcCartpole, OneClassicStepMatchesTheEquationsByHand) {
  GcCartpole env(classicConfig());
  env.resetTo(v({0.f, 0.f, 0.1f, 0.f}), v({1.f}));
  env.step(v({1.f}));
  // force 10 N, theta 0.1, all velocities zero: by hand from the classic equations with tau 0.02
  const double s = std::sin(0.1), c = std::cos(0.1), total = 1.1, ml = 0.05;
  const double temp = 10.0 / total;
  const double thacc = (9.8 * s - c * temp) / (0.5 * (4.0 / 3.0 - 0.1 * c * c / total));
  const double xacc = temp - ml * thacc * c / total;
  const Eigen::Vector4d st = env.state();
  EXPECT_NEAR(st[0], 0.0, 1e-9);  // Euler: x moves with the old velocity
  EXPECT_NEAR(st[1], 0.02 * xacc, 1e-6);
  EXPECT_NEAR(st[2], 0.1, 1e-7);
  EXPECT_NEAR(st[3], 0.02 * thacc, 1e-6);
  EXPECT_LT(thacc, 0);  // pushing the cart right swings the pole back left
}

TEST(GcCartpole, PoleFallIsTerminalAndAGoalIsNot) {
  GcCartpole env(loadEnvConfig("gc_cartpole"));
  env.resetTo(v({0.f, 0.f, 0.05f, 0.f}), v({0.02f}));  // starts inside the goal
  StepResult r = env.step(v({0.f}));
  EXPECT_EQ(r.reward, 1.f);  // rewarded for being at the goal, and the episode goes on
  EXPECT_FALSE(r.terminal);
  int t = 1;
  while (!r.terminal && t < 500) {
    r = env.step(v({0.f}));
    ++t;
  }
  ASSERT_TRUE(r.terminal);  // unpushed, the pole falls past 12 degrees
  EXPECT_GT(std::abs(r.obs[1]), env.thetaThreshold());
  EXPECT_TRUE(env.failed(r.obs));
  EXPECT_LT(t, 100);
  EXPECT_FALSE(env.failed(v({0.f, 0.2f, 0.f})));
  EXPECT_TRUE(env.failed(v({0.f, -0.21f, 0.f})));
  // a balanced pole runs to the time limit: truncated, never terminal
  env.resetTo(v({0.f, 0.f, 0.f, 0.f}), v({3.f}));
  for (int k = 0; k < 500; ++k) r = env.step(v({0.f}));
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminal);
  EXPECT_EQ(r.reward, 0.f);
}

TEST(GcCartpole, GoalsAreCheckedAtEverySubstep) {
  GcCartpole env(loadEnvConfig("gc_cartpole"));
  // 6 m/s crosses 0.12 per step, more than the goal's width (0.1); a sub-step inside it still counts
  env.resetTo(v({0.f, 6.f, 0.f, 0.f}), v({0.3f}));
  bool hit = false;
  for (int k = 0; k < 5; ++k) hit = hit || env.step(v({0.f})).reward > 0;
  EXPECT_TRUE(hit);
}

TEST(GcCartpole, RelativeGoalInputLeavesPositionsOut) {
  GcCartpole env(loadEnvConfig("gc_cartpole"));
  const InputBuilder two(env, true), one(env, false);
  EXPECT_EQ(two.dim(), 3 + 2);
  EXPECT_EQ(one.dim(), 3 + 1);
  const Vector obs = v({0.5f, 0.1f, -0.2f});
  // the same offsets from the cart give the same input anywhere on the track
  const Vector a = two.build(obs, v({-2.f}), v({-1.f}), v({0.f}));
  const Vector b = two.build(obs, v({8.f}), v({9.f}), v({10.f}));
  EXPECT_TRUE(a.isApprox(b));
  EXPECT_FLOAT_EQ(a[3], 1.f);
  EXPECT_FLOAT_EQ(a[4], 2.f);
}

TEST(GcCartpole, SameSeedSameEpisodeAndTrainingTargetsInRange) {
  GcCartpole a(loadEnvConfig("gc_cartpole")), b(loadEnvConfig("gc_cartpole"));
  Rng ra(4), rb(4);
  for (int ep = 0; ep < 50; ++ep) {
    a.reset(ra);
    b.reset(rb);
    ASSERT_EQ(a.envGoal(), b.envGoal());
    ASSERT_LE(std::abs(a.envGoal()[0]), 5.f);
    ASSERT_EQ(a.achievedGoal()[0], 0.f);
    ASSERT_LE(a.observation().cwiseAbs().maxCoeff(), 0.05f);
  }
  for (int t = 0; t < 50; ++t) ASSERT_EQ(a.step(v({0.3f})).obs, b.step(v({0.3f})).obs);
  EXPECT_THROW(a.resetTo(v({0.f, 0.f, 0.3f, 0.f}), v({1.f})), UsageError);  // theta past the threshold
  EXPECT_THROW(a.resetTo(v({0.f, 0.f, 0.f}), v({1.f})), UsageError);
}

TEST(LinePlanner, EvenlySpacedGoalsEndingAtTheTarget) {
  const LinePlanner p(1, 1.0, 0.05);
  PlanResult r = p.plan(v({0.f}), v({-3.5f}));
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.goals.cols(), 4);  // ceil(3.5 / 1)
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(r.goals(0, k), -3.5f * (k + 1) / 4, 1e-6);
  r = p.plan(v({1.f}), v({1.02f}));
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.goals.cols(), 1);
  const LinePlanner q(2, 0.5, 0.1);
  r = q.plan(v({0.f, 0.f}), v({3.f, 4.f}));
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.goals.cols(), 10);
  for (Eigen::Index k = 1; k < r.goals.cols(); ++k) EXPECT_NEAR((r.goals.col(k) - r.goals.col(k - 1)).norm(), 0.5, 1e-5);
  EXPECT_EQ(r.goals.col(9), v({3.f, 4.f}));
  // the batched first goals are the plans' first goals
  Matrix from(2, 3), to(2, 3);
  from << 0, 1, -2, 0, 1, 5;
  to << 3, 1.05f, 2, 4, 1, -5;
  const Matrix fg = q.firstGoals(from, to);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(fg.col(i).isApprox(q.plan(from.col(i), to.col(i)).goals.col(0)));
  // refusals say what is wrong
  r = q.plan(v({0.f}), v({1.f, 1.f}));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("2-D"), std::string::npos) << r.message;
  r = q.plan(v({0.f, NAN}), v({1.f, 1.f}));
  EXPECT_FALSE(r.ok);
  EXPECT_THROW(LinePlanner(1, 0.0, 0.1), UsageError);
}
