#include "gcp_core/agent/xgc.h"

namespace gcp::core {

float xgcReward(const Env& env, const Eigen::Ref<const Matrix>& path, const Eigen::Ref<const Vector>& next_obs,
                const Eigen::Ref<const Vector>& bg) {
  float r = env.reached(path, bg) ? 1.f : 0.f;
  if (env.failed(next_obs)) r += env.failureReward();
  return r;
}

bool xgcTerminal(const Env& env, const Eigen::Ref<const Matrix>& path, const Eigen::Ref<const Vector>& next_obs,
                 const Eigen::Ref<const Vector>& fg) {
  return env.failed(next_obs) || (env.goalsTerminal() && env.reached(path, fg));
}

InputBuilder::InputBuilder(const Env& env, bool two_goals, bool deltas)
    : two_(two_goals),
      relative_(env.relativeGoals()),
      deltas_(deltas),
      obs_dim_(env.obsDim()),
      goal_dim_(env.goalDim()),
      dim_(env.obsDim() + (two_goals ? 2 : 1) * (relative_ || !deltas ? 1 : 2) * env.goalDim()),
      oo_(env.obsOffset()),
      os_(env.obsScale()),
      go_(env.goalOffset()),
      gs_(env.goalScale()),
      ds_(env.goalDeltaScale()) {}

void InputBuilder::build(const Eigen::Ref<const Vector>& obs, const Eigen::Ref<const Vector>& ag,
                         const Eigen::Ref<const Vector>& bg, const Eigen::Ref<const Vector>& fg, Eigen::Ref<Vector> out) const {
  const int g = goal_dim_;
  out.head(obs_dim_) = (obs - oo_).cwiseQuotient(os_);
  if (relative_) {
    out.segment(obs_dim_, g) = (bg - ag).cwiseQuotient(ds_);
    if (two_) out.segment(obs_dim_ + g, g) = (fg - ag).cwiseQuotient(ds_);
    return;
  }
  out.segment(obs_dim_, g) = (bg - go_).cwiseQuotient(gs_);
  if (!deltas_) {
    if (two_) out.segment(obs_dim_ + g, g) = (fg - go_).cwiseQuotient(gs_);
    return;
  }
  if (two_) {
    out.segment(obs_dim_ + g, g) = (fg - go_).cwiseQuotient(gs_);
    out.segment(obs_dim_ + 2 * g, g) = (bg - ag).cwiseQuotient(ds_);
    out.segment(obs_dim_ + 3 * g, g) = (fg - ag).cwiseQuotient(ds_);
  } else {
    out.segment(obs_dim_ + g, g) = (bg - ag).cwiseQuotient(ds_);
  }
}

Vector InputBuilder::build(const Vector& obs, const Vector& ag, const Vector& bg, const Vector& fg) const {
  Vector v(dim_);
  build(obs, ag, bg, fg, v);
  return v;
}

}  // namespace gcp::core
