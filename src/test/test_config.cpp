// Run configuration: environment defaults, overrides, unknown keys and names refused with a message,
// and config.yaml round-trips.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "gcp_core/env/registry.h"
#include "gcp_core/train/train_config.h"
#include "gcp_core/util/strict_param.h"

using namespace gcp::core;

namespace {
std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(TrainConfig, TakesThePaperDefaultsFromTheEnvironment) {
  const TrainConfig c = TrainConfig::resolve("dubins_hallway", "gcp2", YAML::Node(YAML::NodeType::Map));
  EXPECT_EQ(c.sac.hidden, (std::vector<int>{256, 256}));
  EXPECT_FLOAT_EQ(c.sac.gamma, 0.98f);
  EXPECT_FLOAT_EQ(c.sac.actor_lr, 3e-4f);
  EXPECT_FLOAT_EQ(c.sac.alpha_lr, 5e-3f);
  EXPECT_EQ(c.sac.batch_size, 256);
  EXPECT_EQ(c.random_steps, 5000);
  EXPECT_EQ(c.eval_every, 5000);
  EXPECT_FLOAT_EQ(c.her.relabel_prob, 0.8f);
  EXPECT_EQ(c.her.mode(), "both");
}

TEST(TrainConfig, OverridesAndRoundTrip) {
  YAML::Node over;
  over["seed"] = 7;
  over["steps"] = 1234;
  over["sac"]["hidden"] = std::vector<int>{32};
  over["her"]["mode"] = "fg_only";
  const TrainConfig c = TrainConfig::resolve("dubins_hallway", "gcp_final", over);
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.steps, 1234);
  EXPECT_EQ(c.sac.hidden, (std::vector<int>{32}));
  EXPECT_FLOAT_EQ(c.sac.gamma, 0.98f);  // untouched keys keep the environment's value
  EXPECT_FALSE(c.her.relabel_bg);
  const TrainConfig back = TrainConfig::fromYaml(YAML::Load(YAML::Dump(c.toYaml())));
  EXPECT_EQ(YAML::Dump(back.toYaml()), YAML::Dump(c.toYaml()));
}

TEST(TrainConfig, RefusesBadInputWithAMessage) {
  EXPECT_NE(messageOf([] { TrainConfig::resolve("maze9", "gcp2", YAML::Node()); }).find("unknown environment 'maze9'; available: dubins_hallway"),
            std::string::npos);
  EXPECT_NE(messageOf([] { TrainConfig::resolve("dubins_hallway", "dqn", YAML::Node()); }).find("unknown agent 'dqn'"), std::string::npos);
  YAML::Node typo;
  typo["sac"]["gama"] = 0.9;
  EXPECT_EQ(messageOf([&] { TrainConfig::resolve("dubins_hallway", "gcp2", typo); }), "unknown key config.sac.gama");
  YAML::Node bad;
  bad["sac"]["gamma"] = 1.5;
  EXPECT_EQ(messageOf([&] { TrainConfig::resolve("dubins_hallway", "gcp2", bad); }), "sac.gamma must be in (0, 1)");
  YAML::Node type;
  type["steps"] = "many";
  EXPECT_EQ(messageOf([&] { TrainConfig::resolve("dubins_hallway", "gcp2", type); }), "config.steps has the wrong type: expected an integer, got 'many'");
  YAML::Node her;
  her["her"]["mode"] = "half";
  EXPECT_NE(messageOf([&] { TrainConfig::resolve("dubins_hallway", "gcp2", her); }).find("unknown her mode 'half'"), std::string::npos);
}

TEST(EnvRegistry, ListsTheShippedEnvironments) {
  const auto names = environmentNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "dubins_hallway"), names.end());
}

TEST(TrainConfig, EnvConfigOverridesChangeTheEnvironmentsYamlAndRefuseMisspeltKeys) {
  YAML::Node over = YAML::Load("env_config: {planner: {join: nodes}, max_episode_steps: 60}");
  const TrainConfig c = TrainConfig::resolve("dubins_hallway", "gcp2", over);
  EXPECT_EQ(c.env_config["planner"]["join"].as<std::string>(), "nodes");
  EXPECT_EQ(c.env_config["max_episode_steps"].as<int>(), 60);
  EXPECT_EQ(c.env_config["planner"]["goal_spacing"].as<double>(), 1.5);  // the rest of the map is kept
  EXPECT_EQ(TrainConfig::resolve("dubins_hallway", "gcp2", YAML::Node(YAML::NodeType::Map)).env_config["planner"]["join"].as<std::string>(),
            "edges");
  EXPECT_EQ(messageOf([] { TrainConfig::resolve("dubins_hallway", "gcp2", YAML::Load("env_config: {planer: {join: nodes}}")); }),
            "unknown key env_config.planer: the environment's YAML has no such key");
}

