// stop.test: agent_node and sim_node get SIGINT at once in the middle of a run, as roslaunch's Ctrl-C gives them.
// The agent must stop by itself within seconds (roslaunch sends SIGTERM after 15 s, then SIGKILL) with resume.bin
// written and the stop recorded in meta.yaml; the run then resumes from there to its end.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include "gcp_core/train/trainer.h"
#include "gcp_core/util/files.h"
#include "gcp_core/util/yaml_util.h"
#include "graph_watch.h"

namespace fs = std::filesystem;

TEST(StopRos, SigintToTheAgentAndItsSimulatorStopsTheRunWhereItResumes) {
  ros::NodeHandle nh;
  gcp::test::GraphWatch watch(nh);
  std::string out;
  ASSERT_TRUE(ros::param::get("~out", out));
  ASSERT_TRUE(gcp::test::waitStep(watch, 2500, 180)) << "the agent did not train past step 2500";
  const long agent = gcp::test::nodePid("agent_node", "agent"), sim = gcp::test::nodePid("sim_node", "sim");
  ASSERT_GT(agent, 0);
  ASSERT_GT(sim, 0);
  const auto signalled = std::chrono::steady_clock::now();
  ASSERT_EQ(kill(static_cast<pid_t>(sim), SIGINT), 0);
  ASSERT_EQ(kill(static_cast<pid_t>(agent), SIGINT), 0);
  double took = 0;
  while (gcp::test::running(agent) && took < 30) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    took = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  }
  RecordProperty("agent_exit_seconds", std::to_string(took));  // in the result XML
  EXPECT_LT(took, 10.0) << "agent_node did not stop by itself in time: roslaunch would have killed it";

  const YAML::Node meta = gcp::core::loadYamlFile(out + "/meta.yaml");
  const YAML::Node last = meta["sessions"][meta["sessions"].size() - 1];
  ASSERT_TRUE(last["stopped"]) << gcp::core::readFile(out + "/meta.yaml");
  const std::string stopped = last["stopped"].as<std::string>();
  ASSERT_EQ(stopped.rfind("signal 2 at step ", 0), 0u) << stopped;
  const long at = std::stol(stopped.substr(17));
  EXPECT_GE(at, 2500);
  EXPECT_LT(at, 6000);
  EXPECT_TRUE(fs::exists(out + "/resume.bin"));

  // finished here, as gcp_train --resume finishes it
  gcp::core::RunOptions resume;
  resume.resume = true;
  std::ostringstream log;
  EXPECT_TRUE(
      gcp::core::Trainer(gcp::core::TrainConfig::fromYaml(gcp::core::loadYamlFile(out + "/config.yaml"))).run(out, log, resume))
      << log.str();
  EXPECT_NE(log.str().find("resuming " + out + " at step " + std::to_string(at)), std::string::npos) << log.str();
  std::istringstream evals(gcp::core::readFile(out + "/eval.csv"));
  std::string line;
  std::getline(evals, line);  // header
  std::vector<long> steps;
  while (std::getline(evals, line)) steps.push_back(std::stol(line));
  EXPECT_EQ(steps, (std::vector<long>{0, 1000, 2000, 3000, 4000, 5000, 6000}));  // each evaluation once, none lost
}
