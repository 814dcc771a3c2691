// agent_node executing a checkpoint trained by gcp_train, through sim_node and planner_node: it reaches
// the Dubins evaluation goals, and every goal switch it publishes happens at a step whose state lies
// within the goal radius of the previous bg. execute.test runs it in lock-step, execute_realtime.test with sim_node
// stepping on its own clock at the environment's step time (~speed): the outcomes are the same, and the run takes
// at least the simulated time it covers.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "gcp_core/env/registry.h"
#include "gcp_core/util/files.h"
#include "graph_watch.h"

using namespace gcp;

TEST(Execute, ReachesTheEvaluationGoalsAndSwitchesOnlyAtReachedGoals) {
  ros::NodeHandle nh, pnh("~");
  test::GraphWatch watch(nh);
  ASSERT_TRUE(watch.waitDone(150)) << "agent_node published no final status within 150 s";
  EXPECT_GE(watch.status()->success_rate, 0.95f);
  EXPECT_GT(watch.switches(), 5u);
  const auto env = core::makeEnv(core::loadEnvConfig("dubins_hallway"));
  watch.expectSwitchesAtReachedGoals(*env);
  const double speed = pnh.param("realtime_speed", 0.0);  // 0: lock-step
  if (speed > 0) {  // real time: the states came at the environment's pace, steps x dt / speed in all
    const double paced = static_cast<double>(watch.stepStates()) * env->stepSeconds() / speed;
    std::printf("real time at speed %.2f: %zu steps, %.1f s expected, %.1f s from first state to last\n", speed,
                watch.stepStates(), paced, watch.stateSpan());
    EXPECT_GE(watch.stateSpan(), 0.9 * paced) << "a real-time run faster than real time";
  }
}

TEST(Execute, WritesTheResultsCsvGcpEvalWritesForTheSameRunAndCases) {
  ros::NodeHandle nh, pnh("~");
  test::GraphWatch watch(nh);
  ASSERT_TRUE(watch.waitDone(150)) << "agent_node published no final status within 150 s";
  const char* run = std::getenv("GCP_TEST_RUN");
  ASSERT_NE(run, nullptr) << "GCP_TEST_RUN (the executed run folder) is not set";
  std::string ros_out;
  ASSERT_TRUE(pnh.getParam("out", ros_out)) << "the test node needs ~out (agent_node's out folder)";
  const std::string ref = ros_out + "_gcp_eval";
  const std::string cmd = std::string(GCP_EVAL) + " --run " + run + " --deterministic --out " + ref + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  // agent_node writes each episode's row as it ends, all of them before its final status
  const std::string ros = gcp::core::readFile(ros_out + "/results.csv"), eval = gcp::core::readFile(ref + "/results.csv");
  EXPECT_EQ(std::count(eval.begin(), eval.end(), '\n'), 6) << eval;  // header + the five Dubins cases, once each
  // real time: each step had its action before the next tick, so success, steps and switches are lock-step's
  EXPECT_EQ(ros, eval) << "agent_node's results.csv differs from gcp_eval's";
}
