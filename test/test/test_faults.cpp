// Faults in the ROS graph during training (faults.test): sim_node, planner_node and agent_node are each killed with
// SIGKILL at a point of the run and respawned by roslaunch; the agent notices, waits, drops the partial episode or
// resumes from its resume.bin, and the run ends with its whole budget evaluated.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <signal.h>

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

/// SIGKILL sim_node while a training episode is in progress, so that the agent is left waiting for a state that never
/// comes. Killed between episodes, the agent would wait in its reset call instead and lose nothing: sim_node is first
/// stopped (SIGSTOP), what it sent is let arrive, and it is killed only if its last state left the episode going;
/// otherwise it goes on (SIGCONT) and the next try comes a moment later. False if no try found an episode going.
bool killSimMidEpisode(gcp::test::GraphWatch& watch) {
  const long pid = gcp::test::nodePid("sim_node", "sim");
  if (pid <= 0) return false;
  for (int tries = 0; tries < 100; ++tries) {
    if (::kill(static_cast<pid_t>(pid), SIGSTOP) != 0) return false;
    ros::WallDuration(0.3).sleep();  // the states already sent (the agent's state_timeout is 3 s)
    const auto s = watch.latest();
    if (s && s->step > 0 && !s->terminal && !s->truncated) return ::kill(static_cast<pid_t>(pid), SIGKILL) == 0;
    ::kill(static_cast<pid_t>(pid), SIGCONT);
    ros::WallDuration(0.1).sleep();
  }
  return false;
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
  ASSERT_TRUE(killSimMidEpisode(watch)) << "sim_node was never seen in the middle of an episode";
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
