// SnakeMaze5: the generated MuJoCo model, sizes, the velocity clip, walls, goal rules, determinism, the
// evaluation case and its expert plan.
#include <gtest/gtest.h>

#include <cmath>

#include "gcp_core/env/registry.h"
#include "gcp_core/env/snake_maze.h"

using namespace gcp::core;

namespace {
Vector v2(float a, float b) { return (Vector(2) << a, b).finished(); }

struct Maze {
  YAML::Node cfg = loadEnvConfig("snake_maze5");
  SnakeMaze env{cfg};
};
}  // namespace

TEST(SnakeMaze, SizesAndModel) {
  Maze m;
  EXPECT_EQ(m.env.obsDim(), 4);
  EXPECT_EQ(m.env.goalDim(), 2);
  EXPECT_EQ(m.env.actionDim(), 2);
  EXPECT_EQ(m.env.startDim(), 2);
  EXPECT_FLOAT_EQ(m.env.goalRadius(), 0.45f);
  EXPECT_TRUE(m.env.goalsTerminal());
  const mjModel* mm = m.env.sim().model();
  EXPECT_EQ(mm->nq, 2);
  EXPECT_EQ(mm->nu, 2);
  EXPECT_DOUBLE_EQ(mm->opt.timestep, 0.01);
  EXPECT_DOUBLE_EQ(mm->actuator_gear[0], 100.0);
  EXPECT_DOUBLE_EQ(mm->dof_damping[0], 1.0);
  EXPECT_DOUBLE_EQ(mm->body_mass[m.env.sim().bodyId("ball")], 1.0);
  // wall cells merge into one box per run in a row: the top and bottom rows are one run, the other 9 rows two
  int walls = 0;
  for (int g = 0; g < mm->ngeom; ++g) walls += mm->geom_type[g] == mjGEOM_BOX;
  EXPECT_EQ(walls, 2 + 9 * 2);
  // five corridors: the route from the start to the hardest goal is 28 long
  ASSERT_EQ(m.env.evalCases().size(), 1u);
  auto planner = makePlanner(m.cfg, m.env);
  const auto c = m.env.evalCases()[0];
  const PlanResult p = planner->plan(c.start, c.goal);
  ASSERT_TRUE(p.ok) << p.message;
  double len = (p.goals.col(0) - c.start).norm();
  for (Eigen::Index k = 1; k < p.goals.cols(); ++k) {
    len += (p.goals.col(k) - p.goals.col(k - 1)).norm();
    EXPECT_TRUE(m.env.map().segmentFree(p.goals(0, k - 1), p.goals(1, k - 1), p.goals(0, k), p.goals(1, k)));
  }
  EXPECT_NEAR(len, 28.0, 1e-4);
  EXPECT_EQ(p.goals.cols(), 14);  // 4-long corridors in two goals, 2-long links in one
}

TEST(SnakeMaze, FullThrustReachesTheSpeedLimitAndStaysThere) {
  Maze m;
  m.env.resetTo(v2(1.5f, 1.5f), v2(5.5f, 9.5f));
  // 100 N on 1 kg (less the damping's 1 N per m/s): 9.5 m/s after about 0.1 s
  int steps_to_limit = -1;
  double max_v = 0;
  for (int t = 0; t < 50; ++t) {
    const StepResult r = m.env.step(v2(1.f, 0.f));
    max_v = std::max(max_v, static_cast<double>(r.obs[2]));
    if (steps_to_limit < 0 && r.obs[2] > 9.5f) steps_to_limit = t + 1;
    EXPECT_NEAR(r.obs[1], 1.5f, 1e-5);
  }
  EXPECT_GE(steps_to_limit, 9);
  EXPECT_LE(steps_to_limit, 12);
  EXPECT_LE(max_v, 10.0 + 100.0 / m.env.sim().model()->body_mass[1] * 0.01 + 1e-9);
  // the ball stops at the east wall (x = 6 minus its radius), never far inside it
  StepResult r;
  for (int t = 0; t < 200; ++t) r = m.env.step(v2(1.f, 0.f));
  const float rad = static_cast<float>(m.env.ballRadius());
  EXPECT_LT(r.obs[0], 6.0f - rad + 0.06f);
  EXPECT_GT(r.obs[0], 6.0f - rad - 0.05f);
  EXPECT_LT(std::abs(r.obs[2]), 0.5f);
  // hitting a wall at the speed limit from any phase of a step: the centre stays out of the wall cell
  double deepest = 0;
  for (int k = 0; k < 40; ++k) {
    m.env.resetTo(v2(1.3f + 0.01f * k, 1.5f), v2(5.5f, 9.5f));
    for (int t = 0; t < 80; ++t) deepest = std::max(deepest, m.env.step(v2(1.f, 0.f)).obs[0] + m.env.ballRadius() - 6.0);
  }
  EXPECT_GT(deepest, 0.0);  // MuJoCo's contacts are soft
  EXPECT_LT(deepest, 0.8 * m.env.ballRadius());
}

