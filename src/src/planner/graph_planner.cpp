#include "gcp_core/planner/graph_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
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
    if (!p.ok) throw PlanRefused("planner failed on a batched query: " + p.message);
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
                           double goal_spacing, double goal_radius, Join join)
    : map_(map), nodes_(std::move(nodes)), edges_(edges), spacing_(goal_spacing), radius_(goal_radius), join_(join) {
  const int n = static_cast<int>(nodes_.cols());
  if (n == 0) throw UsageError("planner graph has no nodes");
  if (!(spacing_ > 0) || !std::isfinite(spacing_)) throw UsageError("planner goal_spacing must be a positive finite number");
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
    if (a == b) throw UsageError("planner edge (" + std::to_string(a) + ", " + std::to_string(b) + ") joins node " + std::to_string(a) + " to itself");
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
  Join join = Join::Edges;
  if (node["join"]) {
    const auto j = as<std::string>(node["join"], "planner.join");
    if (j == "nodes") join = Join::Nodes;
    else if (j != "edges") throw UsageError("planner.join must be 'edges' (join the graph anywhere on an edge) or 'nodes' (only at nodes), got '" + j + "'");
  }
  return GraphPlanner(map, std::move(nodes), edges, as<double>(need(node, "goal_spacing", "planner"), "planner.goal_spacing"),
                      goal_radius, join);
}

double polylineLength(const Matrix& poly) {
  double len = 0;
  for (Eigen::Index i = 1; i < poly.cols(); ++i) len += (poly.col(i) - poly.col(i - 1)).norm();
  return len;
}

PlanResult GraphPlanner::plan(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& goal) const {
  PlanResult r;
  const Matrix poly = route(from, goal, &r.message);
  if (poly.cols() == 0) return r;
  r.goals = dropReachedGoals(resamplePath(poly, spacing_), from, radius_, map_);
  r.ok = true;
  return r;
}

Matrix GraphPlanner::route(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& goal, std::string* why) const {
  const std::string refused = refuseMapQuery(from, goal, map_);
  if (!refused.empty()) {
    if (why != nullptr) *why = refused;
    return Matrix();
  }
  return join_ == Join::Nodes ? routeByNodes(from, goal, why) : routeByEdges(from, goal, why);
}

std::vector<int> GraphPlanner::graphHops(int from, int to) const {
  const int n = static_cast<int>(nodes_.cols());
  std::vector<int> hops{from};
  while (hops.back() != to) hops.push_back(next_[hops.back() * n + to]);
  return hops;
}

Matrix GraphPlanner::routeByNodes(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& goal, std::string* why) const {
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
    if (why != nullptr)
      *why = std::string("no graph node is reachable by a wall-free segment from the ") +
             (std::all_of(ds.begin(), ds.end(), [](double d) { return d == kInf; }) ? "start " + formatPoint(from) : "goal " + formatPoint(goal));
    return Matrix();
  }
  const std::vector<int> hops = graphHops(bi, bj);
  Matrix poly(2, static_cast<Eigen::Index>(hops.size() + 2));
  poly.col(0) = from;
  for (std::size_t k = 0; k < hops.size(); ++k) poly.col(static_cast<Eigen::Index>(k + 1)) = nodes_.col(hops[k]);
  poly.col(poly.cols() - 1) = goal;
  return poly;
}

