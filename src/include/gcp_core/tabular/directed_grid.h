#pragma once
#include <utility>
#include <vector>

namespace gcp::core {

/// A cell (x, y) of a directed grid; the goal it achieves is its x component.
struct GridCell {
  int x = 0;
  int y = 0;
  /// Two cells are equal when both coordinates are.
  bool operator==(const GridCell& o) const { return x == o.x && y == o.y; }
  /// Negation of operator==.
  bool operator!=(const GridCell& o) const { return !(*this == o); }
};

/// The tabular task of appendix A.4: cells (x, y), deterministic moves along directed edges, a "wait" action,
/// goals = the x component, and an expert planner that steps x one unit at a time towards the final goal.
///
/// States are cell indices (in the order the cells were given). In state s, action 0 is "wait" (stay) and action
/// i >= 1 follows the i-th outgoing edge of s, in the order the edges were given. The goal space is every integer
/// from the smallest to the largest x of the cells.
class DirectedGrid {
 public:
  /// Builds a grid from its cells and its directed edges (from, to). Throws std::invalid_argument on an empty or
  /// duplicated cell list, or on an edge that names an unknown cell, is a self-loop (use "wait") or is repeated.
  DirectedGrid(std::vector<GridCell> cells, const std::vector<std::pair<GridCell, GridCell>>& edges);

  /// The grid designed for appendix A.4 (Fig. 9 is not in the text); the start is (0, 0), the final goal x = 4:
  ///
  ///     y=2   (0,2) -> (1,2) -> (2,2) -> (3,2) -> (4,2)     long route: the only one reaching x = 3 and x = 4
  ///             ^
  ///     y=1   (0,1) -> (1,1) -> (2,1)                       trap: from (1,1) only (1,1), (2,1); (2,1) can only wait
  ///             ^
  ///     y=0   (0,0)                                         start
  ///
  /// Out-edges of (0,1) are given in the order (1,1), (0,2). Rewards (discounted gamma^(t-1) for step t):
  /// trap (bg=1 reached at t=2, bg=2 at t=3): gamma + gamma^2; long route: x = 1..4 reached at t = 3..6.
  /// From (0,0) with (bg=1, fg=3) the trap wins iff gamma + gamma^2 > gamma^2 + gamma^3 + gamma^4, i.e.
  /// gamma^2 + gamma^3 < 1, i.e. gamma < 0.75488 (root of g^3 + g^2 = 1); with (bg=1, fg=4) the long route wins iff
  /// gamma^2 + gamma^3 + gamma^4 + gamma^5 > gamma + gamma^2, i.e. gamma^2 + gamma^3 + gamma^4 > 1, i.e.
  /// gamma > 0.68233 (root of g^3 + g = 1, since g^4 + g^3 + g^2 - 1 = (g + 1)(g^3 + g - 1)). With fg = 2 the trap
  /// always wins (gamma + gamma^2 > gamma^2 + gamma^3). So GCP-2 and GCP-3 take the trap and GCP-4 (= GCP-final
  /// here) the long route exactly for gamma in (0.68233, 0.75488).
  static DirectedGrid appendixA4();

  /// Number of cells (= states).
  int numStates() const { return static_cast<int>(cells_.size()); }
  /// The cell of state s.
  const GridCell& cell(int s) const { return cells_.at(static_cast<std::size_t>(s)); }
  /// The state of a cell; throws std::invalid_argument if the cell is not in the grid.
  int stateOf(const GridCell& c) const;
  /// Number of actions in state s: 1 ("wait") + out-degree.
  int numActions(int s) const { return 1 + static_cast<int>(out_.at(static_cast<std::size_t>(s)).size()); }
  /// Deterministic successor of state s under action a (0 = wait); throws std::out_of_range on a bad action.
  int next(int s, int a) const;