TEST(SnakeMaze, FrictionlessWallsLetABallPressedIntoOneSlideAlongIt) {
  // Thrust mostly into the corridor's north wall (y = 2) and a little east: without friction the ball slides east
  // along the wall; with friction 1 the 100 N into the wall holds it against the 30 N along it.
  auto slide = [](double friction) {
    YAML::Node cfg = loadEnvConfig("snake_maze5");
    if (friction >= 0) cfg["ball"]["friction"] = friction;
    else cfg["ball"].remove("friction");
    SnakeMaze env(cfg);
    for (int g = 0; g < env.sim().model()->ngeom; ++g)
      EXPECT_EQ(env.sim().model()->geom_condim[g], friction > 0 ? 3 : 1);
    env.resetTo(v2(2.0f, 1.5f), v2(5.5f, 9.5f));
    StepResult r;
    for (int t = 0; t < 10; ++t) r = env.step(v2(0.3f, 1.f));  // 0.25 up to the wall: about 7 steps
    const float x_at_wall = r.obs[0];
    for (int t = 0; t < 30; ++t) {
      r = env.step(v2(0.3f, 1.f));
      EXPECT_NEAR(r.obs[1], 2.0f - env.ballRadius(), 0.05);  // against the wall
    }
    return r.obs[0] - x_at_wall;
  };
  const float by_default = slide(-1), frictionless = slide(0), with_friction = slide(1);
  EXPECT_FLOAT_EQ(by_default, frictionless);  // without the key: frictionless
  EXPECT_GT(frictionless, 1.0f);               // 30 N on 1 kg, already moving east at the wall: about 2
  EXPECT_LT(with_friction, 0.02f);
}

TEST(SnakeMaze, AchievedGoalStaysInFreeSpaceWhenAContactPushesTheCentreIntoAWall) {
  // A ball of radius 0.1 moves its radius in one step at the speed limit; MuJoCo finds the contact at the start
  // of a step, so the centre can end a step inside the wall. The achieved goal, what planners are asked about,
  // is then the nearest free point.
  YAML::Node cfg = loadEnvConfig("snake_maze5");
  cfg["ball"]["radius"] = 0.1;
  SnakeMaze env(cfg);
  int centre_in_wall = 0;
  for (int k = 0; k < 40; ++k) {
    env.resetTo(v2(1.5f, 1.2f + 0.01f * k), v2(5.5f, 9.5f));
    for (int t = 0; t < 40; ++t) {
      const StepResult r = env.step(v2(0.f, 1.f));  // north into the wall at y = 2
      const double y = env.sim().data()->qpos[1];
      const Vector ag = env.achievedGoal();
      ASSERT_TRUE(env.map().free(ag[0], ag[1])) << "achieved goal (" << ag[0] << ", " << ag[1] << ")";
      EXPECT_FLOAT_EQ(r.achieved_path(1, 0), ag[1]);
      if (y > 2.0) {
        ++centre_in_wall;
        EXPECT_LT(2.0f - ag[1], 1e-3);  // pulled out to the wall's face, not further
      } else {
        EXPECT_FLOAT_EQ(ag[1], static_cast<float>(y));  // a free centre is the achieved goal itself
      }
    }
  }
  EXPECT_GT(centre_in_wall, 0);  // the case this guards against does occur
}

TEST(SnakeMaze, RandomActionsNeverEnterAWall) {
  Maze m;
  Rng rng(5);
  for (int ep = 0; ep < 10; ++ep) {
    m.env.reset(rng);
    for (int t = 0; t < 1000; ++t) {
      const StepResult r = m.env.step(v2(static_cast<float>(rng.uniform(-1, 1)), static_cast<float>(rng.uniform(-1, 1))));
      // MuJoCo's soft contacts let the ball sink into a wall by part of its radius at 10 m/s, never so far that
      // its centre, the achieved goal the planners are asked about, leaves free space
      ASSERT_TRUE(m.env.map().freeWithMargin(r.obs[0], r.obs[1], 0.05)) << "ball at (" << r.obs[0] << ", " << r.obs[1] << ")";
      ASSERT_LE(std::abs(r.obs[2]), 10.f + 100.f * 0.01f + 0.05f);  // clipped to 10, then one step of full thrust
      if (r.terminal) break;
    }
  }
}

