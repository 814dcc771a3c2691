// The ROS adapters' conversions, without a ROS master: a sim_node state as the core's step result and episode start,
// planner_node's answers as plans and first goals, and the status and goal-switch messages the reporter publishes.
#include <gtest/gtest.h>

#include <cmath>

#include "gcp_core/env/registry.h"
#include "ros/reporter.h"
#include "ros/ros_planner.h"
#include "ros/ros_sim.h"

using namespace gcp;

namespace {
const core::Env& dubins() {
  static const auto env = core::makeEnv(core::loadEnvConfig("dubins_hallway"));
  return *env;
}
}  // namespace

TEST(RosSimSeam, StatesBecomeStepResultsWithEveryFlag) {
  gcp_msgs::State s;
  s.step = 4;
  s.observation = {1.f, 1.75f, 1.f, 0.f};
  s.achieved_goal = {1.f, 1.75f};
  s.achieved_path = {0.9f, 1.75f, 1.f, 1.75f};  // two sub-steps of 2-D goals
  s.terminal = false;
  s.truncated = true;
  s.absorbing = true;
  s.reward = 1.f;
  const core::StepResult r = agent::toStepResult(s, dubins());
  EXPECT_EQ(r.obs.size(), 4);
  ASSERT_EQ(r.achieved_path.cols(), 2);
  EXPECT_FLOAT_EQ(r.achieved_path(0, 1), 1.f);
  EXPECT_FLOAT_EQ(r.achieved_path(1, 0), 1.75f);
  EXPECT_TRUE(r.truncated);
  EXPECT_TRUE(r.absorbing);
  EXPECT_FALSE(r.terminal);
  EXPECT_FLOAT_EQ(r.reward, 1.f);
  s.achieved_path = {0.9f, 1.75f, 1.f};  // not whole goals
  EXPECT_THROW(agent::toStepResult(s, dubins()), std::runtime_error);
  s.achieved_path.clear();
  EXPECT_THROW(agent::toStepResult(s, dubins()), std::runtime_error);
}

TEST(RosSimSeam, MalformedStatesAreNamedSoThatTheyAreDroppedNotTrainedOn) {
  gcp_msgs::State s;
  s.step = 3;
  s.observation = {1.f, 1.75f, 1.f, 0.f};
  s.achieved_goal = {1.f, 1.75f};
  s.env_goal = {5.25f, 1.75f};
  s.achieved_path = {0.9f, 1.75f, 1.f, 1.75f};
  EXPECT_EQ(agent::malformed(s, dubins()), "");
  auto bad = s;
  bad.observation.pop_back();
  EXPECT_EQ(agent::malformed(bad, dubins()), "its observation has 3 values, dubins_hallway has 4");
  bad = s;
  bad.achieved_goal = {1.f};
  EXPECT_EQ(agent::malformed(bad, dubins()), "its achieved goal has 1 values, dubins_hallway has 2");
  bad = s;
  bad.achieved_path = {1.f, 1.75f, 1.f};
  EXPECT_EQ(agent::malformed(bad, dubins()), "its achieved path has 3 values, not whole goals");
  bad = s;
  bad.observation[2] = std::nanf("");
  EXPECT_EQ(agent::malformed(bad, dubins()), "it holds a NaN or infinite value");
  bad = s;
  bad.reward = INFINITY;
  EXPECT_EQ(agent::malformed(bad, dubins()), "its reward is not finite");
  bad = s;
  bad.step = 0;  // a reset state has no path
  bad.achieved_path.clear();
  EXPECT_EQ(agent::malformed(bad, dubins()), "");
}

TEST(RosSimSeam, EpisodeStartsOfAnotherEnvironmentAreRefusedWithAMessage) {
  gcp_msgs::State s;
  s.observation = {0.25f, 1.75f, 1.f, 0.f};
  s.achieved_goal = {0.25f, 1.75f};
  s.env_goal = {5.25f, 1.75f};
  const core::EpisodeStart e = agent::toEpisodeStart(s, dubins());
  EXPECT_FLOAT_EQ(e.env_goal[0], 5.25f);
  s.observation = {0.f, 0.f, 0.f};  // a cart-pole's
  try {
    agent::toEpisodeStart(s, dubins());
    ADD_FAILURE() << "a 3-D observation was accepted for dubins_hallway";
  } catch (const core::UsageError& err) {
    EXPECT_NE(std::string(err.what()).find("give sim_node and agent_node the same ~env"), std::string::npos) << err.what();
  }
}

