#pragma once
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "gcp_core/env/grid_map.h"
#include "gcp_core/planner/planner.h"

namespace gcp::core {

/// Shortest path on an expert waypoint graph over a 2-D map. Start and goal join the graph at the nearest
/// wall-free point of each edge (and at visible nodes), or connect directly when that segment is wall-free and
/// no longer, so that an agent standing between two nodes goes on to the one ahead instead of back to the one
/// behind. The path is resampled so consecutive goals are at most `goal_spacing` apart, and leading goals
/// already within `goal_radius` of the start are dropped where the start sees the goal that follows them.
class GraphPlanner : public Planner {
 public:
  /// How start and goal join the graph.
  enum class Join {
    Edges,  ///< nearest wall-free point of an edge, a visible node, or directly (the default)
    Nodes,  ///< visible nodes only, connections weighted 1.05 (the planner before issue 10, for ablations)
  };
  /// nodes: 2 x N; edges: index pairs (undirected); every edge must be wall-free.
  GraphPlanner(const GridMap& map, Matrix nodes, const std::vector<std::pair<int, int>>& edges, double goal_spacing,
               double goal_radius, Join join = Join::Edges);
  /// From the YAML keys nodes, edges, goal_spacing and the optional join ("edges" or "nodes").
  static GraphPlanner fromYaml(const YAML::Node& node, const GridMap& map, double goal_radius);

  int goalDim() const override { return 2; }
  PlanResult plan(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& final_goal) const override;
  const Matrix& nodes() const { return nodes_; }
  const std::vector<std::pair<int, int>>& edges() const { return edges_; }
  Join join() const { return join_; }
  /// The route before resampling: start, the points where it joins and leaves the graph, the nodes between,
  /// the goal (2 x M). Empty when the query is refused or no route exists; `why` then says which.
  Matrix route(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& goal, std::string* why = nullptr) const;

 private:
  /// The nodes of the shortest graph path from node `from` to node `to`, both included.
  std::vector<int> graphHops(int from, int to) const;
  Matrix routeByNodes(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& goal, std::string* why) const;
  Matrix routeByEdges(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& goal, std::string* why) const;
  GridMap map_;
  Matrix nodes_;
  std::vector<std::pair<int, int>> edges_;
  std::vector<double> dist_;  ///< all-pairs graph distance, N x N
  std::vector<int> next_;     ///< next hop on the shortest path, N x N
  double spacing_, radius_;
  Join join_;
};

/// Length of a polyline (2 x M).
double polylineLength(const Matrix& polyline);

/// Resample a polyline (2 x M, first column = start) into goals: each segment split into
/// ceil(length / spacing) equal parts (the start itself is not a goal; zero-length hops are skipped).
Matrix resamplePath(const Matrix& polyline, double spacing);
/// The goals without the leading ones already within `radius` of `from`, dropped only where `from` sees the
/// goal after them: skipping a waypoint must not turn a corner into a segment through a wall.
Matrix dropReachedGoals(const Matrix& goals, const Eigen::Ref<const Vector>& from, double radius, const GridMap& map);
/// "(x, y)", for planner messages.
std::string formatPoint(const Eigen::Ref<const Vector>& p);
/// Why a map planner refuses a query (not 2-D, not finite, a start or goal outside the map or inside a wall),
/// or "" when it can take it.
std::string refuseMapQuery(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& goal, const GridMap& map);

}  // namespace gcp::core
