#include "gcp_core/planner/graph_planner.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "gcp_core/util/yaml_util.h"

namespace gcp::core {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::string formatPoint(const Eigen::Ref<const Vector>& p) {
  std::ostringstream s;
  s << "(" << p[0] << ", " << p[1] << ")";
  return s.str();
}

std::string refuseMapQuery(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& goal, const GridMap& map) {
  if (from.size() != 2 || goal.size() != 2)
    return "planner expects 2-D start and goal, got " + std::to_string(from.size()) + " and " + std::to_string(goal.size());
  if (!from.allFinite() || !goal.allFinite()) return "start or goal is not finite";
  if (!map.free(from[0], from[1]))
    return "start " + formatPoint(from) + (map.inside(from[0], from[1]) ? " is inside a wall" : " is outside the map");
  if (!map.free(goal[0], goal[1]))
    return "goal " + formatPoint(goal) + (map.inside(goal[0], goal[1]) ? " is inside a wall" : " is outside the map");
  return "";
}

Matrix dropReachedGoals(const Matrix& goals, const Eigen::Ref<const Vector>& from, double radius, const GridMap& map) {
  Eigen::Index first = 0;
  while (first + 1 < goals.cols() && (goals.col(first) - from).norm() < radius &&
         map.segmentFree(from[0], from[1], goals(0, first + 1), goals(1, first + 1)))
    ++first;
  return goals.rightCols(goals.cols() - first);
}

Matrix Planner::firstGoals(const Matrix& from, const Matrix& final_goals) const {
  Matrix out(goalDim(), from.cols());
  for (Eigen::Index i = 0; i < from.cols(); ++i) {
    const PlanResult p = plan(from.col(i), final_goals.col(i));
    if (!p.ok) throw std::runtime_error("planner failed on a batched query: " + p.message);
    out.col(i) = p.goals.col(0);
  }
  return out;
}

Matrix resamplePath(const Matrix& poly, double spacing) {
  std::vector<Vector> pts;
  for (Eigen::Index i = 1; i < poly.cols(); ++i) {
    const Vector a = poly.col(i - 1), b = poly.col(i);
    const double len = (b - a).norm();
    if (len < 1e-9) continue;  // a goal on a node: no zero-length hop
    const int parts = std::max(1, static_cast<int>(std::ceil(len / spacing - 1e-9)));
    for (int k = 1; k <= parts; ++k) pts.push_back(a + (b - a) * (static_cast<float>(k) / parts));
  }
  if (pts.empty()) pts.push_back(poly.col(poly.cols() - 1));
  Matrix out(poly.rows(), static_cast<Eigen::Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = pts[i];
  return out;
}

GraphPlanner::GraphPlanner(const GridMap& map, Matrix nodes, const std::vector<std::pair<int, int>>& edges,
                           double goal_spacing, double goal_radius)
    : map_(map), nodes_(std::move(nodes)), edges_(edges), spacing_(goal_spacing), radius_(goal_radius) {
  const int n = static_cast<int>(nodes_.cols());
  if (n == 0) throw UsageError("planner graph has no nodes");
  if (!(spacing_ > 0)) throw UsageError("planner goal_spacing must be positive");
  for (int i = 0; i < n; ++i)
    if (!map_.free(nodes_(0, i), nodes_(1, i)))
      throw UsageError("planner node " + std::to_string(i) + " " + formatPoint(nodes_.col(i)) + " is in a wall");
  dist_.assign(static_cast<std::size_t>(n) * n, kInf);
  next_.assign(static_cast<std::size_t>(n) * n, -1);
  for (int i = 0; i < n; ++i) {
    dist_[i * n + i] = 0;
    next_[i * n + i] = i;
  }
  for (const auto& [a, b] : edges_) {
    if (a < 0 || b < 0 || a >= n || b >= n) throw UsageError("planner edge (" + std::to_string(a) + ", " + std::to_string(b) + ") names a missing node");
    if (!map_.segmentFree(nodes_(0, a), nodes_(1, a), nodes_(0, b), nodes_(1, b)))
      throw UsageError("planner edge (" + std::to_string(a) + ", " + std::to_string(b) + ") crosses a wall");
    const double d = (nodes_.col(a) - nodes_.col(b)).norm();
    dist_[a * n + b] = dist_[b * n + a] = d;
    next_[a * n + b] = b;
    next_[b * n + a] = a;
  }
  for (int k = 0; k < n; ++k)  // Floyd-Warshall: the graphs are small
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (dist_[i * n + k] + dist_[k * n + j] < dist_[i * n + j] - 1e-12) {
          dist_[i * n + j] = dist_[i * n + k] + dist_[k * n + j];
          next_[i * n + j] = next_[i * n + k];
        }
}

GraphPlanner GraphPlanner::fromYaml(const YAML::Node& node, const GridMap& map, double goal_radius) {
  const auto ns = need(node, "nodes", "planner");
  Matrix nodes(2, static_cast<Eigen::Index>(ns.size()));
  for (std::size_t i = 0; i < ns.size(); ++i) nodes.col(static_cast<Eigen::Index>(i)) = asVector(ns[i], "planner.nodes[i]", 2);
  std::vector<std::pair<int, int>> edges;
  for (const auto& e : need(node, "edges", "planner")) {
    if (!e.IsSequence() || e.size() != 2) throw UsageError("planner.edges entries must be [i, j] pairs");
    edges.emplace_back(as<int>(e[0], "planner.edges[i]"), as<int>(e[1], "planner.edges[i]"));
  }
  return GraphPlanner(map, std::move(nodes), edges, as<double>(need(node, "goal_spacing", "planner"), "planner.goal_spacing"),
                      goal_radius);
}

PlanResult GraphPlanner::plan(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& goal) const {
  PlanResult r;
  r.message = refuseMapQuery(from, goal, map_);
  if (!r.message.empty()) return r;
  const int n = static_cast<int>(nodes_.cols());
  std::vector<double> ds(n, kInf), dg(n, kInf);
  for (int i = 0; i < n; ++i) {
    if (map_.segmentFree(from[0], from[1], nodes_(0, i), nodes_(1, i))) ds[i] = (nodes_.col(i) - from).norm();
    if (map_.segmentFree(goal[0], goal[1], nodes_(0, i), nodes_(1, i))) dg[i] = (nodes_.col(i) - goal).norm();
  }
  // Connections to the graph cost a little more than graph edges, so that among routes of equal length
  // the one through the expert's waypoints wins (a straight hallway keeps its junction waypoints).
  constexpr double kConnectionCost = 1.05;
  double best = kInf;
  int bi = -1, bj = -1;
  for (int i = 0; i < n; ++i) {
    if (ds[i] == kInf) continue;
    for (int j = 0; j < n; ++j) {
      const double c = kConnectionCost * (ds[i] + dg[j]) + dist_[i * n + j];
      if (c < best - 1e-9) {
        best = c;
        bi = i;
        bj = j;
      }
    }
  }
  if (bi < 0) {
    r.message = std::string("no graph node is reachable by a wall-free segment from the ") +
                (std::all_of(ds.begin(), ds.end(), [](double d) { return d == kInf; }) ? "start " + formatPoint(from) : "goal " + formatPoint(goal));
    return r;
  }
  std::vector<int> route{bi};
  while (route.back() != bj) route.push_back(next_[route.back() * n + bj]);
  Matrix poly(2, static_cast<Eigen::Index>(route.size() + 2));
  poly.col(0) = from;
  for (std::size_t k = 0; k < route.size(); ++k) poly.col(static_cast<Eigen::Index>(k + 1)) = nodes_.col(route[k]);
  poly.col(poly.cols() - 1) = goal;
  r.goals = dropReachedGoals(resamplePath(poly, spacing_), from, radius_, map_);
  r.ok = true;
  return r;
}

}  // namespace gcp::core
