#include "gcp_core/planner/ompl_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "gcp_core/planner/graph_planner.h"
#include "gcp_core/util/yaml_util.h"

namespace gcp::core {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// An OMPL planner offered by name, and how a query runs it.
struct Algorithm {
  const char* name;
  const char* alias;   ///< the starred spelling, or ""
  bool anytime;        ///< asymptotically optimal tree: refines its path for the whole time limit
  bool keeps_roadmap;  ///< a LazyPRM whose roadmap serves the next query too (up to kMaxRoadmap milestones)
  ob::PlannerPtr (*allocate)(const ob::SpaceInformationPtr&);
};

template <typename P>
ob::PlannerPtr allocate(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}

/// BIT* in its default k-nearest form must be named kBITstar (OMPL warns and renames it otherwise).
ob::PlannerPtr allocateBITstar(const ob::SpaceInformationPtr& si) { return std::make_shared<og::BITstar>(si, "kBITstar"); }

// Only LazyPRM* keeps its roadmap between queries: PRM and PRM* grow theirs in one thread while another searches
// it, so a kept roadmap grows by ~100 milestones a query and every query gets slower (measured on snake_maze5:
// 17 ms for the first 100 queries, 115 ms after 400, against a steady 4 to 25 ms when cleared). LazyPRM* answers
// a query on a kept roadmap in about 1 ms instead of 8 to 10 ms; each query leaves its start and goal in it, so it
// is cleared when it passes kMaxRoadmap milestones.
const Algorithm kAlgorithms[] = {
    {"RRTConnect", "", false, false, &allocate<og::RRTConnect>},
    {"RRT", "", false, false, &allocate<og::RRT>},
    {"RRTstar", "RRT*", true, false, &allocate<og::RRTstar>},
    {"BITstar", "BIT*", true, false, &allocateBITstar},
    {"PRM", "", false, false, &allocate<og::PRM>},
    {"PRMstar", "PRM*", false, false, &allocate<og::PRMstar>},
    {"LazyPRMstar", "LazyPRM*", false, true, &allocate<og::LazyPRMstar>},
};
constexpr unsigned long kMaxRoadmap = 1000;

const Algorithm& findAlgorithm(const std::string& name) {
  for (const auto& a : kAlgorithms)
    if (name == a.name || (*a.alias != '\0' && name == a.alias)) return a;
  std::string list;
  for (const auto& n : OmplPlanner::algorithms()) list += (list.empty() ? "" : ", ") + n;
  throw UsageError("unknown OMPL algorithm '" + name + "'; expected one of " + list);
}

/// OMPL's seed and console are process-wide: set them once, before OMPL draws its first random number.
void initOmplOnce(std::uint64_t seed) {
  static const bool done = [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed % 0xffffffffULL) + 1);  // OMPL ignores a seed of 0
    return true;
  }();
  (void)done;
}

Vector p2(double x, double y) { return (Vector(2) << static_cast<float>(x), static_cast<float>(y)).finished(); }

/// Index of the first goal whose segment from the previous point (the start for goal 0) crosses a wall, or -1.
Eigen::Index firstBlocked(const GridMap& map, const Eigen::Ref<const Vector>& from, const Matrix& goals) {
  Vector prev = from;
  for (Eigen::Index k = 0; k < goals.cols(); ++k) {
    if (!map.segmentFree(prev[0], prev[1], goals(0, k), goals(1, k))) return k;
    prev = goals.col(k);
  }
  return -1;
}

/// Why a query ended without an exact path: OMPL's statuses are translated here only.
std::string failure(const ob::PlannerStatus& status, const char* algorithm, double time_limit) {
  std::ostringstream s;
  switch (static_cast<ob::PlannerStatus::StatusType>(status)) {
    case ob::PlannerStatus::TIMEOUT:
    case ob::PlannerStatus::APPROXIMATE_SOLUTION:
    case ob::PlannerStatus::EXACT_SOLUTION:  // but no path in the problem definition
      s << "no path found within " << time_limit << " s by " << algorithm;
      break;
    default:
      s << "OMPL's " << algorithm << " failed: " << status.asString();
  }
  return s.str();
}

