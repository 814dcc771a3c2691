// resume.test: train.launch's agent_node is killed with SIGKILL at a random step after its first resume state and
// restarted (respawn:=true resume:=auto); the run it finishes must be gcp_train's uninterrupted run of the same seed
// and config, byte for byte: config, evaluations, every stored transition, train.csv less its wall-clock column, and
// the final networks.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "gcp_core/train/trainer.h"
#include "gcp_core/util/yaml_util.h"
#include "gcp_core/util/files.h"
#include "graph_watch.h"

namespace fs = std::filesystem;

TEST(ResumeRos, AKilledAgentResumesIntoTheUninterruptedRun) {
  ros::NodeHandle nh;
  gcp::test::GraphWatch watch(nh);
  std::string out;
  ASSERT_TRUE(ros::param::get("~out", out));
  // after the first resume state (the first episode end after the evaluation at 1000) and before the end
  std::random_device entropy;
  const std::uint64_t kill_at = std::uniform_int_distribution<std::uint64_t>(1500, 4500)(entropy);
  std::cout << "[resume_ros] killing agent_node after step " << kill_at << std::endl;
  ASSERT_TRUE(gcp::test::waitStep(watch, kill_at, 180)) << "the agent did not train past step " << kill_at;
  gcp::test::killNode("agent_node", "agent");
  ASSERT_TRUE(watch.waitDone(300)) << "the respawned agent did not finish";
  ASSERT_EQ(watch.status()->steps, 6000u);

  // resume.test's agent parameters, as config.yaml overrides
  YAML::Node over = gcp::core::loadYamlFile(GCP_TEST_DIR "/resume_params.yaml");
  over["seed"] = 5;
  over["steps"] = 6000;
  over["random_steps"] = 500;
  over["eval_every"] = 1000;
  const fs::path ref = out + "_gcp_train";
  fs::remove_all(ref);
  std::ostringstream log;
  gcp::core::RunOptions opt;
  opt.transitions = true;
  gcp::core::Trainer(gcp::core::TrainConfig::resolve("dubins_hallway", "gcp2", over)).run(ref.string(), log, opt);
  for (const char* f : {"config.yaml", "eval.csv", "transitions.csv", "checkpoint.bin", "best.bin"}) {
    const std::string a = gcp::core::comparable(fs::path(out) / f), b = gcp::core::comparable(ref / f);
    EXPECT_FALSE(a.empty()) << out << "/" << f;
    EXPECT_TRUE(a == b) << f << " differs between the resumed ROS run " << out << " and gcp_train's " << ref;
  }
  EXPECT_EQ(gcp::core::comparable(fs::path(out) / "train.csv"), gcp::core::comparable(ref / "train.csv"));
}
