#include "gcp_core/env/dubins_hallway.h"

#include <cmath>

#include "gcp_core/util/yaml_util.h"

namespace gcp::core {
namespace {
std::string fmt2(double x, double y) { return "(" + std::to_string(x) + ", " + std::to_string(y) + ")"; }
}  // namespace

DubinsHallway::DubinsHallway(const YAML::Node& c) {
  const auto m = need(c, "map", "env");
  map_ = GridMap(as<std::string>(need(m, "grid", "env.map"), "env.map.grid"),
                 m["cell_size"] ? as<double>(m["cell_size"], "env.map.cell_size") : 1.0);
  const auto d = need(c, "dynamics", "env");
  speed_ = numberIn(need(d, "speed", "env.dynamics"), "env.dynamics.speed", 0, map_.cellSize(), true);  // per step
  turn_ = numberIn(need(d, "max_turn_rate", "env.dynamics"), "env.dynamics.max_turn_rate", 0, M_PI, true);  // rad per step
  substeps_ = static_cast<int>(integerIn(need(d, "substeps", "env.dynamics"), "env.dynamics.substeps", 1, 1000));
  radius_ = static_cast<float>(numberIn(need(c, "goal_radius", "env"), "env.goal_radius", 0, map_.cellSize() * map_.cols(), true));
  max_steps_ = static_cast<int>(integerIn(need(c, "max_episode_steps", "env"), "env.max_episode_steps", 1, 10000000));
  margin_ = c["start_margin"] ? numberIn(c["start_margin"], "env.start_margin", 0, map_.cellSize() / 2) : 0.1;
  if (c["start_heading"]) {
    const auto mode = as<std::string>(c["start_heading"], "env.start_heading");
    if (mode != "uniform" && mode != "corridor") throw UsageError("env.start_heading must be uniform or corridor, got '" + mode + "'");
    align_starts_ = mode == "corridor";
  }
  jitter_ = c["start_heading_jitter"] ? numberIn(c["start_heading_jitter"], "env.start_heading_jitter", 0, M_PI) : 0.25;
  const auto e = need(c, "eval", "env");
  const Vector start = asVector(need(e, "start", "env.eval"), "env.eval.start", 3);
  for (const auto& g : need(e, "goals", "env.eval")) eval_.push_back({start, asVector(g, "env.eval.goals[i]", 2)});
  if (eval_.empty()) throw UsageError("env.eval.goals is empty: list at least one [x, y] evaluation goal");
  for (const auto& ec : eval_) {
    if (!map_.free(ec.start[0], ec.start[1])) throw UsageError("env.eval.start " + fmt2(ec.start[0], ec.start[1]) + " is in a wall");
    if (!map_.free(ec.goal[0], ec.goal[1])) throw UsageError("env.eval goal " + fmt2(ec.goal[0], ec.goal[1]) + " is in a wall");
  }
  goal_ = Vector::Zero(2);
}

double DubinsHallway::sampleHeading(Rng& rng) const {
  if (!align_starts_) return rng.uniform(-M_PI, M_PI);
  // along a corridor axis with free space ahead: a car started across a corridor narrower than its
  // turn diameter can only crash, and would spend its episode stuck
  const double cell = map_.cellSize();
  double options[4];
  int n = 0;
  for (int k = 0; k < 4; ++k) {
    const double th = k * M_PI / 2;
    bool clear = true;
    for (double s = 0.05 * cell; s <= cell + 1e-9 && clear; s += 0.05 * cell) clear = map_.free(x_ + s * std::cos(th), y_ + s * std::sin(th));
    if (clear) options[n++] = th;
  }
  if (n == 0) return rng.uniform(-M_PI, M_PI);
  return std::remainder(options[rng.uniformInt(0, n - 1)] + rng.uniform(-jitter_, jitter_), 2 * M_PI);
}

bool DubinsHallway::goalAhead(const Eigen::Ref<const Vector>& obs, const Eigen::Ref<const Vector>& goal) const {
  // obs = (x, y, cos theta, sin theta): the goal within 120 degrees of the heading
  return !goalBehind(goal - obs.head<2>(), obs.tail<2>());
}

void DubinsHallway::reset(Rng& rng) {
  const Vector p = map_.sampleFree(rng, margin_);
  x_ = p[0];
  y_ = p[1];
  th_ = sampleHeading(rng);
  goal_ = map_.sampleFree(rng, margin_);
  stuck_ = false;
  t_ = 0;
}

void DubinsHallway::checkCase(const Vector& start, const Vector& goal) const {
  if (start.size() != 3) throw UsageError("dubins_hallway start needs 3 values (x y theta), got " + std::to_string(start.size()));
  if (goal.size() != 2) throw UsageError("dubins_hallway goal needs 2 values (x y), got " + std::to_string(goal.size()));
  if (!start.allFinite() || !goal.allFinite()) throw UsageError("dubins_hallway start and goal must be finite numbers");
  if (!map_.free(start[0], start[1])) throw UsageError("start " + fmt2(start[0], start[1]) + " is in a wall or outside the map");
  if (!map_.free(goal[0], goal[1])) throw UsageError("goal " + fmt2(goal[0], goal[1]) + " is in a wall or outside the map");
}

void DubinsHallway::resetTo(const Vector& start, const Vector& goal) {
  checkCase(start, goal);
  x_ = start[0];
  y_ = start[1];
  th_ = start[2];
  goal_ = goal;
  stuck_ = false;
  t_ = 0;
}

StepResult DubinsHallway::step(const Vector& action) {
  StepResult r;
  r.achieved_path.resize(2, substeps_);
  const double a = std::clamp(static_cast<double>(action[0]), -1.0, 1.0);
  const double dth = turn_ * a / substeps_, ds = speed_ / substeps_;
  for (int k = 0; k < substeps_; ++k) {
    if (!stuck_) {
      const double th = th_ + dth;
      const double nx = x_ + ds * std::cos(th), ny = y_ + ds * std::sin(th);
      if (map_.free(nx, ny)) {
        x_ = nx;
        y_ = ny;
        th_ = th;
      } else {
        stuck_ = true;
      }
    }
    r.achieved_path(0, k) = static_cast<float>(x_);
    r.achieved_path(1, k) = static_cast<float>(y_);
  }
  th_ = std::remainder(th_, 2.0 * M_PI);
  r.obs = observation();
  r.absorbing = stuck_;
  endGoalTerminalStep(r, ++t_, max_steps_);
  return r;
}

Vector DubinsHallway::observation() const {
  return (Vector(4) << static_cast<float>(x_), static_cast<float>(y_), static_cast<float>(std::cos(th_)),
          static_cast<float>(std::sin(th_)))
      .finished();
}

Vector DubinsHallway::achievedGoal() const { return (Vector(2) << static_cast<float>(x_), static_cast<float>(y_)).finished(); }

Vector DubinsHallway::obsOffset() const { return (Vector(4) << map_.width() / 2, map_.height() / 2, 0, 0).finished(); }
Vector DubinsHallway::obsScale() const { return (Vector(4) << map_.width() / 2, map_.height() / 2, 1, 1).finished(); }
Vector DubinsHallway::goalOffset() const { return obsOffset().head(2); }
Vector DubinsHallway::goalScale() const { return obsScale().head(2); }
Vector DubinsHallway::goalDeltaScale() const { return Vector::Constant(2, static_cast<float>(map_.cellSize())); }

}  // namespace gcp::core
