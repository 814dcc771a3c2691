#include "gcp_core/tabular/directed_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gcp::core {
namespace {
std::string str(const GridCell& c) { return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; }

constexpr double kConvergence = 1e-14;  ///< stop value iteration when no Q changes by more than this
constexpr int kMaxSweeps = 1000000;
constexpr double kTie = 1e-9;  ///< action values this close count as tied
}  // namespace

DirectedGrid::DirectedGrid(std::vector<GridCell> cells, const std::vector<std::pair<GridCell, GridCell>>& edges)
    : cells_(std::move(cells)) {
  if (cells_.empty()) throw std::invalid_argument("directed grid has no cells");
  for (std::size_t i = 0; i < cells_.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (cells_[i] == cells_[j]) throw std::invalid_argument("directed grid cell " + str(cells_[i]) + " is repeated");
  out_.assign(cells_.size(), {});
  for (const auto& [from, to] : edges) {
    if (from == to) throw std::invalid_argument("directed grid edge " + str(from) + " is a self-loop; use wait");
    const int a = stateOf(from), b = stateOf(to);
    auto& succ = out_[static_cast<std::size_t>(a)];
    if (std::find(succ.begin(), succ.end(), b) != succ.end())
      throw std::invalid_argument("directed grid edge " + str(from) + " -> " + str(to) + " is repeated");
    succ.push_back(b);
  }
  min_x_ = max_x_ = cells_[0].x;
  for (const GridCell& c : cells_) {
    min_x_ = std::min(min_x_, c.x);
    max_x_ = std::max(max_x_, c.x);
  }
}

DirectedGrid DirectedGrid::appendixA4() {
  std::vector<GridCell> cells = {{0, 0}, {0, 1}, {1, 1}, {2, 1}, {0, 2}, {1, 2}, {2, 2}, {3, 2}, {4, 2}};
  std::vector<std::pair<GridCell, GridCell>> edges = {
      {{0, 0}, {0, 1}},                                                     // start -> fork
      {{0, 1}, {1, 1}}, {{1, 1}, {2, 1}},                                   // trap row y = 1
      {{0, 1}, {0, 2}},                                                     // detour up to the long row
      {{0, 2}, {1, 2}}, {{1, 2}, {2, 2}}, {{2, 2}, {3, 2}}, {{3, 2}, {4, 2}},  // long row y = 2
  };
  return DirectedGrid(std::move(cells), edges);
}

int DirectedGrid::stateOf(const GridCell& c) const {
  for (std::size_t i = 0; i < cells_.size(); ++i)
    if (cells_[i] == c) return static_cast<int>(i);
  throw std::invalid_argument("cell " + str(c) + " is not in the directed grid");
}

int DirectedGrid::next(int s, int a) const {
  if (a < 0 || a >= numActions(s))
    throw std::out_of_range("action " + std::to_string(a) + " is not available in state " + std::to_string(s));
  return a == 0 ? s : out_[static_cast<std::size_t>(s)][static_cast<std::size_t>(a - 1)];
}

std::vector<int> DirectedGrid::plan(int s, int final_goal) const {
  if (final_goal < min_x_ || final_goal > max_x_)
    throw std::invalid_argument("final goal x = " + std::to_string(final_goal) + " is outside the goal space [" +
                                std::to_string(min_x_) + ", " + std::to_string(max_x_) + "]");
  const int x0 = achieved(s);
  const int step = final_goal > x0 ? 1 : -1;
  std::vector<int> goals;
  for (int x = x0; x != final_goal;) {
    x += step;
    goals.push_back(x);
  }
  return goals;
}

int DirectedGrid::nextGoal(int s_next, int bg, int fg) const {
  if (!inGoal(s_next, bg)) return bg;
  const std::vector<int> p = plan(s_next, fg);
  return p.empty() ? fg : p.front();
}

XgcValueTable::XgcValueTable(DirectedGrid grid, double gamma) : grid_(std::move(grid)), gamma_(gamma) {
  if (!(gamma_ >= 0.0 && gamma_ < 1.0)) throw std::invalid_argument("discount gamma must lie in [0, 1)");
  const int ns = grid_.numStates(), ng = grid_.numGoals(), g0 = grid_.minGoal();
  offset_.resize(static_cast<std::size_t>(ns));
  for (int s = 0; s < ns; ++s) {
    offset_[static_cast<std::size_t>(s)] = block_;
    block_ += static_cast<std::size_t>(grid_.numActions(s));
  }
  q_.assign(block_ * static_cast<std::size_t>(ng) * static_cast<std::size_t>(ng), 0.0);

  // Gauss-Seidel sweeps in a fixed order (fg, bg, s, a); deterministic, and a gamma-contraction like plain sweeps.
  for (sweeps_ = 1; sweeps_ <= kMaxSweeps; ++sweeps_) {
    double change = 0.0;
    for (int fg = g0; fg < g0 + ng; ++fg)
      for (int bg = g0; bg < g0 + ng; ++bg)
        for (int s = 0; s < ns; ++s)
          for (int a = 0; a < grid_.numActions(s); ++a) {
            const int sn = grid_.next(s, a);
            const double r = grid_.inGoal(sn, bg) ? 1.0 : 0.0;
            const double boot = grid_.inGoal(sn, fg) ? 0.0 : v(sn, grid_.nextGoal(sn, bg, fg), fg);
            double& slot = q_[index(s, bg, fg) + static_cast<std::size_t>(a)];
            const double updated = r + gamma_ * boot;
            change = std::max(change, std::abs(updated - slot));
            slot = updated;
          }
    if (change <= kConvergence) return;
  }
  throw std::runtime_error("xGC value iteration did not converge");
}

std::size_t XgcValueTable::index(int s, int bg, int fg) const {
  const int ng = grid_.numGoals(), g0 = grid_.minGoal();
  if (s < 0 || s >= grid_.numStates()) throw std::out_of_range("state " + std::to_string(s) + " is not in the grid");
  if (bg < g0 || bg >= g0 + ng || fg < g0 || fg >= g0 + ng)
    throw std::out_of_range("goal outside the goal space of the grid");
  const std::size_t pair = static_cast<std::size_t>(fg - g0) * static_cast<std::size_t>(ng) +
                           static_cast<std::size_t>(bg - g0);
  return pair * block_ + offset_[static_cast<std::size_t>(s)];
}

double XgcValueTable::q(int s, int bg, int fg, int a) const {
  if (a < 0 || a >= grid_.numActions(s)) throw std::out_of_range("action " + std::to_string(a) + " is not available");
  return q_[index(s, bg, fg) + static_cast<std::size_t>(a)];
}

double XgcValueTable::v(int s, int bg, int fg) const {
  const std::size_t i = index(s, bg, fg);
  double best = q_[i];
  for (int a = 1; a < grid_.numActions(s); ++a) best = std::max(best, q_[i + static_cast<std::size_t>(a)]);
  return best;
}

int XgcValueTable::greedyAction(int s, int bg, int fg) const {
  const double best = v(s, bg, fg);
  const std::size_t i = index(s, bg, fg);
  for (int a = 0; a < grid_.numActions(s); ++a)
    if (q_[i + static_cast<std::size_t>(a)] >= best - kTie) return a;
  return 0;  // unreachable: the maximum is always within kTie of itself
}

TabularRollout rolloutGcp(const XgcValueTable& table, int start, int final_goal, int n, int max_steps) {
  if (n < 0) throw std::invalid_argument("GCP-N needs N >= 1, or N = 0 for GCP-final");
  if (max_steps < 0) throw std::invalid_argument("max_steps must be non-negative");
  const DirectedGrid& grid = table.grid();
  TabularRollout out;
  int s = start;
  out.states.push_back(s);
  std::vector<int> plan = grid.plan(s, final_goal);
  if (plan.empty()) {
    out.reached = true;
    return out;
  }
  for (int t = 0; t < max_steps; ++t) {
    const int bg = plan.front();
    const int len = static_cast<int>(plan.size());
    const int cond_fg = n == 0 ? final_goal : plan[static_cast<std::size_t>(std::min(n, len) - 1)];
    out.conditioning.emplace_back(bg, cond_fg);
    s = grid.next(s, table.greedyAction(s, bg, cond_fg));
    out.states.push_back(s);
    if (grid.inGoal(s, final_goal)) {
      out.reached = true;
      break;
    }
    if (grid.inGoal(s, bg)) plan = grid.plan(s, final_goal);  // eq. 3: replan only when plan[0] is reached
  }
  return out;
}

}  // namespace gcp::core
