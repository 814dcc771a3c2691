// agent_node executing a checkpoint trained by gcp_train, through sim_node and planner_node: it reaches
// the Dubins evaluation goals, and every goal switch it publishes happens at a step whose state lies
// within the goal radius of the previous bg.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "gcp_core/env/registry.h"
#include "gcp_core/util/files.h"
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

TEST(Execute, WritesTheResultsCsvGcpEvalWritesForTheSameRunAndCases) {
  ros::NodeHandle nh;
  test::GraphWatch watch(nh);
  ASSERT_TRUE(watch.waitDone(150)) << "agent_node published no final status within 150 s";
  const char* run = std::getenv("GCP_TEST_RUN");
  ASSERT_NE(run, nullptr) << "GCP_TEST_RUN (the executed run folder) is not set";
  const char* env_out = std::getenv("GCP_TEST_EXEC_OUT");
  const std::string ros_out = env_out != nullptr ? env_out : "/tmp/gcp_test_execute";
  const std::string ref = ros_out + "_gcp_eval";
  const std::string cmd = std::string(GCP_EVAL) + " --run " + run + " --deterministic --out " + ref + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (int i = 0; i < 50 && gcp::core::readFile(ros_out + "/results.csv").empty(); ++i) ros::WallDuration(0.1).sleep();  // written after the status
  const std::string ros = gcp::core::readFile(ros_out + "/results.csv"), eval = gcp::core::readFile(ref + "/results.csv");
  EXPECT_EQ(std::count(eval.begin(), eval.end(), '\n'), 6) << eval;  // header + the five Dubins cases, once each
  EXPECT_EQ(ros, eval) << "agent_node's results.csv differs from gcp_eval's";
}
