#include "gcp_core/train/evaluator.h"

#include <cmath>
#include <limits>

#include "gcp_core/agent/goal_tracker.h"

namespace gcp::core {

EpisodeOutcome runEpisode(Env& env, const Planner& planner, const AgentSpec& spec, Sac& sac, const InputBuilder& inputs,
                          const EvalCase& c, Rng& rng, bool record) {
  EpisodeOutcome o;
  env.resetTo(c.start, c.goal);
  GoalTracker tracker(planner, spec);
  tracker.reset(env.achievedGoal(), env.envGoal());
  std::vector<Vector> cols;
  Vector input(inputs.dim());
  bool failed = false;
  for (int t = 0; t < env.maxEpisodeSteps(); ++t) {
    const Vector obs = env.observation(), ag = env.achievedGoal();
    const Vector bg = spec.twoGoals() ? tracker.bg() : tracker.goal();
    const Vector fg = spec.twoGoals() ? tracker.fg() : bg;
    inputs.build(obs, ag, bg, fg, input);
    const Vector a = sac.act(input, true, rng).col(0);
    if (record) {
      Vector col(obs.size() + 2 * bg.size() + a.size());
      col << obs, bg, fg, a;
      cols.push_back(col);
    }
    const StepResult r = env.step(a);
    o.ret += r.reward;
    ++o.steps;
    if (o.time_to_goal < 0 && env.reached(r.achieved_path, env.envGoal())) o.time_to_goal = t + 1;
    failed = failed || env.failed(r.obs);
    if (r.terminal || r.truncated) break;
    if (tracker.update(env, r)) ++o.switches;
  }
  o.success = o.time_to_goal > 0 && !failed;
  if (record && !cols.empty()) {
    o.trajectory.resize(cols[0].size(), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t i = 0; i < cols.size(); ++i) o.trajectory.col(static_cast<Eigen::Index>(i)) = cols[i];
  }
  return o;
}

EvalSummary evaluate(Env& env, const Planner& planner, const AgentSpec& spec, Sac& sac, const InputBuilder& inputs,
                     const std::vector<EvalCase>& cases, int episodes_per_case, Rng& rng,
                     std::vector<EpisodeOutcome>* outcomes, bool record) {
  EvalSummary s;
  double ttg = 0;
  int ok = 0;
  for (const auto& c : cases)
    for (int k = 0; k < episodes_per_case; ++k) {
      EpisodeOutcome o = runEpisode(env, planner, spec, sac, inputs, c, rng, record);
      ++s.episodes;
      s.mean_return += o.ret;
      if (o.success) {
        ++ok;
        ttg += o.time_to_goal;
      }
      if (outcomes != nullptr) outcomes->push_back(std::move(o));
    }
  if (s.episodes > 0) {
    s.success_rate = static_cast<double>(ok) / s.episodes;
    s.mean_return /= s.episodes;
  }
  s.mean_time_to_goal = ok > 0 ? ttg / ok : std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace gcp::core
