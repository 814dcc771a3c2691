#pragma once
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gcp_core/agent/agent_spec.h"
#include "gcp_core/sac/sac_config.h"

namespace gcp::core {

struct TrainConfig;

/// One hyper-parameter, declared once: its config.yaml key ("steps", "sac.gamma", "her.mode"), a one-line doc, how
/// it is read into a TrainConfig (its check included: UsageError naming the key) and written back. config.yaml,
/// the environment YAMLs' train and sac sections, gcp_train's flags and agent_node's rosparams all go through it.
struct TrainParam {
  std::string key, doc;
  std::function<void(TrainConfig&, const YAML::Node&)> read;
  std::function<YAML::Node(const TrainConfig&)> write;
  /// The command-line flag: the key with '.' and '_' as '-' (--random-steps, --sac-gamma, --her-mode).
  std::string flag() const;
  /// The private rosparam: the key with '.' as '/' (~sac/gamma), as <rosparam command="load"> nests a map.
  std::string rosparam() const;
};
/// Every hyper-parameter of a run, in config.yaml's order.
const std::vector<TrainParam>& trainParams();
/// Put `value` at a dotted key of a map, of any depth ("sac.gamma" -> n["sac"]["gamma"]; env_config.planner.join).
void setAt(YAML::Node& n, const std::string& key, const YAML::Node& value);

/// Everything one training run depends on; written out fully resolved as config.yaml.
struct TrainConfig {
  std::string env = "dubins_hallway";  ///< environment name (a YAML under config/envs)
  std::string agent = "gcp2";          ///< sac_her, sac_her_seq, gcp_final, gcp<N>, and GCP names + _no_bg_her / _no_fg_her
  std::uint64_t seed = 0;
  long steps = 100000;           ///< environment steps
  long random_steps = 5000;      ///< uniform random actions first; gradient updates start after them
  long eval_every = 5000;        ///< evaluation period in environment steps
  int eval_episodes = 10;        ///< episodes per evaluation case (1 where policy and environment are deterministic)
  long buffer_capacity = 1000000;
  int updates_per_step = 1;
  int threads = 1;               ///< Eigen threads for the network maths
  double progress_seconds = 10;  ///< period of the progress line
  /// Absolute-goal environments also feed the networks bg - ag and fg - ag beside (s, bg, fg) (ours; false: the
  /// paper's input). Relative-goal environments see only the offsets either way.
  bool goal_deltas = true;
  /// Draw a training start again while the plan's first goal lies behind the agent (Env::goalAhead false: a Dubins
  /// car facing away from it in a corridor), a task it cannot do; a third of Dubins' random starts are such (issue
  /// 10, section 14). Ours: the paper samples starts and goals uniformly in the maze. Config key
  /// `redraw_behind_starts`.
  bool redraw_behind_starts = false;
  HerConfig her;
  SacConfig sac;
  YAML::Node env_config;  ///< the environment's YAML, embedded so a run folder is self-contained

  /// Defaults from the environment YAML (sections sac and train; sac_her_gamma for sac_her), then `overrides`
  /// (a map with the same keys as config.yaml; its env_config map changes keys of the environment's YAML, for
  /// example env_config: {planner: {join: nodes}}). Throws UsageError on unknown keys or bad values.
  static TrainConfig resolve(const std::string& env, const std::string& agent, const YAML::Node& overrides);
  /// Read a config.yaml written by toYaml().
  static TrainConfig fromYaml(const YAML::Node& node);
  YAML::Node toYaml() const;
};

/// The environment YAML that a simulator or planner serving a run builds (sim_node, planner_node): the env_config
/// of `run`'s config.yaml when `run` is given (what the agent trained or executes on, overrides included; `env`,
/// when also given, must be its name); else `env`'s YAML with the env_config of the overrides file `config_file`
/// (gcp_train --config's file; empty: none). Throws UsageError naming what is wrong.
YAML::Node environmentOf(const std::string& env, const std::string& config_file, const std::string& run);

}  // namespace gcp::core
