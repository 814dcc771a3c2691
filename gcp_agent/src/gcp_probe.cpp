// gcp_probe: what a checkpoint's networks say at one state: the policy's mean action and spread, and the
// critic's value over a grid of actions, to see where the actor and the critic disagree (a policy that stalls
// just outside a goal, say).
#include <iomanip>
#include <iostream>

#include "cli.h"
#include "gcp_core/train/run_folder.h"
#include "gcp_core/util/yaml_util.h"

int main(int argc, char** argv) {
  using namespace gcp;
  return agent::runTool("gcp_probe", [&] {
    const agent::Args args(argc, argv,
                           {{"run", "run folder written by gcp_train (required)"},
                            {"checkpoint", "latest (default), best, or a checkpoint file"},
                            {"obs", "observation, space-separated (required)"},
                            {"ag", "achieved goal phi(s) (required)"},
                            {"bg", "behavioural goal (required)"},
                            {"fg", "second conditioning goal (default: bg)"},
                            {"grid", "values per action dimension in [-1, 1] (default 9; action dimensions 1 or 2)"}},
                           "usage: gcp_probe --run DIR --obs \"...\" --ag \"...\" --bg \"...\" [--fg \"...\"] [--grid N]");
    if (args.help()) {
      std::cout << args.usage();
      return 0;
    }
    for (const char* f : {"run", "obs", "ag", "bg"})
      if (!args.has(f)) throw core::UsageError(std::string("--") + f + " is required (see --help)");
    const std::string run = args.get("run");
    core::LoadedRun loaded = core::loadRun(run, args.get("checkpoint", "latest"));
    const long step = loaded.step;
    const core::Env& env = *loaded.env;
    core::Policy& policy = *loaded.policy;
    const core::Vector obs = core::parseVector(args.get("obs"), "--obs"), ag = core::parseVector(args.get("ag"), "--ag");
    const core::Vector bg = core::parseVector(args.get("bg"), "--bg");
    const core::Vector fg = args.has("fg") ? core::parseVector(args.get("fg"), "--fg") : bg;
    if (obs.size() != env.obsDim()) throw core::UsageError("--obs has " + std::to_string(obs.size()) + " values, " + env.name() + " observes " + std::to_string(env.obsDim()));
    for (const auto* g : {&ag, &bg, &fg})
      if (g->size() != env.goalDim()) throw core::UsageError("goals of " + env.name() + " have " + std::to_string(env.goalDim()) + " values");
    const int ad = env.actionDim();
    if (ad > 2) throw core::UsageError(env.name() + " has " + std::to_string(ad) + " action dimensions; the grid covers 1 or 2");
    const int n = static_cast<int>(args.getLong("grid", 9));
    if (n < 2) throw core::UsageError("--grid must be >= 2");
    const core::Vector input = policy.inputs().build(obs, ag, bg, fg);
    const core::Matrix out = policy.sac().actor().forward(input);
    core::Rng rng(0);
    const core::Vector mean_action = policy.sac().act(input, true, rng).col(0);
    std::cout << std::fixed << std::setprecision(4) << "checkpoint step " << step << ", alpha " << policy.sac().alpha() << "\n";
    std::cout << "policy: tanh(mean) " << mean_action.transpose() << ", pre-tanh mean " << out.col(0).head(ad).transpose()
              << ", raw log std " << out.col(0).tail(ad).transpose() << "\n";
    std::cout << "Q(s, bg, fg, tanh(mean)) " << policy.sac().q(input, mean_action)[0] << "\n";
    const int cells = ad == 1 ? n : n * n;
    core::Matrix acts(ad, cells);
    for (int k = 0; k < cells; ++k) {
      acts(0, k) = -1.f + 2.f * static_cast<float>(k % n) / (n - 1);
      if (ad == 2) acts(1, k) = -1.f + 2.f * static_cast<float>(k / n) / (n - 1);
    }
    const core::Vector q = policy.sac().q(input.replicate(1, cells), acts);
    std::cout << "min Q over actions" << (ad == 2 ? " (rows: a[1] from -1 to 1; columns: a[0] from -1 to 1)" : " (a from -1 to 1)") << ":\n";
    for (int r = 0; r < (ad == 2 ? n : 1); ++r) {
      for (int c = 0; c < n; ++c) std::cout << (c ? " " : "") << std::setw(7) << q[r * n + c];
      std::cout << "\n";
    }
    Eigen::Index best = 0;
    q.maxCoeff(&best);
    std::cout << "best grid action " << acts.col(best).transpose() << " (Q " << q[best] << ")\n";
    return 0;
  });
}
