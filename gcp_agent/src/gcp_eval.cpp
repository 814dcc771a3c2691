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
/// (the first kCaseLines), episode by episode as they end: an evaluation stopped part way keeps every episode it ran,
/// and no episode's steps are held once written.
class EpisodeWriter {
 public:
  EpisodeWriter(const std::filesystem::path& path, const core::Env& env, const std::vector<core::EvalCase>& cases, int per_case)
      : traj_(path), cases_(cases), per_case_(per_case), od_(env.obsDim()), gd_(env.goalDim()), ad_(env.actionDim()) {
    if (!traj_) throw core::UsageError("cannot write " + path.string());
    traj_ << "case,episode,step,obs,bg,fg,action,q\n";
  }

  void add(const core::EpisodeOutcome& o) {
    const std::size_t ci = static_cast<std::size_t>(episodes_ / per_case_);
    const int ep = static_cast<int>(episodes_ % per_case_);
    ++episodes_;
    for (Eigen::Index k = 0; k < o.trajectory.cols(); ++k) {
      const auto c = o.trajectory.col(k);
      traj_ << ci << "," << ep << "," << k << "," << vec(c.head(od_)) << "," << vec(c.segment(od_, gd_)) << ","
            << vec(c.segment(od_ + gd_, gd_)) << "," << vec(c.segment(od_ + 2 * gd_, ad_)) << "," << c[od_ + 2 * gd_ + ad_]
            << "\n";
    }
    traj_.flush();
    reached_ += o.success ? 1 : 0;
    if (ep + 1 < per_case_) return;
    const int reached = reached_;
    reached_ = 0;
    if (ci == kCaseLines) std::cout << "... " << cases_.size() - kCaseLines << " more cases: every episode is in results.csv\n";
    if (ci >= kCaseLines) return;
    if (per_case_ == 1)
      std::cout << "case " << ci << ": goal (" << vec(cases_[ci].goal) << ") " << (o.success ? "reached" : "missed") << " in "
                << o.steps << " steps, return " << o.ret << "\n";
    else
      std::cout << "case " << ci << ": goal (" << vec(cases_[ci].goal) << ") reached in " << reached << " of " << per_case_
                << " episodes\n";
  }

 private:
  std::ofstream traj_;
  const std::vector<core::EvalCase>& cases_;
  int per_case_, od_, gd_, ad_;
  long episodes_ = 0;
  int reached_ = 0;  // of the case at hand
};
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

    // the stream of the run's own evaluation at this step: on the run's evaluation set, the same figures as eval.csv
    core::Rng rng = core::RunRngs::eval(cfg.seed, step, deterministic);
    // long case files: a progress line every 10 s on stderr (stdout ends with success_rate)
    core::ProgressLine line(std::cerr, "gcp_eval", 10.0, static_cast<long>(cases.size()) * per_case, 0, "episode");
    core::ResultsCsv results((out / "results.csv").string(), cases, per_case);
    EpisodeWriter episodes(out / "trajectories.csv", env, cases, per_case);
    const core::EvalSummary s = core::evaluate(
        env, *loaded.policy, cases, per_case, rng, deterministic, nullptr, true,
        [&](long done, double success) { line.tick(done, success); },
        [&](const core::EpisodeOutcome& o) {
          results.add(o);
          episodes.add(o);
        });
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
