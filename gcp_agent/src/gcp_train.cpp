// gcp_train: one training run in process; writes a run folder (config.yaml, train.csv, eval.csv, checkpoint.bin).
#include <iostream>

#include "cli.h"
#include "gcp_core/env/registry.h"
#include "gcp_core/train/trainer.h"
#include "gcp_core/util/allocator.h"
#include "gcp_core/util/yaml_util.h"

int main(int argc, char** argv) {
  gcp::core::keepLargeAllocationsOnTheHeap();
  using namespace gcp;
  return agent::runTool("gcp_train", [&] {
    const agent::Args args(argc, argv,
                           {{"env", "environment name (default dubins_hallway)"},
                            {"agent", "sac_her | sac_her_seq | gcp_final | gcp<N> (default gcp2); GCP agents + _no_bg_her or _no_fg_her: the paper's HER ablations"},
                            {"seed", "random seed (default 0)"},
                            {"steps", "environment steps (default: the environment's train.steps)"},
                            {"out", "run folder to write (required)"},
                            {"config", "YAML file of overrides, keys as in config.yaml"},
                            {"her", "both | bg_only | fg_only | none (default both)"},
                            {"threads", "threads for the network maths (default 1)"},
                            {"random-steps", "uniform random actions first (default 5000)"},
                            {"eval-every", "evaluation period in steps (default 5000)"},
                            {"transitions", "true: also write transitions.csv, every stored step (default false)"},
                            {"planner", core::plannerNames() + " (default: the environment's planner.type)"}},
                           "usage: gcp_train --out DIR [--env NAME] [--agent NAME] [--seed N] [--steps N] [...]");
    if (args.help()) {
      std::cout << args.usage();
      return 0;
    }
    if (!args.has("out")) throw core::UsageError("--out DIR is required (the run folder to write)");
    YAML::Node over = args.has("config") ? core::loadYamlFile(args.get("config")) : YAML::Node(YAML::NodeType::Map);
    if (!over.IsMap()) throw core::UsageError("--config file must hold a YAML map");
    if (args.has("seed")) {
      const long s = args.getLong("seed", 0);
      if (s < 0) throw core::UsageError("--seed must be >= 0");
      over["seed"] = s;
    }
    if (args.has("steps")) over["steps"] = args.getLong("steps", 0);
    if (args.has("threads")) over["threads"] = args.getLong("threads", 1);
    if (args.has("random-steps")) over["random_steps"] = args.getLong("random-steps", 0);
    if (args.has("eval-every")) over["eval_every"] = args.getLong("eval-every", 0);
    if (args.has("her")) over["her"]["mode"] = args.get("her");
    auto cfg = core::TrainConfig::resolve(args.get("env", "dubins_hallway"), args.get("agent", "gcp2"), over);
    core::selectPlanner(cfg.env_config, args.get("planner", ""));  // recorded in config.yaml with the environment
    core::Trainer trainer(cfg);
    std::cout << "[gcp_train] env " << cfg.env << " | agent " << cfg.agent << " | seed " << cfg.seed << " | steps " << cfg.steps
              << " | out " << args.get("out") << std::endl;
    core::RunOptions opt;
    const std::string tr = args.get("transitions", "false");
    if (tr != "true" && tr != "false") throw core::UsageError("--transitions expects true or false, got '" + tr + "'");
    opt.transitions = tr == "true";
    trainer.run(args.get("out"), std::cout, opt);
    std::cout << "[gcp_train] done: " << args.get("out") << "/eval.csv" << std::endl;
    return 0;
  });
}
