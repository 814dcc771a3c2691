// The ROS side of agent_node: sim_node as a core StepSource, planner_node as a core Planner, and a
// TrainObserver that publishes goal switches and status. Each adapts one gcp_core interface to topics
// and services; no learning happens here.
#pragma once
#include <gcp_msgs/Action.h>
#include <gcp_msgs/GoalSwitch.h>
#include <gcp_msgs/NextGoals.h>
#include <gcp_msgs/PlanPath.h>
#include <gcp_msgs/Reset.h>
#include <gcp_msgs/State.h>
#include <gcp_msgs/TrainingStatus.h>
#include <ros/ros.h>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <sstream>

#include "gcp_core/train/trainer.h"

namespace gcp::agent {

/// Message arrays to and from core vectors.
inline core::Vector vec(const std::vector<float>& v) { return Eigen::Map<const core::Vector>(v.data(), static_cast<Eigen::Index>(v.size())); }
inline std::vector<float> floats(const Eigen::Ref<const core::Matrix>& m) { return {m.data(), m.data() + m.size()}; }

/// A core Planner whose answers come from planner_node's services.
class RosPlanner : public core::Planner {
 public:
  RosPlanner(ros::NodeHandle& nh, int goal_dim)
      : goal_dim_(goal_dim), plan_(nh.serviceClient<gcp_msgs::PlanPath>("plan_path", true)),
        next_(nh.serviceClient<gcp_msgs::NextGoals>("next_goals", true)) {}
  int goalDim() const override { return goal_dim_; }

  core::PlanResult plan(const Eigen::Ref<const core::Vector>& from, const Eigen::Ref<const core::Vector>& goal) const override {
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

  core::Matrix firstGoals(const core::Matrix& from, const core::Matrix& final_goals) const override {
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

 private:
  /// Persistent clients (one connection per service); reconnect once if planner_node was restarted.
  template <class Srv>
  static bool call(ros::ServiceClient& client, Srv& srv, const char* name) {
    if (client.isValid() && client.call(srv)) return true;
    ros::NodeHandle nh;
    client = nh.serviceClient<Srv>(name, true);
    return client.waitForExistence(ros::Duration(5.0)) && client.call(srv);
  }
  int goal_dim_;
  mutable ros::ServiceClient plan_, next_;
};

/// sim_node as a core StepSource: reset over the service, actions and states over the topics (lock-step).
class RosSim : public core::StepSource {
 public:
  RosSim(ros::NodeHandle& nh, const core::Env& rules) : rules_(rules) {
    action_pub_ = nh.advertise<gcp_msgs::Action>("action", 10);
    state_sub_ = nh.subscribe("state", 100, &RosSim::onState, this, ros::TransportHints().tcpNoDelay());
    reset_ = nh.serviceClient<gcp_msgs::Reset>("reset", true);
  }

  /// Wait until sim_node serves reset and both topics are connected.
  void connect(double seconds) {
    const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && (!reset_.exists() || action_pub_.getNumSubscribers() == 0 || state_sub_.getNumPublishers() == 0)) {
      if (ros::WallTime::now() > give_up)
        throw std::runtime_error("sim_node not connected within " + std::to_string(static_cast<int>(seconds)) +
                                 " s (reset service, state and action topics): is it running, in lockstep mode?");
      ros::WallDuration(0.05).sleep();
    }
  }

  core::EpisodeStart reset() override { return start(gcp_msgs::Reset::Request()); }
  core::EpisodeStart resetTo(const core::EvalCase& c) override {
    gcp_msgs::Reset::Request req;
    req.start = floats(c.start);
    req.goal = floats(c.goal);
    return start(req);
  }

  void begin(const core::Vector& action) override {
    gcp_msgs::Action msg;
    msg.episode = last_.episode;
    msg.step = last_.step;
    msg.values = floats(action);
    action_pub_.publish(msg);
  }

  core::StepResult finish() override {
    last_ = next(last_.episode, last_.step + 1);
    core::StepResult r;
    r.obs = vec(last_.observation);
    const Eigen::Index gd = rules_.goalDim();
    if (last_.achieved_path.empty() || last_.achieved_path.size() % gd != 0)
      throw std::runtime_error("state " + std::to_string(last_.step) + " has an achieved path of " + std::to_string(last_.achieved_path.size()) +
                               " values; expected a multiple of the goal size " + std::to_string(gd));
    r.achieved_path = Eigen::Map<const core::Matrix>(last_.achieved_path.data(), gd, static_cast<Eigen::Index>(last_.achieved_path.size()) / gd);
    r.terminal = last_.terminal;
    r.truncated = last_.truncated;
    r.absorbing = last_.absorbing;
    r.reward = last_.reward;
    return r;
  }

  /// The latest state received (what a goal switch is stamped with).
  const gcp_msgs::State& last() const { return last_; }

 private:
  core::EpisodeStart start(gcp_msgs::Reset::Request req) {
    gcp_msgs::Reset srv;
    srv.request = std::move(req);
    if (!reset_.call(srv)) throw std::runtime_error("sim_node's reset service call failed (is sim_node running?)");
    if (!srv.response.success) throw core::UsageError("sim_node refused the reset: " + srv.response.message);
    last_ = srv.response.state;
    if (static_cast<int>(last_.observation.size()) != rules_.obsDim() || static_cast<int>(last_.achieved_goal.size()) != rules_.goalDim())
      throw core::UsageError("sim_node's states have " + std::to_string(last_.observation.size()) + "-D observations and " +
                             std::to_string(last_.achieved_goal.size()) + "-D goals; " + rules_.name() + " has " +
                             std::to_string(rules_.obsDim()) + " and " + std::to_string(rules_.goalDim()) +
                             ": give sim_node and agent_node the same ~env");
    return {vec(last_.observation), vec(last_.achieved_goal), vec(last_.env_goal)};
  }

  void onState(const gcp_msgs::State& s) {
    std::lock_guard<std::mutex> l(m_);
    states_.push_back(s);
    cv_.notify_all();
  }

  /// Wait for the state (episode, step), dropping older ones (the reset state also comes on the topic).
  gcp_msgs::State next(std::uint32_t episode, std::uint32_t step) {
    std::unique_lock<std::mutex> l(m_);
    for (;;) {
      while (!states_.empty()) {
        gcp_msgs::State s = std::move(states_.front());
        states_.pop_front();
        if (s.episode == episode && s.step == step) return s;
      }
      if (!cv_.wait_for(l, std::chrono::seconds(10), [&] { return !states_.empty() || !ros::ok(); }) || !ros::ok())
        throw std::runtime_error("no state for episode " + std::to_string(episode) + " step " + std::to_string(step) +
                                 " within 10 s (is sim_node running in lockstep mode?)");
    }
  }

  const core::Env& rules_;
  ros::Publisher action_pub_;
  ros::Subscriber state_sub_;
  ros::ServiceClient reset_;
  gcp_msgs::State last_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<gcp_msgs::State> states_;
};

/// Publishes goal switches and the 1 Hz status of a run.
class Reporter : public core::TrainObserver {
 public:
  Reporter(ros::NodeHandle& nh, const RosSim& sim, const core::Sac& sac) : sim_(sim), sac_(sac) {
    switch_pub_ = nh.advertise<gcp_msgs::GoalSwitch>("goal_switch", 100);
    status_pub_ = nh.advertise<gcp_msgs::TrainingStatus>("status", 1, true);
  }

