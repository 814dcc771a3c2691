// xGC-MDP acting rules: plan updates only when bg is reached (eq. 3), bg / fg per agent, reward and
// learning terminal for the conditioning goals.
#include <gtest/gtest.h>

#include "dubins_fixture.h"
#include "gcp_core/agent/goal_tracker.h"
#include "gcp_core/agent/xgc.h"

using namespace gcp::core;

namespace {
using Fixture = test::DubinsFixture;
StepResult stepAt(const Vector& end) {
  StepResult r;
  r.achieved_path = end;
  r.obs = Vector::Zero(4);
  return r;
}
}  // namespace

TEST(GoalTracker, ReplansOnlyWhenTheFirstGoalIsReached) {
  Fixture f;
  GoalTracker t(*f.planner, AgentSpec::parse("gcp2"));
  t.reset(f.at(1.5f, 3.5f), f.at(7.5f, 5.2f));  // plan (3.5,3.5) (5.5,3.5) (7.5,3.5) (7.5,5.2)
  ASSERT_EQ(t.plan().cols(), 4);
  EXPECT_LT((t.bg() - f.at(3.5f, 3.5f)).norm(), 1e-6);
  EXPECT_LT((t.fg() - f.at(5.5f, 3.5f)).norm(), 1e-6);
  // a step that ends elsewhere (even where a fresh plan would differ) keeps the plan: eq. 3
  EXPECT_FALSE(t.update(f.env, stepAt(f.at(2.6f, 3.3f))));
  EXPECT_EQ(t.plan().cols(), 4);
  EXPECT_EQ(t.switches(), 0);
  // 0.09 from bg (radius 0.1): switch, replanned from the reached position
  EXPECT_TRUE(t.update(f.env, stepAt(f.at(3.5f, 3.5f) - Vector::Unit(2, 0) * 0.09f)));
  EXPECT_EQ(t.switches(), 1);
  EXPECT_LT((t.bg() - f.at(5.5f, 3.5f)).norm(), 1e-6);
  EXPECT_LT((t.fg() - f.at(7.5f, 3.5f)).norm(), 1e-6);
  EXPECT_LT((t.lastSwitch().previous_bg - f.at(3.5f, 3.5f)).norm(), 1e-6);
  EXPECT_EQ(t.lastSwitch().plan_left, 3);
}

TEST(GoalTracker, ConditioningGoalsPerAgent) {
  Fixture f;
  const Vector start = f.at(1.5f, 3.5f), goal = f.at(7.5f, 5.2f);
  auto tracker = [&](const char* name) {
    GoalTracker t(*f.planner, AgentSpec::parse(name));
    t.reset(start, goal);
    return t;
  };
  EXPECT_LT((tracker("gcp3").fg() - f.at(7.5f, 3.5f)).norm(), 1e-6);
  EXPECT_LT((tracker("gcp4").fg() - goal).norm(), 1e-6);
  EXPECT_LT((tracker("gcp9").fg() - goal).norm(), 1e-6);  // min(N, len)
  EXPECT_LT((tracker("gcp_final").fg() - goal).norm(), 1e-6);
  EXPECT_LT((tracker("sac_her").goal() - goal).norm(), 1e-6);
  EXPECT_LT((tracker("sac_her_seq").goal() - f.at(3.5f, 3.5f)).norm(), 1e-6);
  EXPECT_LT((tracker("sac_her_seq").storedBg() - f.at(3.5f, 3.5f)).norm(), 1e-6);
  EXPECT_LT((tracker("sac_her").storedBg() - goal).norm(), 1e-6);
}

TEST(XgcRules, RewardForBgAndTerminalOnlyForTheConditioningFg) {
  Fixture f;
  Matrix path(2, 2);
  path << 3.0f, 3.45f, 3.5f, 3.5f;  // second sub-step within 0.05 cell of junction A's centre
  path *= f.cell;
  const Vector obs = Vector::Zero(4);
  EXPECT_EQ(xgcReward(f.env, path, obs, f.at(3.5f, 3.5f)), 1.0f);
  EXPECT_EQ(xgcReward(f.env, path, obs, f.at(5.5f, 3.5f)), 0.0f);
  EXPECT_TRUE(xgcTerminal(f.env, path, obs, f.at(3.5f, 3.5f)));
  EXPECT_FALSE(xgcTerminal(f.env, path, obs, f.at(5.5f, 3.5f)));  // bg reached, fg elsewhere: not terminal
}

TEST(AgentSpec, ParsesNamesAndRefusesOthers) {
  EXPECT_EQ(AgentSpec::parse("gcp2").n, 2);
  EXPECT_EQ(AgentSpec::parse("gcp12").n, 12);
  EXPECT_EQ(AgentSpec::parse("gcp_final").n, 0);
  EXPECT_TRUE(AgentSpec::parse("gcp_final").twoGoals());
  EXPECT_FALSE(AgentSpec::parse("sac_her").twoGoals());
  EXPECT_EQ(AgentSpec::parse("sac_her_seq").kind, AgentSpec::Kind::SacHerSeq);
  for (const char* bad : {"gcp", "gcp1", "gcp0", "gcp02", "gcpx", "sac", "GCP2", "", "sac_her_no_bg_her", "gcp2_no_bg_her_no_fg_her",
                          "_no_fg_her", "gcp2_no_bg"})
    EXPECT_THROW(AgentSpec::parse(bad), UsageError) << bad;
  // the paper's HER ablations (sec. 5.2) under its names: "w/o bg" relabels only fg, "w/o fg" only bg
  for (const char* name : {"gcp2_no_bg_her", "gcp_final_no_bg_her", "gcp2_no_fg_her", "gcp_final_no_fg_her"}) {
    const AgentSpec s = AgentSpec::parse(name);
    const bool no_bg = std::string(name).find("no_bg") != std::string::npos;
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.n, std::string(name).rfind("gcp2", 0) == 0 ? 2 : 0) << name;
    EXPECT_EQ(s.her_bg, !no_bg) << name;
    EXPECT_EQ(s.her_fg, no_bg) << name;
  }
  try {
    AgentSpec::parse("ppo");
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("expected sac_her, sac_her_seq, gcp_final or gcp<N>"), std::string::npos);
  }
}

TEST(InputBuilder, FeedsGoalOffsetsBesideAbsoluteGoalsOnlyWhenAsked) {
  test::DubinsFixture f;
  const InputBuilder with(f.env, true), without(f.env, true, false), one(f.env, false, false);
  EXPECT_EQ(with.dim(), 4 + 4 * 2);  // obs, bg, fg, bg - ag, fg - ag
  EXPECT_EQ(without.dim(), 4 + 2 * 2);  // the paper's (s, bg, fg)
  EXPECT_EQ(one.dim(), 4 + 2);
  const Vector obs = f.env.observation(), ag = f.env.achievedGoal();
  const Vector bg = f.at(3.5f, 3.5f), fg = f.at(7.5f, 3.5f);
  const Vector a = with.build(obs, ag, bg, fg), b = without.build(obs, ag, bg, fg);
  EXPECT_LT((a.head(8) - b).norm(), 1e-6);  // the same normalised observation and goals, the offsets left out
}