namespace {
/// Among routes of (nearly) equal length the one that leaves the expert's graph least wins: a straight
/// hallway keeps its junction waypoints rather than one segment from start to goal.
constexpr double kOffGraphCost = 1e-4;

/// A point of the plane: fixed size, so the many points a query makes take no heap allocation.
using P2 = Eigen::Vector2f;

/// The nearest point of the segment a-b that `p` sees along a wall-free straight line: the foot of the
/// perpendicular where it is visible, else the nearest visible of 33 evenly spaced points. False if none.
bool nearestVisibleOnEdge(const GridMap& map, const P2& p, const P2& a, const P2& b, P2* out) {
  const P2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp(static_cast<double>((p - a).dot(ab)) / len2, 0.0, 1.0) : 0.0;
  // a + ab t with one rounding per coordinate, as the dynamic-size expression was compiled: the same plans
  const float tf = static_cast<float>(t);
  const P2 foot(std::fma(ab[0], tf, a[0]), std::fma(ab[1], tf, a[1]));
  if (map.segmentFree(p[0], p[1], foot[0], foot[1])) {
    *out = foot;
    return true;
  }
  constexpr int kSamples = 32;
  double best = kInf;
  for (int k = 0; k <= kSamples; ++k) {
    const float tk = static_cast<float>(k) / kSamples;
    const P2 q(std::fma(ab[0], tk, a[0]), std::fma(ab[1], tk, a[1]));
    const double d = (q - p).norm();
    if (d < best && map.segmentFree(p[0], p[1], q[0], q[1])) {
      best = d;
      *out = q;
    }
  }
  return best < kInf;
}

/// The cheapest way between a query point and each node: its length, the part of it off the graph, and
/// the point where it joins the graph (the node itself when it connects straight to the node).
struct Access {
  double len = kInf, off = 0;
  P2 via = P2::Zero();
  double score() const { return len + kOffGraphCost * off; }
};

/// How a query point joins the graph: the nearest point of each edge it sees (if it sees one), and the cheapest
/// access to each node, straight or along an edge it sees.
struct Joins {
  std::vector<P2> on_edge;
  std::vector<bool> sees_edge;
  std::vector<Access> node;
};

Joins joinsOf(const GridMap& map, const Matrix& nodes, const std::vector<std::pair<int, int>>& edges, const P2& p) {
  Joins j;
  j.on_edge.resize(edges.size(), P2::Zero());
  j.sees_edge.resize(edges.size());
  j.node.resize(static_cast<std::size_t>(nodes.cols()));
  auto offer = [](Access& acc, double len, double off, const P2& via) {
    if (len + kOffGraphCost * off < acc.score()) acc = Access{len, off, via};
  };
  for (Eigen::Index i = 0; i < nodes.cols(); ++i) {
    const P2 node = nodes.col(i);
    if (map.segmentFree(p[0], p[1], node[0], node[1])) offer(j.node[i], (node - p).norm(), (node - p).norm(), node);
  }
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    j.sees_edge[e] = nearestVisibleOnEdge(map, p, nodes.col(a), nodes.col(b), &j.on_edge[e]);
    if (!j.sees_edge[e]) continue;
    for (const int end : {a, b}) {
      const P2 node = nodes.col(end);
      offer(j.node[end], (j.on_edge[e] - p).norm() + (node - j.on_edge[e]).norm(), (j.on_edge[e] - p).norm(), j.on_edge[e]);
    }
  }
  return j;
}

/// The cheapest route through the graph: join at node i, the shortest graph path to node j, leave there.
struct Through {
  double len = kInf, off = 0;
  int i = -1, j = -1;
};

Through throughGraph(const Joins& s, const Joins& g, const std::vector<double>& dist) {
  const int n = static_cast<int>(s.node.size());
  Through best;
  for (int i = 0; i < n; ++i) {
    if (s.node[i].len == kInf) continue;
    for (int j = 0; j < n; ++j) {
      if (g.node[j].len == kInf || dist[i * n + j] == kInf) continue;
      const double len = s.node[i].len + dist[i * n + j] + g.node[j].len, off = s.node[i].off + g.node[j].off;
      if (len + kOffGraphCost * off < best.len + kOffGraphCost * best.off) best = Through{len, off, i, j};
    }
  }
  return best;
}
}  // namespace

Matrix GraphPlanner::routeByEdges(const Eigen::Ref<const Vector>& from_ref, const Eigen::Ref<const Vector>& goal_ref,
                                  std::string* why) const {
  const P2 from = from_ref, goal = goal_ref;
  const Joins s = joinsOf(map_, nodes_, edges_, from), g = joinsOf(map_, nodes_, edges_, goal);
  // the best of: directly; along one edge (joining and leaving it); through the graph between two nodes
  double best = kInf;
  Matrix poly;
  auto consider = [&](double len, double off, const std::function<Matrix()>& make) {
    if (len + kOffGraphCost * off < best) {
      best = len + kOffGraphCost * off;
      poly = make();
    }
  };
  if (map_.segmentFree(from[0], from[1], goal[0], goal[1])) {
    const double d = (goal - from).norm();
    consider(d, d, [&] { return (Matrix(2, 2) << from, goal).finished(); });
  }
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    if (!s.sees_edge[e] || !g.sees_edge[e]) continue;
    const double off = (s.on_edge[e] - from).norm() + (goal - g.on_edge[e]).norm();
    consider(off + (g.on_edge[e] - s.on_edge[e]).norm(), off, [&] { return (Matrix(2, 4) << from, s.on_edge[e], g.on_edge[e], goal).finished(); });
  }
  const Through t = throughGraph(s, g, dist_);
  if (t.i >= 0)
    consider(t.len, t.off, [&] {
      const std::vector<int> hops = graphHops(t.i, t.j);
      Matrix p(2, static_cast<Eigen::Index>(hops.size() + 4));
      Eigen::Index c = 0;
      p.col(c++) = from;
      p.col(c++) = s.node[t.i].via;
      for (const int h : hops) p.col(c++) = nodes_.col(h);
      p.col(c++) = g.node[t.j].via;
      p.col(c++) = goal;
      return p;
    });
  if (poly.cols() == 0 && why != nullptr) {
    const bool start_sees = std::any_of(s.node.begin(), s.node.end(), [](const Access& a) { return a.len < kInf; });
    *why = std::string("no route on the expert graph: no wall-free segment joins the ") +
           (start_sees ? "goal " + formatPoint(goal) : "start " + formatPoint(from)) + " to a node or an edge";
  }
  return poly;
}

}  // namespace gcp::core
