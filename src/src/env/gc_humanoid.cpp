#include "gcp_core/env/gc_humanoid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "gcp_core/util/yaml_util.h"

namespace gcp::core {
namespace {
/// Where Debian's libmujoco-samples puts MuJoCo's models; GCP_MUJOCO_MODELS overrides it.
std::string defaultModelDir() {
  if (const char* d = std::getenv("GCP_MUJOCO_MODELS")) return d;
  return "/usr/share/mujoco/model";
}
}  // namespace

GcHumanoid::GcHumanoid(const YAML::Node& c) {
  name_ = as<std::string>(need(c, "name", "env"), "env.name");
  const std::string dir = c["model_dir"] ? as<std::string>(c["model_dir"], "env.model_dir") : defaultModelDir();
  const auto rel = as<std::string>(need(c, "model", "env"), "env.model");
  path_ = std::filesystem::path(rel).is_absolute() ? rel : (std::filesystem::path(dir) / rel).string();
  sim_ = MujocoSim::fromFile(path_);
  const mjModel* m = sim_.model();
  torso_ = sim_.bodyId("torso");
  if (m->nq < 7 || m->jnt_type[0] != mjJNT_FREE) throw UsageError(path_ + ": the humanoid's first joint must be its free root joint");
  frame_skip_ = static_cast<int>(integerIn(need(c, "frame_skip", "env"), "env.frame_skip", 1, 1000));
  const Vector h = asVector(need(c, "healthy_height", "env"), "env.healthy_height", 2);
  min_z_ = h[0];
  max_z_ = h[1];
  if (!(min_z_ < max_z_)) throw UsageError("env.healthy_height must be [low, high] with low < high");
  fall_reward_ = as<float>(need(c, "fall_reward", "env"), "env.fall_reward");
  radius_ = static_cast<float>(numberIn(need(c, "goal_radius", "env"), "env.goal_radius", 0, 1e3, true));
  max_steps_ = static_cast<int>(integerIn(need(c, "max_episode_steps", "env"), "env.max_episode_steps", 1, 10000000));
  target_range_ = as<double>(need(c, "target_range", "env"), "env.target_range");
  reset_noise_ = c["reset_noise"] ? as<double>(c["reset_noise"], "env.reset_noise") : 0.0;
  if (!(target_range_ > 0) || reset_noise_ < 0) throw UsageError("env.target_range must be > 0 and env.reset_noise >= 0");

  const auto blocks = obsBlocks();
  obs_dim_ = 0;
  for (int b : blocks) obs_dim_ += b;
  const auto s = need(c, "obs_scale", "env");
  const char* keys[] = {"qpos", "qvel", "cinert", "cvel", "actuator", "contact"};
  scale_.resize(obs_dim_);
  int at = 0;
  for (int b = 0; b < 6; ++b) {
    const float v = as<float>(need(s, keys[b], "env.obs_scale"), std::string("env.obs_scale.") + keys[b]);
    if (!(v > 0)) throw UsageError(std::string("env.obs_scale.") + keys[b] + " must be positive");
    scale_.segment(at, blocks[b]).setConstant(v);
    at += blocks[b];
  }
  const auto e = need(c, "eval", "env");
  const int count = as<int>(need(e, "count", "env.eval"), "env.eval.count");
  const double r = as<double>(need(e, "radius", "env.eval"), "env.eval.radius");
  if (count < 1 || !(r > 0)) throw UsageError("env.eval needs count >= 1 and radius > 0");
  for (int k = 0; k < count; ++k) {
    const double a = 2 * M_PI * k / count;
    eval_.push_back({Vector::Zero(2), (Vector(2) << static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))).finished()});
  }
  goal_ = eval_[0].goal;
  place(0, 0, std::atan2(goal_[1], goal_[0]), nullptr);
}

std::vector<int> GcHumanoid::obsBlocks() const {
  const mjModel* m = sim_.model();
  const int bodies = m->nbody - 1;
  return {m->nq - 2, m->nv, 10 * bodies, 6 * bodies, m->nv - 6, 6 * bodies};
}

