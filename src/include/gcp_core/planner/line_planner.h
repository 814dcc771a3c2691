#pragma once
#include <yaml-cpp/yaml.h>

#include "gcp_core/planner/planner.h"

namespace gcp::core {

/// Evenly spaced goals on the straight line from the achieved goal to the final goal, in any goal
/// dimension: the planner of GC-Cartpole (waypoints along x) and GC-Humanoid-Walk (paper sec. 5.1). The
/// segment is split into ceil(distance / goal_spacing) equal parts; a final goal within goal_radius is the
/// whole plan. Every finite goal is answered: HER asks about any achieved position.
class LinePlanner : public Planner {
 public:
  LinePlanner(int goal_dim, double goal_spacing, double goal_radius);
  /// From the YAML key goal_spacing.
  static LinePlanner fromYaml(const YAML::Node& node, int goal_dim, double goal_radius);

  int goalDim() const override { return dim_; }
  PlanResult plan(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& final_goal) const override;
  Matrix firstGoals(const Matrix& from, const Matrix& final_goals) const override;
  double spacing() const { return spacing_; }

 private:
  /// Goals on a segment of this length: one within the goal radius, else one per goal_spacing (rounded up).
  int partsFor(double distance) const;
  int dim_;
  double spacing_, radius_;
};

}  // namespace gcp::core
