// train.launch for a short budget: agent_node trains through sim_node and planner_node, publishes goal
// switches only at reached goals and a status at 1 Hz, writes the run folder that gcp_train writes for the
// same seed and config byte for byte (transitions, evaluations, checkpoint), and the rosbag recorded
// meanwhile holds as many goal_switch messages as the agent reports.
#include <gcp_msgs/Action.h>
#include <gcp_msgs/GoalSwitch.h>
#include <gcp_msgs/TrainingStatus.h>
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <xmlrpcpp/XmlRpc.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gcp_core/env/registry.h"
#include "gcp_core/train/trainer.h"
#include "gcp_core/util/files.h"
#include "gcp_core/util/yaml_util.h"
#include "graph_watch.h"
#include "reference_run.h"

using namespace gcp;
namespace fs = std::filesystem;

namespace {
std::string param(const std::string& name) {
  std::string v;
  if (!ros::param::get("~" + name, v)) ADD_FAILURE() << "train.test sets no string ~" << name;
  return v;
}
long number(const std::string& name) {
  int v = 0;
  if (!ros::param::get("~" + name, v)) ADD_FAILURE() << "train.test sets no integer ~" << name;
  return v;
}

/// Ask a node to shut down over its XML-RPC API (what `rosnode kill` does); rosbag record then closes its bag.
bool shutdownNode(const std::string& name) {
  XmlRpc::XmlRpcValue args, result, uri;
  args[0] = ros::this_node::getName();
  args[1] = name;
  if (!ros::master::execute("lookupNode", args, result, uri, true)) return false;
  std::string host;
  std::uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(uri), host, port)) return false;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue sargs, sres;
  sargs[0] = ros::this_node::getName();
  sargs[1] = "train test: bag complete";
  return client.execute("shutdown", sargs, sres);
}

/// Messages on a topic, however the recorder spelt its name ("goal_switch" as given, or "/goal_switch").
int count(const rosbag::Bag& bag, const std::string& topic) {
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{topic, "/" + topic}));
  return static_cast<int>(view.size());
}
}  // namespace

TEST(Train, TheRosRunIsGcpTrainsRunAndItsBagHoldsEverySwitch) {
  ros::NodeHandle nh;
  test::GraphWatch watch(nh);
  const fs::path out = param("out"), bag_path = param("bag");
  const long steps = number("steps");
  ASSERT_TRUE(watch.waitDone(240)) << "agent_node published no final status within 240 s";
  const auto status = watch.status();
  EXPECT_EQ(status->steps, static_cast<std::uint64_t>(steps));
  EXPECT_GE(watch.runningReports(), 3) << "a status at 1 Hz while training";
  EXPECT_GT(watch.switches(), 5u);
  watch.expectSwitchesAtReachedGoals(*core::makeEnv(core::loadEnvConfig(param("env"))));

  // gcp_train's run for the same seed and config, in this process
  YAML::Node over;
  over["seed"] = number("seed");
  over["steps"] = steps;
  over["random_steps"] = number("random_steps");
  over["eval_every"] = number("eval_every");
  // what the agent got by <rosparam command="load">, as config.yaml overrides
  const YAML::Node loaded = core::loadYamlFile(param("params"));
  for (const auto& kv : loaded) over[kv.first.as<std::string>()] = YAML::Clone(kv.second);
  test::expectGcpTrainsRun(out, param("env"), param("agent"), over);
  const std::string tr = gcp::core::readFile(out / "transitions.csv");
  // one row per stored step: every step taken but the repeats of a stuck car's step (Dubins' absorbing_once)
  const long rows = static_cast<long>(std::count(tr.begin(), tr.end(), '\n')) - 1;
  EXPECT_LT(rows, steps);
  EXPECT_GT(rows, steps / 10);

  // the recorder closes its bag on shutdown
  ASSERT_TRUE(shutdownNode("/record")) << "could not reach the rosbag recorder";
  for (int i = 0; i < 100 && !(fs::exists(bag_path) && !fs::exists(bag_path.string() + ".active")); ++i) ros::WallDuration(0.1).sleep();
  ASSERT_TRUE(fs::exists(bag_path)) << bag_path << " was not closed within 10 s";
  rosbag::Bag bag(bag_path.string(), rosbag::bagmode::Read);
  EXPECT_EQ(count(bag, "goal_switch"), static_cast<int>(status->goal_switches));
  EXPECT_EQ(count(bag, "action"), steps);
  rosbag::View switches(bag, rosbag::TopicQuery(std::vector<std::string>{"goal_switch", "/goal_switch"}));
  for (const rosbag::MessageInstance& mi : switches) {
    const auto g = mi.instantiate<gcp_msgs::GoalSwitch>();
    ASSERT_TRUE(g);
    EXPECT_EQ(g->reason, "reached");
    EXPECT_EQ(g->previous_bg.size(), 2u);
  }
  // all that rviz needs to show the run again (rosbag play --clock BAG): the clock, the agent's frame, the map, the
  // plans, the goals and the status
  EXPECT_GE(count(bag, "clock"), steps) << "a tick per step (and per reset)";
  EXPECT_GE(count(bag, "tf"), steps);
  EXPECT_EQ(count(bag, "map"), 1) << "the latched OccupancyGrid, once";
  EXPECT_GE(count(bag, "markers"), 1);
  EXPECT_GT(count(bag, "plan"), 5) << "planner:=service publishes each plan";
  EXPECT_EQ(count(bag, "goal_markers"), static_cast<int>(status->goal_switches));
  EXPECT_GE(count(bag, "status"), 3);
  // one clock: under /use_sim_time every stamp and the bag's own times are simulated seconds (a few hundred for 3000
  // Dubins steps), not wall time (1.8e9 s)
  rosbag::View all(bag);
  EXPECT_GT(all.getBeginTime().toSec(), 0.0);
  EXPECT_LT(all.getEndTime().toSec(), 1e5);
  rosbag::View st(bag, rosbag::TopicQuery(std::vector<std::string>{"status", "/status"}));
  for (const rosbag::MessageInstance& mi : st) EXPECT_LT(mi.instantiate<gcp_msgs::TrainingStatus>()->header.stamp.toSec(), 1e5);
}
