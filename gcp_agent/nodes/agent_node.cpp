// agent_node: trains (~mode train) or runs (~mode execute) a GCP-N policy through the ROS graph: steps come
// from sim_node (service reset, topics state / action, lock-step mode), plans from planner_node (services
// plan_path, next_goals). The learning is gcp_core's train(), every episode gcp_core's EpisodeDriver.
//   ~mode (string, execute)      train | execute
//   ~planner (string, service)   service: plans from planner_node; local: the core planner in this process
//   ~planner_type (string, "")  graph | line | ompl instead of the YAML's planner.type (the local planner)
//   ~listeners (int, 0)          wait until this many nodes subscribe to goal_switch (a recorder, a test)
//   ~linger (bool, false)        stay up when done, keeping the latched status (tests); else exit
//   ~call_timeout (double, 60)   s before a service call to sim_node or planner_node is given up and retried
//   ~wait_limit (double, 600)    s a node may stay away (warned about every 10 s) before the agent gives up
//   ~state_timeout (double, 10)  s for sim_node's state after an action; then the episode is dropped (sim lost)
//   ~stop_grace (double, 1)      the same once a stop is asked for (SIGINT, SIGTERM): sim_node stopped with the agent
//  train (writes the run folder gcp_train writes):
//   ~out (string, required)      run folder
//   ~env (string, dubins_hallway), ~agent (string, gcp2), ~seed (int, 0): as gcp_train; sim_node's ~seed must match
//   ~steps, ~random_steps, ~sac/gamma, ~her/mode, ...: every hyper-parameter of config.yaml (core::trainParams()),
//                                nested maps as rosparam namespaces; <rosparam command="load"> of such a map works
//   ~her (string)                both | bg_only | fg_only | none (the older name of ~her/mode)
//   ~config (string)             YAML file of overrides, keys as in config.yaml (gcp_train --config)
//   ~transitions (bool, false)   also write transitions.csv (every stored step)
//   ~resume (false)              true: continue the run in ~out from its resume.bin, as its config.yaml says (the
//                                other hyper-parameters are not read; sim_node restarts its stream of training
//                                starts); auto: resume where ~out has a resume.bin, else start (a respawned agent)
//   ~force (bool, false)         replace the run already in ~out (without it, or ~resume, such a folder is refused)
//  execute:
//   ~run (string, required)      run folder (config.yaml, checkpoint.bin) of gcp_train or of mode train
//   ~episodes (int, 1)           episodes per case
//   ~cases (string)              CSV of cases with columns start and goal (default: the evaluation set)
//   ~out (string, "")            folder to write results.csv into, as gcp_eval --out does (byte-identical)
// Publishes every bg switch on goal_switch, gcp_msgs/TrainingStatus on status at 1 Hz (latched; the last
// one when done), and logs progress.
// Stopping: in train mode SIGINT or SIGTERM (roslaunch's Ctrl-C, kill) or rosnode kill stops the run at the next
// episode end with resume.bin written, as gcp_train does; where sim_node stops with the agent (roslaunch stops every
// node at once) the episode in progress is dropped after ~stop_grace (1 s) without a state, and the run stops there.
// The exit status is then 128 + the signal (rosnode kill: SIGTERM's, as RosSim records it); resume:=true (or auto) continues the
// run. A second signal shuts the node down at once, as does a signal in execute mode or outside the training run itself
// (connecting, lingering after it).
#include <ros/ros.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <memory>

#include "gcp_core/env/registry.h"
#include "gcp_core/train/evaluator.h"
#include "gcp_core/train/run_folder.h"
#include "gcp_core/train/trainer.h"
#include "gcp_core/util/allocator.h"
#include "gcp_core/util/stop_signals.h"
#include "gcp_core/util/strict_param.h"
#include "gcp_core/util/yaml_util.h"
#include "ros/reporter.h"
#include "ros/ros_planner.h"
#include "ros/ros_sim.h"

