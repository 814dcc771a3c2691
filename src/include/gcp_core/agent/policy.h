#pragma once
#include <memory>

#include "gcp_core/agent/agent_spec.h"
#include "gcp_core/agent/xgc.h"
#include "gcp_core/env/env.h"
#include "gcp_core/planner/planner.h"
#include "gcp_core/sac/sac.h"

namespace gcp::core {

/// A goal-conditioned policy: the agent's rules (which goals it conditions on), the planner that supplies them,
/// the network input builder and SAC's networks. Training owns one; gcp_eval, gcp_probe and agent_node load one
/// from a run folder (loadRun) without the trainer's second environment and replay buffer.
class Policy {
 public:
  /// Networks initialised from `init`; `planner` plans the goals (its goal size must match the environment's).
  Policy(const AgentSpec& spec, const Env& env, std::unique_ptr<Planner> planner, bool goal_deltas, const SacConfig& sac, Rng& init);

  const AgentSpec& spec() const { return spec_; }
  const Planner& planner() const { return *planner_; }
  const InputBuilder& inputs() const { return inputs_; }
  Sac& sac() { return *sac_; }
  const Sac& sac() const { return *sac_; }

  /// The action for (obs, ag, bg, fg): sampled from `rng` (SAC's stochastic policy), or tanh of the mean.
  Vector act(const Vector& obs, const Vector& ag, const Vector& bg, const Vector& fg, bool deterministic, Rng& rng);
  /// min Q(s, bg, fg, a) of the critics.
  float q(const Vector& obs, const Vector& ag, const Vector& bg, const Vector& fg, const Vector& action);

 private:
  AgentSpec spec_;
  std::unique_ptr<Planner> planner_;
  InputBuilder inputs_;
  std::unique_ptr<Sac> sac_;
  Vector input_;
};

}  // namespace gcp::core
