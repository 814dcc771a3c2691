// What agent_node tells the ROS graph: every goal switch on goal_switch with the new bg and fg drawn on
// goal_markers (latched), a 1 Hz status on status (latched), and the trainer's progress lines on rosout.
#pragma once
#include <gcp_msgs/GoalSwitch.h>
#include <gcp_msgs/TrainingStatus.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <sstream>

#include "gcp_core/train/step_source.h"
#include "ros_sim.h"

namespace gcp::agent {

/// The status message of a run's progress (the seam the unit tests use without a master).
gcp_msgs::TrainingStatus statusMessage(const core::TrainProgress& p, std::uint64_t switches, bool done);
/// The goal_switch message of a switch caused by state `s`.
gcp_msgs::GoalSwitch switchMessage(const core::GoalSwitch& sw, const gcp_msgs::State& s);
/// The markers of a switch: the new bg (yellow) and fg (orange) as spheres of the goal radius, in its frame.
visualization_msgs::MarkerArray goalMarkers(const gcp_msgs::GoalSwitch& m, double goal_radius);

/// Publishes goal switches and the 1 Hz status of a run.
class Reporter : public core::TrainObserver {
 public:
  Reporter(ros::NodeHandle& nh, const RosSim& sim, double goal_radius);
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
  ros::Publisher switch_pub_, status_pub_, goal_markers_pub_;
  double goal_radius_;
  core::TrainProgress progress_;
  ros::WallTime last_status_;
  std::uint64_t switches_ = 0;
};

/// Lines written to it go to rosout (the Trainer's progress lines); once the node is shut down, to stdout.
class RosLogBuf : public std::stringbuf {
  int sync() override;
};

}  // namespace gcp::agent
