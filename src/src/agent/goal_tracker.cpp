#include "gcp_core/agent/goal_tracker.h"

#include <stdexcept>

namespace gcp::core {

void GoalTracker::replan(const Vector& from) {
  const PlanResult p = planner_.plan(from, env_goal_);
  if (!p.ok) throw PlanRefused("planner: " + p.message);
  plan_ = p.goals;
  bg_ = plan_.col(0);
}

void GoalTracker::reset(const Vector& achieved, const Vector& env_goal) {
  env_goal_ = env_goal;
  switches_ = 0;
  replan(achieved);
}

bool GoalTracker::update(const Env& env, const StepResult& step) {
  if (!env.reached(step.achieved_path, bg_)) return false;
  last_.previous_bg = bg_;
  replan(step.achieved_path.col(step.achieved_path.cols() - 1));
  last_.new_bg = bg_;
  last_.fg = fg();
  last_.plan_left = static_cast<int>(plan_.cols());
  ++switches_;
  return true;
}

Vector GoalTracker::fg() const {
  const Eigen::Index k = spec_.fgIndex(plan_.cols());
  return k < 0 ? env_goal_ : Vector(plan_.col(k));
}

}  // namespace gcp::core