namespace {
/// A config.yaml from before the replay and target keys (her.sampling, goal_deltas, absorbing_*): C's without them.
TrainConfig legacyOf(const TrainConfig& c) {
  YAML::Node old = c.toYaml();
  old["her"].remove("sampling");
  old.remove("goal_deltas");
  old.remove("absorbing_terminal");
  old.remove("absorbing_once");
  old.remove("absorbing_weight");
  return TrainConfig::fromYaml(old);
}
}  // namespace

TEST(TrainConfig, ReplaySamplingAndGoalOffsetsRoundTripAndOldRunFoldersKeepWhatTheyUsed) {
  const TrainConfig c = TrainConfig::resolve("dubins_hallway", "gcp2", YAML::Load("{her: {sampling: episodes}, goal_deltas: false, absorbing_terminal: true}"));
  EXPECT_TRUE(c.her.episode_first);
  EXPECT_FALSE(c.goal_deltas);
  EXPECT_TRUE(c.her.absorbing_terminal);
  const TrainConfig back = TrainConfig::fromYaml(YAML::Load(YAML::Dump(c.toYaml())));
  EXPECT_TRUE(back.her.episode_first);
  EXPECT_FALSE(back.goal_deltas);
  EXPECT_TRUE(back.her.absorbing_terminal);
  const TrainConfig legacy = legacyOf(c);
  EXPECT_FALSE(legacy.her.episode_first);
  EXPECT_TRUE(legacy.goal_deltas);
  EXPECT_FALSE(legacy.her.absorbing_terminal);
  EXPECT_FALSE(legacy.her.absorbing_once);
  EXPECT_EQ(legacy.her.absorbing_weight, 1);
  EXPECT_NE(messageOf([] { TrainConfig::resolve("dubins_hallway", "gcp2", YAML::Load("{her: {sampling: steps}}")); }).find("her.sampling must be"),
            std::string::npos);
}

TEST(TrainConfig, DubinsStoresAStuckStepOnceEndingItsTargetAndWeightsItOnlyThen) {
  // Dubins stores a stuck step once and ends its target (issue 10); with the repeats left out the target must end
  // there, so turning absorbing_terminal off alone is refused, both off is the paper's targets
  const TrainConfig dubins = TrainConfig::resolve("dubins_hallway", "gcp2", YAML::Node());
  EXPECT_TRUE(dubins.her.absorbing_once);
  EXPECT_TRUE(dubins.her.absorbing_terminal);
  EXPECT_TRUE(TrainConfig::fromYaml(YAML::Load(YAML::Dump(dubins.toYaml()))).her.absorbing_once);
  EXPECT_NE(messageOf([] { TrainConfig::resolve("dubins_hallway", "gcp2", YAML::Load("{absorbing_terminal: false}")); })
                .find("absorbing_once needs absorbing_terminal: true"),
            std::string::npos);
  EXPECT_FALSE(TrainConfig::resolve("dubins_hallway", "gcp2", YAML::Load("{absorbing_terminal: false, absorbing_once: false}")).her.absorbing_once);
  EXPECT_FALSE(TrainConfig::resolve("snake_maze5", "gcp2", YAML::Node()).her.absorbing_once);
  // a crash's weight in sampling: 1 (uniform) by default and in config.yaml files from before the key; it needs
  // the crash stored once, and 0 is refused
  EXPECT_EQ(dubins.her.absorbing_weight, 1);
  EXPECT_EQ(TrainConfig::resolve("dubins_hallway", "gcp2", YAML::Load("{absorbing_weight: 4}")).her.absorbing_weight, 4);
  EXPECT_NE(messageOf([] {
              TrainConfig::resolve("dubins_hallway", "gcp2",
                                   YAML::Load("{absorbing_terminal: true, absorbing_once: false, absorbing_weight: 4}"));
            }).find("absorbing_weight 4 needs absorbing_once: true"),
            std::string::npos);
  EXPECT_NE(messageOf([] {
              TrainConfig::resolve("dubins_hallway", "gcp2", YAML::Load("{absorbing_weight: 0}"));
            }).find("absorbing_weight must be from 1"),
            std::string::npos);
}

