// gcp_train: one training run in process; writes a run folder (config.yaml, train.csv, eval.csv, checkpoint.bin,
// best.bin, resume.bin), or continues one (--resume DIR).

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>

#include "cli.h"
#include "gcp_core/env/registry.h"
#include "gcp_core/train/trainer.h"
#include "gcp_core/util/allocator.h"
#include "gcp_core/util/stop_signals.h"
#include "gcp_core/util/yaml_util.h"

namespace {
/// The signal that asked the run to stop (0: none). SIGINT or SIGTERM stops it at the next episode end, after
/// writing resume.bin (RunOptions::stop); a second one ends the process at once.
std::atomic<int> stop_signal{0};

extern "C" void onStopSignal(int sig) {
  if (stop_signal.exchange(sig) != 0) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

/// After Trainer::run: 0 when the run is complete, else 128 + the signal that stopped it (the shell's convention).
int finished(bool complete, const std::string& dir) {
  if (!complete) return 128 + stop_signal.load();
  std::cout << "[gcp_train] done: " << dir << "/eval.csv" << std::endl;
  return 0;
}

/// --snapshot-seconds, checked.
double snapshotSeconds(const gcp::agent::Args& args) {
  const std::string v = args.get("snapshot-seconds", "300");
  char* end = nullptr;
  const double s = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !std::isfinite(s))
    throw gcp::core::UsageError("--snapshot-seconds " + v +
                                ": expected a number of seconds (0: at every episode end, -1: only after evaluations)");
  return s;
}

/// The command line as typed (words with spaces quoted), for meta.yaml.
std::string commandLine(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    s += (i ? " " : "") + (a.find(' ') != std::string::npos ? "'" + a + "'" : a);
  }
  return s;
}

/// gcp_train --resume DIR: the run's own configuration, continued from its resume.bin.
int resume(const gcp::agent::Args& args, const std::string& command) {
  using namespace gcp;
  for (const auto& f : args.given())
    if (f != "resume" && f != "overlap-her" && f != "keep-checkpoints" && f != "snapshot-seconds" && f != "print-config")
      throw core::UsageError("--resume continues a run as its config.yaml says; drop --" + f);
  const std::string dir = args.get("resume");
  if (!std::ifstream(dir + "/config.yaml")) throw core::UsageError(dir + " has no config.yaml; is it a gcp_train run folder?");
  const auto cfg = core::TrainConfig::fromYaml(core::loadYamlFile(dir + "/config.yaml"));
  if (args.on("print-config")) {  // the settings the run resumes with, every key (a run older than a key: its value then)
    std::cout << cfg.toYaml() << "\n";
    return 0;
  }
  const auto overlap = core::overlapFromName(args.get("overlap-her", "auto"), "--overlap-her");
  const double snapshot = snapshotSeconds(args);
  core::Trainer trainer(cfg);
  std::cout << "[gcp_train] resume " << dir << " | env " << cfg.env << " | agent " << cfg.agent << " | seed " << cfg.seed << " | steps "
            << cfg.steps << std::endl;
  core::RunOptions opt;
  opt.resume = true;
  opt.command = command;
  opt.overlap = overlap;
  opt.keep_checkpoints = args.on("keep-checkpoints");
  opt.snapshot_seconds = snapshot;
  opt.stop = &stop_signal;
  return finished(trainer.run(dir, std::cout, opt), dir);
}
/// "Defaults for ENV and AGENT:" and one line per hyper-parameter with the value a run would get from the
/// environment's YAML (what "default: the environment's" means above).
std::string defaultsText(const std::string& env, const std::string& agent) {
  using namespace gcp;
  const core::TrainConfig resolved = core::TrainConfig::resolve(env, agent, YAML::Node(YAML::NodeType::Map));
  std::string out = "defaults for --env " + env + " --agent " + agent + " (" + core::configDir() + "/envs/" + env +
                    ".yaml; --env NAME --help for another):\n";
  for (const auto& p : core::trainParams()) {
    if (p.key == "env" || p.key == "agent") continue;
    YAML::Emitter e;
    e << YAML::Flow << p.write(resolved);  // the value config.yaml would hold
    std::string text = e.c_str();
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (text.find('.') != std::string::npos && end == text.c_str() + text.size()) {  // a float: its float32 digits as %g
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", x);
      text = buf;
    }
    out += "  --" + p.flag() + std::string(p.flag().size() < 24 ? 24 - p.flag().size() : 1, ' ') + text + "\n";
  }
  return out;
}
/// The command line: one flag per hyper-parameter of core::trainParams() (--steps, --sac-gamma, ...; the boolean ones
/// as switches), the run's own flags, and --set.
gcp::agent::Args parseArgs(int argc, char** argv) {
  using namespace gcp;
  // one flag per hyper-parameter of core::trainParams() (--steps, --sac-gamma, --her-mode, ...), beside the run's own
  std::map<std::string, std::string> flags{
      {"out", "run folder to write (required unless --resume)"},
      {"resume",
       "DIR: continue the run in DIR from its resume.bin, as its config.yaml says (no other flag but --overlap-her, "
       "--keep-checkpoints, --snapshot-seconds)"},
      {"snapshot-seconds",
       "write resume.bin at the first episode end this many seconds after the last (default 300; 0: every "
       "episode end; -1: only after evaluations); the run is the same either way. SIGINT or SIGTERM "
       "stops a run at its next episode end, resume.bin written (a second one at once)"},
      {"config", "YAML file of overrides, keys as in config.yaml"},
      {"her", "same as --her-mode"},
      {"planner", core::plannerNames() + " (default: the environment's planner.type)"},
      {"overlap-her",
       "auto, on or off: complete each next HER batch (its planner calls) on a second thread "
       "during the update; the run is the same either way (default auto: on only "
       "for a planner in another process)"}};
  std::map<std::string, std::string> switches{{"force", "replace the run already in --out (without it such a folder is refused)"},
                                              {"transitions", "also write transitions.csv, every stored step (default false)"},
                                              {"keep-checkpoints",
                                               "also keep each evaluation's checkpoint as "
                                               "checkpoints/STEP.bin (probes along the curve; "
                                               "with --resume too)"},
                                              {"print-config",
                                               "print the config.yaml this command would write, and exit: nothing is "
                                               "trained (scripts/experiment and scripts/sweep compare it with a run's); "
                                               "with --resume, the settings that run resumes with"}};
  for (const auto& p : core::trainParams()) {
    const YAML::Node initial = p.write(core::TrainConfig{});
    const bool boolean = initial.IsScalar() && (initial.Scalar() == "true" || initial.Scalar() == "false");
    (boolean ? switches : flags)[p.flag()] =
        p.doc + (p.key == "env" ? " (default dubins_hallway)" : p.key == "agent" ? " (default gcp2)" : " (config.yaml: " + p.key + ")");
  }
  return agent::Args(argc, argv, flags,
                     "usage: gcp_train --out DIR [--env NAME] [--agent NAME] [--seed N] [--steps N] [--sac-gamma X] [...]\n"
                     "       gcp_train --resume DIR",
                     switches,
                     "any config.yaml key, dotted (sac.gamma=0.98, her.mode=fg_only, env_config.planner.join=nodes); "
                     "VALUE is YAML; may be given many times, after --config");
}

