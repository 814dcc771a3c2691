#pragma once
#include <stdexcept>
#include <string>

#include "gcp_core/util/types.h"

namespace gcp::core {

/// A query the planner has no plan for (a start or goal in a wall or outside the map, not finite): a refusal, which
/// training counts and survives, unlike a planner that cannot be reached at all.
class PlanRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A plan, or the reason there is none.
struct PlanResult {
  bool ok = false;
  std::string message;  ///< why planning failed (empty on success)
  Matrix goals;         ///< goal_dim x K intermediate goals; the last column is the final goal
};

/// Maps (achieved goal of the state, final goal) to a sequence of intermediate goals ending at the final goal.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual int goalDim() const = 0;
  /// Plan from the achieved goal phi(s) to a final goal; a refusal says which input is wrong.
  virtual PlanResult plan(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& final_goal) const = 0;
  /// First goal of each plan for many queries at once (one call per batch; columns are queries).
  /// Throws PlanRefused if any query has no plan (plan() says which).
  virtual Matrix firstGoals(const Matrix& from, const Matrix& final_goals) const;
  /// True where the answers come from another process (planner_node's services): a trainer then completes each
  /// HER batch, planner calls included, during the update before (RunOptions::overlap), which hides the round trips.
  virtual bool remote() const { return false; }
};

}  // namespace gcp::core
