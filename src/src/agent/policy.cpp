#include "gcp_core/agent/policy.h"

namespace gcp::core {

Policy::Policy(const AgentSpec& spec, const Env& env, std::unique_ptr<Planner> planner, bool goal_deltas, const SacConfig& sac, Rng& init)
    : spec_(spec), planner_(std::move(planner)), inputs_(env, spec.twoGoals(), goal_deltas), input_(inputs_.dim()) {
  if (planner_->goalDim() != env.goalDim())
    throw UsageError("the planner plans " + std::to_string(planner_->goalDim()) + "-D goals, " + env.name() + " has " +
                     std::to_string(env.goalDim()) + "-D goals");
  sac_ = std::make_unique<Sac>(inputs_.dim(), env.actionDim(), sac, init);
}

Vector Policy::act(const Vector& obs, const Vector& ag, const Vector& bg, const Vector& fg, bool deterministic, Rng& rng) {
  inputs_.build(obs, ag, bg, fg, input_);
  return sac_->act(input_, deterministic, rng).col(0);
}

float Policy::q(const Vector& obs, const Vector& ag, const Vector& bg, const Vector& fg, const Vector& action) {
  inputs_.build(obs, ag, bg, fg, input_);
  return sac_->q(input_, action)[0];
}

}  // namespace gcp::core
