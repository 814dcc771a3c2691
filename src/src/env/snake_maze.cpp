#include "gcp_core/env/snake_maze.h"

#include <algorithm>
#include <sstream>

#include "gcp_core/util/yaml_util.h"

namespace gcp::core {
namespace {
std::string fmt2(double x, double y) {
  std::ostringstream s;
  s << "(" << x << ", " << y << ")";
  return s.str();
}

/// MJCF for a point mass in the map's walls: one box per horizontal run of wall cells.
std::string mazeXml(const std::string& name, const GridMap& map, double ball_radius, double mass, double friction,
                    double timestep, double gear, double damping) {
  std::ostringstream x;
  const double c = map.cellSize(), w = map.width(), h = map.height(), wall_h = 0.5 * c;
  x << "<mujoco model=\"" << name << "\">\n"
    << "  <option timestep=\"" << timestep << "\" gravity=\"0 0 0\"/>\n"
    // a contact takes the larger friction and condim of its two geoms: set both on every geom
    << "  <default><geom " << (friction > 0 ? "friction=\"" + std::to_string(friction) + " 0.005 0.0001\"" : std::string("condim=\"1\""))
    << "/></default>\n"
    << "  <worldbody>\n"
    << "    <geom name=\"floor\" type=\"plane\" pos=\"" << w / 2 << " " << h / 2 << " 0\" size=\"" << w / 2 << " " << h / 2
    << " 0.1\" contype=\"0\" conaffinity=\"0\" rgba=\".9 .9 .9 1\"/>\n";
  int n = 0;
  for (int cy = 0; cy < map.rows(); ++cy)
    for (int cx = 0; cx < map.cols();) {
      if (!map.wallCell(cx, cy)) {
        ++cx;
        continue;
      }
      int end = cx;
      while (end + 1 < map.cols() && map.wallCell(end + 1, cy)) ++end;
      const double hx = 0.5 * (end - cx + 1) * c;
      x << "    <geom name=\"wall" << n++ << "\" type=\"box\" pos=\"" << cx * c + hx << " " << (cy + 0.5) * c << " " << wall_h
        << "\" size=\"" << hx << " " << 0.5 * c << " " << wall_h << "\" rgba=\".4 .4 .5 1\"/>\n";
      cx = end + 1;
    }
  x << "    <body name=\"ball\" pos=\"0 0 " << ball_radius << "\">\n"
    << "      <joint name=\"ball_x\" type=\"slide\" axis=\"1 0 0\" damping=\"" << damping << "\"/>\n"
    << "      <joint name=\"ball_y\" type=\"slide\" axis=\"0 1 0\" damping=\"" << damping << "\"/>\n"
    << "      <geom name=\"ball\" type=\"sphere\" size=\"" << ball_radius << "\" mass=\"" << mass << "\" rgba=\"0 .3 1 1\"/>\n"
    << "    </body>\n"
    << "  </worldbody>\n"
    << "  <actuator>\n"
    << "    <motor name=\"motor_x\" joint=\"ball_x\" gear=\"" << gear << "\" ctrlrange=\"-1 1\" ctrllimited=\"true\"/>\n"
    << "    <motor name=\"motor_y\" joint=\"ball_y\" gear=\"" << gear << "\" ctrlrange=\"-1 1\" ctrllimited=\"true\"/>\n"
    << "  </actuator>\n"
    << "</mujoco>\n";
  return x.str();
}
}  // namespace

SnakeMaze::SnakeMaze(const YAML::Node& c) {
  name_ = as<std::string>(need(c, "name", "env"), "env.name");
  const auto m = need(c, "map", "env");
  map_ = GridMap(as<std::string>(need(m, "grid", "env.map"), "env.map.grid"),
                 m["cell_size"] ? as<double>(m["cell_size"], "env.map.cell_size") : 1.0);
  const auto b = need(c, "ball", "env");
  ball_radius_ = as<double>(need(b, "radius", "env.ball"), "env.ball.radius");
  const double mass = as<double>(need(b, "mass", "env.ball"), "env.ball.mass");
  const double friction = b["friction"] ? as<double>(b["friction"], "env.ball.friction") : 0.0;
  if (friction < 0) throw UsageError("env.ball.friction must be >= 0 (0: frictionless walls)");
  const auto d = need(c, "dynamics", "env");
  const double timestep = as<double>(need(d, "timestep", "env.dynamics"), "env.dynamics.timestep");
  substeps_ = as<int>(need(d, "substeps", "env.dynamics"), "env.dynamics.substeps");
  const double gear = numberIn(need(d, "gear", "env.dynamics"), "env.dynamics.gear", 0, 1e6, true);
  const double damping = numberIn(need(d, "damping", "env.dynamics"), "env.dynamics.damping", 0, 1e6);
  max_speed_ = as<double>(need(d, "max_speed", "env.dynamics"), "env.dynamics.max_speed");
  if (!(ball_radius_ > 0) || ball_radius_ >= 0.5 * map_.cellSize()) throw UsageError("env.ball.radius must be in (0, cell_size / 2)");
  if (!(mass > 0)) throw UsageError("env.ball.mass must be positive");
  if (!(timestep > 0)) throw UsageError("env.dynamics.timestep must be positive");
  if (substeps_ < 1) throw UsageError("env.dynamics.substeps must be >= 1");
  if (!(max_speed_ > 0)) throw UsageError("env.dynamics.max_speed must be positive");
  radius_ = static_cast<float>(numberIn(need(c, "goal_radius", "env"), "env.goal_radius", 0, map_.cellSize() * map_.cols(), true));
  max_steps_ = static_cast<int>(integerIn(need(c, "max_episode_steps", "env"), "env.max_episode_steps", 1, 10000000));
  train_steps_ = c["train_episode_steps"] ? static_cast<int>(integerIn(c["train_episode_steps"], "env.train_episode_steps", 1, 10000000))
                                          : max_steps_;
  margin_ = c["start_margin"] ? as<double>(c["start_margin"], "env.start_margin") : ball_radius_;
  if (margin_ < ball_radius_) throw UsageError("env.start_margin must be at least the ball radius");
  const auto e = need(c, "eval", "env");
  const Vector start = asVector(need(e, "start", "env.eval"), "env.eval.start", 2);
  for (const auto& g : need(e, "goals", "env.eval")) eval_.push_back({start, asVector(g, "env.eval.goals[i]", 2)});
  if (eval_.empty()) throw UsageError("env.eval.goals is empty: list at least one [x, y] evaluation goal");
  if (e["start_noise"]) start_noise_ = as<double>(e["start_noise"], "env.eval.start_noise");
  if (start_noise_ < 0) throw UsageError("env.eval.start_noise must be >= 0");
  for (const auto& ec : eval_) {
    if (!map_.freeWithMargin(ec.start[0], ec.start[1], margin_ + start_noise_))
      throw UsageError("env.eval.start " + fmt2(ec.start[0], ec.start[1]) + " is within start_margin + start_noise of a wall");
    if (!map_.free(ec.goal[0], ec.goal[1])) throw UsageError("env.eval goal " + fmt2(ec.goal[0], ec.goal[1]) + " is in a wall");
  }
  xml_ = mazeXml(name_, map_, ball_radius_, mass, friction, timestep, gear, damping);
  sim_ = MujocoSim::fromXmlString(xml_, name_);
  goal_ = Vector::Zero(2);
  place(eval_.empty() ? map_.width() / 2 : eval_[0].start[0], eval_.empty() ? map_.height() / 2 : eval_[0].start[1]);
}

void SnakeMaze::place(double x, double y) {
  sim_.resetData();
  sim_.data()->qpos[0] = x;
  sim_.data()->qpos[1] = y;
  mj_forward(sim_.model(), sim_.data());
  t_ = 0;
  limit_ = max_steps_;
}

void SnakeMaze::reset(Rng& rng) {
  const Vector s = map_.sampleFree(rng, margin_);
  goal_ = map_.sampleFree(rng, margin_);
  place(s[0], s[1]);
  limit_ = train_steps_;
}

void SnakeMaze::checkCase(const Vector& start, const Vector& goal) const {
  if (start.size() != 2) throw UsageError(name_ + " start needs 2 values (x y), got " + std::to_string(start.size()));
  if (goal.size() != 2) throw UsageError(name_ + " goal needs 2 values (x y), got " + std::to_string(goal.size()));
  if (!start.allFinite() || !goal.allFinite()) throw UsageError(name_ + " start and goal must be finite numbers");
  if (!map_.freeWithMargin(start[0], start[1], ball_radius_))
    throw UsageError("start " + fmt2(start[0], start[1]) + " is in a wall, outside the map or closer to a wall than the ball radius " +
                     std::to_string(ball_radius_));
  if (!map_.free(goal[0], goal[1])) throw UsageError("goal " + fmt2(goal[0], goal[1]) + " is in a wall or outside the map");
}

void SnakeMaze::resetTo(const Vector& start, const Vector& goal) {
  checkCase(start, goal);
  goal_ = goal;
  place(start[0], start[1]);
}

EvalCase SnakeMaze::evalVariant(const EvalCase& c, Rng& rng) const {
  if (start_noise_ == 0) return c;
  EvalCase v = c;
  v.start[0] += static_cast<float>(rng.uniform(-start_noise_, start_noise_));
  v.start[1] += static_cast<float>(rng.uniform(-start_noise_, start_noise_));
  return v;
}

StepResult SnakeMaze::step(const Vector& action) {
  mjData* d = sim_.data();
  d->ctrl[0] = std::clamp(static_cast<double>(action[0]), -1.0, 1.0);
  d->ctrl[1] = std::clamp(static_cast<double>(action[1]), -1.0, 1.0);
  StepResult r;
  r.achieved_path.resize(2, substeps_);
  for (int k = 0; k < substeps_; ++k) {
    d->qvel[0] = std::clamp(d->qvel[0], -max_speed_, max_speed_);
    d->qvel[1] = std::clamp(d->qvel[1], -max_speed_, max_speed_);
    mj_step(sim_.model(), d);
    r.achieved_path.col(k) = achievedGoal();
  }
  r.obs = observation();
  endGoalTerminalStep(r, ++t_, limit_);
  return r;
}

Vector SnakeMaze::observation() const {
  const mjData* d = sim_.data();
  return (Vector(4) << static_cast<float>(d->qpos[0]), static_cast<float>(d->qpos[1]), static_cast<float>(d->qvel[0]),
          static_cast<float>(d->qvel[1]))
      .finished();
}

Vector SnakeMaze::achievedGoal() const {
  // phi(s) is the ball's centre in free space: a soft contact can push the centre a little into a wall, where
  // no planner answers; such a centre counts as the nearest free point (within a radius; never further)
  return map_.nearestFree(sim_.data()->qpos[0], sim_.data()->qpos[1], ball_radius_);
}

Vector SnakeMaze::obsOffset() const { return (Vector(4) << map_.width() / 2, map_.height() / 2, 0, 0).finished(); }
Vector SnakeMaze::obsScale() const {
  return (Vector(4) << map_.width() / 2, map_.height() / 2, max_speed_, max_speed_).finished();
}
Vector SnakeMaze::goalOffset() const { return obsOffset().head(2); }
Vector SnakeMaze::goalScale() const { return obsScale().head(2); }
Vector SnakeMaze::goalDeltaScale() const { return Vector::Constant(2, static_cast<float>(map_.cellSize())); }

Eigen::Vector4d SnakeMaze::agentPose() const { return {sim_.data()->qpos[0], sim_.data()->qpos[1], ball_radius_, 0.0}; }

}  // namespace gcp::core