namespace gcp::agent {
namespace {
/// The signal that asked the node to stop (0: none): the training run's RunOptions::stop and RosSim's patience.
std::atomic<int> stop_signal{0};
/// While a training run goes: the first signal stops it where it can save; otherwise (execute mode, connecting,
/// lingering after the run, a second signal) the node shuts down at once, as roscpp's own SIGINT handler does.
std::atomic<bool> training{false};
/// ~mode train (for what a stop says).
bool train_mode = false;

extern "C" void onStopSignal(int sig) {
  if (stop_signal.exchange(sig) != 0 || !training.load()) ros::requestShutdown();  // a flag: safe in a handler
}
}  // namespace

/// A rosparam value as YAML (ints, doubles, booleans, strings and lists of them).
YAML::Node toYaml(XmlRpc::XmlRpcValue v, const std::string& name) {  // a copy: XmlRpcValue converts only when non-const
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeInt: return YAML::Node(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble: return YAML::Node(static_cast<double>(v));
    case XmlRpc::XmlRpcValue::TypeBoolean: return YAML::Node(static_cast<bool>(v));
    case XmlRpc::XmlRpcValue::TypeString: return YAML::Node(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i) seq.push_back(toYaml(v[i], name));
      return seq;
    }
    default: throw core::UsageError("~" + name + " must be a number, a boolean, a string or a list of them");
  }
}

/// The overrides gcp_train takes on its command line, from private parameters: ~config (a YAML file), then one
/// rosparam per hyper-parameter of core::trainParams() (~steps, ~sac/gamma, ~her/mode: what <rosparam
/// command="load"> of a config.yaml-shaped map gives), each checked as config.yaml's key is.
YAML::Node overridesFromParams(ros::NodeHandle& pnh) {
  const std::string file = core::strictParam<std::string>(pnh, "config", "");
  YAML::Node over = !file.empty() ? core::loadYamlFile(file) : YAML::Node(YAML::NodeType::Map);
  if (!over.IsMap()) throw core::UsageError("~config file " + file + " must hold a YAML map");
  XmlRpc::XmlRpcValue her;  // the older name of ~her/mode; ~her is also the namespace of ~her/mode and the like
  if (pnh.getParam("her", her) && her.getType() == XmlRpc::XmlRpcValue::TypeString) over["her"]["mode"] = static_cast<std::string>(her);
  for (const auto& p : core::trainParams()) {
    XmlRpc::XmlRpcValue v;
    if (p.key == "env" || p.key == "agent" || !pnh.getParam(p.rosparam(), v)) continue;
    const YAML::Node value = toYaml(v, p.rosparam());
    core::TrainConfig scratch;
    try {
      p.read(scratch, value);
    } catch (const core::UsageError& e) {
      throw core::UsageError("~" + p.rosparam() + ": " + e.what());
    }
    core::setAt(over, p.key, value);
  }
  return over;
}

/// ~resume: true, false, or auto (resume where the folder has a resume.bin).
bool resumeWanted(ros::NodeHandle& pnh, const std::string& run) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam("resume", v)) return false;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeBoolean) return static_cast<bool>(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString && static_cast<std::string>(v) == "auto")
    return std::filesystem::exists(run + "/resume.bin") || std::filesystem::exists(run + "/resume.bin.prev");
  throw core::UsageError("~resume must be true, false or auto");
}

/// ~call_timeout, ~wait_limit, ~state_timeout and ~stop_grace; waits end early once a stop is asked for.
Patience patience(const ros::NodeHandle& pnh) {
  Patience p;
  p.call_s = core::strictParam(pnh, "call_timeout", p.call_s);
  p.total_s = core::strictParam(pnh, "wait_limit", p.total_s);
  p.state_s = core::strictParam(pnh, "state_timeout", p.state_s);
  p.stop_grace_s = core::strictParam(pnh, "stop_grace", p.stop_grace_s);
  if (!(p.call_s > 0) || !(p.total_s > 0) || !(p.state_s > 0) || !(p.stop_grace_s > 0))
    throw core::UsageError("~call_timeout, ~wait_limit, ~state_timeout and ~stop_grace must be > 0 seconds");
  p.stop = &stop_signal;
  return p;
}

/// The planner_node client, or nullptr for the core planner in this process (~planner local).
std::unique_ptr<core::Planner> remotePlanner(ros::NodeHandle& nh, const std::string& planner, const core::TrainConfig& cfg,
                                             const Patience& wait) {
  if (planner != "service") return nullptr;
  return std::make_unique<RosPlanner>(nh, core::makeEnv(cfg.env_config)->goalDim(), wait);
}

/// Wait for planner_node's services (when used), sim_node and the listeners asked for.
void connect(const std::string& planner, RosSim& sim, Reporter& reporter, int listeners) {
  if (planner == "service") {
    if (!ros::service::waitForService("plan_path", ros::Duration(30)) || !ros::service::waitForService("next_goals", ros::Duration(5)))
      throw std::runtime_error("planner_node's services plan_path / next_goals not up within 30 s (or run with ~planner local)");
  }
  sim.connect(30);
  reporter.waitForListeners(listeners, 30);
}

