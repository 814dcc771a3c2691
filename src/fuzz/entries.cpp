#include "entries.h"

#include <yaml-cpp/yaml.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "gcp_core/agent/policy.h"
#include "gcp_core/env/registry.h"
#include "gcp_core/train/evaluator.h"
#include "gcp_core/train/run_folder.h"
#include "gcp_core/train/train_config.h"
#include "gcp_core/util/state_file.h"

namespace gcp::fuzz {
namespace {
using core::UsageError;

const char* const kEnvs[] = {"dubins_hallway", "snake_maze5", "gc_cartpole"};

/// YAML text as a tool gets it from loadYamlFile: a parse error is the loader's UsageError, not the fuzzer's find.
bool parse(const std::string& text, YAML::Node& out) {
  try {
    out = YAML::Load(text);
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

/// A file the loaders can open, private to this process.
std::string scratchPath() {
  static const std::string path = "/tmp/gcp_fuzz_" + std::to_string(::getpid()) + ".bin";
  return path;
}

/// The small learner the checkpoints are loaded into, with a valid checkpoint of it (whose header the wrapped mode
/// reuses).
struct Learner {
  std::unique_ptr<core::Env> env = core::makeEnv(core::loadEnvConfig("dubins_hallway"));
  core::TrainConfig config = [] {
    YAML::Node over;
    over["sac"]["hidden"] = std::vector<int>{8};
    return core::TrainConfig::resolve("dubins_hallway", "gcp2", over);
  }();
  core::Rng rng{1};
  core::Policy policy{core::AgentSpec::parse("gcp2"), *env, core::makePlanner(config.env_config, *env), true, config.sac, rng};
  std::string header;
  Learner() {
    core::saveCheckpoint(scratchPath(), policy.sac(), {5, "dubins_hallway", "gcp2"});
    std::ifstream in(scratchPath(), std::ios::binary);
    header.resize(32);  // magic, kind, version, reserved, payload size
    in.read(header.data(), 32);
  }
};
}  // namespace

void envYaml(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::string env = kEnvs[data[0] % 3];
  const bool whole = (data[0] / 3) % 2 == 1;
  YAML::Node given;
  if (!parse(std::string(reinterpret_cast<const char*>(data) + 1, size - 1), given)) return;
  try {
    YAML::Node config;
    if (whole) {
      config = given;
    } else {
      YAML::Node over;
      over["env_config"] = given;
      config = core::TrainConfig::resolve(env, "gcp2", over).env_config;
    }
    const auto e = core::makeEnv(config);
    if (e->gridMap() != nullptr) core::makePlanner(config, *e);
  } catch (const UsageError&) {
  }
}

void caseFile(const std::uint8_t* data, std::size_t size) {
  static const auto env = core::makeEnv(core::loadEnvConfig("dubins_hallway"));
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    core::readCases(in, "fuzz.csv", *env);
  } catch (const UsageError&) {
  }
}

void checkpoint(const std::uint8_t* data, std::size_t size) {
  static Learner learner;
  if (size == 0) return;
  std::string file;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 0) {
    file = rest;
  } else {
    file = learner.header;
    const std::uint64_t n = rest.size();
    std::memcpy(file.data() + 24, &n, 8);
    const std::uint64_t sum = core::stateChecksum(rest.data(), rest.size(), core::stateChecksum(file.data(), file.size()));
    file += rest;
    file.append(reinterpret_cast<const char*>(&sum), 8);
  }
  std::ofstream(scratchPath(), std::ios::binary | std::ios::trunc) << file;
  try {
    core::loadCheckpoint(scratchPath(), learner.policy.sac());
  } catch (const UsageError&) {
  }
}

}  // namespace gcp::fuzz
