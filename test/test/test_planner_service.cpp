// planner_node over ROS: plans for the evaluation set are valid (end at the final goal, no segment
// through a wall), batched next goals match single plans, and bad requests are refused with a reason.
#include <gcp_msgs/NextGoals.h>
#include <gcp_msgs/PlanPath.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>

#include <cmath>

#include "gcp_core/env/dubins_hallway.h"
#include "gcp_core/env/registry.h"

using namespace gcp;

namespace {
gcp_msgs::PlanPath call(const std::vector<float>& from, const std::vector<float>& goal) {
  gcp_msgs::PlanPath srv;
  srv.request.achieved_goal = from;
  srv.request.final_goal = goal;
  EXPECT_TRUE(ros::service::call("plan_path", srv));
  return srv;
}
}  // namespace

TEST(PlannerNode, PlansOfTheEvaluationSetAreValid) {
  ASSERT_TRUE(ros::service::waitForService("plan_path", ros::Duration(20)));
  const core::DubinsHallway env(core::loadEnvConfig("dubins_hallway"));
  for (const auto& c : env.evalCases()) {
    const auto srv = call({c.start[0], c.start[1]}, {c.goal[0], c.goal[1]});
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    ASSERT_EQ(srv.response.goal_dim, 2u);
    const auto& g = srv.response.goals;
    ASSERT_GE(g.size(), 2u);
    EXPECT_FLOAT_EQ(g[g.size() - 2], c.goal[0]);
    EXPECT_FLOAT_EQ(g[g.size() - 1], c.goal[1]);
    float px = c.start[0], py = c.start[1];
    for (std::size_t k = 0; k < g.size(); k += 2) {
      EXPECT_TRUE(env.map().segmentFree(px, py, g[k], g[k + 1])) << "segment " << k / 2 << " crosses a wall";
      px = g[k];
      py = g[k + 1];
    }
  }
}

TEST(PlannerNode, AStartBetweenTwoNodesGetsTheGoalAheadNotTheNodeBehind) {
  ASSERT_TRUE(ros::service::waitForService("plan_path", ros::Duration(20)));
  // issue 10's two queries: joined only at nodes they answered (3.75, 1.75) and (1.75, 1.75) first
  for (const auto& [from, goal] : std::vector<std::pair<std::vector<float>, std::vector<float>>>{
           {{4.0f, 1.75f}, {4.5f, 1.75f}}, {{1.0f, 1.75f}, {1.5f, 1.75f}}}) {
    const auto srv = call(from, goal);
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    ASSERT_EQ(srv.response.goals.size(), 2u) << "one goal: the final goal itself";
    EXPECT_FLOAT_EQ(srv.response.goals[0], goal[0]);
    EXPECT_FLOAT_EQ(srv.response.goals[1], goal[1]);
  }
}

TEST(PlannerNode, PublishesTheLastPlanAsAPath) {
  ros::NodeHandle nh;
  nav_msgs::PathConstPtr last;
  auto sub = nh.subscribe<nav_msgs::Path>("plan", 1, [&](const nav_msgs::PathConstPtr& p) { last = p; });
  const auto srv = call({0.25f, 1.75f}, {3.75f, 2.6f});
  ASSERT_TRUE(srv.response.success);
  for (int i = 0; i < 100 && (!last || last->poses.size() * 2 != srv.response.goals.size()); ++i) ros::Duration(0.05).sleep();
  ASSERT_TRUE(last);
  EXPECT_EQ(last->poses.size() * 2, srv.response.goals.size());
  EXPECT_EQ(last->header.frame_id, "map");
  EXPECT_FLOAT_EQ(last->poses.back().pose.position.x, 3.75f);
}

TEST(PlannerNode, RefusesBadRequestsWithAMessage) {
  auto expectRefused = [](const gcp_msgs::PlanPath& srv, const std::string& part) {
    EXPECT_FALSE(srv.response.success);
    EXPECT_NE(srv.response.message.find(part), std::string::npos) << srv.response.message;
  };
  expectRefused(call({0.25f, 1.75f}, {1.25f, 2.75f}), "inside a wall");
  expectRefused(call({0.25f, 1.75f}, {9.f, 1.75f}), "outside the map");
  expectRefused(call({0.25f, 1.75f, 0.f}, {3.75f, 2.6f}), "need 2 values each");
  expectRefused(call({std::nanf(""), 1.75f}, {3.75f, 2.6f}), "not finite");
}

TEST(PlannerNode, BatchedNextGoalsMatchSinglePlans) {
  gcp_msgs::NextGoals srv;
  srv.request.goal_dim = 2;
  srv.request.achieved_goals = {0.25f, 1.75f, 1.70f, 1.75f, 4.0f, 1.75f};
  srv.request.final_goals = {3.75f, 2.6f, 1.75f, 0.9f, 5.25f, 1.75f};
  ASSERT_TRUE(ros::service::call("next_goals", srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  ASSERT_EQ(srv.response.first_goals.size(), 6u);
  for (int i = 0; i < 3; ++i) {
    const auto single = call({srv.request.achieved_goals[2 * i], srv.request.achieved_goals[2 * i + 1]},
                             {srv.request.final_goals[2 * i], srv.request.final_goals[2 * i + 1]});
    EXPECT_FLOAT_EQ(srv.response.first_goals[2 * i], single.response.goals[0]);
    EXPECT_FLOAT_EQ(srv.response.first_goals[2 * i + 1], single.response.goals[1]);
  }
  srv.request.final_goals.pop_back();
  ASSERT_TRUE(ros::service::call("next_goals", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("as many final goals"), std::string::npos) << srv.response.message;
  srv.request.final_goals = {3.75f, 2.6f, 1.75f, 0.9f, 1.25f, 2.75f};  // the last goal is in a wall
  ASSERT_TRUE(ros::service::call("next_goals", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("inside a wall"), std::string::npos) << srv.response.message;
}
