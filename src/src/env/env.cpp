#include "gcp_core/env/env.h"

namespace gcp::core {

bool goalBehind(const Eigen::Ref<const Vector>& to_goal, const Eigen::Ref<const Vector>& motion) {
  const float n = to_goal.norm() * motion.norm();
  return n > 0 && to_goal.dot(motion) < -0.5f * n;
}

bool Env::reached(const Eigen::Ref<const Matrix>& path, const Eigen::Ref<const Vector>& goal) const {
  const float r2 = goalRadius() * goalRadius();
  for (Eigen::Index k = 0; k < path.cols(); ++k)
    if ((path.col(k) - goal).squaredNorm() < r2) return true;
  return false;
}

void Env::endGoalTerminalStep(StepResult& r, int t, int limit) const {
  const bool hit = reached(r.achieved_path, envGoal());
  r.reward = hit ? 1.f : 0.f;
  r.terminal = hit;
  r.truncated = !hit && t >= limit;
}

}  // namespace gcp::core
