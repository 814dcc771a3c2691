// What the rostest clients watch of a running agent: every state, every goal switch and the status, and
// the check that each switch happened at a state within the goal radius of the previous bg.
#pragma once
#include <gcp_msgs/GoalSwitch.h>
#include <gcp_msgs/State.h>
#include <gcp_msgs/TrainingStatus.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

#include "gcp_core/env/env.h"

namespace gcp::test {

class GraphWatch {
 public:
  explicit GraphWatch(ros::NodeHandle& nh) {
    state_sub_ = nh.subscribe<gcp_msgs::State>("state", 1000, [this](const gcp_msgs::StateConstPtr& s) {
      std::lock_guard<std::mutex> l(m_);
      states_[{s->episode, s->step}] = *s;
      latest_ = *s;
      last_state_ = ros::WallTime::now();
      if (first_state_.isZero()) first_state_ = last_state_;
    });
    switch_sub_ = nh.subscribe<gcp_msgs::GoalSwitch>("goal_switch", 1000, [this](const gcp_msgs::GoalSwitchConstPtr& g) {
      std::lock_guard<std::mutex> l(m_);
      switches_.push_back(*g);
    });
    status_sub_ = nh.subscribe<gcp_msgs::TrainingStatus>("status", 10, [this](const gcp_msgs::TrainingStatusConstPtr& s) {
      std::lock_guard<std::mutex> l(m_);
      status_ = s;
      if (!s->done) ++running_reports_;
    });
  }

  /// Wait for the agent's final status (done); false on time-out.
  bool waitDone(double seconds) {
    const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::WallTime::now() < give_up) {
      {
        std::lock_guard<std::mutex> l(m_);
        if (status_ && status_->done) break;
      }
      ros::WallDuration(0.1).sleep();
    }
    ros::WallDuration(0.5).sleep();  // the last messages in flight
    std::lock_guard<std::mutex> l(m_);
    return status_ && status_->done;
  }

  /// Every switch arrived (as many as the agent counted), and each at a received state whose sub-step path
  /// passes within the goal radius of the previous bg.
  void expectSwitchesAtReachedGoals(const core::Env& env) {
    std::lock_guard<std::mutex> l(m_);
    ASSERT_TRUE(status_);
    EXPECT_EQ(status_->goal_switches, switches_.size());
    const int gd = env.goalDim();
    for (const auto& g : switches_) {
      const auto it = states_.find({g.episode, g.step});
      ASSERT_NE(it, states_.end()) << "switch at episode " << g.episode << " step " << g.step << " has no state";
      const auto& path = it->second.achieved_path;
      ASSERT_EQ(path.size() % gd, 0u);
      ASSERT_EQ(g.previous_bg.size(), static_cast<std::size_t>(gd));
      const core::Matrix p = Eigen::Map<const core::Matrix>(path.data(), gd, static_cast<Eigen::Index>(path.size()) / gd);
      EXPECT_TRUE(env.reached(p, Eigen::Map<const core::Vector>(g.previous_bg.data(), gd)))
          << "switch at episode " << g.episode << " step " << g.step << " without reaching the previous bg";
    }
  }

  /// States received that a step produced (not a reset's).
  std::size_t stepStates() {
    std::lock_guard<std::mutex> l(m_);
    std::size_t n = 0;
    for (const auto& kv : states_) n += kv.first.second > 0;
    return n;
  }
  /// The state that arrived last; none before the first.
  std::optional<gcp_msgs::State> latest() {
    std::lock_guard<std::mutex> l(m_);
    return latest_;
  }
  ros::WallTime firstState() {
    std::lock_guard<std::mutex> l(m_);
    return first_state_;
  }
  ros::WallTime lastState() {
    std::lock_guard<std::mutex> l(m_);
    return last_state_;
  }
  /// Wall seconds from the first state received to the last.
  double stateSpan() {
    std::lock_guard<std::mutex> l(m_);
    return (last_state_ - first_state_).toSec();
  }
  gcp_msgs::TrainingStatusConstPtr status() {
    std::lock_guard<std::mutex> l(m_);
    return status_;
  }
  std::size_t switches() {
    std::lock_guard<std::mutex> l(m_);
    return switches_.size();
  }
  /// Status messages published while the run was going (the 1 Hz reports).
  int runningReports() {
    std::lock_guard<std::mutex> l(m_);
    return running_reports_;
  }

 private:
  std::mutex m_;
  ros::WallTime first_state_, last_state_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, gcp_msgs::State> states_;
  std::optional<gcp_msgs::State> latest_;
  std::vector<gcp_msgs::GoalSwitch> switches_;
  gcp_msgs::TrainingStatusConstPtr status_;
  int running_reports_ = 0;
  ros::Subscriber state_sub_, switch_sub_, status_sub_;
};

/// The latest status's step (0 before the first).
inline std::uint64_t stepNow(GraphWatch& watch) {
  const auto s = watch.status();
  return s ? s->steps : 0;
}

/// Wait until the agent has trained past `step` (statuses come at 1 Hz); false on time-out.
inline bool waitStep(GraphWatch& watch, std::uint64_t step, double seconds) {
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < give_up) {
    if (stepNow(watch) > step) return true;
    ros::WallDuration(0.1).sleep();
  }
  return false;
}

/// The pgrep / pkill -f pattern (quoted for the shell) of the node `name`, executable `exe`, of this launch; "" without
/// a /run_id (not under roslaunch). roslaunch gives a node the arguments __name:=name and __log:=.../RUN_ID/name-N.log:
/// matching the launch's /run_id leaves alone any other graph on the machine (a user's training, another test) whose
/// node has the same name.
inline std::string nodePattern(const std::string& exe, const std::string& name) {
  std::string run_id;
  if (!ros::param::get("/run_id", run_id)) return "";
  // "[a]gent_node": the pattern must not match the shell that runs pkill, whose command line holds it
  return "'[" + exe.substr(0, 1) + "]" + exe.substr(1) + " .*__name:=" + name + " .*/" + run_id + "/'";
}

/// SIGKILL the process of the node `name` of this launch (nodePattern), as a crash would.
inline void killNode(const std::string& exe, const std::string& name) {
  const std::string pattern = nodePattern(exe, name);
  ASSERT_FALSE(pattern.empty()) << "no /run_id: not under roslaunch?";
  const std::string cmd = "pkill -KILL -f " + pattern;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

/// The pid of the node `name` of this launch (nodePattern); -1 when there is none.
inline long nodePid(const std::string& exe, const std::string& name) {
  const std::string pattern = nodePattern(exe, name);
  if (pattern.empty()) return -1;
  FILE* p = popen(("pgrep -f " + pattern).c_str(), "r");
  if (p == nullptr) return -1;
  long pid = -1;
  if (std::fscanf(p, "%ld", &pid) != 1) pid = -1;
  pclose(p);
  return pid;
}

/// Whether the process `pid` still runs (a zombie, exited but not yet reaped by roslaunch, does not).
inline bool running(long pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close = line.rfind(')');  // pid (comm) state ...: comm may hold spaces
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
}

}  // namespace gcp::test