/// Returns false where a signal (or rosnode kill) stopped the run before its end.
bool train(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& planner, const std::string& planner_type, int listeners,
           bool linger) {
  const std::string run = core::strictParam<std::string>(pnh, "out", "");
  if (run.empty()) throw core::UsageError("~out is required in train mode: the run folder to write");
  const std::string env = core::strictParam<std::string>(pnh, "env", "dubins_hallway");
  const std::string agent = core::strictParam<std::string>(pnh, "agent", "gcp2");
  core::RunOptions opt;
  opt.resume = resumeWanted(pnh, run);
  opt.overwrite = core::strictParam(pnh, "force", false);
  opt.overlap = core::overlapFromName(core::strictParam<std::string>(pnh, "overlap_her", "auto"), "~overlap_her");
  const std::string saved = run + "/config.yaml";
  if (opt.resume && !std::filesystem::exists(saved)) throw core::UsageError("~resume: " + run + " has no config.yaml; is it a run folder?");
  core::TrainConfig cfg = opt.resume ? core::TrainConfig::fromYaml(core::loadYamlFile(saved))
                                     : core::TrainConfig::resolve(env, agent, overridesFromParams(pnh));
  core::selectPlanner(cfg.env_config, planner_type);  // the local planner's type (graph | line | ompl)
  const std::unique_ptr<core::Env> rules = core::makeEnv(cfg.env_config);  // goal reached and failure: the simulator's rules
  const Patience wait = patience(pnh);
  RosSim sim(nh, *rules, wait);
  Reporter reporter(nh, sim, rules->goalRadius());
  connect(planner, sim, reporter, listeners);
  ROS_INFO("agent_node: training %s on %s, seed %lu, %ld steps -> %s (planner: %s)", cfg.agent.c_str(), cfg.env.c_str(),
           static_cast<unsigned long>(cfg.seed), cfg.steps, run.c_str(), planner.c_str());
  RosLogBuf buf;
  std::ostream log(&buf);
  opt.source = &sim;
  opt.observer = &reporter;
  opt.log_prefix = "agent_node";
  opt.command = "agent_node " + ros::this_node::getName() + " (train.launch; its parameters: rosparam get " + ros::this_node::getName() + ")";
  opt.transitions = core::strictParam(pnh, "transitions", false);
  opt.stop = &stop_signal;
  if (stop_signal.load() != 0) return false;  // stopped while connecting: nothing trained, nothing to save
  bool complete = false;
  {
    training.store(true);  // from here on a signal stops the run where it can save (a ROS shutdown too: RosSim)
    complete = core::train(cfg, remotePlanner(nh, planner, cfg, wait), run, log, opt);
    training.store(false);  // lingering or leaving: a signal shuts the node down at once
  }
  if (!complete) return false;  // the trainer said where it stopped and how to resume
  reporter.publish(true);
  ROS_INFO("agent_node: done: %s/eval.csv (success_rate %g at step %ld), %lu goal switches published", run.c_str(),
           reporter.progress().success_rate, cfg.steps, static_cast<unsigned long>(reporter.switches()));
  if (linger) ros::waitForShutdown();  // the publishers, and so the latched status, live in this scope
  return true;
}