/// True where (x, y), rounded to the float of a goal, keeps the clearance from walls: the states OMPL accepts are
/// exactly the goals plan() returns.
bool keepsClearance(const GridMap& map, double x, double y, double clearance) {
  return map.freeWithMargin(static_cast<float>(x), static_cast<float>(y), clearance);
}

/// Motion check on the map: exact against walls (grid traversal between the float-rounded ends) and, at samples
/// every `step`, against the clearance. OMPL's default check only samples, and a sampled check lets a segment clip
/// a wall corner between two samples (or a roadmap keep such an edge for every later query).
class GridMotionValidator : public ob::MotionValidator {
 public:
  GridMotionValidator(const ob::SpaceInformationPtr& si, const GridMap* map, double clearance, double step)
      : ob::MotionValidator(si), map_(map), clearance_(clearance), step_(step) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (!wallFree(s1, s2)) {  // the common rejection, before any sample
      ++invalid_;
      return false;
    }
    std::pair<ob::State*, double> unused{nullptr, 0.0};
    return checkMotion(s1, s2, unused);
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const double* a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto ax = static_cast<float>(a[0]), ay = static_cast<float>(a[1]);
    const bool straight = wallFree(s1, s2);
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / step_)));
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n, x = a[0] + t * (b[0] - a[0]), y = a[1] + t * (b[1] - a[1]);
      // where the whole segment crosses a wall, the motion stops at the last sample the start still sees
      if (!keepsClearance(*map_, x, y, clearance_) ||
          (!straight && !map_->segmentFree(ax, ay, static_cast<float>(x), static_cast<float>(y)))) {
        const double t_last = static_cast<double>(k - 1) / n;
        if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, t_last, last_valid.first);
        last_valid.second = t_last;
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return true;
  }

 private:
  /// The segment between the float-rounded states crosses no wall cell.
  bool wallFree(const ob::State* s1, const ob::State* s2) const {
    const double* a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
    return map_->segmentFree(static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(b[0]),
                             static_cast<float>(b[1]));
  }

  const GridMap* map_;
  double clearance_, step_;
};

}  // namespace

struct OmplPlanner::Ompl {
  GridMap map;
  const Algorithm* algorithm = nullptr;
  double clearance = 0;
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  ob::PlannerPtr planner;
  std::unique_ptr<og::PathSimplifier> simplifier;

  bool valid(double x, double y) const { return keepsClearance(map, x, y, clearance); }

  /// p itself where it keeps the clearance; otherwise the nearest point that does and that p sees (rings of
  /// 32 directions, a quarter clearance apart, out to 4 clearances), or nothing.
  std::optional<Vector> anchor(const Vector& p) const {
    if (valid(p[0], p[1])) return p;
    for (int ring = 1; ring <= 16; ++ring)
      for (int k = 0; k < 32; ++k) {
        const double a = 2 * M_PI * k / 32, r = ring * clearance / 4;
        const Vector q = p2(p[0] + r * std::cos(a), p[1] + r * std::sin(a));
        if (valid(q[0], q[1]) && map.segmentFree(p[0], p[1], q[0], q[1])) return q;
      }
    return std::nullopt;
  }

