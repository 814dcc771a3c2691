// sim_node as a core StepSource: reset over its service, actions and states over its topics, in lock-step.
#pragma once
#include <gcp_msgs/Reset.h>
#include <gcp_msgs/State.h>
#include <ros/ros.h>

#include <condition_variable>
#include <deque>
#include <mutex>

#include "gcp_core/env/env.h"
#include "gcp_core/train/step_source.h"
#include "patient_call.h"

namespace gcp::agent {

/// A sim_node state as the core's step result (the seam the adapters' unit tests use without a master); throws
/// std::runtime_error when its achieved path is not a whole number of goals of `rules`.
core::StepResult toStepResult(const gcp_msgs::State& s, const core::Env& rules);
/// What makes a state unusable for `rules` (sizes, NaN or infinite values), or "" when it is well formed; RosSim drops
/// such states (a stray publisher on `state`) with a warning instead of letting them end the run.
std::string malformed(const gcp_msgs::State& s, const core::Env& rules);
/// The first state of an episode; throws core::UsageError when its sizes are not those of `rules` (sim_node runs
/// another environment).
core::EpisodeStart toEpisodeStart(const gcp_msgs::State& s, const core::Env& rules);

/// sim_node as a core StepSource: reset over the service, actions and states over the topics (lock-step).
class RosSim : public core::StepSource {
 public:
  /// `rules`: the same environment as sim_node's, for the sizes its states must have.
  /// A reset that fails or times out is retried until sim_node answers again (`patience`); a state that does not
  /// come within patience.state_s ends the step with core::SourceLost.
  RosSim(ros::NodeHandle& nh, const core::Env& rules, const Patience& patience = {});
  /// Wait until sim_node serves reset and both topics are connected; throws after `seconds`.
  void connect(double seconds);

  /// A training draw made by sim_node with `draw`'s state, which comes back advanced.
  core::EpisodeStart reset(core::Rng& draw) override;
  core::EpisodeStart resetTo(const core::EvalCase& c) override;
  void begin(const core::Vector& action) override;
  core::StepResult finish() override;

  /// The latest state received (what a goal switch is stamped with).
  const gcp_msgs::State& last() const { return last_; }

 private:
  core::EpisodeStart start(gcp_msgs::Reset::Request req, gcp_msgs::Reset::Response* response = nullptr);
  void onState(const gcp_msgs::State& s);
  /// Wait for the state (episode, step), dropping older ones (the reset state also comes on the topic).
  gcp_msgs::State next(std::uint32_t episode, std::uint32_t step);

  const core::Env& rules_;
  Patience patience_;
  ros::Publisher action_pub_;
  ros::Subscriber state_sub_;
  ros::ServiceClient reset_;
  gcp_msgs::State last_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<gcp_msgs::State> states_;
};

}  // namespace gcp::agent