TEST(RosPlannerSeam, AnswersBecomePlansAndBadOnesAreRefusals) {
  gcp_msgs::PlanPath::Response res;
  res.success = true;
  res.goals = {1.75f, 1.75f, 1.75f, 2.6f};
  core::PlanResult p = agent::toPlanResult(res, 2);
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.goals.cols(), 2);
  EXPECT_FLOAT_EQ(p.goals(1, 1), 2.6f);
  res.goals.pop_back();  // 3 values for 2-D goals
  p = agent::toPlanResult(res, 2);
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.message.find("not a whole number"), std::string::npos) << p.message;
  res.success = false;
  res.message = "start in a wall";
  EXPECT_EQ(agent::toPlanResult(res, 2).message, "start in a wall");

  gcp_msgs::NextGoals::Response batch;
  batch.success = true;
  batch.first_goals = {1.f, 2.f, 3.f, 4.f, 5.f, 6.f};
  const core::Matrix first = agent::toFirstGoals(batch, 3, 2);
  EXPECT_FLOAT_EQ(first(0, 2), 5.f);
  EXPECT_THROW(agent::toFirstGoals(batch, 2, 2), std::runtime_error);  // 6 values for 2 queries
  batch.success = false;
  EXPECT_THROW(agent::toFirstGoals(batch, 3, 2), std::runtime_error);
}

TEST(ReporterSeam, StatusAndSwitchMessagesCarryTheRunsFigures) {
  core::TrainProgress p;
  p.step = 1200;
  p.steps_per_second = 150;
  p.success_rate = 0.4;
  p.last_update.alpha = 0.02f;
  p.last_update.critic_loss = 0.5f;
  const gcp_msgs::TrainingStatus st = agent::statusMessage(p, 7, true);
  EXPECT_EQ(st.steps, 1200u);
  EXPECT_FLOAT_EQ(st.success_rate, 0.4f);
  EXPECT_FLOAT_EQ(st.temperature, 0.02f);
  EXPECT_FLOAT_EQ(st.critic_loss, 0.5f);
  EXPECT_EQ(st.goal_switches, 7u);
  EXPECT_TRUE(st.done);
  EXPECT_TRUE(std::isnan(agent::statusMessage(core::TrainProgress{}, 0, false).success_rate));  // before the first evaluation

  core::GoalSwitch sw;
  sw.previous_bg = (core::Vector(2) << 1.75f, 1.75f).finished();
  sw.new_bg = (core::Vector(2) << 1.75f, 2.6f).finished();
  sw.fg = sw.new_bg;
  sw.plan_left = 1;
  gcp_msgs::State s;
  s.episode = 3;
  s.step = 12;
  s.header.frame_id = "map";
  const gcp_msgs::GoalSwitch m = agent::switchMessage(sw, s);
  EXPECT_EQ(m.episode, 3u);
  EXPECT_EQ(m.step, 12u);
  EXPECT_EQ(m.header.frame_id, "map");
  EXPECT_EQ(m.reason, "reached");
  EXPECT_EQ(m.plan_left, 1u);
  ASSERT_EQ(m.new_bg.size(), 2u);
  EXPECT_FLOAT_EQ(m.new_bg[1], 2.6f);

  // the switch drawn for rviz: bg and fg where the message puts them, in its frame, as wide as the goal radius
  const visualization_msgs::MarkerArray marks = agent::goalMarkers(m, 0.15);
  ASSERT_EQ(marks.markers.size(), 2u);
  EXPECT_EQ(marks.markers[0].ns, "bg");
  EXPECT_EQ(marks.markers[1].ns, "fg");
  EXPECT_EQ(marks.markers[0].header.frame_id, "map");
  EXPECT_DOUBLE_EQ(marks.markers[0].pose.position.y, 2.6f);
  EXPECT_DOUBLE_EQ(marks.markers[0].scale.x, 0.3);
  EXPECT_EQ(marks.markers[0].action, visualization_msgs::Marker::ADD);
  gcp_msgs::GoalSwitch cart = m;  // a 1-D goal (GC-Cartpole) has nothing to draw
  cart.new_bg = cart.fg = {0.5f};
  EXPECT_EQ(agent::goalMarkers(cart, 0.1).markers[1].action, visualization_msgs::Marker::DELETE);
}
