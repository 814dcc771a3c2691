#include "ros_planner.h"

#include <stdexcept>

#include "msg_util.h"
#include "patient_call.h"

namespace gcp::agent {

core::PlanResult toPlanResult(const gcp_msgs::PlanPath::Response& res, int goal_dim) {
  core::PlanResult r;
  r.ok = res.success;
  r.message = res.message;
  if (r.ok && (res.goals.empty() || res.goals.size() % static_cast<std::size_t>(goal_dim) != 0)) {
    r.ok = false;
    r.message = "plan_path answered " + std::to_string(res.goals.size()) + " values, not a whole number of " + std::to_string(goal_dim) + "-D goals";
  }
  if (r.ok) r.goals = Eigen::Map<const core::Matrix>(res.goals.data(), goal_dim, static_cast<Eigen::Index>(res.goals.size()) / goal_dim);
  return r;
}

core::Matrix toFirstGoals(const gcp_msgs::NextGoals::Response& res, Eigen::Index queries, int goal_dim) {
  if (!res.success) throw core::PlanRefused("planner_node refused a batch: " + res.message);
  if (res.first_goals.size() != static_cast<std::size_t>(queries * goal_dim))
    throw std::runtime_error("next_goals answered " + std::to_string(res.first_goals.size()) + " values for " + std::to_string(queries) +
                             " queries");
  return Eigen::Map<const core::Matrix>(res.first_goals.data(), goal_dim, queries);
}

RosPlanner::RosPlanner(ros::NodeHandle& nh, int goal_dim, const Patience& patience)
    : goal_dim_(goal_dim), patience_(patience), plan_(nh.serviceClient<gcp_msgs::PlanPath>("plan_path", true)),
      next_(nh.serviceClient<gcp_msgs::NextGoals>("next_goals", true)) {}

core::PlanResult RosPlanner::plan(const Eigen::Ref<const core::Vector>& from, const Eigen::Ref<const core::Vector>& goal) const {
  gcp_msgs::PlanPath srv;
  srv.request.achieved_goal = floats(from);
  srv.request.final_goal = floats(goal);
  callPatiently(plan_, srv, "plan_path", "planner_node", patience_);  // a planner that is down is waited for, not a refusal
  return toPlanResult(srv.response, goal_dim_);
}

core::Matrix RosPlanner::firstGoals(const core::Matrix& from, const core::Matrix& final_goals) const {
  gcp_msgs::NextGoals srv;
  srv.request.goal_dim = static_cast<std::uint32_t>(goal_dim_);
  srv.request.achieved_goals = floats(from);
  srv.request.final_goals = floats(final_goals);
  callPatiently(next_, srv, "next_goals", "planner_node", patience_);
  return toFirstGoals(srv.response, from.cols(), goal_dim_);
}

}  // namespace gcp::agent
