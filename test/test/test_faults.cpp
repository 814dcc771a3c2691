// Faults in the ROS graph during training (faults.test): sim_node, planner_node and agent_node are each killed with
// SIGKILL at a point of the run and respawned by roslaunch; the agent notices, waits, drops the partial episode or
// resumes from its resume.bin, and the run ends with its whole budget evaluated.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>

#include "graph_watch.h"

namespace fs = std::filesystem;

namespace {
std::string lastLine(const fs::path& p) {
  std::ifstream in(p);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}
}  // namespace

TEST(Faults, KilledSimPlannerAndAgentAreSurvivedAndTheRunFinishesItsBudget) {
  ros::NodeHandle nh;
  gcp::test::GraphWatch watch(nh);
  std::mutex m;
  std::string said;  // what agent_node logged (its stdout is lost with the process; /rosout keeps it)
  const ros::Subscriber rosout = nh.subscribe<rosgraph_msgs::Log>("/rosout", 1000, [&](const rosgraph_msgs::LogConstPtr& l) {
    std::lock_guard<std::mutex> g(m);
    if (l->name == "/agent") said += l->msg + "\n";
  });
  std::string out;
  int steps = 0;
  ASSERT_TRUE(ros::param::get("~out", out));
  ASSERT_TRUE(ros::param::get("~steps", steps));
  // statuses come at 1 Hz, which is hundreds of steps here: the kills are thousands of steps apart
  ASSERT_TRUE(gcp::test::waitStep(watch, 1000, 120)) << "the agent did not train past step 1000";
  gcp::test::killNode("sim_node", "sim");
  ASSERT_TRUE(gcp::test::waitStep(watch, 4000, 120)) << "no progress to step 4000 after sim_node was killed and respawned";
  gcp::test::killNode("planner_node", "planner");
  ASSERT_TRUE(gcp::test::waitStep(watch, 7000, 120)) << "no progress to step 7000 after planner_node was killed and respawned";
  gcp::test::killNode("agent_node", "agent");  // after several evaluations, so a resume state exists
  ASSERT_TRUE(watch.waitDone(300)) << "the respawned agent did not finish";
  EXPECT_EQ(watch.status()->steps, static_cast<std::uint64_t>(steps));
  ros::WallDuration(1.0).sleep();  // the last /rosout messages
  {
    std::lock_guard<std::mutex> g(m);
    EXPECT_NE(said.find("sim_node sent no state for episode"), std::string::npos) << said;
    EXPECT_NE(said.find("the episode in progress is dropped"), std::string::npos) << said;
    EXPECT_NE(said.find("resuming " + out + " at step "), std::string::npos) << said;
  }
  EXPECT_EQ(lastLine(fs::path(out) / "eval.csv").rfind(std::to_string(steps) + ",", 0), 0u) << lastLine(fs::path(out) / "eval.csv");
}