  /// Solve a to b (both valid) into `path`; false with the reason otherwise.
  bool solve(const Vector& a, const Vector& b, double time_limit, og::PathGeometric* path, std::string* why) {
    ob::ScopedState<> s(si), g(si);
    s[0] = a[0];
    s[1] = a[1];
    g[0] = b[0];
    g[1] = b[1];
    pdef->clearSolutionPaths();
    pdef->setStartAndGoalStates(s, g);
    if (algorithm->keeps_roadmap && static_cast<const og::LazyPRM&>(*planner).milestoneCount() < kMaxRoadmap)
      planner->clearQuery();
    else
      planner->clear();
    const ob::PlannerTerminationCondition ptc =
        algorithm->anytime ? ob::timedPlannerTerminationCondition(time_limit)
                           : ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(time_limit),
                                                               ob::exactSolnPlannerTerminationCondition(pdef));
    ob::PlannerStatus status;
    try {
      status = planner->solve(ptc);
    } catch (const ompl::Exception& e) {
      *why = std::string("OMPL's ") + algorithm->name + " failed: " + e.what();
      return false;
    }
    if (status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution()) {
      *path = *pdef->getSolutionPath()->as<og::PathGeometric>();
      return true;
    }
    *why = failure(status, algorithm->name, time_limit);
    return false;
  }

  /// from, the path's states, goal as a 2 x M polyline (duplicate points are skipped by resamplePath).
  static Matrix polyline(const Vector& from, const og::PathGeometric& path, const Vector& goal) {
    Matrix poly(2, static_cast<Eigen::Index>(path.getStateCount()) + 2);
    poly.col(0) = from;
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
      const auto* st = path.getState(static_cast<unsigned>(i))->as<ob::RealVectorStateSpace::StateType>();
      poly.col(static_cast<Eigen::Index>(i) + 1) = p2(st->values[0], st->values[1]);
    }
    poly.col(poly.cols() - 1) = goal;
    return poly;
  }
};

OmplPlanner::OmplPlanner(const GridMap& map, const OmplOptions& options) : options_(options), ompl_(std::make_unique<Ompl>()) {
  const Algorithm& algorithm = findAlgorithm(options.algorithm);
  if (!(options.time_limit > 0) || !std::isfinite(options.time_limit)) throw UsageError("ompl.time_limit must be positive");
  if (!(options.clearance >= 0) || !std::isfinite(options.clearance)) throw UsageError("ompl.clearance must be >= 0");
  if (!(options.goal_spacing > 0)) throw UsageError("planner goal_spacing must be positive");
  if (!(options.goal_radius >= 0)) throw UsageError("planner goal_radius must be >= 0");
  if (map.cols() == 0 || map.rows() == 0) throw UsageError("OMPL planner needs a map");
  initOmplOnce(options.seed);

  Ompl& o = *ompl_;
  o.map = map;
  o.algorithm = &algorithm;
  o.clearance = options.clearance;
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, 0);
  bounds.setHigh(0, map.width());
  bounds.setLow(1, 0);
  bounds.setHigh(1, map.height());
  space->setBounds(bounds);
  o.si = std::make_shared<ob::SpaceInformation>(space);
  const Ompl* self = &o;  // the Ompl block (and its map) stays put when the planner is moved
  o.si->setStateValidityChecker([self](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return self->valid(v->values[0], v->values[1]);
  });
  // Motions are checked for the clearance every min(clearance / 2, cell / 20); the same resolution sets how densely
  // OMPL's own interpolation (RRT's range, path simplification) samples.
  const double step = std::min(options.clearance > 0 ? options.clearance / 2 : map.cellSize(), map.cellSize() / 20);
  o.si->setStateValidityCheckingResolution(step / o.si->getMaximumExtent());
  o.si->setMotionValidator(std::make_shared<GridMotionValidator>(o.si, &o.map, options.clearance, step));
  o.si->setup();
  o.pdef = std::make_shared<ob::ProblemDefinition>(o.si);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(o.si);
  if (!algorithm.anytime) objective->setCostThreshold(objective->infiniteCost());  // any path ends the query
  o.pdef->setOptimizationObjective(objective);
  o.planner = algorithm.allocate(o.si);
  o.planner->setProblemDefinition(o.pdef);
  o.simplifier = std::make_unique<og::PathSimplifier>(o.si);
}

OmplPlanner::OmplPlanner(OmplPlanner&&) noexcept = default;
OmplPlanner& OmplPlanner::operator=(OmplPlanner&&) noexcept = default;
OmplPlanner::~OmplPlanner() = default;

std::vector<std::string> OmplPlanner::algorithms() {
  std::vector<std::string> out;
  for (const auto& a : kAlgorithms) out.push_back(*a.alias != '\0' ? std::string(a.name) + " (" + a.alias + ")" : a.name);
  return out;
}

