#pragma once
#include <memory>
#include <string>
#include <vector>

#include "gcp_core/util/rng.h"
#include "gcp_core/util/types.h"

namespace gcp::core {

class GridMap;

/// What one environment step produced.
struct StepResult {
  Vector obs;            ///< observation of s_{t+1}
  Matrix achieved_path;  ///< goal_dim x substeps: phi after each sub-step; the last column is phi(s_{t+1})
  bool terminal = false;   ///< the environment's own episode end (its goal reached, or a failure)
  bool truncated = false;  ///< time limit; never stops bootstrapping
  /// s_{t+1} is absorbing: no later action moves the agent again before the episode ends (a car stuck on a
  /// wall), so no later reward can come; the environment's episode still runs to its limit.
  bool absorbing = false;
  float reward = 0.f;      ///< reward w.r.t. the environment's goal
};

/// One evaluation case: a start (in the environment's documented start convention) and a final goal.
struct EvalCase {
  Vector start;
  Vector goal;
};

/// True where `to_goal` points more than 120 degrees away from `motion`: reaching the goal means turning round
/// (a turn into a side corridor is 90 degrees). False when either is zero.
bool goalBehind(const Eigen::Ref<const Vector>& to_goal, const Eigen::Ref<const Vector>& motion);

/// A goal-conditioned environment with the rules the xGC-MDP needs; deterministic given the seed.
class Env {
 public:
  virtual ~Env() = default;
  virtual std::string name() const = 0;
  virtual int obsDim() const = 0;
  virtual int goalDim() const = 0;
  virtual int actionDim() const = 0;
  virtual int maxEpisodeSteps() const = 0;
  /// Size and meaning of a start vector, e.g. "x y theta".
  virtual int startDim() const = 0;
  virtual std::string startConvention() const = 0;

  /// Training episode: start and goal drawn from the environment's training distribution.
  virtual void reset(Rng& rng) = 0;
  /// Throws UsageError saying what is wrong when start or goal cannot begin an episode (sizes, NaN or infinite
  /// values, a wall); changes nothing, so case files and service requests are checked before anything runs.
  virtual void checkCase(const Vector& start, const Vector& goal) const = 0;
  /// Episode from a given start and goal; throws UsageError (checkCase's) when either is invalid.
  virtual void resetTo(const Vector& start, const Vector& goal) = 0;
  virtual StepResult step(const Vector& action) = 0;

  virtual Vector observation() const = 0;
  /// phi(s) of the current state.
  virtual Vector achievedGoal() const = 0;
  virtual const Vector& envGoal() const = 0;

  /// s in S_g for some sub-step of a step (the columns of achieved_path).
  virtual bool reached(const Eigen::Ref<const Matrix>& achieved_path, const Eigen::Ref<const Vector>& goal) const;
  virtual float goalRadius() const = 0;
  /// Failure states terminal under any goal (a fallen humanoid); none by default.
  virtual bool failed(const Eigen::Ref<const Vector>& /*obs*/) const { return false; }
  /// False where the agent at `obs` cannot make for `goal` at all because of how it faces: a Dubins car cannot turn
  /// round in a corridor narrower than its turn diameter, so a goal more than 120 degrees from its heading is out of
  /// reach (TrainConfig::redraw_behind_starts). True by default.
  virtual bool goalAhead(const Eigen::Ref<const Vector>& /*obs*/, const Eigen::Ref<const Vector>& /*goal*/) const { return true; }
  virtual float failureReward() const { return 0.f; }
  /// True where reaching the conditioning final goal ends the episode.
  virtual bool goalsTerminal() const = 0;

  /// The fixed evaluation set.
  virtual std::vector<EvalCase> evalCases() const = 0;
  /// True when a fixed start and goal always give the same episode (one evaluation episode per case then suffices).
  virtual bool deterministic() const { return true; }
  /// The case an evaluation episode actually starts from: the case itself, or (environments that are not
  /// deterministic()) the case with the environment's start noise drawn from `rng`.
  virtual EvalCase evalVariant(const EvalCase& c, Rng& /*rng*/) const { return c; }
  /// True where the networks see goals only relative to the achieved goal (paper appendix A.2): the
  /// observation then leaves the position out, and the absolute goals are not network inputs.
  virtual bool relativeGoals() const { return false; }

  /// Affine normalisation of observations and goals for the networks: (v - offset) / scale.
  virtual Vector obsOffset() const = 0;
  virtual Vector obsScale() const = 0;
  virtual Vector goalOffset() const = 0;
  virtual Vector goalScale() const = 0;
  /// Scale of goal differences (goal - achieved goal) in the network input; the goal scale by default.
  virtual Vector goalDeltaScale() const { return goalScale(); }

  /// Simulated seconds per environment step (what sim_node advances /clock by).
  virtual double stepSeconds() const { return 0.1; }
  /// Pose of the agent for visualisation (x, y, z, yaw).
  virtual Eigen::Vector4d agentPose() const = 0;
  /// The 2-D occupancy map, for environments that have one (walls for markers and planners).
  virtual const GridMap* gridMap() const { return nullptr; }

 protected:
  /// The end of step number `t` (from 1) where reaching the goal ends the episode: reward 1 and terminal when
  /// a sub-step of r.achieved_path reached the goal, else truncated once t reaches `limit`.
  void endGoalTerminalStep(StepResult& r, int t, int limit) const;
};

}  // namespace gcp::core
