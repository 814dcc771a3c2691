// What agent_node tells the ROS graph: every goal switch on goal_switch, a 1 Hz status on status (latched),
// and the trainer's progress lines on rosout.
#pragma once
#include <ros/ros.h>

#include <sstream>

#include "gcp_core/train/step_source.h"
#include "ros_sim.h"

namespace gcp::agent {

/// Publishes goal switches and the 1 Hz status of a run.
class Reporter : public core::TrainObserver {
 public:
  Reporter(ros::NodeHandle& nh, const RosSim& sim);
  /// Wait until `listeners` nodes subscribe to goal_switch (a recorder started with the launch file).
  void waitForListeners(int listeners, double seconds);
  void onSwitch(const core::GoalSwitch& sw) override;
  void onStep(const core::TrainProgress& p) override;
  /// Publish the status now; `done` marks the latched last word of a run.
  void publish(bool done = false);

  core::TrainProgress& progress() { return progress_; }
  std::uint64_t switches() const { return switches_; }

 private:
  const RosSim& sim_;
  ros::Publisher switch_pub_, status_pub_;
  core::TrainProgress progress_;
  ros::WallTime last_status_;
  std::uint64_t switches_ = 0;
};

/// Lines written to it go to rosout (the Trainer's progress lines).
class RosLogBuf : public std::stringbuf {
  int sync() override;
};

}  // namespace gcp::agent