void execute(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& planner, const std::string& planner_type, int listeners, bool linger) {
  const std::string run = core::strictParam<std::string>(pnh, "run", "");
  if (run.empty()) throw core::UsageError("~run is required in execute mode: a run folder written by gcp_train");
  if (!std::filesystem::exists(std::filesystem::path(run) / "config.yaml"))
    throw core::UsageError(run + " has no config.yaml; is it a gcp_train run folder?");
  core::TrainConfig probe = core::TrainConfig::fromYaml(core::loadYamlFile(run + "/config.yaml"));
  const std::string env = core::strictParam<std::string>(pnh, "env", "");  // optional: the run's config.yaml names it
  if (!env.empty() && env != probe.env)
    throw core::UsageError("~env is " + env + " but the run " + run + " was trained on " + probe.env + ": leave env out (the run's config.yaml names it)");
  core::selectPlanner(probe.env_config, planner_type);
  const Patience wait = patience(pnh);
  core::LoadedRun loaded = core::loadRun(run, "latest", planner_type, remotePlanner(nh, planner, probe, wait));
  const core::Env& rules = *loaded.env;
  const int episodes = core::strictParam(pnh, "episodes", 1);  // every parameter is checked before the waiting starts
  // watching a policy: its mean action; false samples as the paper's evaluation does
  const bool deterministic = core::strictParam(pnh, "deterministic", true);
  if (episodes < 1) throw core::UsageError("~episodes must be >= 1, got " + std::to_string(episodes));
  const std::string case_file = core::strictParam<std::string>(pnh, "cases", "");
  const auto cases = !case_file.empty() ? core::readCases(case_file, rules) : rules.evalCases();
  const std::string out = core::strictParam<std::string>(pnh, "out", "");
  RosSim sim(nh, rules, wait);
  Reporter reporter(nh, sim, rules.goalRadius());
  connect(planner, sim, reporter, listeners);
  core::Rng rng = core::RunRngs::eval(loaded.config.seed, loaded.step, deterministic);
  std::unique_ptr<core::ResultsCsv> results;  // what gcp_eval --out writes for the same run, cases and seed, row by row
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    results = std::make_unique<core::ResultsCsv>(out + "/results.csv", cases, episodes);
  }
  int ok = 0, total = 0;
  for (std::size_t ci = 0; ci < cases.size() && ros::ok(); ++ci)
    for (int k = 0; k < episodes && ros::ok(); ++k) {
      // the case as evaluate() runs it: with the environment's start noise (snake_maze5), drawn from the same stream
      const core::EvalCase c = rules.evalVariant(cases[ci], rng);
      const core::EpisodeOutcome o = core::runEpisode(sim, rules, *loaded.policy, c, rng, deterministic, false, &reporter);
      ++total;
      ok += o.success;
      ROS_INFO("agent_node: case %zu episode %d: %s in %d steps, %d goal switches", ci, k, o.success ? "reached" : "missed", o.steps, o.switches);
      if (results) results->add(o);
    }
  if (results) ROS_INFO("agent_node: results: %s/results.csv (%ld episodes)", out.c_str(), results->rows());
  core::TrainProgress& p = reporter.progress();
  p.step = loaded.step;
  p.last_update.alpha = loaded.policy->sac().alpha();
  p.success_rate = total > 0 ? static_cast<double>(ok) / total : 0.0;
  reporter.publish(true);
  ROS_INFO("agent_node: success_rate: %g over %d episodes (checkpoint step %ld), %lu goal switches published", p.success_rate, total,
           loaded.step, static_cast<unsigned long>(reporter.switches()));
  if (linger) ros::waitForShutdown();
}

/// The node's work; false where a stop ended a training run before its end.
bool runNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  const auto mode = core::strictParam<std::string>(pnh, "mode", "execute");
  const auto planner = core::strictParam<std::string>(pnh, "planner", "service");
  const auto planner_type = core::strictParam<std::string>(pnh, "planner_type", "");
  const int listeners = core::strictParam(pnh, "listeners", 0);
  const bool linger = core::strictParam(pnh, "linger", false);
  if (mode != "train" && mode != "execute") throw core::UsageError("~mode must be train or execute, got '" + mode + "'");
  if (planner != "service" && planner != "local") throw core::UsageError("~planner must be service or local, got '" + planner + "'");
  train_mode = mode == "train";
  if (!train_mode) {
    execute(nh, pnh, planner, planner_type, listeners, linger);
    return true;
  }
  return train(nh, pnh, planner, planner_type, listeners, linger);
}

}  // namespace gcp::agent

int main(int argc, char** argv) {
  gcp::core::keepLargeAllocationsOnTheHeap();
  ros::init(argc, argv, "agent_node", ros::init_options::NoSigintHandler);  // ours: a training run saves first
  gcp::core::onStopSignals(gcp::agent::onStopSignal);
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  try {
    if (!gcp::agent::runNode(nh, pnh)) return 128 + gcp::agent::stop_signal.load();
  } catch (const gcp::core::SourceLost& e) {  // a node stopped with the agent where the run could not save
    const int sig = gcp::agent::stop_signal.load();
    if (sig == 0) {
      ROS_FATAL("agent_node: %s", e.what());
      return 2;
    }
    if (gcp::agent::train_mode)
      ROS_WARN(
          "agent_node: stopped (signal %d) before the run could save: %s; where its folder has a resume.bin (written every "
          "snapshot_seconds, 300 s by default), resume:=true continues from it",
          sig, e.what());
    else
      ROS_INFO("agent_node: stopped (signal %d) in the middle of an episode: %s", sig, e.what());
    return 128 + sig;
  } catch (const std::exception& e) {
    ROS_FATAL("agent_node: %s", e.what());
    return 2;
  }
  return 0;
}
