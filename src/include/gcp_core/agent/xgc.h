#pragma once
#include "gcp_core/agent/agent_spec.h"
#include "gcp_core/env/env.h"

namespace gcp::core {

/// Reward of the xGC-MDP: 1[s_{t+1} in S_bg] plus the failure reward where s_{t+1} is a failure state.
/// With bg = g it is also the standard GC-MDP reward.
float xgcReward(const Env& env, const Eigen::Ref<const Matrix>& path, const Eigen::Ref<const Vector>& next_obs,
                const Eigen::Ref<const Vector>& bg);
/// Learning terminal T(fg) for the conditioning final goal: a failure, or fg reached where goals are terminal.
bool xgcTerminal(const Env& env, const Eigen::Ref<const Matrix>& path, const Eigen::Ref<const Vector>& next_obs,
                 const Eigen::Ref<const Vector>& fg);

/// Builds network inputs from (observation, achieved goal, goals): normalised observation, normalised goals,
/// and with `deltas` each goal relative to the achieved goal (on the environment's delta scale); only the relative
/// goals where the environment's goals are relative. Two goals for GCP agents, one otherwise.
class InputBuilder {
 public:
  InputBuilder(const Env& env, bool two_goals, bool deltas = true);
  int dim() const { return dim_; }
  /// Write one input column.
  void build(const Eigen::Ref<const Vector>& obs, const Eigen::Ref<const Vector>& ag, const Eigen::Ref<const Vector>& bg,
             const Eigen::Ref<const Vector>& fg, Eigen::Ref<Vector> out) const;
  Vector build(const Vector& obs, const Vector& ag, const Vector& bg, const Vector& fg) const;

 private:
  bool two_, relative_, deltas_;
  int obs_dim_, goal_dim_, dim_;
  Vector oo_, os_, go_, gs_, ds_;
};

}  // namespace gcp::core
