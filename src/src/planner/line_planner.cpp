#include "gcp_core/planner/line_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gcp_core/util/yaml_util.h"

namespace gcp::core {
LinePlanner::LinePlanner(int goal_dim, double goal_spacing, double goal_radius)
    : dim_(goal_dim), spacing_(goal_spacing), radius_(goal_radius) {
  if (dim_ < 1) throw UsageError("line planner needs a goal dimension >= 1");
  if (!(spacing_ > 0) || !std::isfinite(spacing_)) throw UsageError("planner goal_spacing must be a positive finite number");
}

LinePlanner LinePlanner::fromYaml(const YAML::Node& node, int goal_dim, double goal_radius) {
  return LinePlanner(goal_dim, as<double>(need(node, "goal_spacing", "planner"), "planner.goal_spacing"), goal_radius);
}

int LinePlanner::partsFor(double distance) const {
  return distance < radius_ ? 1 : std::max(1, static_cast<int>(std::ceil(distance / spacing_ - 1e-9)));
}

PlanResult LinePlanner::plan(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& goal) const {
  PlanResult r;
  if (from.size() != dim_ || goal.size() != dim_) {
    r.message = "planner expects " + std::to_string(dim_) + "-D start and goal, got " + std::to_string(from.size()) + " and " +
                std::to_string(goal.size());
    return r;
  }
  if (!from.allFinite() || !goal.allFinite()) {
    r.message = "start or goal is not finite";
    return r;
  }
  const int parts = partsFor((goal - from).norm());
  r.goals.resize(dim_, parts);
  for (int k = 1; k <= parts; ++k) r.goals.col(k - 1) = from + (goal - from) * (static_cast<float>(k) / parts);
  r.goals.col(parts - 1) = goal;
  r.ok = true;
  return r;
}

Matrix LinePlanner::firstGoals(const Matrix& from, const Matrix& final_goals) const {
  Matrix out(dim_, from.cols());
  for (Eigen::Index i = 0; i < from.cols(); ++i) {
    const Vector f = from.col(i), g = final_goals.col(i);
    const double d = (g - f).norm();
    if (!std::isfinite(d)) throw PlanRefused("planner failed on a batched query: start or goal is not finite");
    const int parts = partsFor(d);
    out.col(i) = parts == 1 ? g : Vector(f + (g - f) / static_cast<float>(parts));
  }
  return out;
}

}  // namespace gcp::core
