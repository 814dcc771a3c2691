
// planner_node: the planner of an environment of gcp_core behind two services.
//   ~env (string, default dubins_hallway): environment whose YAML names the planner and the map
//   ~config (string): overrides file whose env_config changes the environment (gcp_train --config's)
//   ~run (string): a run folder: the environment its config.yaml holds (~env, if given, must match)
//   ~planner_type (string, default ""): graph | line | ompl instead of the YAML's planner.type
//   ~frame_id (string, default map): frame of the published plan (REP 105)
// Services: plan_path (gcp_msgs/PlanPath), next_goals (gcp_msgs/NextGoals, one call per batch).
// Topics: plan (nav_msgs/Path, 2-D goals), plan_markers (visualization_msgs/MarkerArray).
#include <gcp_msgs/NextGoals.h>
#include <gcp_msgs/PlanPath.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>

#include "gcp_core/env/registry.h"
#include "gcp_core/train/train_config.h"
#include "gcp_core/util/strict_param.h"

namespace gcp::planner {

/// ROS wrapper of a gcp_core planner: requests are checked here, planning is the core's.
class PlannerRos {
 public:
  PlannerRos(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    const std::string run = core::strictParam<std::string>(pnh, "run", "");
    const std::string env = core::strictParam<std::string>(pnh, "env", run.empty() ? "dubins_hallway" : "");
    const std::string config = core::strictParam<std::string>(pnh, "config", "");
    frame_ = core::strictParam<std::string>(pnh, "frame_id", "map");
    YAML::Node cfg = core::environmentOf(env, config, run);
    env_name_ = cfg["name"].as<std::string>();
    const std::string type = core::strictParam<std::string>(pnh, "planner_type", "");
    core::selectPlanner(cfg, type);
    env_ = core::makeEnv(cfg);
    planner_ = core::makePlanner(cfg, *env_);
    path_pub_ = nh.advertise<nav_msgs::Path>("plan", 1, true);
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("plan_markers", 1, true);
    plan_srv_ = nh.advertiseService("plan_path", &PlannerRos::plan, this);
    next_srv_ = nh.advertiseService("next_goals", &PlannerRos::next, this);
    ROS_INFO("planner_node: %s planner (%s) ready (goal dim %d)", env_name_.c_str(), cfg["planner"]["type"].as<std::string>().c_str(),
             planner_->goalDim());
  }

 private:
  bool plan(gcp_msgs::PlanPath::Request& req, gcp_msgs::PlanPath::Response& res) {
    const int g = planner_->goalDim();
    res.goal_dim = static_cast<std::uint32_t>(g);
    if (static_cast<int>(req.achieved_goal.size()) != g || static_cast<int>(req.final_goal.size()) != g) {
      res.message = "achieved_goal and final_goal need " + std::to_string(g) + " values each, got " +
                    std::to_string(req.achieved_goal.size()) + " and " + std::to_string(req.final_goal.size());
      return refuse(res.success, res.message);
    }
    const core::PlanResult p = planner_->plan(Eigen::Map<const core::Vector>(req.achieved_goal.data(), g),
                                              Eigen::Map<const core::Vector>(req.final_goal.data(), g));
    if (!p.ok) {
      res.message = p.message;
      return refuse(res.success, res.message);
    }
    res.goals.assign(p.goals.data(), p.goals.data() + p.goals.size());
    res.success = true;
    publish(p.goals);
    return true;
  }

  bool next(gcp_msgs::NextGoals::Request& req, gcp_msgs::NextGoals::Response& res) {
    const int g = planner_->goalDim();
    if (static_cast<int>(req.goal_dim) != g || req.achieved_goals.size() % g != 0 ||
        req.achieved_goals.size() != req.final_goals.size()) {
      res.message = "next_goals needs goal_dim " + std::to_string(g) + " and as many final goals as achieved goals (multiples of " +
                    std::to_string(g) + "), got goal_dim " + std::to_string(req.goal_dim) + ", " + std::to_string(req.achieved_goals.size()) +
                    " and " + std::to_string(req.final_goals.size()) + " values";
      return refuse(res.success, res.message);
    }
    const auto n = static_cast<Eigen::Index>(req.achieved_goals.size() / g);
    const core::Matrix from = Eigen::Map<const core::Matrix>(req.achieved_goals.data(), g, n);
    const core::Matrix finals = Eigen::Map<const core::Matrix>(req.final_goals.data(), g, n);
    try {
      const core::Matrix first = planner_->firstGoals(from, finals);
      res.first_goals.assign(first.data(), first.data() + first.size());
    } catch (const std::exception& e) {
      res.message = e.what();
      return refuse(res.success, res.message);
    }
    res.success = true;
    return true;
  }

  /// A refused request still answers (success false + message): the service call itself succeeds.
  bool refuse(std::uint8_t& success, const std::string& message) {
    success = false;
    ROS_WARN("planner_node: refused: %s", message.c_str());
    return true;
  }

  void publish(const core::Matrix& goals) {
    if (goals.rows() != 2) return;
    nav_msgs::Path path;
    path.header.stamp = ros::Time::now();
    path.header.frame_id = frame_;
    visualization_msgs::MarkerArray markers;
    visualization_msgs::Marker m;
    m.header = path.header;
    m.ns = "plan";
    m.type = visualization_msgs::Marker::SPHERE_LIST;
    m.scale.x = m.scale.y = m.scale.z = 2 * env_->goalRadius();
    m.color.g = 0.8f;
    m.color.a = 1.0f;
    m.pose.orientation.w = 1.0;
    for (Eigen::Index k = 0; k < goals.cols(); ++k) {
      geometry_msgs::PoseStamped p;
      p.header = path.header;
      p.pose.position.x = goals(0, k);
      p.pose.position.y = goals(1, k);
      p.pose.orientation.w = 1.0;
      path.poses.push_back(p);
      m.points.push_back(p.pose.position);
    }
    markers.markers.push_back(m);
    path_pub_.publish(path);
    marker_pub_.publish(markers);
  }

  std::string env_name_, frame_;
  std::unique_ptr<core::Env> env_;
  std::unique_ptr<core::Planner> planner_;
  ros::Publisher path_pub_, marker_pub_;
  ros::ServiceServer plan_srv_, next_srv_;
};

}  // namespace gcp::planner

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner_node");
  ros::NodeHandle nh, pnh("~");
  try {
    gcp::planner::PlannerRos node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("planner_node: %s", e.what());
    return 2;
  }
  return 0;
}
