// planner_node as a core Planner: agent_node's plans come from its services plan_path and next_goals.
#pragma once
#include <gcp_msgs/NextGoals.h>
#include <gcp_msgs/PlanPath.h>
#include <ros/ros.h>

#include "gcp_core/planner/planner.h"
#include "patient_call.h"

namespace gcp::agent {

/// planner_node's answers as the core's (the seam the unit tests use without a master): a plan, refused or not.
core::PlanResult toPlanResult(const gcp_msgs::PlanPath::Response& res, int goal_dim);
/// The first goals of `queries` batched queries; throws core::PlanRefused on a refusal, std::runtime_error on a
/// wrong size.
core::Matrix toFirstGoals(const gcp_msgs::NextGoals::Response& res, Eigen::Index queries, int goal_dim);

/// A core Planner whose answers come from planner_node's services.
class RosPlanner : public core::Planner {
 public:
  /// Calls that fail or time out are retried until planner_node answers again (`patience`).
  RosPlanner(ros::NodeHandle& nh, int goal_dim, const Patience& patience = {});
  int goalDim() const override { return goal_dim_; }
  core::PlanResult plan(const Eigen::Ref<const core::Vector>& from, const Eigen::Ref<const core::Vector>& goal) const override;
  core::Matrix firstGoals(const core::Matrix& from, const core::Matrix& final_goals) const override;
  bool remote() const override { return true; }

 private:
  int goal_dim_;
  Patience patience_;
  mutable ros::ServiceClient plan_, next_;
};

}  // namespace gcp::agent
