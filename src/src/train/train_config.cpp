#include "gcp_core/train/train_config.h"

#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "gcp_core/env/registry.h"
#include "gcp_core/util/types.h"
#include "gcp_core/util/yaml_util.h"

namespace gcp::core {
namespace {

void checkKeys(const YAML::Node& n, const std::set<std::string>& keys, const std::string& where) {
  if (!n) return;
  if (!n.IsMap()) throw UsageError(where + " must be a map");
  for (const auto& kv : n) {
    const auto k = keyOf(kv.first, where);
    if (!keys.count(k)) throw UsageError("unknown key " + where + "." + k);
  }
}

/// Overlay the keys of src onto dst (one level, plus the nested maps sac and her).
void overlay(YAML::Node& dst, const YAML::Node& src) {
  if (!src) return;
  for (const auto& kv : src) {
    const auto k = keyOf(kv.first, "config");
    if ((k == "sac" || k == "her") && kv.second.IsMap()) {
      YAML::Node sub = dst[k];
      for (const auto& s : kv.second) sub[keyOf(s.first, "config." + k)] = YAML::Clone(s.second);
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
    const auto k = keyOf(kv.first, where);
    if (!dst[k]) throw UsageError("unknown key " + where + "." + k + ": the environment's YAML has no such key");
    YAML::Node sub = dst[k];
    if (kv.second.IsMap() && sub.IsMap())
      mergeEnv(sub, kv.second, where + "." + k);
    else
      dst[k] = YAML::Clone(kv.second);
  }
}

/// A parameter stored in a TrainConfig field reached by `get`; `check` returns what is wrong with a value, or "".
template <typename T, typename Get>
TrainParam field(const std::string& key, const std::string& doc, Get get, std::function<std::string(const T&)> check = nullptr) {
  TrainParam p;
  p.key = key;
  p.doc = doc;
  p.read = [key, get, check](TrainConfig& c, const YAML::Node& v) {
    const T x = as<T>(v, "config." + key);
    if (check) {
      const std::string why = check(x);
      if (!why.empty()) throw UsageError(why);
    }
    get(c) = x;
  };
  p.write = [get](const TrainConfig& c) { return YAML::Node(get(const_cast<TrainConfig&>(c))); };  // get only reads here
  return p;
}

template <typename T>
std::function<std::string(const T&)> atLeast(T lo, const std::string& message) {
  return [lo, message](const T& v) { return v < lo ? message : std::string(); };
}

template <typename T>
std::string text(T v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// A number from lo to hi (lo itself excluded when open_lo); NaN and infinities are refused, as nothing trains on
/// them. `hint` says what the parameter is and what a sensible value looks like.
template <typename T>
std::function<std::string(const T&)> within(const std::string& key, T lo, T hi, const std::string& hint, bool open_lo = false) {
  return [=](const T& v) {
    if (inRange(static_cast<double>(v), static_cast<double>(lo), static_cast<double>(hi), open_lo)) return std::string();
    return key + " must be in " + (open_lo ? "(" : "[") + text(lo) + ", " + text(hi) + "], got " + text(v) + ": " + hint;
  };
}

/// The YAML node at a dotted key ("sac.gamma"), if the map has one.
std::optional<YAML::Node> at(const YAML::Node& n, const std::string& key) {
  const auto dot = key.find('.');
  const YAML::Node sub = dot == std::string::npos ? n : n[key.substr(0, dot)];
  if (!sub || !sub.IsMap()) return std::nullopt;
  const YAML::Node v = sub[dot == std::string::npos ? key : key.substr(dot + 1)];
  if (!v) return std::nullopt;
  return v;
}

/// Unknown keys are errors: at the top level, and inside the sections (sac, her) that group parameters.
void checkAgainstTable(const YAML::Node& n, const std::string& where) {
  if (!n) return;
  std::set<std::string> top, sections;
  std::map<std::string, std::set<std::string>> inner;
  for (const auto& p : trainParams()) {
    const auto dot = p.key.find('.');
    top.insert(p.key.substr(0, dot));
    if (dot != std::string::npos) {
      sections.insert(p.key.substr(0, dot));
      inner[p.key.substr(0, dot)].insert(p.key.substr(dot + 1));
    }
  }
  checkKeys(n, top, where);
  for (const auto& sec : sections) checkKeys(n[sec], inner[sec], where + "." + sec);
}

TrainConfig parse(const YAML::Node& n) {
  checkAgainstTable(n, "config");
  TrainConfig c;
  for (const auto& p : trainParams()) {
    if (const auto v = at(n, p.key)) p.read(c, *v);
  }
  c.her.gamma = c.sac.gamma;  // n-step sums discount with SAC's gamma
  if (c.her.absorbing_once && !c.her.absorbing_terminal)
    throw UsageError("absorbing_once needs absorbing_terminal: true (with the repeats of a stuck step not stored, its target "
                     "must not bootstrap from the stuck state); set both or neither");
  if (c.her.absorbing_weight > 1 && !c.her.absorbing_once)
    throw UsageError(
        "absorbing_weight " + std::to_string(c.her.absorbing_weight) +
        " needs absorbing_once: true (it weighs the one stored step of each crash); set absorbing_once or absorbing_weight: 1");
  if (!(c.sac.log_std_min < c.sac.log_std_max))
    throw UsageError("sac.log_std_min (" + text(c.sac.log_std_min) + ") must be below sac.log_std_max (" + text(c.sac.log_std_max) + ")");
  return c;
}

}  // namespace

namespace {
using C = TrainConfig;

/// The run's budget and bookkeeping.
std::vector<TrainParam> runParams() {
  return {
      field<std::string>("env", "environment name (a YAML in " + configDir() + "/envs)", [](C& c) -> std::string& { return c.env; }),
      field<std::string>("agent", "sac_her | sac_her_seq | gcp_final | gcp<N>, GCP names + _no_bg_her / _no_fg_her",
                         [](C& c) -> std::string& { return c.agent; },
                         [](const std::string& a) {
                           AgentSpec::parse(a);  // throws, listing the valid names
                           return std::string();
                         }),
      field<std::uint64_t>("seed", "random seed", [](C& c) -> std::uint64_t& { return c.seed; }),
      field<long>("steps", "environment steps", [](C& c) -> long& { return c.steps; }, atLeast(1L, "steps must be >= 1")),
      field<long>("random_steps", "uniform random actions first; updates start after them", [](C& c) -> long& { return c.random_steps; },
                  atLeast(0L, "random_steps must be >= 0")),
      field<long>("eval_every", "evaluation period in environment steps", [](C& c) -> long& { return c.eval_every; },
                  atLeast(1L, "eval_every must be >= 1")),
      field<int>("eval_episodes", "episodes per evaluation case (the paper: 10)", [](C& c) -> int& { return c.eval_episodes; },
                 atLeast(1, "eval_episodes must be >= 1")),
      field<long>("buffer_capacity", "replay capacity in transitions", [](C& c) -> long& { return c.buffer_capacity; },
                  atLeast(1L, "buffer_capacity must be >= 1")),
      field<int>("updates_per_step", "gradient updates per environment step", [](C& c) -> int& { return c.updates_per_step; },
                 within("updates_per_step", 0, 1000, "gradient updates per environment step (the paper: 1; 0 only collects)")),
      field<int>("threads", "Eigen threads for the network maths", [](C& c) -> int& { return c.threads; }, within("threads", 1, 256, "Eigen threads for the network maths (1 per run when two run side by side)")),
      field<double>("progress_seconds", "period of the progress line", [](C& c) -> double& { return c.progress_seconds; },
                    within("progress_seconds", 0.0, 86400.0, "seconds between progress lines (default 10)", true)),
  };
}

/// Replay and the learning target: HER, the networks' inputs, the target rules of issue 10.
std::vector<TrainParam> targetParams() {
  std::vector<TrainParam> t;
  TrainParam mode;
  mode.key = "her.mode";
  mode.doc = "both | bg_only | fg_only | none: which goals two-goal HER relabels";
  mode.read = [](C& c, const YAML::Node& v) {
    const HerConfig h = HerConfig::parse(as<std::string>(v, "config.her.mode"), c.her.relabel_prob);
    c.her.relabel_bg = h.relabel_bg;
    c.her.relabel_fg = h.relabel_fg;
  };
  mode.write = [](const C& c) { return YAML::Node(c.her.mode()); };
  t.push_back(mode);
  t.push_back(field<float>("her.relabel_prob", "probability that a sampled transition is relabelled", [](C& c) -> float& { return c.her.relabel_prob; },
                           [](const float& p) { return p >= 0.f && p <= 1.f ? std::string() : "her.relabel_prob must be in [0, 1]"; }));
  TrainParam sampling;
  sampling.key = "her.sampling";
  sampling.doc = "transitions (uniform over stored steps) | episodes (an episode, then a step: the paper's Alg. 2)";
  sampling.read = [](C& c, const YAML::Node& v) {
    const std::string s = as<std::string>(v, "config.her.sampling");
    if (s != "transitions" && s != "episodes")
      throw UsageError("her.sampling must be 'transitions' (uniform over stored steps) or 'episodes' (an episode, then a step: "
                       "the paper's Alg. 2), got '" + s + "'");
    c.her.episode_first = s == "episodes";
  };
  sampling.write = [](const C& c) { return YAML::Node(c.her.sampling()); };
  t.push_back(sampling);
  t.push_back(field<bool>("her.clip_final", "clip the TD target to 1 where bg = fg (two-goal agents in goal-terminal environments; ours)",
                          [](C& c) -> bool& { return c.her.clip_final; }));
  t.push_back(field<bool>("her.clip_all", "clip every TD target to the most its goals pay: 2, 1 where bg = fg (two-goal agents, goal-terminal; ours)",
                          [](C& c) -> bool& { return c.her.clip_all; }));
  t.push_back(field<bool>("goal_deltas", "absolute-goal environments also feed bg - ag and fg - ag (ours; false: the paper's input)",
                          [](C& c) -> bool& { return c.goal_deltas; }));
  t.push_back(field<bool>("redraw_behind_starts",
                          "draw a training start again while the plan's first goal is behind the agent (ours)",
                          [](C& c) -> bool& { return c.redraw_behind_starts; }));
  t.push_back(field<bool>("absorbing_terminal", "end the TD target at absorbing states, a stuck Dubins car (ours)",
                          [](C& c) -> bool& { return c.her.absorbing_terminal; }));
  t.push_back(field<bool>("absorbing_once", "store an absorbing step once, not its repeats until the episode ends (ours; needs absorbing_terminal)",
                          [](C& c) -> bool& { return c.her.absorbing_once; }));
  t.push_back(field<int>(
      "absorbing_weight",
      "sample each stored crash step this many times as often as other steps (ours; 1: uniform; needs absorbing_once)",
      [](C& c) -> int& { return c.her.absorbing_weight; },
      [](const int& k) {
        return k >= 1 && k <= 1000 ? std::string()
                                   : "absorbing_weight must be from 1 (uniform) to 1000, got " + std::to_string(k);
      }));
  t.push_back(field<int>("n_step", "steps per TD target (1: the paper's one-step targets)", [](C& c) -> int& { return c.her.n_step; },
                         [](const int& n) {
                           return n >= 1 && n <= 1000 ? std::string()
                                                      : "n_step must be from 1 (one-step targets, the paper's) to 1000, got " + std::to_string(n);
                         }));
  return t;
}

/// SAC's hyper-parameters (paper Table 5; the environment YAMLs' sac sections).
std::vector<TrainParam> sacParams() {
  std::vector<TrainParam> t;
  t.push_back(field<std::vector<int>>("sac.hidden", "hidden layer sizes of actor and critics", [](C& c) -> std::vector<int>& { return c.sac.hidden; },
                                      [](const std::vector<int>& h) {
                                        if (h.empty() || h.size() > 16)
                                          return "sac.hidden must list 1 to 16 layer sizes, got " + std::to_string(h.size()) +
                                                 " (the paper: [256, 256] or [512, 512])";
                                        for (int x : h)
                                          if (x < 1 || x > 16384)
                                            return "sac.hidden sizes must be from 1 to 16384, got " + std::to_string(x) +
                                                   " (the paper: 256 or 512)";
                                        return std::string();
                                      }));
  t.push_back(field<float>("sac.gamma", "discount factor", [](C& c) -> float& { return c.sac.gamma; },
                           [](const float& g) { return g > 0 && g < 1 ? std::string() : "sac.gamma must be in (0, 1)"; }));
  const auto rate = [](const std::string& key, const std::string& paper) {
    return within(key, 0.f, 1.f, "a learning rate (the paper's Table 5: " + paper + ")", true);
  };
  t.push_back(field<float>("sac.actor_lr", "policy learning rate", [](C& c) -> float& { return c.sac.actor_lr; }, rate("sac.actor_lr", "3e-4")));
  t.push_back(field<float>("sac.critic_lr", "Q learning rate", [](C& c) -> float& { return c.sac.critic_lr; }, rate("sac.critic_lr", "3e-4")));
  t.push_back(field<float>("sac.alpha_lr", "temperature learning rate", [](C& c) -> float& { return c.sac.alpha_lr; }, rate("sac.alpha_lr", "5e-3")));
  t.push_back(field<float>("sac.tau", "Polyak factor of the target critics", [](C& c) -> float& { return c.sac.tau; },
                           within("sac.tau", 0.f, 1.f, "the share of the critics moved into their targets per update (SAC: 0.005)", true)));
  t.push_back(field<int>("sac.batch_size", "transitions per gradient update", [](C& c) -> int& { return c.sac.batch_size; },
                         atLeast(1, "sac.batch_size must be >= 1")));
  t.push_back(field<float>("sac.init_alpha", "initial temperature", [](C& c) -> float& { return c.sac.init_alpha; },
                           within("sac.init_alpha", 0.f, 1e6f, "the initial temperature, a positive number (SAC: 1)", true)));
  t.push_back(field<float>("sac.log_std_min", "lower bound of the policy's log standard deviation", [](C& c) -> float& { return c.sac.log_std_min; },
                           within("sac.log_std_min", -50.f, 10.f, "the lower bound of the policy's log standard deviation (default -5)")));
  t.push_back(field<float>("sac.log_std_max", "upper bound of the policy's log standard deviation", [](C& c) -> float& { return c.sac.log_std_max; },
                           within("sac.log_std_max", -50.f, 10.f, "the upper bound of the policy's log standard deviation (default 2)")));
  t.push_back(field<bool>("sac.auto_alpha", "learn the temperature towards the target entropy", [](C& c) -> bool& { return c.sac.auto_alpha; }));
  t.push_back(field<float>("sac.target_entropy_per_dim", "target entropy per action dimension (-1: SAC's -dim(A))",
                           [](C& c) -> float& { return c.sac.target_entropy_per_dim; },
                           within("sac.target_entropy_per_dim", -100.f, 100.f, "the target entropy per action dimension (SAC: -1)")));
  return t;
}
}  // namespace

const std::vector<TrainParam>& trainParams() {
  static const std::vector<TrainParam> table = [] {
    std::vector<TrainParam> t = runParams();
    for (auto part : {targetParams(), sacParams()}) t.insert(t.end(), part.begin(), part.end());
    return t;
  }();
  return table;
}

std::string TrainParam::flag() const {
  std::string f = key;
  for (char& ch : f)
    if (ch == '.' || ch == '_') ch = '-';
  return f;
}

std::string TrainParam::rosparam() const {
  std::string r = key;
  for (char& ch : r)
    if (ch == '.') ch = '/';
  return r;
}

void setAt(YAML::Node& n, const std::string& key, const YAML::Node& value) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) {
    n[key] = value;
    return;
  }
  YAML::Node sub = n[key.substr(0, dot)];
  setAt(sub, key.substr(dot + 1), value);  // any depth: env_config.planner.join
}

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
  checkAgainstTable(defaults, env + ".train");
  overlay(n, defaults);
  if (env_config["sac"]) {
    YAML::Node sac_only;
    sac_only["sac"] = env_config["sac"];
    checkAgainstTable(sac_only, env);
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
  // Run folders written before these keys existed used what they now select explicitly; any other key missing is a
  // hand edit (toYaml writes each), which the struct's default must not fill silently (a run's sac.gamma is its
  // environment's, not TrainConfig's). scripts/same_config's ADDED is this table; test_sweep holds them together.
  static const std::map<std::string, YAML::Node> legacy = {
      {"goal_deltas", YAML::Node(true)},           {"absorbing_terminal", YAML::Node(false)},
      {"absorbing_once", YAML::Node(false)},       {"n_step", YAML::Node(1)},
      {"absorbing_weight", YAML::Node(1)},         {"redraw_behind_starts", YAML::Node(false)},
      {"her.sampling", YAML::Node("transitions")}, {"her.clip_all", YAML::Node(false)},
      {"her.clip_final", YAML::Node(false)},       {"sac.target_entropy_per_dim", YAML::Node(-1)}};
  for (const auto& p : trainParams()) {
    if (at(copy, p.key)) continue;
    const auto old = legacy.find(p.key);
    if (old == legacy.end())
      throw UsageError("config.yaml has no " + p.key +
                       ": a run folder's config.yaml holds every setting (gcp_train --print-config "
                       "lists them); put it back, or train the run again");
    setAt(copy, p.key, YAML::Clone(old->second));
  }
  TrainConfig c = parse(copy);
  c.env_config = env_config;
  return c;
}

YAML::Node TrainConfig::toYaml() const {
  YAML::Node n;
  for (const auto& p : trainParams()) setAt(n, p.key, p.write(*this));
  n["env_config"] = env_config;
  return n;
}

YAML::Node environmentOf(const std::string& env, const std::string& config_file, const std::string& run) {
  if (!run.empty()) {
    const std::string file = run + "/config.yaml";
    if (!std::ifstream(file)) throw UsageError(file + " not found: ~run must be a run folder written by gcp_train or train.launch");
    const TrainConfig cfg = TrainConfig::fromYaml(loadYamlFile(file));
    if (!env.empty() && env != cfg.env)
      throw UsageError("the run " + run + " was trained on " + cfg.env + ", not " + env + ": leave env out (the run's config.yaml names it)");
    return cfg.env_config;
  }
  if (env.empty()) throw UsageError("no environment: give ~env (a name) or ~run (a run folder)");
  if (config_file.empty()) return loadEnvConfig(env);
  const YAML::Node over = loadYamlFile(config_file);
  if (!over.IsMap()) throw UsageError("config file " + config_file + " must hold a YAML map");
  return TrainConfig::resolve(env, "gcp2", over).env_config;
}

}  // namespace gcp::core
