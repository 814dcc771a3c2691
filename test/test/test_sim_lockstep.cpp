// sim_node in lock-step: every valid action is answered by exactly one state; actions of the wrong
// size, with NaN, or for a stale step are rejected and do not step the simulation; bad resets are refused.
#include <gcp_msgs/Action.h>
#include <gcp_msgs/Reset.h>
#include <gcp_msgs/State.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>

#include "gcp_core/env/dubins_hallway.h"
#include "gcp_core/env/registry.h"
#include "sim_client.h"

using namespace gcp;

using Client = gcp::test::SimClient;

TEST(SimLockstep, EachActionIsAnsweredByExactlyOneState) {
  ASSERT_TRUE(ros::service::waitForService("reset", ros::Duration(20)));
  Client c;
  ASSERT_TRUE(c.connected());
  gcp_msgs::Reset reset;
  reset.request.use_eval_case = true;
  reset.request.eval_case = 4;  // straight down the hallway
  ASSERT_TRUE(ros::service::call("reset", reset));
  ASSERT_TRUE(reset.response.success) << reset.response.message;
  const auto ep = reset.response.state.episode;
  EXPECT_EQ(reset.response.state.step, 0u);
  ASSERT_EQ(c.waitFor(1), 1u);  // the reset state itself
  const float x0 = reset.response.state.observation[0];

  for (std::uint32_t k = 0; k < 5; ++k) {
    c.send(ep, k, {0.f});
    ASSERT_EQ(c.waitFor(k + 2), k + 2) << "action " << k;
    EXPECT_EQ(c.last().step, k + 1);
    EXPECT_EQ(c.last().episode, ep);
  }

  const core::DubinsHallway env(core::loadEnvConfig("dubins_hallway"));
  const std::size_t before = c.count();
  c.send(ep, 5, {0.f, 0.f});          // wrong size
  c.send(ep, 5, {std::nanf("")});     // NaN
  c.send(ep, 5, {INFINITY});          // Inf
  c.send(ep, 3, {0.f});               // stale step id
  c.send(ep + 7, 5, {0.f});           // wrong episode
  EXPECT_EQ(c.waitFor(before + 1, 0.5), before) << "a bad action stepped the simulation";

  c.send(ep, 5, {0.f});
  ASSERT_EQ(c.waitFor(before + 1), before + 1);
  EXPECT_EQ(c.last().step, 6u);
  // six accepted straight steps, none of the rejected ones
  EXPECT_NEAR(c.last().observation[0], x0 + 6 * env.speed(), 1e-4);
  EXPECT_EQ(c.last().achieved_path.size(), 10u);  // 5 sub-steps of (x, y)
  EXPECT_GT(c.last().header.stamp.toSec(), 0.0);
}

TEST(SimLockstep, RefusesBadResets) {
  gcp_msgs::Reset reset;
  reset.request.start = {0.25f, 0.25f, 0.f};  // in the bottom wall
  reset.request.goal = {5.25f, 1.75f};
  ASSERT_TRUE(ros::service::call("reset", reset));
  EXPECT_FALSE(reset.response.success);
  EXPECT_NE(reset.response.message.find("in a wall"), std::string::npos) << reset.response.message;
  reset.request.start = {0.25f, 1.75f};
  ASSERT_TRUE(ros::service::call("reset", reset));
  EXPECT_FALSE(reset.response.success);
  EXPECT_NE(reset.response.message.find("needs 3 values"), std::string::npos) << reset.response.message;
  gcp_msgs::Reset bad_case;
  bad_case.request.use_eval_case = true;
  bad_case.request.eval_case = 9;
  ASSERT_TRUE(ros::service::call("reset", bad_case));
  EXPECT_FALSE(bad_case.response.success);
  EXPECT_NE(bad_case.response.message.find("out of range"), std::string::npos);
  gcp_msgs::Reset draw;  // neither case nor start: a training draw
  ASSERT_TRUE(ros::service::call("reset", draw));
  EXPECT_TRUE(draw.response.success) << draw.response.message;
  EXPECT_EQ(draw.response.state.observation.size(), 4u);
}
