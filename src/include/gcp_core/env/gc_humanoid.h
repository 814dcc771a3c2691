#pragma once
#include <yaml-cpp/yaml.h>

#include "gcp_core/env/env.h"
#include "gcp_core/env/mujoco_sim.h"

namespace gcp::core {

/// GC-Humanoid-Walk (paper sec. 5.1): the humanoid model shipped with MuJoCo (Debian libmujoco-samples),
/// loaded at run time, walking to (x, y) targets in its empty arena. The observation has Gymnasium
/// Humanoid-v5's composition: qpos without the root's x and y, qvel, body inertias (cinert), centre-of-mass
/// velocities (cvel), actuator forces on the non-root joints (qfrc_actuator) and external contact forces
/// (cfrc_ext), the last three per body excluding the world. Goal: the torso's (x, y), seen by the networks
/// only relative to the torso; reached within goal_radius; the torso height outside [min_height, max_height]
/// is a failure (terminal, reward fall_reward). Reaching goals never ends the episode. Start convention "x y":
/// the torso's position; the body always starts facing the goal.
class GcHumanoid : public Env {
 public:
  /// Keys: model (path, relative to model_dir), model_dir (default: MuJoCo's shipped models), frame_skip,
  /// healthy_height [lo, hi], fall_reward, goal_radius, max_episode_steps, target_range, reset_noise,
  /// obs_scale (qpos, qvel, cinert, cvel, actuator, contact), eval (radius, count).
  explicit GcHumanoid(const YAML::Node& config);

  std::string name() const override { return name_; }
  int obsDim() const override { return obs_dim_; }
  int goalDim() const override { return 2; }
  int actionDim() const override { return sim_.model()->nu; }
  int maxEpisodeSteps() const override { return max_steps_; }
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
  bool failed(const Eigen::Ref<const Vector>& obs) const override { return obs[0] < min_z_ || obs[0] > max_z_; }
  float failureReward() const override { return fall_reward_; }
  bool goalsTerminal() const override { return false; }
  bool relativeGoals() const override { return true; }
  std::vector<EvalCase> evalCases() const override { return eval_; }

  Vector obsOffset() const override { return Vector::Zero(obs_dim_); }
  Vector obsScale() const override { return scale_; }
  Vector goalOffset() const override { return Vector::Zero(2); }
  Vector goalScale() const override { return Vector::Constant(2, static_cast<float>(target_range_)); }
  Vector goalDeltaScale() const override { return Vector::Constant(2, 1.f); }

  double stepSeconds() const override { return sim_.model()->opt.timestep * frame_skip_; }
  Eigen::Vector4d agentPose() const override;
  const MujocoSim& sim() const { return sim_; }
  const std::string& modelPath() const { return path_; }
  /// Sizes of the observation's blocks, in order: qpos[2:], qvel, cinert, cvel, qfrc_actuator, cfrc_ext.
  std::vector<int> obsBlocks() const;
  /// Torso height (world z).
  double torsoHeight() const { return sim_.data()->xpos[3 * torso_ + 2]; }

 private:
  void place(double x, double y, double yaw_to_goal, Rng* noise);

  std::string name_, path_;
  MujocoSim sim_;
  int torso_, frame_skip_, max_steps_, obs_dim_, t_ = 0;
  float radius_, fall_reward_, min_z_, max_z_;
  double target_range_, reset_noise_;
  Vector scale_, goal_;
  std::vector<EvalCase> eval_;
};

}  // namespace gcp::core