TEST(TrainConfig, RedrawingStartsBehindTheFirstGoalIsDubinsDefaultOnly) {
  // Dubins' default (its YAML), off elsewhere and in config.yaml files from before the key;
  // src/config/ablations/uniform_starts.yaml turns it off
  const TrainConfig dubins = TrainConfig::resolve("dubins_hallway", "gcp2", YAML::Node());
  EXPECT_TRUE(dubins.redraw_behind_starts);
  EXPECT_FALSE(TrainConfig::resolve("snake_maze5", "gcp2", YAML::Node()).redraw_behind_starts);
  EXPECT_FALSE(TrainConfig::resolve("dubins_hallway", "gcp2",
                                    YAML::LoadFile(std::string(GCP_TEST_SOURCE_DIR) + "/../config/ablations/uniform_starts.yaml"))
                   .redraw_behind_starts);
  EXPECT_TRUE(TrainConfig::fromYaml(dubins.toYaml()).redraw_behind_starts);
  YAML::Node before = dubins.toYaml();
  before.remove("redraw_behind_starts");
  EXPECT_FALSE(TrainConfig::fromYaml(before).redraw_behind_starts);
}

TEST(TrainConfig, AConfigYamlWithoutAKeyEveryOneHasHadIsRefusedNamingIt) {
  // such a key is not filled in as a newer one is: a hand-edited run folder
  const YAML::Node full = TrainConfig::resolve("dubins_hallway", "gcp2", YAML::Node()).toYaml();
  YAML::Node edited = YAML::Clone(full);
  edited["sac"].remove("gamma");
  EXPECT_NE(messageOf([&] { TrainConfig::fromYaml(edited); }).find("config.yaml has no sac.gamma"), std::string::npos);
  edited = YAML::Clone(full);
  edited.remove("seed");
  EXPECT_NE(messageOf([&] { TrainConfig::fromYaml(edited); }).find("config.yaml has no seed"), std::string::npos);
}

TEST(Registry, TablesBuildEveryShippedEnvironmentAndTheLaunchDocsNameEveryPlanner) {
  std::set<std::string> env_types;
  for (const auto& e : envTypes()) {
    EXPECT_FALSE(e.doc.empty()) << e.name;
    env_types.insert(e.name);
  }
  for (const auto& name : environmentNames()) {
    const YAML::Node c = loadEnvConfig(name);
    const std::string type = c["type"] ? c["type"].as<std::string>() : name;
    EXPECT_TRUE(env_types.count(type)) << name << " names type " << type << ", which is not in envTypes()";
  }
  EXPECT_EQ(plannerNames(), "graph | line | ompl");
  // train.launch and execute.launch send the reader of ~planner_type to the list the table generates (gcp_train --help)
  // rather than keep a copy of it that a new planner would leave stale
  for (const char* launch : {"train.launch", "execute.launch"}) {
    std::ifstream in(std::string(GCP_TEST_SOURCE_DIR) + "/../../launch/" + launch);
    ASSERT_TRUE(in) << launch;
    std::string line, doc;
    while (std::getline(in, line))
      if (line.find("arg name=\"planner_type\"") != std::string::npos) doc = line;
    EXPECT_NE(doc.find("yaml: the environment YAML's planner; or the name of another planner (the list: rosrun gcp_agent gcp_train --help"),
              std::string::npos)
        << launch << ": " << doc;
    for (const auto& p : plannerTypes()) EXPECT_EQ(doc.find(p.name + ","), std::string::npos) << launch << " lists planner names itself: " << doc;
  }
  const YAML::Node dubins = loadEnvConfig("dubins_hallway");
  const auto env = makeEnv(dubins);
  for (const auto& p : plannerTypes()) {
    YAML::Node c = YAML::Clone(dubins);
    selectPlanner(c, p.name);
    EXPECT_EQ(makePlanner(c, *env)->goalDim(), 2) << p.name;
  }
}

namespace {
/// A parameter server of one parameter, typed as ROS's XML-RPC values are: getParam fails on another type.
struct OneParam {
  std::string name, text;
  bool is_int;
  bool hasParam(const std::string& n) const { return n == name; }
  bool getParam(const std::string& n, int& v) const {
    if (n != name || !is_int) return false;
    v = std::stoi(text);
    return true;
  }
  bool getParam(const std::string& n, std::string& v) const {
    if (n != name || is_int) return false;
    v = text;
    return true;
  }
};
}  // namespace

TEST(StrictParam, UnsetGivesTheDefaultSetGivesTheValueAndTheWrongTypeIsAnErrorNamingIt) {
  const OneParam seed{"seed", "abc", false};  // _seed:=abc
  EXPECT_EQ(strictParam(seed, "episodes", 3), 3);
  EXPECT_EQ(messageOf([&] { strictParam(seed, "seed", 0); }).rfind("~seed has the wrong type: expected an integer", 0), 0u);
  const OneParam good{"seed", "7", true};
  EXPECT_EQ(strictParam(good, "seed", 0), 7);
  EXPECT_NE(messageOf([&] { strictParam<std::string>(good, "seed", ""); }).find("expected a string"), std::string::npos);
}
