#pragma once
#include <yaml-cpp/yaml.h>

#include "gcp_core/env/env.h"
#include "gcp_core/env/grid_map.h"

namespace gcp::core {

/// Kinematic car at constant speed in a hallway map; action = turn rate in [-1, 1]; stuck on wall contact.
/// State (x, y, cos th, sin th); goal (x, y); start convention "x y theta".
class DubinsHallway : public Env {
 public:
  /// Build from the environment YAML (keys map, dynamics, goal_radius, max_episode_steps, start_margin, eval).
  explicit DubinsHallway(const YAML::Node& config);

  std::string name() const override { return "dubins_hallway"; }
  bool goalAhead(const Eigen::Ref<const Vector>& obs, const Eigen::Ref<const Vector>& goal) const override;
  int obsDim() const override { return 4; }
  int goalDim() const override { return 2; }
  int actionDim() const override { return 1; }
  int maxEpisodeSteps() const override { return max_steps_; }
  int startDim() const override { return 3; }
  std::string startConvention() const override { return "x y theta"; }

  void reset(Rng& rng) override;
  void checkCase(const Vector& start, const Vector& goal) const override;
  void resetTo(const Vector& start, const Vector& goal) override;
  StepResult step(const Vector& action) override;

  Vector observation() const override;
  Vector achievedGoal() const override;
  const Vector& envGoal() const override { return goal_; }
  float goalRadius() const override { return radius_; }
  bool goalsTerminal() const override { return true; }
  std::vector<EvalCase> evalCases() const override { return eval_; }

  Vector obsOffset() const override;
  Vector obsScale() const override;
  Vector goalOffset() const override;
  Vector goalScale() const override;
  /// One cell: the goal radius must stay visible to the networks next to the map's extent.
  Vector goalDeltaScale() const override;

  Eigen::Vector4d agentPose() const override { return {x_, y_, 0.0, th_}; }
  const GridMap* gridMap() const override { return &map_; }
  const GridMap& map() const { return map_; }
  bool stuck() const { return stuck_; }
  double speed() const { return speed_; }
  double maxTurnRate() const { return turn_; }

 private:
  double sampleHeading(Rng& rng) const;

  GridMap map_;
  double speed_, turn_, margin_, jitter_ = 0.25;
  bool align_starts_ = false;
  int substeps_, max_steps_;
  float radius_;
  std::vector<EvalCase> eval_;
  double x_ = 0, y_ = 0, th_ = 0;
  bool stuck_ = false;
  int t_ = 0;
  Vector goal_;
};

}  // namespace gcp::core
