#pragma once
#include <fstream>
#include <functional>
#include <istream>
#include <limits>
#include <string>
#include <vector>

#include "gcp_core/agent/policy.h"
#include "gcp_core/env/env.h"
#include "gcp_core/train/step_source.h"

namespace gcp::core {

/// Outcome of one evaluation episode.
struct EpisodeOutcome {
  bool success = false;
  int steps = 0;
  int time_to_goal = -1;  ///< first step at which the final goal was reached, -1 if never
  float ret = 0.f;        ///< sum of the environment's rewards
  int switches = 0;
  Matrix trajectory;      ///< rows: obs, bg, fg (conditioning), action, min Q(s, bg, fg, a); a column per step (on request)
  std::string refusal;    ///< the planner's refusal that ended the episode (a failure), if one did
  /// The critic's value of the start, min Q(s_0, bg_0, fg_0, a_0) for the first action taken (the paper's V(s_0) of
  /// Figure 4(b) and 12 where the policy is deterministic).
  float value0 = std::numeric_limits<float>::quiet_NaN();
  /// The return the critic estimates, from this episode: sum of gamma^k r_{k+1} of the agent's MDP (the xGC reward
  /// for bg_k) until the learning terminal of fg_0, the conditioning final goal at the start (the paper's MC(0, N)).
  float mc_return = 0.f;
};

/// Aggregate over an evaluation set.
struct EvalSummary {
  double success_rate = 0, mean_time_to_goal = 0, mean_return = 0;
  int episodes = 0, episodes_per_case = 0;
  std::vector<float> value0, mc_return;  ///< each episode's EpisodeOutcome figures, case by case
};

/// Run one episode from a case, stepping through `source`; `rules` (the same environment) judges goals and
/// failures. The policy samples its actions from `rng` (the paper's evaluation: SAC's stochastic policy), or
/// with `deterministic` takes tanh of its mean. The observer hears of every goal switch.
EpisodeOutcome runEpisode(StepSource& source, const Env& rules, Policy& policy, const EvalCase& c, Rng& rng, bool deterministic,
                          bool record, TrainObserver* observer = nullptr);
/// The same, stepping `env` in process.
EpisodeOutcome runEpisode(Env& env, Policy& policy, const EvalCase& c, Rng& rng, bool deterministic, bool record);
/// Success rate, mean time to goal (successful episodes; NaN if none) and mean return over cases, each case
/// run `episodes_per_case` times.
/// `progress`, when given, hears after each episode how many are done and what share of them succeeded; `each`, when
/// given, gets each episode's outcome as it ends (case by case), so a caller can write it out and keep nothing.
EvalSummary evaluate(Env& env, Policy& policy, const std::vector<EvalCase>& cases, int episodes_per_case, Rng& rng,
                     bool deterministic, std::vector<EpisodeOutcome>* outcomes = nullptr, bool record = false,
                     const std::function<void(long done, double success)>& progress = nullptr,
                     const std::function<void(const EpisodeOutcome&)>& each = nullptr);

/// results.csv of an evaluation: one row per episode (case, episode, start, goal, success, steps, time_to_goal,
/// return, goal_switches), written and flushed as each episode ends, so an evaluation stopped part way keeps every
/// episode it finished. gcp_eval and agent_node's execute mode both write it, so the two agree byte for byte on the
/// same run, cases and seed.
class ResultsCsv {
 public:
  /// Creates (truncates) `path` with its header; throws UsageError when it cannot.
  ResultsCsv(const std::string& path, const std::vector<EvalCase>& cases, int episodes_per_case);
  /// The next episode's row, in evaluate()'s order (case by case, each case's episodes in turn).
  void add(const EpisodeOutcome& o);
  long rows() const { return rows_; }

 private:
  std::ofstream out_;
  const std::vector<EvalCase>& cases_;
  int per_case_;
  long rows_ = 0;
};

/// The whole of results.csv at once, `outcomes` ordered case by case as evaluate() returns them.
void writeResults(const std::string& path, const std::vector<EvalCase>& cases, int episodes_per_case,
                  const std::vector<EpisodeOutcome>& outcomes);

/// Cases from a CSV with columns start and goal (values separated by spaces), checked against the environment's
/// start and goal sizes; throws UsageError naming the file and line of a bad row.
std::vector<EvalCase> readCases(const std::string& path, const Env& env);
/// The same from a stream; `origin` names it in messages (the file's path).
std::vector<EvalCase> readCases(std::istream& in, const std::string& origin, const Env& env);

}  // namespace gcp::core
