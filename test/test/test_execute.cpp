// agent_node executing a checkpoint trained by gcp_train, through sim_node and planner_node: it reaches
// the Dubins evaluation goals, and every goal switch it publishes happens at a step whose state lies
// within the goal radius of the previous bg.
#include <gcp_msgs/GoalSwitch.h>
#include <gcp_msgs/State.h>
#include <gcp_msgs/TrainingStatus.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <map>
#include <mutex>

#include "gcp_core/env/dubins_hallway.h"
#include "gcp_core/env/registry.h"

using namespace gcp;

TEST(Execute, ReachesTheEvaluationGoalsAndSwitchesOnlyAtReachedGoals) {
  ros::NodeHandle nh;
  std::mutex m;
  std::map<std::pair<std::uint32_t, std::uint32_t>, gcp_msgs::State> states;
  std::vector<gcp_msgs::GoalSwitch> switches;
  gcp_msgs::TrainingStatusConstPtr status;
  auto s1 = nh.subscribe<gcp_msgs::State>("state", 1000, [&](const gcp_msgs::StateConstPtr& s) {
    std::lock_guard<std::mutex> l(m);
    states[{s->episode, s->step}] = *s;
  });
  auto s2 = nh.subscribe<gcp_msgs::GoalSwitch>("goal_switch", 1000, [&](const gcp_msgs::GoalSwitchConstPtr& g) {
    std::lock_guard<std::mutex> l(m);
    switches.push_back(*g);
  });
  auto s3 = nh.subscribe<gcp_msgs::TrainingStatus>("status", 1, [&](const gcp_msgs::TrainingStatusConstPtr& s) {
    std::lock_guard<std::mutex> l(m);
    status = s;
  });
  for (int i = 0; i < 1500; ++i) {
    {
      std::lock_guard<std::mutex> l(m);
      if (status) break;
    }
    ros::WallDuration(0.1).sleep();
  }
  ros::WallDuration(0.5).sleep();  // the last messages in flight
  std::lock_guard<std::mutex> l(m);
  ASSERT_TRUE(status) << "agent_node published no status within 150 s";
  EXPECT_GE(status->success_rate, 0.95f);

  const core::DubinsHallway env(core::loadEnvConfig("dubins_hallway"));
  ASSERT_GT(switches.size(), 5u);
  EXPECT_EQ(status->goal_switches, switches.size());  // every switch the agent counted arrived
  for (const auto& g : switches) {
    const auto it = states.find({g.episode, g.step});
    ASSERT_NE(it, states.end()) << "switch at episode " << g.episode << " step " << g.step << " has no state";
    const auto& path = it->second.achieved_path;
    const core::Matrix p = Eigen::Map<const core::Matrix>(path.data(), 2, static_cast<Eigen::Index>(path.size()) / 2);
    EXPECT_TRUE(env.reached(p, Eigen::Map<const core::Vector>(g.previous_bg.data(), 2)))
        << "switch at episode " << g.episode << " step " << g.step << " without reaching the previous bg";
  }
}
