#include "reporter.h"

#include <iostream>
#include <stdexcept>

#include "msg_util.h"

namespace gcp::agent {

Reporter::Reporter(ros::NodeHandle& nh, const RosSim& sim, double goal_radius) : sim_(sim), goal_radius_(goal_radius) {
  switch_pub_ = nh.advertise<gcp_msgs::GoalSwitch>("goal_switch", 100);
  goal_markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("goal_markers", 1, true);
  status_pub_ = nh.advertise<gcp_msgs::TrainingStatus>("status", 1, true);
}

void Reporter::waitForListeners(int listeners, double seconds) {
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && static_cast<int>(switch_pub_.getNumSubscribers()) < listeners) {
    if (ros::WallTime::now() > give_up)
      throw std::runtime_error(std::to_string(switch_pub_.getNumSubscribers()) + " of " + std::to_string(listeners) +
                               " listeners subscribed to goal_switch within " + std::to_string(static_cast<int>(seconds)) + " s");
    ros::WallDuration(0.05).sleep();
  }
  if (listeners > 0) ros::WallDuration(1.0).sleep();  // their subscriptions to state and action settle too
}

gcp_msgs::GoalSwitch switchMessage(const core::GoalSwitch& sw, const gcp_msgs::State& s) {
  gcp_msgs::GoalSwitch m;
  m.header.stamp = s.header.stamp;
  m.header.frame_id = s.header.frame_id;
  m.episode = s.episode;
  m.step = s.step;
  m.previous_bg = floats(sw.previous_bg);
  m.new_bg = floats(sw.new_bg);
  m.fg = floats(sw.fg);
  m.plan_left = static_cast<std::uint32_t>(sw.plan_left);
  m.reason = "reached";
  return m;
}

visualization_msgs::MarkerArray goalMarkers(const gcp_msgs::GoalSwitch& m, double goal_radius) {
  visualization_msgs::MarkerArray arr;
  const std::pair<const std::vector<float>*, const char*> goals[] = {{&m.new_bg, "bg"}, {&m.fg, "fg"}};
  for (const auto& [g, name] : goals) {
    visualization_msgs::Marker k;
    k.header = m.header;
    k.ns = name;
    k.type = visualization_msgs::Marker::SPHERE;
    k.action = g->size() >= 2 ? visualization_msgs::Marker::ADD : visualization_msgs::Marker::DELETE;  // 1-D goals: none
    if (g->size() >= 2) {
      k.pose.position.x = (*g)[0];
      k.pose.position.y = (*g)[1];
    }
    k.pose.position.z = 0.05;  // over the map and the plan
    k.pose.orientation.w = 1.0;
    k.scale.x = k.scale.y = 2 * goal_radius;
    k.scale.z = 0.05;
    k.color.r = 1.0f;
    k.color.g = name[0] == 'b' ? 0.9f : 0.5f;
    k.color.a = 0.8f;
    arr.markers.push_back(k);
  }
  return arr;
}

gcp_msgs::TrainingStatus statusMessage(const core::TrainProgress& p, std::uint64_t switches, bool done) {
  gcp_msgs::TrainingStatus st;
  st.steps = static_cast<std::uint64_t>(p.step);
  st.steps_per_second = static_cast<float>(p.steps_per_second);
  st.success_rate = static_cast<float>(p.success_rate);
  st.critic_loss = p.last_update.critic_loss;
  st.actor_loss = p.last_update.actor_loss;
  st.temperature = p.last_update.alpha;  // the temperature after the latest update (0 before the first)
  st.goal_switches = switches;
  st.done = done;
  return st;
}

void Reporter::onSwitch(const core::GoalSwitch& sw) {
  const gcp_msgs::GoalSwitch m = switchMessage(sw, sim_.last());
  switch_pub_.publish(m);
  goal_markers_pub_.publish(goalMarkers(m, goal_radius_));
  ++switches_;
}

void Reporter::onStep(const core::TrainProgress& p) {
  progress_ = p;
  const ros::WallTime now = ros::WallTime::now();
  if ((now - last_status_).toSec() >= 1.0) {
    last_status_ = now;
    publish();
  }
}

void Reporter::publish(bool done) {
  gcp_msgs::TrainingStatus st = statusMessage(progress_, switches_, done);
  st.header.stamp = ros::Time::now();
  status_pub_.publish(st);
}

int RosLogBuf::sync() {
  std::string s = str();
  while (!s.empty() && s.back() == '\n') s.pop_back();
  const bool up = ros::ok();  // shut down (rosnode kill): rosconsole prints no more
  if (!s.empty() && up) ROS_INFO("%s", s.c_str());
  if (!s.empty() && !up) std::cout << s << std::endl;
  str("");
  return 0;
}

}  // namespace gcp::agent
