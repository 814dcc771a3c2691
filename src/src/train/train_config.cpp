#include "gcp_core/train/train_config.h"

#include <set>

#include "gcp_core/env/registry.h"
#include "gcp_core/util/types.h"
#include "gcp_core/util/yaml_util.h"

namespace gcp::core {
namespace {

const std::set<std::string> kTrainKeys{"env",       "agent",        "seed",          "steps",   "random_steps",
                                        "eval_every", "eval_episodes", "buffer_capacity", "updates_per_step",
                                        "threads",   "progress_seconds", "her",          "sac",
                                        "goal_deltas", "absorbing_terminal", "n_step"};
const std::set<std::string> kSacKeys{"hidden",   "gamma",      "actor_lr",    "critic_lr",   "alpha_lr", "tau",
                                      "batch_size", "init_alpha", "log_std_min", "log_std_max", "auto_alpha",
                                      "target_entropy_per_dim"};
const std::set<std::string> kHerKeys{"relabel_prob", "mode", "sampling", "clip_final"};

void checkKeys(const YAML::Node& n, const std::set<std::string>& keys, const std::string& where) {
  if (!n) return;
  if (!n.IsMap()) throw UsageError(where + " must be a map");
  for (const auto& kv : n) {
    const auto k = kv.first.as<std::string>();
    if (!keys.count(k)) throw UsageError("unknown key " + where + "." + k);
  }
}

/// Overlay the keys of src onto dst (one level, plus the nested maps sac and her).
void overlay(YAML::Node& dst, const YAML::Node& src) {
  if (!src) return;
  for (const auto& kv : src) {
    const auto k = kv.first.as<std::string>();
    if ((k == "sac" || k == "her") && kv.second.IsMap()) {
      YAML::Node sub = dst[k];
      for (const auto& s : kv.second) sub[s.first.as<std::string>()] = YAML::Clone(s.second);
    } else {
      dst[k] = YAML::Clone(kv.second);
    }
  }
}

/// Overlay `src` onto the environment YAML `dst`, map into map; every key must already be there, so that a
/// misspelt key is an error rather than a setting nobody reads.
void mergeEnv(YAML::Node dst, const YAML::Node& src, const std::string& where) {
  if (!src.IsMap()) throw UsageError(where + " must be a map");
  for (const auto& kv : src) {
    const auto k = kv.first.as<std::string>();
    if (!dst[k]) throw UsageError("unknown key " + where + "." + k + ": the environment's YAML has no such key");
    YAML::Node sub = dst[k];
    if (kv.second.IsMap() && sub.IsMap())
      mergeEnv(sub, kv.second, where + "." + k);
    else
      dst[k] = YAML::Clone(kv.second);
  }
}

template <typename T>
void read(const YAML::Node& n, const char* key, T& v, const std::string& where) {
  if (n[key]) v = as<T>(n[key], where + "." + key);
}

TrainConfig parse(const YAML::Node& n) {
  checkKeys(n, kTrainKeys, "config");
  checkKeys(n["sac"], kSacKeys, "config.sac");
  checkKeys(n["her"], kHerKeys, "config.her");
  TrainConfig c;
  read(n, "env", c.env, "config");
  read(n, "agent", c.agent, "config");
  AgentSpec::parse(c.agent);
  read(n, "seed", c.seed, "config");
  read(n, "steps", c.steps, "config");
  read(n, "random_steps", c.random_steps, "config");
  read(n, "eval_every", c.eval_every, "config");
  read(n, "eval_episodes", c.eval_episodes, "config");
  read(n, "buffer_capacity", c.buffer_capacity, "config");
  read(n, "updates_per_step", c.updates_per_step, "config");
  read(n, "threads", c.threads, "config");
  read(n, "progress_seconds", c.progress_seconds, "config");
  if (c.steps < 1) throw UsageError("steps must be >= 1");
  if (c.random_steps < 0) throw UsageError("random_steps must be >= 0");
  if (c.eval_every < 1) throw UsageError("eval_every must be >= 1");
  if (c.eval_episodes < 1) throw UsageError("eval_episodes must be >= 1");
  if (c.threads < 1) throw UsageError("threads must be >= 1");
  if (c.buffer_capacity < 1) throw UsageError("buffer_capacity must be >= 1");
  const YAML::Node s = n["sac"];
  if (s) {
    if (s["hidden"]) {
      c.sac.hidden = as<std::vector<int>>(s["hidden"], "config.sac.hidden");
      for (int h : c.sac.hidden)
        if (h < 1) throw UsageError("config.sac.hidden sizes must be >= 1");
    }
    read(s, "gamma", c.sac.gamma, "config.sac");
    read(s, "actor_lr", c.sac.actor_lr, "config.sac");
    read(s, "critic_lr", c.sac.critic_lr, "config.sac");
    read(s, "alpha_lr", c.sac.alpha_lr, "config.sac");
    read(s, "tau", c.sac.tau, "config.sac");
    read(s, "batch_size", c.sac.batch_size, "config.sac");
    read(s, "init_alpha", c.sac.init_alpha, "config.sac");
    read(s, "log_std_min", c.sac.log_std_min, "config.sac");
    read(s, "log_std_max", c.sac.log_std_max, "config.sac");
    read(s, "auto_alpha", c.sac.auto_alpha, "config.sac");
    read(s, "target_entropy_per_dim", c.sac.target_entropy_per_dim, "config.sac");
  }
  if (!(c.sac.gamma > 0 && c.sac.gamma < 1)) throw UsageError("sac.gamma must be in (0, 1)");
  if (c.sac.batch_size < 1) throw UsageError("sac.batch_size must be >= 1");
  read(n, "goal_deltas", c.goal_deltas, "config");
  float prob = 0.8f;
  std::string mode = "both", sampling = c.her.sampling();
  bool clip_final = c.her.clip_final, absorbing_terminal = c.her.absorbing_terminal;
  int n_step = c.her.n_step;
  read(n, "absorbing_terminal", absorbing_terminal, "config");
  read(n, "n_step", n_step, "config");
  if (n_step < 1 || n_step > 1000) throw UsageError("n_step must be from 1 (one-step targets, the paper's) to 1000, got " + std::to_string(n_step));
  if (n["her"]) {
    read(n["her"], "clip_final", clip_final, "config.her");
    read(n["her"], "relabel_prob", prob, "config.her");
    read(n["her"], "mode", mode, "config.her");
    read(n["her"], "sampling", sampling, "config.her");
  }
  c.her = HerConfig::parse(mode, prob);
  if (sampling != "transitions" && sampling != "episodes")
    throw UsageError("her.sampling must be 'transitions' (uniform over stored steps) or 'episodes' (an episode, then a step: "
                     "the paper's Alg. 2), got '" + sampling + "'");
  c.her.episode_first = sampling == "episodes";
  c.her.clip_final = clip_final;
  c.her.absorbing_terminal = absorbing_terminal;
  c.her.n_step = n_step;
  c.her.gamma = c.sac.gamma;
  return c;
}

}  // namespace

TrainConfig TrainConfig::resolve(const std::string& env, const std::string& agent, const YAML::Node& given) {
  YAML::Node env_config = loadEnvConfig(env);
  YAML::Node overrides = YAML::Clone(given);
  if (overrides && overrides.IsMap() && overrides["env_config"]) {  // settings of the environment itself
    mergeEnv(env_config, overrides["env_config"], "env_config");
    overrides.remove("env_config");
  }
  const AgentSpec spec = AgentSpec::parse(agent);
  YAML::Node n(YAML::NodeType::Map);
  n["env"] = env;
  n["agent"] = agent;
  const YAML::Node defaults = env_config["train"];
  checkKeys(defaults, kTrainKeys, env + ".train");
  overlay(n, defaults);
  if (env_config["sac"]) {
    checkKeys(env_config["sac"], kSacKeys, env + ".sac");
    YAML::Node wrap;
    wrap["sac"] = env_config["sac"];
    overlay(n, wrap);
  }
  if (spec.kind == AgentSpec::Kind::SacHer && env_config["sac_her_gamma"]) n["sac"]["gamma"] = YAML::Clone(env_config["sac_her_gamma"]);
  overlay(n, overrides);
  if (n["env"].as<std::string>() != env || n["agent"].as<std::string>() != agent)
    throw UsageError("env and agent are given by name, not in the overrides");
  TrainConfig c = parse(n);
  c.env_config = env_config;
  return c;
}

TrainConfig TrainConfig::fromYaml(const YAML::Node& node) {
  YAML::Node copy = YAML::Clone(node);
  const YAML::Node env_config = copy["env_config"];
  if (!env_config) throw UsageError("config.yaml has no env_config section");
  copy.remove("env_config");
  // run folders written before these keys existed used what they now select explicitly
  if (!copy["goal_deltas"]) copy["goal_deltas"] = true;
  if (!copy["absorbing_terminal"]) copy["absorbing_terminal"] = false;
  if (!copy["n_step"]) copy["n_step"] = 1;
  if (!copy["her"]["sampling"]) copy["her"]["sampling"] = "transitions";
  TrainConfig c = parse(copy);
  c.env_config = env_config;
  return c;
}

YAML::Node TrainConfig::toYaml() const {
  YAML::Node n;
  n["env"] = env;
  n["agent"] = agent;
  n["seed"] = seed;
  n["steps"] = steps;
  n["random_steps"] = random_steps;
  n["eval_every"] = eval_every;
  n["eval_episodes"] = eval_episodes;
  n["buffer_capacity"] = buffer_capacity;
  n["updates_per_step"] = updates_per_step;
  n["threads"] = threads;
  n["progress_seconds"] = progress_seconds;
  n["her"]["mode"] = her.mode();
  n["her"]["relabel_prob"] = her.relabel_prob;
  n["her"]["sampling"] = her.sampling();
  n["her"]["clip_final"] = her.clip_final;
  n["goal_deltas"] = goal_deltas;
  n["absorbing_terminal"] = her.absorbing_terminal;
  n["n_step"] = her.n_step;
  n["sac"]["hidden"] = sac.hidden;
  n["sac"]["gamma"] = sac.gamma;
  n["sac"]["actor_lr"] = sac.actor_lr;
  n["sac"]["critic_lr"] = sac.critic_lr;
  n["sac"]["alpha_lr"] = sac.alpha_lr;
  n["sac"]["tau"] = sac.tau;
  n["sac"]["batch_size"] = sac.batch_size;
  n["sac"]["init_alpha"] = sac.init_alpha;
  n["sac"]["log_std_min"] = sac.log_std_min;
  n["sac"]["log_std_max"] = sac.log_std_max;
  n["sac"]["auto_alpha"] = sac.auto_alpha;
  n["sac"]["target_entropy_per_dim"] = sac.target_entropy_per_dim;
  n["env_config"] = env_config;
  return n;
}

}  // namespace gcp::core