/// The config.yaml overrides the command line gives: --config's file, then --set, then the flags, each checked.
YAML::Node overridesOf(const gcp::agent::Args& args) {
  using namespace gcp;
  YAML::Node over = args.has("config") ? core::loadYamlFile(args.get("config")) : YAML::Node(YAML::NodeType::Map);
  if (!over.IsMap()) throw core::UsageError("--config " + args.get("config") + " must hold a YAML map of overrides (keys as in config.yaml)");
  if (args.has("her")) over["her"]["mode"] = args.get("her");
  for (const std::string& kv : args.sets()) {  // --set KEY=VALUE, checked with the rest by TrainConfig::resolve
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw core::UsageError("--set " + kv + ": expected KEY=VALUE (for example --set sac.gamma=0.98)");
    const std::string key = kv.substr(0, eq);
    const bool known = key.rfind("env_config.", 0) == 0 || std::any_of(core::trainParams().begin(), core::trainParams().end(),
                                                                       [&](const core::TrainParam& p) { return p.key == key; });
    if (!known || key == "env" || key == "agent")
      throw core::UsageError("--set " + key + ": not a config.yaml key (--help lists them as flags: sac.gamma is --sac-gamma; env_config.* "
                             "changes the environment's YAML)");
    try {
      core::setAt(over, key, YAML::Load(kv.substr(eq + 1)));
    } catch (const YAML::Exception& e) {
      throw core::UsageError("--set " + kv + ": the value is not YAML (" + e.what() + ")");
    }
  }
  for (const auto& p : core::trainParams()) {
    if (!args.has(p.flag()) || p.key == "env" || p.key == "agent") continue;
    YAML::Node value;
    core::TrainConfig scratch;
    try {
      value = YAML::Load(args.get(p.flag()));
      p.read(scratch, value);  // the parameter's own check, named by its flag
    } catch (const YAML::Exception& e) {
      throw core::UsageError("--" + p.flag() + " " + args.get(p.flag()) + ": not a YAML value (" + e.what() + ")");
    } catch (const core::UsageError& e) {
      throw core::UsageError("--" + p.flag() + " " + args.get(p.flag()) + ": " + e.what());
    }
    core::setAt(over, p.key, value);
  }
  return over;
}

}  // namespace

int main(int argc, char** argv) {
  gcp::core::keepLargeAllocationsOnTheHeap();
  gcp::core::onStopSignals(onStopSignal);
  using namespace gcp;
  return agent::runTool("gcp_train", [&] {
    const agent::Args args = parseArgs(argc, argv);
    if (args.help()) {  // with the defaults that --env (and --agent) give
      std::cout << args.usage() << defaultsText(args.get("env", "dubins_hallway"), args.get("agent", "gcp2"));
      return 0;
    }
    if (args.has("resume")) return resume(args, commandLine(argc, argv));
    const auto overlap = core::overlapFromName(args.get("overlap-her", "auto"), "--overlap-her");
    const double snapshot = snapshotSeconds(args);
    const YAML::Node over = overridesOf(args);
    auto cfg = core::TrainConfig::resolve(args.get("env", "dubins_hallway"), args.get("agent", "gcp2"), over);
    core::selectPlanner(cfg.env_config, args.get("planner", ""));  // recorded in config.yaml with the environment
    if (args.on("print-config")) {  // the bytes Trainer::run writes as config.yaml
      std::cout << cfg.toYaml() << "\n";
      return 0;
    }
    if (!args.has("out")) throw core::UsageError("--out DIR is required (the run folder to write)");
    core::Trainer trainer(cfg);
    std::cout << "[gcp_train] env " << cfg.env << " | agent " << cfg.agent << " | seed " << cfg.seed << " | steps " << cfg.steps
              << " | out " << args.get("out") << std::endl;
    core::RunOptions opt;
    opt.command = commandLine(argc, argv);
    opt.transitions = args.on("transitions");
    opt.keep_checkpoints = args.on("keep-checkpoints");
    opt.overwrite = args.on("force");
    opt.overlap = overlap;
    opt.snapshot_seconds = snapshot;
    opt.stop = &stop_signal;
    return finished(trainer.run(args.get("out"), std::cout, opt), args.get("out"));
  });
}
