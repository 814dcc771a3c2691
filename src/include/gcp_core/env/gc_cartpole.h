#pragma once
#include <yaml-cpp/yaml.h>

#include "gcp_core/env/env.h"

namespace gcp::core {

/// GC-Cartpole (paper sec. 5.1, appendix A.2): the classic cart-pole equations (Barto, Sutton and Anderson
/// 1983, as in Gym's CartPole) with a continuous force of force_mag x action, action in [-1, 1], on an
/// unbounded track. The observation (xdot, theta, thetadot) leaves the cart's position out; the goal is the
/// cart's x, and the networks see it only relative to the cart (relativeGoals()). Reached when
/// |x - target| < goal_radius; terminal when |theta| exceeds the threshold; reaching goals never ends the
/// episode. Start convention "x xdot theta thetadot".
class GcCartpole : public Env {
 public:
  /// Keys: physics (gravity, mass_cart, mass_pole, half_length, force_mag, tau, substeps), theta_threshold_deg,
  /// goal_radius, max_episode_steps, target_range, start_noise, eval (start, goals, start_noise).
  explicit GcCartpole(const YAML::Node& config);

  std::string name() const override { return name_; }
  int obsDim() const override { return 3; }
  int goalDim() const override { return 1; }
  int actionDim() const override { return 1; }
  int maxEpisodeSteps() const override { return max_steps_; }
  int startDim() const override { return 4; }
  std::string startConvention() const override { return "x xdot theta thetadot"; }

  void reset(Rng& rng) override;
  void checkCase(const Vector& start, const Vector& goal) const override;
  void resetTo(const Vector& start, const Vector& goal) override;
  StepResult step(const Vector& action) override;

  Vector observation() const override;
  Vector achievedGoal() const override;
  const Vector& envGoal() const override { return goal_; }
  float goalRadius() const override { return radius_; }
  bool failed(const Eigen::Ref<const Vector>& obs) const override { return std::abs(obs[1]) > theta_max_; }
  bool goalsTerminal() const override { return false; }
  bool relativeGoals() const override { return true; }
  std::vector<EvalCase> evalCases() const override { return eval_; }
  bool deterministic() const override { return eval_noise_ == 0; }
  /// The case's xdot, theta and thetadot moved by up to eval.start_noise each.
  EvalCase evalVariant(const EvalCase& c, Rng& rng) const override;

  Vector obsOffset() const override;
  Vector obsScale() const override;
  Vector goalOffset() const override;
  Vector goalScale() const override;
  Vector goalDeltaScale() const override;

  double stepSeconds() const override { return tau_; }
  Eigen::Vector4d agentPose() const override { return {x_, 0.0, 0.0, 0.0}; }
  /// Full state (x, xdot, theta, thetadot).
  Eigen::Vector4d state() const { return {x_, xdot_, th_, thdot_}; }
  double thetaThreshold() const { return theta_max_; }

 private:
  void integrate(double force, double dt);

  std::string name_;
  double gravity_, mass_cart_, mass_pole_, half_length_, force_mag_, tau_, theta_max_;
  double target_range_, train_noise_, eval_noise_;
  int substeps_, max_steps_, t_ = 0;
  float radius_;
  std::vector<EvalCase> eval_;
  double x_ = 0, xdot_ = 0, th_ = 0, thdot_ = 0;
  Vector goal_;
};

}  // namespace gcp::core
