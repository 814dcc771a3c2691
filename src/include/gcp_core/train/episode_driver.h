#pragma once
#include <string>
#include <utility>

#include "gcp_core/agent/goal_tracker.h"
#include "gcp_core/env/env.h"
#include "gcp_core/train/step_source.h"

namespace gcp::core {

/// The one episode loop that training, evaluation and agent_node (both modes) share: it starts episodes through a
/// StepSource, keeps the plan with a GoalTracker (replanning only where bg was reached, eq. 3) and with it the goals
/// the networks see, and steps in two halves, send() and receive(), so that work between them (the trainer's
/// gradient update) overlaps the simulation of the step.
class EpisodeDriver {
 public:
  /// `rules`: the environment whose goal test the tracker uses (the simulator's, wherever it runs).
  EpisodeDriver(StepSource& source, const Env& rules, const Planner& planner, const AgentSpec& spec);

  /// A training episode (the source draws start and goal with `draw`).
  void reset(Rng& draw) { start(source_.reset(draw)); }
  /// An episode from a case.
  void resetTo(const EvalCase& c) { start(source_.resetTo(c)); }

  const Vector& obs() const { return obs_; }
  const Vector& achievedGoal() const { return ag_; }
  const Vector& envGoal() const { return env_goal_; }
  /// The goals the networks see now: (bg, fg) for GCP agents, the one goal twice otherwise.
  std::pair<Vector, Vector> conditioning() const { return tracker_.conditioning(); }

  /// Hand this step's action to the simulator.
  void send(const Vector& action) { source_.begin(action); }
  /// The step's result; the state moves on and, unless the episode ended, the tracker replans where bg was reached
  /// (the observer hears of the switch).
  const StepResult& receive(TrainObserver* observer = nullptr);

  /// The result of the last step received.
  const StepResult& last() const { return last_; }
  bool ended() const { return ended_; }
  /// True when the last step switched bg.
  bool switched() const { return switched_; }
  int steps() const { return steps_; }
  /// The planner's refusal that ended the episode at the last step (a replan at a reached bg had no plan: the
  /// episode ends there, truncated, as a failure); empty otherwise.
  const std::string& refusal() const { return refusal_; }
  const GoalTracker& tracker() const { return tracker_; }

 private:
  void start(const EpisodeStart& s0);
  StepSource& source_;
  const Env& rules_;
  GoalTracker tracker_;
  Vector obs_, ag_, env_goal_;
  StepResult last_;
  bool ended_ = false, switched_ = false;
  int steps_ = 0;
  std::string refusal_;
};

}  // namespace gcp::core
