#pragma once
#include <yaml-cpp/yaml.h>

#include "gcp_core/env/env.h"
#include "gcp_core/env/grid_map.h"
#include "gcp_core/env/mujoco_sim.h"

namespace gcp::core {

/// SnakeMaze5 (paper sec. 5.1): a MuJoCo point mass (slide joints x and y, motors with gear 100 and ctrl in
/// [-1, 1], joint damping 1) in a maze whose walls are generated from the YAML's ASCII map. The velocity is
/// clipped to [-max_speed, max_speed] before every MuJoCo step. State (x, y, vx, vy); goal (x, y); terminal only
/// on reaching the goal. Start convention "x y" (at rest). World coordinates are the map's: (0, 0) is its
/// bottom-left corner.
class SnakeMaze : public Env {
 public:
  /// Keys: map, ball (radius, mass, friction: sliding friction on walls; default 0, frictionless as in the D4RL
  /// point maze), dynamics (timestep, substeps, gear, damping, max_speed), goal_radius,
  /// max_episode_steps (evaluation and given starts), train_episode_steps (training draws; default the same),
  /// start_margin, eval (start, goals, start_noise).
  explicit SnakeMaze(const YAML::Node& config);

  std::string name() const override { return name_; }
  int obsDim() const override { return 4; }
  int goalDim() const override { return 2; }
  int actionDim() const override { return 2; }
  /// The time limit of evaluation episodes; training episodes end at train_episode_steps.
  int maxEpisodeSteps() const override { return max_steps_; }
  int trainEpisodeSteps() const { return train_steps_; }
  int startDim() const override { return 2; }
  std::string startConvention() const override { return "x y"; }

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
  bool deterministic() const override { return start_noise_ == 0; }
  /// The case's start moved by up to start_noise in x and y (kept clear of the walls).
  EvalCase evalVariant(const EvalCase& c, Rng& rng) const override;

  Vector obsOffset() const override;
  Vector obsScale() const override;
  Vector goalOffset() const override;
  Vector goalScale() const override;
  Vector goalDeltaScale() const override;

  double stepSeconds() const override { return sim_.model()->opt.timestep * substeps_; }
  Eigen::Vector4d agentPose() const override;
  const GridMap* gridMap() const override { return &map_; }
  const GridMap& map() const { return map_; }
  const MujocoSim& sim() const { return sim_; }
  /// The MJCF document generated from the map (walls merged into one box per run of wall cells in a row).
  const std::string& modelXml() const { return xml_; }
  double maxSpeed() const { return max_speed_; }
  double ballRadius() const { return ball_radius_; }

 private:
  void place(double x, double y);

  std::string name_;
  GridMap map_;
  std::string xml_;
  MujocoSim sim_;
  double ball_radius_, max_speed_, margin_, start_noise_ = 0;
  int substeps_, max_steps_, train_steps_, limit_, t_ = 0;
  float radius_;
  std::vector<EvalCase> eval_;
  Vector goal_;
};

}  // namespace gcp::core
