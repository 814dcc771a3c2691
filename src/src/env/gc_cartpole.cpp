#include "gcp_core/env/gc_cartpole.h"

#include <algorithm>
#include <cmath>

#include "gcp_core/util/yaml_util.h"

namespace gcp::core {

GcCartpole::GcCartpole(const YAML::Node& c) {
  name_ = as<std::string>(need(c, "name", "env"), "env.name");
  const auto p = need(c, "physics", "env");
  auto get = [&](const char* key) { return numberIn(need(p, key, "env.physics"), std::string("env.physics.") + key, -1e6, 1e6); };
  gravity_ = get("gravity");
  mass_cart_ = get("mass_cart");
  mass_pole_ = get("mass_pole");
  half_length_ = get("half_length");
  force_mag_ = get("force_mag");
  tau_ = get("tau");
  substeps_ = static_cast<int>(integerIn(need(p, "substeps", "env.physics"), "env.physics.substeps", 1, 1000));
  if (!(mass_cart_ > 0) || !(mass_pole_ > 0) || !(half_length_ > 0) || !(tau_ > 0))
    throw UsageError("env.physics: masses, half_length and tau must be positive");
  theta_max_ = numberIn(need(c, "theta_threshold_deg", "env"), "env.theta_threshold_deg", 0, 90, true) * M_PI / 180.0;
  radius_ = static_cast<float>(numberIn(need(c, "goal_radius", "env"), "env.goal_radius", 0, 1e3, true));
  max_steps_ = static_cast<int>(integerIn(need(c, "max_episode_steps", "env"), "env.max_episode_steps", 1, 10000000));
  target_range_ = numberIn(need(c, "target_range", "env"), "env.target_range", 0, 1e3, true);
  train_noise_ = c["start_noise"] ? numberIn(c["start_noise"], "env.start_noise", 0, 1e3) : 0.0;
  const auto e = need(c, "eval", "env");
  const Vector start = asVector(need(e, "start", "env.eval"), "env.eval.start", 4);
  for (const auto& g : need(e, "goals", "env.eval")) eval_.push_back({start, asVector(g, "env.eval.goals[i]", 1)});
  if (eval_.empty()) throw UsageError("env.eval.goals is empty: list at least one [x] evaluation target");
  eval_noise_ = e["start_noise"] ? numberIn(e["start_noise"], "env.eval.start_noise", 0, 1e3) : 0.0;
  if (eval_noise_ >= theta_max_) throw UsageError("env.eval.start_noise must stay below the pole's threshold angle");
  goal_ = Vector::Zero(1);
}

void GcCartpole::reset(Rng& rng) {
  x_ = 0;
  xdot_ = rng.uniform(-train_noise_, train_noise_);
  th_ = rng.uniform(-train_noise_, train_noise_);
  thdot_ = rng.uniform(-train_noise_, train_noise_);
  goal_[0] = static_cast<float>(rng.uniform(-target_range_, target_range_));
  t_ = 0;
}

void GcCartpole::checkCase(const Vector& start, const Vector& goal) const {
  if (start.size() != 4) throw UsageError(name_ + " start needs 4 values (x xdot theta thetadot), got " + std::to_string(start.size()));
  if (goal.size() != 1) throw UsageError(name_ + " goal needs 1 value (target x), got " + std::to_string(goal.size()));
  if (!start.allFinite() || !goal.allFinite()) throw UsageError(name_ + " start and goal must be finite");
  if (std::abs(start[2]) > theta_max_)
    throw UsageError("start theta " + std::to_string(start[2]) + " rad is beyond the failure threshold " + std::to_string(theta_max_));
}

void GcCartpole::resetTo(const Vector& start, const Vector& goal) {
  checkCase(start, goal);
  x_ = start[0];
  xdot_ = start[1];
  th_ = start[2];
  thdot_ = start[3];
  goal_ = goal;
  t_ = 0;
}

EvalCase GcCartpole::evalVariant(const EvalCase& c, Rng& rng) const {
  EvalCase v = c;
  for (int i = 1; i < 4; ++i) v.start[i] += static_cast<float>(rng.uniform(-eval_noise_, eval_noise_));
  return v;
}

void GcCartpole::integrate(double force, double dt) {
  const double total = mass_cart_ + mass_pole_, ml = mass_pole_ * half_length_;
  const double c = std::cos(th_), s = std::sin(th_);
  const double temp = (force + ml * thdot_ * thdot_ * s) / total;
  const double thacc = (gravity_ * s - c * temp) / (half_length_ * (4.0 / 3.0 - mass_pole_ * c * c / total));
  const double xacc = temp - ml * thacc * c / total;
  x_ += dt * xdot_;  // explicit Euler, as in the classic formulation
  xdot_ += dt * xacc;
  th_ += dt * thdot_;
  thdot_ += dt * thacc;
}

StepResult GcCartpole::step(const Vector& action) {
  const double force = force_mag_ * std::clamp(static_cast<double>(action[0]), -1.0, 1.0);
  StepResult r;
  r.achieved_path.resize(1, substeps_);
  for (int k = 0; k < substeps_; ++k) {
    integrate(force, tau_ / substeps_);
    r.achieved_path(0, k) = static_cast<float>(x_);
  }
  ++t_;
  r.obs = observation();
  r.reward = reached(r.achieved_path, goal_) ? 1.f : 0.f;
  r.terminal = failed(r.obs);
  r.truncated = !r.terminal && t_ >= max_steps_;
  return r;
}

Vector GcCartpole::observation() const {
  return (Vector(3) << static_cast<float>(xdot_), static_cast<float>(th_), static_cast<float>(thdot_)).finished();
}
Vector GcCartpole::achievedGoal() const { return Vector::Constant(1, static_cast<float>(x_)); }

Vector GcCartpole::obsOffset() const { return Vector::Zero(3); }
Vector GcCartpole::obsScale() const { return (Vector(3) << 2.f, static_cast<float>(theta_max_), 2.f).finished(); }
Vector GcCartpole::goalOffset() const { return Vector::Zero(1); }
Vector GcCartpole::goalScale() const { return Vector::Constant(1, static_cast<float>(target_range_)); }
Vector GcCartpole::goalDeltaScale() const { return Vector::Constant(1, 1.f); }

}  // namespace gcp::core
