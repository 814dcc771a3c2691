// gcp_train's run for the settings of a ROS run, made in the test's own process, and the files both must share.
#pragma once
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "gcp_core/train/trainer.h"
#include "gcp_core/util/files.h"

namespace gcp::test {

/// Train gcp_train's run of `env`, `agent` and the config.yaml overrides `over` into OUT_gcp_train, and expect its
/// config.yaml, transitions.csv, eval.csv (less its wall_time) and checkpoint.bin to be the ROS run's in `out`, byte
/// for byte.
inline void expectGcpTrainsRun(const std::filesystem::path& out, const std::string& env, const std::string& agent, const YAML::Node& over) {
  const std::filesystem::path ref = std::filesystem::path(out.string() + "_gcp_train");
  std::filesystem::remove_all(ref);
  std::ostringstream log;
  core::RunOptions opt;
  opt.transitions = true;
  core::Trainer(core::TrainConfig::resolve(env, agent, over)).run(ref.string(), log, opt);
  for (const char* f : {"config.yaml", "transitions.csv", "eval.csv", "checkpoint.bin"}) {
    const std::string a = core::comparable(out / f), b = core::comparable(ref / f);
    EXPECT_FALSE(a.empty()) << out / f;
    EXPECT_TRUE(a == b) << f << " differs between the ROS run " << out << " and gcp_train's " << ref;
  }
}

}  // namespace gcp::test
