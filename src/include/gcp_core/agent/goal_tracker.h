#pragma once
#include <string>
#include <utility>

#include "gcp_core/agent/agent_spec.h"
#include "gcp_core/env/env.h"
#include "gcp_core/planner/planner.h"

namespace gcp::core {

/// A behavioural-goal switch, as published on goal_switch.
struct GoalSwitch {
  Vector previous_bg, new_bg, fg;
  int plan_left = 0;  ///< goals left in the new plan
};

/// Acting-time plan and goals of the xGC-MDP: the plan is recomputed only when its first goal is reached
/// (eq. 3); bg = plan[0]; the conditioning fg is plan[min(N, len) - 1] for GCP-N, the final goal otherwise.
class GoalTracker {
 public:
  GoalTracker(const Planner& planner, const AgentSpec& spec) : planner_(planner), spec_(spec) {}
  /// New episode: plan from phi(s_0) to the environment goal. Throws std::runtime_error if there is no plan.
  void reset(const Vector& achieved, const Vector& env_goal);
  /// After a step: replan if bg was reached by any sub-step. Returns true on a switch (see lastSwitch()).
  bool update(const Env& env, const StepResult& step);

  const Vector& bg() const { return bg_; }
  /// The second conditioning goal of GCP agents.
  Vector fg() const;
  /// The single goal of one-goal agents: the final goal (sac_her) or bg (sac_her_seq).
  Vector goal() const { return spec_.kind == AgentSpec::Kind::SacHer ? env_goal_ : bg_; }
  /// The goal stored as "bg" in the replay buffer: bg for GCP, the conditioning goal otherwise.
  Vector storedBg() const { return spec_.twoGoals() ? bg_ : goal(); }
  /// What the networks are conditioned on now, (bg, fg): bg and the GCP agents' fg, or the single goal twice.
  std::pair<Vector, Vector> conditioning() const { return {storedBg(), spec_.twoGoals() ? fg() : storedBg()}; }
  const Matrix& plan() const { return plan_; }
  const GoalSwitch& lastSwitch() const { return last_; }
  int switches() const { return switches_; }

 private:
  void replan(const Vector& from);
  const Planner& planner_;
  AgentSpec spec_;
  Matrix plan_;
  Vector bg_, env_goal_;
  GoalSwitch last_;
  int switches_ = 0;
};

}  // namespace gcp::core
