// A test's side of sim_node's lock-step topics: publishes actions, records every state it is sent.
#pragma once
#include <gcp_msgs/Action.h>
#include <gcp_msgs/State.h>
#include <ros/ros.h>

#include <mutex>
#include <vector>

namespace gcp::test {

struct SimClient {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<gcp_msgs::Action>("action", 100);
  std::mutex m;
  std::vector<gcp_msgs::State> states;
  ros::Subscriber sub = nh.subscribe<gcp_msgs::State>("state", 1000, [this](const gcp_msgs::StateConstPtr& s) {
    std::lock_guard<std::mutex> l(m);
    states.push_back(*s);
  });

  std::size_t count() {
    std::lock_guard<std::mutex> l(m);
    return states.size();
  }
  gcp_msgs::State last() {
    std::lock_guard<std::mutex> l(m);
    return states.back();
  }
  /// Wait until `n` states arrived or the timeout passed; then `settle` longer to catch extra ones.
  std::size_t waitFor(std::size_t n, double timeout = 3.0, double settle = 0.2) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
    while (count() < n && ros::WallTime::now() < end) ros::WallDuration(0.005).sleep();
    ros::WallDuration(settle).sleep();
    return count();
  }
  void send(std::uint32_t episode, std::uint32_t step, std::vector<float> values) {
    gcp_msgs::Action a;
    a.episode = episode;
    a.step = step;
    a.values = std::move(values);
    pub.publish(a);
  }
  /// Wait until both links are up (up to 5 s): sim_node subscribed to the actions, and this client's state
  /// subscription connected to sim_node's publisher (a state sent before that, as a reset's is, would be lost).
  bool connected() {
    for (int i = 0; i < 100 && (pub.getNumSubscribers() == 0 || sub.getNumPublishers() == 0); ++i)
      ros::WallDuration(0.05).sleep();
    return pub.getNumSubscribers() > 0 && sub.getNumPublishers() > 0;
  }
};

}  // namespace gcp::test