OmplPlanner OmplPlanner::fromYaml(const YAML::Node& node, const GridMap& map, double goal_spacing, double goal_radius) {
  OmplOptions o;
  o.goal_spacing = goal_spacing;
  o.goal_radius = goal_radius;
  if (node && !node.IsNull()) {
    if (!node.IsMap()) throw UsageError("ompl must be a map");
    for (const auto& kv : node) {
      const auto key = keyOf(kv.first, "ompl");
      const std::string what = "ompl." + key;
      if (key == "algorithm")
        o.algorithm = as<std::string>(kv.second, what);
      else if (key == "time_limit")
        o.time_limit = as<double>(kv.second, what);
      else if (key == "clearance")
        o.clearance = as<double>(kv.second, what);
      else if (key == "goal_spacing")
        o.goal_spacing = as<double>(kv.second, what);
      else if (key == "seed")
        o.seed = as<std::uint64_t>(kv.second, what);
      else
        throw UsageError("unknown key " + what + "; expected algorithm, time_limit, clearance, seed or goal_spacing");
    }
  }
  return OmplPlanner(map, o);
}

PlanResult OmplPlanner::plan(const Eigen::Ref<const Vector>& from_ref, const Eigen::Ref<const Vector>& goal_ref) const {
  PlanResult r;
  Ompl& o = *ompl_;
  const GridMap& map = o.map;
  r.message = refuseMapQuery(from_ref, goal_ref, map);
  if (!r.message.empty()) return r;
  const Vector from = from_ref, goal = goal_ref;

  // Candidate polylines from start to goal, best first: the straight segment where the start sees the goal;
  // otherwise the simplified OMPL path, then the unsimplified one. Every segment OMPL accepted is wall-free, but
  // the goals resampled along it are floats: plan() checks the goals it returns once more, exactly.
  std::vector<Matrix> candidates;
  if (map.segmentFree(from[0], from[1], goal[0], goal[1])) {
    Matrix poly(2, 2);
    poly << from, goal;
    candidates.push_back(poly);
  } else {
    const std::optional<Vector> a = o.anchor(from), b = o.anchor(goal);
    if (!a || !b) {
      std::ostringstream s;
      s << (a ? "goal " + formatPoint(goal) : "start " + formatPoint(from)) << " is within the clearance " << options_.clearance
        << " of a wall and sees no nearby point that keeps it";
      r.message = s.str();
      return r;
    }
    og::PathGeometric raw(o.si);
    if (!o.solve(*a, *b, options_.time_limit, &raw, &r.message)) return r;
    // Shortcut until it stops paying (each round shortens by random shortcuts), then drop the vertices that the
    // shortcuts left on straight runs: on the snake_maze5 evaluation query, 25.3 long with 18 goals, against 27.0
    // and 23 goals for one round of each, for 0.15 ms more.
    og::PathGeometric simple(raw);
    o.simplifier->reduceVertices(simple);
    for (int round = 0; round < 10; ++round)
      if (!o.simplifier->shortcutPath(simple)) break;
    for (int round = 0; round < 5; ++round)
      if (!o.simplifier->reduceVertices(simple)) break;
    candidates.push_back(Ompl::polyline(from, simple, goal));
    candidates.push_back(Ompl::polyline(from, raw, goal));
  }

  Eigen::Index blocked = -1;
  Matrix goals;
  for (const Matrix& poly : candidates) {
    goals = dropReachedGoals(resamplePath(poly, options_.goal_spacing), from, options_.goal_radius, map);
    blocked = firstBlocked(map, from, goals);
    if (blocked < 0) break;
  }
  if (blocked >= 0) {
    r.message = "the " + std::string(o.algorithm->name) + " path from " + formatPoint(from) + " to " + formatPoint(goal) +
                " crosses a wall at goal " + formatPoint(goals.col(blocked)) + ", and no repair keeps it wall-free";
    return r;
  }
  r.goals = goals;
  r.ok = true;
  return r;
}

}  // namespace gcp::core