TEST(SnakeMaze, GoalIsTerminalAndRewardedOnlyWithinTheRadius) {
  Maze m;
  m.env.resetTo(v2(1.5f, 1.5f), v2(2.5f, 1.5f));  // 1 ahead: reached at 0.55
  bool done = false;
  int t = 0;
  StepResult r;
  while (!done && t < 100) {
    r = m.env.step(v2(0.3f, 0.f));
    ++t;
    done = r.terminal || r.truncated;
    if (!r.terminal) {
      EXPECT_GE((r.achieved_path.col(0) - v2(2.5f, 1.5f)).norm(), 0.45f);
    }
  }
  ASSERT_TRUE(r.terminal);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.reward, 1.f);
  EXPECT_LT((r.achieved_path.col(0) - v2(2.5f, 1.5f)).norm(), 0.45f);
  EXPECT_GT((r.achieved_path.col(0) - v2(2.5f, 1.5f)).norm(), 0.35f);  // ended on entering the ball, not at its centre
  // time-out: truncated, never terminal
  m.env.resetTo(v2(1.5f, 1.5f), v2(5.5f, 9.5f));
  for (int k = 0; k < m.env.maxEpisodeSteps(); ++k) r = m.env.step(v2(0.f, 0.f));
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminal);
  // training draws end at their own, shorter limit
  Rng rng(1);
  m.env.reset(rng);
  int steps = 0;
  do {
    r = m.env.step(v2(0.f, 0.f));
    ++steps;
  } while (!r.truncated && !r.terminal && steps < 2000);
  EXPECT_EQ(steps, m.env.trainEpisodeSteps());
  EXPECT_LT(m.env.trainEpisodeSteps(), m.env.maxEpisodeSteps());
}

TEST(SnakeMaze, SameSeedSameEpisode) {
  Maze a, b;
  Rng ra(11), rb(11), act_a(3), act_b(3);
  a.env.reset(ra);
  b.env.reset(rb);
  for (int t = 0; t < 300; ++t) {
    const Vector u = v2(static_cast<float>(act_a.uniform(-1, 1)), static_cast<float>(act_a.uniform(-1, 1)));
    const Vector w = v2(static_cast<float>(act_b.uniform(-1, 1)), static_cast<float>(act_b.uniform(-1, 1)));
    const StepResult x = a.env.step(u), y = b.env.step(w);
    ASSERT_EQ(x.obs, y.obs) << "step " << t;
  }
  EXPECT_EQ(a.env.envGoal(), b.env.envGoal());
  // the evaluation noise is bounded and drawn from the caller's stream
  Rng e1(2), e2(2);
  const EvalCase c = a.env.evalCases()[0];
  const EvalCase v1 = a.env.evalVariant(c, e1), v2c = a.env.evalVariant(c, e2);
  EXPECT_EQ(v1.start, v2c.start);
  EXPECT_LE((v1.start - c.start).cwiseAbs().maxCoeff(), 0.1f + 1e-6f);
  EXPECT_GT((v1.start - c.start).norm(), 0.f);
  EXPECT_FALSE(a.env.deterministic());
}

TEST(SnakeMaze, RefusesStartsAndGoalsInWalls) {
  Maze m;
  try {
    m.env.resetTo(v2(3.5f, 2.5f), v2(5.5f, 9.5f));  // the wall between the first two corridors
    FAIL() << "start in a wall accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("in a wall"), std::string::npos) << e.what();
  }
  EXPECT_THROW(m.env.resetTo(v2(1.5f, 1.5f), v2(3.5f, 4.5f)), UsageError);
  EXPECT_THROW(m.env.resetTo(v2(1.5f, 1.5f), v2(-1.f, 1.5f)), UsageError);
  EXPECT_THROW(m.env.resetTo(v2(1.2f, 1.5f), v2(5.5f, 9.5f)), UsageError);  // closer to the wall than the ball's radius
  auto planner = makePlanner(m.cfg, m.env);
  const PlanResult p = planner->plan(v2(1.5f, 1.5f), v2(3.5f, 4.5f));
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.message.find("inside a wall"), std::string::npos) << p.message;
}