void GcHumanoid::place(double x, double y, double yaw, Rng* noise) {
  sim_.resetData();
  mjData* d = sim_.data();
  const mjModel* m = sim_.model();
  d->qpos[0] = x;
  d->qpos[1] = y;
  // root orientation: a turn about z by yaw (MuJoCo quaternions are w, x, y, z)
  d->qpos[3] = std::cos(yaw / 2);
  d->qpos[4] = 0;
  d->qpos[5] = 0;
  d->qpos[6] = std::sin(yaw / 2);
  if (noise != nullptr && reset_noise_ > 0) {
    for (int i = 7; i < m->nq; ++i) d->qpos[i] += noise->uniform(-reset_noise_, reset_noise_);
    for (int i = 0; i < m->nv; ++i) d->qvel[i] += noise->uniform(-reset_noise_, reset_noise_);
  }
  mj_forward(m, d);
  t_ = 0;
}

void GcHumanoid::reset(Rng& rng) {
  goal_.resize(2);
  goal_[0] = static_cast<float>(rng.uniform(-target_range_, target_range_));
  goal_[1] = static_cast<float>(rng.uniform(-target_range_, target_range_));
  place(0, 0, std::atan2(goal_[1], goal_[0]), &rng);
}

void GcHumanoid::checkCase(const Vector& start, const Vector& goal) const {
  if (start.size() != 2) throw UsageError(name_ + " start needs 2 values (torso x y), got " + std::to_string(start.size()));
  if (goal.size() != 2) throw UsageError(name_ + " goal needs 2 values (x y), got " + std::to_string(goal.size()));
  if (!start.allFinite() || !goal.allFinite()) throw UsageError(name_ + " start and goal must be finite");
}

void GcHumanoid::resetTo(const Vector& start, const Vector& goal) {
  checkCase(start, goal);
  goal_ = goal;
  place(start[0], start[1], std::atan2(goal[1] - start[1], goal[0] - start[0]), nullptr);
}

StepResult GcHumanoid::step(const Vector& action) {
  const mjModel* m = sim_.model();
  mjData* d = sim_.data();
  for (int i = 0; i < m->nu; ++i) d->ctrl[i] = std::clamp(static_cast<double>(action[i]), -1.0, 1.0);
  StepResult r;
  r.achieved_path.resize(2, frame_skip_);
  for (int k = 0; k < frame_skip_; ++k) {
    mj_step(m, d);
    r.achieved_path(0, k) = static_cast<float>(d->xpos[3 * torso_]);
    r.achieved_path(1, k) = static_cast<float>(d->xpos[3 * torso_ + 1]);
  }
  mj_rnePostConstraint(m, d);  // fills cfrc_ext, the contact forces of the observation
  ++t_;
  r.obs = observation();
  r.reward = reached(r.achieved_path, goal_) ? 1.f : 0.f;
  r.terminal = failed(r.obs);
  if (r.terminal) r.reward += fall_reward_;
  r.truncated = !r.terminal && t_ >= max_steps_;
  return r;
}

Vector GcHumanoid::observation() const {
  const mjModel* m = sim_.model();
  const mjData* d = sim_.data();
  Vector o(obs_dim_);
  int at = 0;
  auto put = [&](const mjtNum* src, int n) {
    for (int i = 0; i < n; ++i) o[at + i] = static_cast<float>(src[i]);
    at += n;
  };
  put(d->qpos + 2, m->nq - 2);
  put(d->qvel, m->nv);
  put(d->cinert + 10, 10 * (m->nbody - 1));
  put(d->cvel + 6, 6 * (m->nbody - 1));
  put(d->qfrc_actuator + 6, m->nv - 6);
  put(d->cfrc_ext + 6, 6 * (m->nbody - 1));
  return o;
}

Vector GcHumanoid::achievedGoal() const {
  const mjData* d = sim_.data();
  return (Vector(2) << static_cast<float>(d->xpos[3 * torso_]), static_cast<float>(d->xpos[3 * torso_ + 1])).finished();
}

Eigen::Vector4d GcHumanoid::agentPose() const {
  const mjData* d = sim_.data();
  const mjtNum* q = d->xquat + 4 * torso_;
  const double yaw = std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
  return {d->xpos[3 * torso_], d->xpos[3 * torso_ + 1], d->xpos[3 * torso_ + 2], yaw};
}

}  // namespace gcp::core
