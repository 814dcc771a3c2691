// agent_node executing a checkpoint trained by gcp_train, through sim_node and planner_node: it reaches
// the Dubins evaluation goals, and every goal switch it publishes happens at a step whose state lies
// within the goal radius of the previous bg.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "gcp_core/env/registry.h"
#include "graph_watch.h"

using namespace gcp;

TEST(Execute, ReachesTheEvaluationGoalsAndSwitchesOnlyAtReachedGoals) {
  ros::NodeHandle nh;
  test::GraphWatch watch(nh);
  ASSERT_TRUE(watch.waitDone(150)) << "agent_node published no final status within 150 s";
  EXPECT_GE(watch.status()->success_rate, 0.95f);
  EXPECT_GT(watch.switches(), 5u);
  watch.expectSwitchesAtReachedGoals(*core::makeEnv(core::loadEnvConfig("dubins_hallway")));
}
