#include "ros_planner.h"

#include <gcp_msgs/NextGoals.h>
#include <gcp_msgs/PlanPath.h>

#include <stdexcept>

#include "msg_util.h"

namespace gcp::agent {
namespace {
/// Persistent clients (one connection per service); reconnect once if planner_node was restarted.
template <class Srv>
bool call(ros::ServiceClient& client, Srv& srv, const char* name) {
  if (client.isValid() && client.call(srv)) return true;
  ros::NodeHandle nh;
  client = nh.serviceClient<Srv>(name, true);
  return client.waitForExistence(ros::Duration(5.0)) && client.call(srv);
}
}  // namespace

RosPlanner::RosPlanner(ros::NodeHandle& nh, int goal_dim)
    : goal_dim_(goal_dim), plan_(nh.serviceClient<gcp_msgs::PlanPath>("plan_path", true)),
      next_(nh.serviceClient<gcp_msgs::NextGoals>("next_goals", true)) {}

core::PlanResult RosPlanner::plan(const Eigen::Ref<const core::Vector>& from, const Eigen::Ref<const core::Vector>& goal) const {
  gcp_msgs::PlanPath srv;
  srv.request.achieved_goal = floats(from);
  srv.request.final_goal = floats(goal);
  core::PlanResult r;
  if (!call(plan_, srv, "plan_path")) {
    r.message = "plan_path service call failed (is planner_node running?)";
    return r;
  }
  r.ok = srv.response.success;
  r.message = srv.response.message;
  if (r.ok)
    r.goals = Eigen::Map<const core::Matrix>(srv.response.goals.data(), goal_dim_, static_cast<Eigen::Index>(srv.response.goals.size()) / goal_dim_);
  return r;
}

core::Matrix RosPlanner::firstGoals(const core::Matrix& from, const core::Matrix& final_goals) const {
  gcp_msgs::NextGoals srv;
  srv.request.goal_dim = static_cast<std::uint32_t>(goal_dim_);
  srv.request.achieved_goals = floats(from);
  srv.request.final_goals = floats(final_goals);
  if (!call(next_, srv, "next_goals")) throw std::runtime_error("next_goals service call failed (is planner_node running?)");
  if (!srv.response.success) throw std::runtime_error("planner_node refused a batch: " + srv.response.message);
  if (srv.response.first_goals.size() != static_cast<std::size_t>(from.size()))
    throw std::runtime_error("next_goals answered " + std::to_string(srv.response.first_goals.size()) + " values for " +
                             std::to_string(from.cols()) + " queries");
  return Eigen::Map<const core::Matrix>(srv.response.first_goals.data(), goal_dim_, from.cols());
}

}  // namespace gcp::agent
