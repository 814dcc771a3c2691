#pragma once
#include <cmath>
#include <stdexcept>

#include "gcp_core/agent/goal_tracker.h"
#include "gcp_core/env/env.h"
#include "gcp_core/sac/sac.h"

namespace gcp::core {

/// The simulator stopped answering in the middle of an episode (a sim_node that died, or stalls): the trainer drops
/// the episode in progress and starts another, which a source waits for its simulator to serve.
class SourceLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The first state of a training episode, as the simulator reports it.
struct EpisodeStart {
  Vector obs, achieved_goal, env_goal;
};

/// Where a trainer's environment steps come from: its own Env in process, or a simulator in another
/// process (sim_node). The trainer calls begin(a), runs its gradient update, then finish(): the update
/// overlaps the simulator's step wherever the two run apart.
class StepSource {
 public:
  virtual ~StepSource() = default;
  /// Start a training episode: start and goal drawn from the environment's training distribution with `draw`, the
  /// trainer's stream (advanced by the draw), so that a run is the same, and resumes the same, wherever it is
  /// simulated: a simulator in another process draws with the state it is handed and hands back the state after.
  virtual EpisodeStart reset(Rng& draw) = 0;
  /// Start an episode from a given start and goal (an evaluation case); throws UsageError if either is invalid.
  virtual EpisodeStart resetTo(const EvalCase& c) = 0;
  /// Hand the action of the current state to the simulator.
  virtual void begin(const Vector& action) = 0;
  /// The result of the step begun last; throws SourceLost when the simulator does not answer.
  virtual StepResult finish() = 0;
};

/// Steps an Env in the calling thread (what gcp_train uses).
class LocalStepSource : public StepSource {
 public:
  explicit LocalStepSource(Env& env) : env_(env) {}
  EpisodeStart reset(Rng& draw) override {
    env_.reset(draw);
    return current();
  }
  EpisodeStart resetTo(const EvalCase& c) override {
    env_.resetTo(c.start, c.goal);
    return current();
  }
  void begin(const Vector& action) override { result_ = env_.step(action); }
  StepResult finish() override { return std::move(result_); }
  EpisodeStart current() const { return {env_.observation(), env_.achievedGoal(), env_.envGoal()}; }

 private:
  Env& env_;
  StepResult result_;
};

/// What a training run has done so far, reported after every step.
struct TrainProgress {
  long step = 0, steps = 0, episodes = 0, goal_switches = 0;
  double steps_per_second = 0;
  double success_rate = std::nan("");  ///< latest evaluation; NaN before the first
  SacStats last_update;                ///< figures of the latest gradient update (zeros before the first)
};

/// Hooks into a training run, for a node that publishes what happens (goal switches, status).
class TrainObserver {
 public:
  virtual ~TrainObserver() = default;
  /// After every environment step (and its update).
  virtual void onStep(const TrainProgress& /*progress*/) {}
  /// A bg switch caused by the state that the step just produced.
  virtual void onSwitch(const GoalSwitch& /*sw*/) {}
};

}  // namespace gcp::core
