// gcp_eval: evaluate a run's checkpoint on its evaluation set or on a CSV of cases (columns start, goal).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli.h"
#include "gcp_core/env/registry.h"
#include "gcp_core/train/evaluator.h"
#include "gcp_core/train/run_folder.h"
#include "gcp_core/train/run_logs.h"
#include "gcp_core/util/allocator.h"
#include "gcp_core/util/run_rngs.h"

namespace {
using namespace gcp;

std::string vec(const Eigen::Ref<const core::Vector>& v) {
  std::ostringstream s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? " " : "") << v[i];
  return s.str();
}

/// Cases printed one line each; the rest are only in results.csv.
constexpr std::size_t kCaseLines = 100;

/// trajectories.csv (every step: observation, conditioning goals, action, min Q) and one line per case on stdout
/// (the first kCaseLines).
void writeTrajectories(const std::filesystem::path& path, const core::Env& env, const std::vector<core::EvalCase>& cases, int per_case,
                       const std::vector<core::EpisodeOutcome>& outcomes) {
  std::ofstream traj(path);
  traj << "case,episode,step,obs,bg,fg,action,q\n";
  const int od = env.obsDim(), gd = env.goalDim(), ad = env.actionDim();
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const auto& o = outcomes[i];
    const std::size_t ci = i / per_case;
    const int ep = static_cast<int>(i % per_case);
    for (Eigen::Index k = 0; k < o.trajectory.cols(); ++k) {
      const auto c = o.trajectory.col(k);
      traj << ci << "," << ep << "," << k << "," << vec(c.head(od)) << "," << vec(c.segment(od, gd)) << "," << vec(c.segment(od + gd, gd))
           << "," << vec(c.segment(od + 2 * gd, ad)) << "," << c[od + 2 * gd + ad] << "\n";
    }
    if (ci == kCaseLines && ep + 1 == per_case)
      std::cout << "... " << cases.size() - kCaseLines << " more cases: every episode is in results.csv\n";
    if (ci >= kCaseLines) continue;
    if (per_case == 1)
      std::cout << "case " << ci << ": goal (" << vec(cases[ci].goal) << ") " << (o.success ? "reached" : "missed") << " in " << o.steps
                << " steps, return " << o.ret << "\n";
    else if (ep + 1 == per_case) {  // one line per case: how many of its episodes reached the goal
      int reached = 0;
      for (int k = 0; k < per_case; ++k) reached += outcomes[i - k].success ? 1 : 0;
      std::cout << "case " << ci << ": goal (" << vec(cases[ci].goal) << ") reached in " << reached << " of " << per_case << " episodes\n";
    }
  }
}
}  // namespace

int main(int argc, char** argv) {
  gcp::core::keepLargeAllocationsOnTheHeap();
  return agent::runTool("gcp_eval", [&] {
    namespace fs = std::filesystem;
    const agent::Args args(argc, argv,
                           {{"run", "run folder written by gcp_train (required)"},
                            {"cases", "CSV with columns start and goal (default: the environment's evaluation set)"},
                            {"checkpoint", "latest (RUN/checkpoint.bin, the default), best (RUN/best.bin: highest evaluation success) or a file"},
                            {"out", "folder for per-case results and trajectories (default RUN/eval_<cases>)"},
                            {"episodes", "episodes per case (default the run's eval_episodes; 1 with --deterministic where the environment is deterministic)"},
                            {"planner", core::plannerNames() + ": plan with this instead of the run's planner"}},
                           "usage: gcp_eval --run DIR [--checkpoint best] [--deterministic] [--cases FILE.csv] [--planner TYPE] [--out DIR]\n"
                           "The policy samples its actions (SAC's stochastic policy, the paper's evaluation) unless --deterministic.",
                           {{"deterministic", "act with tanh of the policy's mean instead of sampling"}});
    if (args.help()) {
      std::cout << args.usage();
      return 0;
    }
    if (!args.has("run")) throw core::UsageError("--run DIR is required (a folder written by gcp_train)");
    const fs::path run = args.get("run");
    const std::string planner = args.get("planner", "");
    core::LoadedRun loaded = core::loadRun(run.string(), args.get("checkpoint", "latest"), planner);
    const core::TrainConfig& cfg = loaded.config;
    const std::string& ckpt = loaded.checkpoint;
    const long step = loaded.step;
    const bool deterministic = args.on("deterministic");
    core::Env& env = *loaded.env;
    const auto cases = args.has("cases") ? core::readCases(args.get("cases"), env) : env.evalCases();
    const int per_case = static_cast<int>(args.getLong("episodes", core::episodesPerCase(cfg, env, deterministic)));
    if (per_case < 1) throw core::UsageError("--episodes must be >= 1");
    const fs::path out = args.get("out", (run / ("eval_" + (args.has("cases") ? fs::path(args.get("cases")).stem().string() : "set") +
                                                 (planner.empty() ? "" : "_" + planner)))
                                             .string());
    core::makeFolder(out.string(), "output folder");

    std::vector<core::EpisodeOutcome> outcomes;
    // the stream of the run's own evaluation at this step: on the run's evaluation set, the same figures as eval.csv
    core::Rng rng = core::RunRngs::eval(cfg.seed, step, deterministic);
    // long case files: a progress line every 10 s on stderr (stdout ends with success_rate)
    core::ProgressLine line(std::cerr, "gcp_eval", 10.0, static_cast<long>(cases.size()) * per_case, 0, "episode");
    const core::EvalSummary s = core::evaluate(env, *loaded.policy, cases, per_case, rng, deterministic, &outcomes, true,
                                               [&](long done, double success) { line.tick(done, success); });
    core::writeResults((out / "results.csv").string(), cases, per_case, outcomes);
    writeTrajectories(out / "trajectories.csv", env, cases, per_case, outcomes);
    std::cout << "checkpoint: " << ckpt << " (step " << step << ")\n";
    std::cout << "policy: " << (deterministic ? "deterministic (tanh of the mean)" : "stochastic (sampled actions)") << ", " << per_case
              << " episode" << (per_case == 1 ? "" : "s") << " per case\n";
    std::cout << "results: " << (out / "results.csv").string() << "\n";
    if (!std::isnan(s.mean_time_to_goal)) std::cout << "mean_time_to_goal: " << s.mean_time_to_goal << "\n";
    std::cout << "mean_return: " << s.mean_return << "\n";
    std::cout << "success_rate: " << s.success_rate << std::endl;
    return 0;
  });
}
