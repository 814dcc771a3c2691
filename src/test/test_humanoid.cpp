// GC-Humanoid-Walk: the shipped model loads, the observation's composition and size, facing the goal,
// the fall rule, relative goals, determinism and a clear error for a missing model.
#include <gtest/gtest.h>

#include <cmath>

#include "gcp_core/agent/xgc.h"
#include "gcp_core/env/gc_humanoid.h"
#include "gcp_core/env/registry.h"

using namespace gcp::core;

namespace {
Vector v2(float a, float b) { return (Vector(2) << a, b).finished(); }
}  // namespace

TEST(GcHumanoid, ObservationHasGymnasiumsCompositionOnTheShippedModel) {
  GcHumanoid env(loadEnvConfig("gc_humanoid_walk"));
  const mjModel* m = env.sim().model();
  EXPECT_EQ(m->nu, 21);
  EXPECT_EQ(m->nv, 27);
  EXPECT_EQ(m->nbody, 17);  // world + 16 bodies
  const std::vector<int> blocks = env.obsBlocks();
  const std::vector<int> expected{26, 27, 160, 96, 21, 96};
  EXPECT_EQ(blocks, expected);
  EXPECT_EQ(env.obsDim(), 426);
  EXPECT_EQ(env.actionDim(), 21);
  EXPECT_EQ(env.goalDim(), 2);
  EXPECT_FALSE(env.goalsTerminal());
  EXPECT_TRUE(env.relativeGoals());
  EXPECT_EQ(env.evalCases().size(), 16u);
  for (const auto& c : env.evalCases()) EXPECT_NEAR(c.goal.norm(), 2.0f, 1e-5);
  const InputBuilder in(env, true);
  EXPECT_EQ(in.dim(), 426 + 4);  // the goals enter only relative to the torso
  // the first observation value is the torso height, which the fall rule reads
  env.resetTo(v2(0, 0), v2(2, 0));
  EXPECT_NEAR(env.observation()[0], env.torsoHeight(), 1e-3);
  EXPECT_GT(env.torsoHeight(), 1.0);
  EXPECT_LT(env.torsoHeight(), 2.0);
}

TEST(GcHumanoid, StartsAtTheCentreFacingTheGoal) {
  GcHumanoid env(loadEnvConfig("gc_humanoid_walk"));
  for (const auto& g : {v2(2, 0), v2(0, 3), v2(-1, -1)}) {
    env.resetTo(v2(0, 0), g);
    const Eigen::Vector4d p = env.agentPose();
    EXPECT_NEAR(p[0], 0.0, 0.05);
    EXPECT_NEAR(p[1], 0.0, 0.05);
    EXPECT_NEAR(std::remainder(p[3] - std::atan2(g[1], g[0]), 2 * M_PI), 0.0, 1e-6);
    EXPECT_EQ(env.achievedGoal().size(), 2);
  }
}

TEST(GcHumanoid, FallingIsTerminalWithTheFallReward) {
  GcHumanoid env(loadEnvConfig("gc_humanoid_walk"));
  env.resetTo(v2(0, 0), v2(3, 0));
  const Vector zero = Vector::Zero(env.actionDim());
  StepResult r;
  int t = 0;
  do {
    r = env.step(zero);
    ++t;
  } while (!r.terminal && !r.truncated);
  ASSERT_TRUE(r.terminal) << "an unactuated humanoid should collapse";
  EXPECT_LT(t, 200);
  EXPECT_LT(env.torsoHeight(), 1.0);
  EXPECT_FLOAT_EQ(r.reward, -10.f);
  EXPECT_TRUE(env.failed(r.obs));
  Vector upright = r.obs;
  upright[0] = 1.3f;
  EXPECT_FALSE(env.failed(upright));
  upright[0] = 2.1f;
  EXPECT_TRUE(env.failed(upright));
}

TEST(GcHumanoid, GoalAtTheTorsoIsRewardedAndNotTerminal) {
  GcHumanoid env(loadEnvConfig("gc_humanoid_walk"));
  env.resetTo(v2(0, 0), v2(3, 0));
  const Vector at = env.achievedGoal();
  env.resetTo(v2(0, 0), at + v2(0.05f, 0));
  const StepResult r = env.step(Vector::Zero(env.actionDim()));
  EXPECT_FLOAT_EQ(r.reward, 1.f);
  EXPECT_FALSE(r.terminal);
  EXPECT_EQ(r.achieved_path.cols(), 3);  // checked at every MuJoCo step of the frame skip
}

TEST(GcHumanoid, SameSeedSameRollout) {
  GcHumanoid a(loadEnvConfig("gc_humanoid_walk")), b(loadEnvConfig("gc_humanoid_walk"));
  Rng ra(8), rb(8), act(1);
  a.reset(ra);
  b.reset(rb);
  ASSERT_EQ(a.envGoal(), b.envGoal());
  ASSERT_EQ(a.observation(), b.observation());
  for (int t = 0; t < 40; ++t) {
    Vector u(a.actionDim());
    for (int i = 0; i < u.size(); ++i) u[i] = static_cast<float>(act.uniform(-1, 1));
    const StepResult x = a.step(u), y = b.step(u);
    ASSERT_EQ(x.obs, y.obs) << "step " << t;
    if (x.terminal) break;
  }
}

TEST(GcHumanoid, MissingModelSaysWhichPackageShipsIt) {
  YAML::Node c = loadEnvConfig("gc_humanoid_walk");
  c["model_dir"] = "/nonexistent";
  try {
    GcHumanoid env(c);
    FAIL() << "a missing model was accepted";
  } catch (const UsageError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/nonexistent/humanoid/humanoid.xml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("libmujoco-samples"), std::string::npos) << msg;
  }
}
