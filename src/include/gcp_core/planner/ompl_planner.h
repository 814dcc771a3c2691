#pragma once
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gcp_core/env/grid_map.h"
#include "gcp_core/planner/planner.h"

namespace gcp::core {

/// Settings of an OmplPlanner; the YAML section `ompl:` of an environment holds the first four and the seed.
struct OmplOptions {
  std::string algorithm = "RRTConnect";  ///< one of OmplPlanner::algorithms()
  double time_limit = 0.5;               ///< seconds one query may plan
  double clearance = 0.1;                ///< distance the planned states keep from walls
  double goal_spacing = 1.0;             ///< consecutive goals are at most this far apart
  double goal_radius = 0.1;              ///< leading goals this close to the start are dropped
  std::uint64_t seed = 0;                ///< OMPL's seed, process-wide: only the first planner of a process sets it
};

/// Sampling-based shortest path over a 2-D map with an OMPL geometric planner (RRTConnect, PRM*, ...). States
/// keep `clearance` from walls and motions are checked exactly against wall cells; a start or goal closer to a wall
/// joins the plan through a wall-free segment to a nearby state that keeps the clearance. The path is simplified,
/// resampled so consecutive goals are at most `goal_spacing` apart, and its goals are checked once more with the
/// map's exact wall test: a plan never crosses a wall. Leading goals already within `goal_radius` of the start are
/// dropped where the start sees the goal that follows them.
///
/// A query ends at the first exact path (PRM and PRM* then answer with the shortest path on their roadmap so far),
/// except with the asymptotically optimal trees (RRTstar, BITstar), which refine their path for the whole time limit;
/// no path within the time limit is a failure. LazyPRMstar keeps its roadmap between queries (later queries take
/// about 1 ms); the others start afresh each query. plan() reuses one OMPL planner and is not thread-safe: use one
/// OmplPlanner per thread. Given the seed and the sequence of queries, RRTConnect, RRT and LazyPRMstar plans are
/// repeatable; PRM and PRM* (a search thread beside the sampling one) and the time-bounded optimisers depend on timing.
class OmplPlanner : public Planner {
 public:
  /// Throws UsageError for an unknown algorithm or an invalid option.
  OmplPlanner(const GridMap& map, const OmplOptions& options);
  /// From an `ompl:` section (null: all defaults) with the keys algorithm, time_limit, clearance, seed and
  /// goal_spacing (overriding the argument); throws UsageError naming an unknown key.
  static OmplPlanner fromYaml(const YAML::Node& ompl_section, const GridMap& map, double goal_spacing, double goal_radius);
  OmplPlanner(OmplPlanner&&) noexcept;
  OmplPlanner& operator=(OmplPlanner&&) noexcept;
  ~OmplPlanner() override;

  int goalDim() const override { return 2; }
  PlanResult plan(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& final_goal) const override;
  const OmplOptions& options() const { return options_; }
  /// The accepted algorithm names (each also in its starred spelling where it has one: "PRM*" for "PRMstar").
  static std::vector<std::string> algorithms();

 private:
  struct Ompl;  ///< the OMPL objects, kept out of this header
  OmplOptions options_;
  std::unique_ptr<Ompl> ompl_;
};

}  // namespace gcp::core