  /// Wait until `listeners` nodes subscribe to goal_switch (a recorder started with the launch file).
  void waitForListeners(int listeners, double seconds) {
    const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && static_cast<int>(switch_pub_.getNumSubscribers()) < listeners) {
      if (ros::WallTime::now() > give_up)
        throw std::runtime_error(std::to_string(switch_pub_.getNumSubscribers()) + " of " + std::to_string(listeners) +
                                 " listeners subscribed to goal_switch within " + std::to_string(static_cast<int>(seconds)) + " s");
      ros::WallDuration(0.05).sleep();
    }
    if (listeners > 0) ros::WallDuration(1.0).sleep();  // their subscriptions to state and action settle too
  }

  void onSwitch(const core::GoalSwitch& sw) override {
    const gcp_msgs::State& s = sim_.last();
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
    switch_pub_.publish(m);
    ++switches_;
  }

  void onStep(const core::TrainProgress& p) override {
    progress_ = p;
    const ros::WallTime now = ros::WallTime::now();
    if ((now - last_status_).toSec() >= 1.0) {
      last_status_ = now;
      publish();
    }
  }

  /// Publish the status now; `done` marks the latched last word of a run.
  void publish(bool done = false) {
    gcp_msgs::TrainingStatus st;
    st.header.stamp = ros::Time::now();
    st.steps = static_cast<std::uint64_t>(progress_.step);
    st.steps_per_second = static_cast<float>(progress_.steps_per_second);
    st.success_rate = static_cast<float>(progress_.success_rate);
    st.critic_loss = progress_.last_update.critic_loss;
    st.actor_loss = progress_.last_update.actor_loss;
    st.temperature = sac_.alpha();
    st.goal_switches = switches_;
    st.done = done;
    status_pub_.publish(st);
  }

  core::TrainProgress& progress() { return progress_; }
  std::uint64_t switches() const { return switches_; }

 private:
  const RosSim& sim_;
  const core::Sac& sac_;
  ros::Publisher switch_pub_, status_pub_;
  core::TrainProgress progress_;
  ros::WallTime last_status_;
  std::uint64_t switches_ = 0;
};

/// Lines written to it go to rosout (the Trainer's progress lines).
class RosLogBuf : public std::stringbuf {
  int sync() override {
    std::string s = str();
    while (!s.empty() && s.back() == '\n') s.pop_back();
    if (!s.empty()) ROS_INFO("%s", s.c_str());
    str("");
    return 0;
  }
};

}  // namespace gcp::agent