  /// Smallest goal (smallest x of the cells).
  int minGoal() const { return min_x_; }
  /// Largest goal (largest x of the cells).
  int maxGoal() const { return max_x_; }
  /// Number of goals, maxGoal() - minGoal() + 1.
  int numGoals() const { return max_x_ - min_x_ + 1; }
  /// phi(s): the goal achieved in state s, i.e. its x.
  int achieved(int s) const { return cell(s).x; }
  /// Whether state s lies in the goal set S_g, i.e. x(s) == g.
  bool inGoal(int s, int g) const { return achieved(s) == g; }

  /// Expert planner: from x0 = x(s) to final goal k returns (x0+1, ..., k) if k > x0, (x0-1, ..., k) if k < x0,
  /// and an empty plan if k == x0 (already there). Throws std::invalid_argument if k is outside the goal space.
  std::vector<int> plan(int s, int final_goal) const;
  /// Goal transition of eq. 5: plan(s', fg)[0] if s' is in S_bg, bg otherwise. When s' is in S_fg (terminal, empty
  /// plan) it returns fg.
  int nextGoal(int s_next, int bg, int fg) const;

 private:
  std::vector<GridCell> cells_;
  std::vector<std::vector<int>> out_;  ///< out_[s] = successor states, in edge order
  int min_x_ = 0, max_x_ = 0;
};

/// Optimal action values Q(s, bg, fg, a) of the xGC-MDP on a DirectedGrid, by value iteration run to convergence
/// (sweep-to-sweep change below 1e-14; the grid is tiny so this is exact to rounding).
///
/// Learning holds fg fixed: Q(s, bg, fg, a) = r + gamma * 1[s' not in S_fg] * max_a' Q(s', bg', fg, a') with
/// s' = next(s, a), r = 1[s' in S_bg] and bg' from eq. 5. Every (bg, fg) pair of the goal space is solved.
class XgcValueTable {
 public:
  /// Solves the grid (copied) for discount gamma in [0, 1); throws std::invalid_argument otherwise.
  XgcValueTable(DirectedGrid grid, double gamma);

  /// The grid this table solves.
  const DirectedGrid& grid() const { return grid_; }
  /// The discount factor.
  double gamma() const { return gamma_; }
  /// Number of value-iteration sweeps it took.
  int sweeps() const { return sweeps_; }
  /// Q(s, bg, fg, a); throws std::out_of_range on a bad index or goal.
  double q(int s, int bg, int fg, int a) const;
  /// V(s, bg, fg) = max_a Q(s, bg, fg, a).
  double v(int s, int bg, int fg) const;
  /// Greedy action; ties (within 1e-9) go to the lowest action index, i.e. "wait" first, then edges in the order
  /// they were given to the grid.
  int greedyAction(int s, int bg, int fg) const;

 private:
  std::size_t index(int s, int bg, int fg) const;  ///< offset of Q(s, bg, fg, 0) in q_
  DirectedGrid grid_;
  double gamma_;
  int sweeps_ = 0;
  std::vector<std::size_t> offset_;  ///< offset_[s] = first action slot of s inside one (bg, fg) block
  std::size_t block_ = 0;            ///< sum of numActions over all states
  std::vector<double> q_;
};

/// What a greedy tabular GCP-N rollout did.
struct TabularRollout {
  std::vector<int> states;                        ///< visited states, the start first
  std::vector<std::pair<int, int>> conditioning;  ///< (bg, conditioning fg) used at each step
  bool reached = false;                           ///< whether x = final goal was reached (the episode then stops)
};

/// Rolls out GCP-N greedily from start towards final_goal for at most max_steps steps. N >= 1 acts with
/// Q(s, bg = plan[0], fg = plan[min(N, len) - 1]); N = 0 means GCP-final (fg = final_goal). The plan is recomputed
/// only when the state reaches its first goal (eq. 3); the episode stops when x = final_goal. Throws
/// std::invalid_argument if n < 0 or max_steps < 0.
TabularRollout rolloutGcp(const XgcValueTable& table, int start, int final_goal, int n, int max_steps);

}  // namespace gcp::core
