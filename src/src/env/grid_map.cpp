#include "gcp_core/env/grid_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace gcp::core {

GridMap::GridMap(const std::string& ascii, double cell_size) : cell_(cell_size) {
  if (!(cell_size > 0)) throw UsageError("map cell_size must be positive");
  std::vector<std::string> lines;
  std::istringstream in(ascii);
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) lines.push_back(line);
  }
  if (lines.empty()) throw UsageError("map grid is empty");
  rows_ = static_cast<int>(lines.size());
  cols_ = static_cast<int>(lines[0].size());
  for (int r = 0; r < rows_; ++r)
    if (static_cast<int>(lines[r].size()) != cols_)
      throw UsageError("map grid row " + std::to_string(r + 1) + " has " + std::to_string(lines[r].size()) +
                       " cells, the first row has " + std::to_string(cols_));
  for (int r = 0; r < rows_; ++r) {
    const auto bad = lines[r].find_first_not_of("#.");
    if (bad != std::string::npos)
      throw UsageError("map grid row " + std::to_string(r + 1) + " has '" + lines[r][bad] + "' at column " + std::to_string(bad + 1) +
                       ": cells are '#' (wall) or '.' (free)");
  }
  for (int r = rows_ - 1; r >= 0; --r) cells_ += lines[r];
}

bool GridMap::freeWithMargin(double x, double y, double margin) const {
  if (!free(x, y)) return false;
  static const double d = std::sqrt(0.5);
  const double dirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {d, d}, {d, -d}, {-d, d}, {-d, -d}};
  for (const auto& dir : dirs)
    if (!free(x + margin * dir[0], y + margin * dir[1])) return false;
  return true;
}

Vector GridMap::sampleFree(Rng& rng, double margin) const {
  for (int tries = 0; tries < 100000; ++tries) {
    const double x = rng.uniform(0, width()), y = rng.uniform(0, height());
    if (freeWithMargin(x, y, margin)) return (Vector(2) << static_cast<float>(x), static_cast<float>(y)).finished();
  }
  throw UsageError("map has no free space " + std::to_string(margin) + " from its walls for training starts (start_margin too large?)");
}

Vector GridMap::nearestFree(double x, double y, double max_distance) const {
  Vector best = (Vector(2) << static_cast<float>(x), static_cast<float>(y)).finished();
  if (free(x, y)) return best;
  // a little inside the free cell, so that the float result passes free() for certain
  const double inset = 1e-4 * cell_;
  const int reach = static_cast<int>(std::ceil(max_distance / cell_));
  const int cx0 = static_cast<int>(std::floor(x / cell_)), cy0 = static_cast<int>(std::floor(y / cell_));
  double best_d = max_distance;
  for (int cy = cy0 - reach; cy <= cy0 + reach; ++cy)
    for (int cx = cx0 - reach; cx <= cx0 + reach; ++cx) {
      if (cx < 0 || cy < 0 || cx >= cols_ || cy >= rows_ || wallCell(cx, cy)) continue;
      const double px = std::clamp(x, cx * cell_ + inset, (cx + 1) * cell_ - inset);
      const double py = std::clamp(y, cy * cell_ + inset, (cy + 1) * cell_ - inset);
      const double d = std::hypot(px - x, py - y);
      if (d <= best_d) {
        best_d = d;
        best << static_cast<float>(px), static_cast<float>(py);
      }
    }
  return best;
}

bool GridMap::segmentFree(double ax, double ay, double bx, double by) const {
  if (!free(ax, ay) || !free(bx, by)) return false;
  int cx = static_cast<int>(std::floor(ax / cell_)), cy = static_cast<int>(std::floor(ay / cell_));
  const int ex = static_cast<int>(std::floor(bx / cell_)), ey = static_cast<int>(std::floor(by / cell_));
  const double dx = bx - ax, dy = by - ay;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  double tmx = dx != 0 ? (((cx + (sx > 0)) * cell_) - ax) / dx : inf;
  double tmy = dy != 0 ? (((cy + (sy > 0)) * cell_) - ay) / dy : inf;
  const double tdx = dx != 0 ? cell_ / std::abs(dx) : inf, tdy = dy != 0 ? cell_ / std::abs(dy) : inf;
  for (int guard = 0; guard < 4 * (rows_ + cols_) + 4; ++guard) {
    if (wallCell(cx, cy)) return false;
    if (cx == ex && cy == ey) return true;
    if (std::abs(tmx - tmy) < 1e-12) {  // through a corner: both neighbours must be free
      if (wallCell(cx + sx, cy) || wallCell(cx, cy + sy)) return false;
      cx += sx;
      cy += sy;
      tmx += tdx;
      tmy += tdy;
    } else if (tmx < tmy) {
      cx += sx;
      tmx += tdx;
    } else {
      cy += sy;
      tmy += tdy;
    }
    if (std::min(tmx, tmy) > 1.0 + 1e-12 && !(cx == ex && cy == ey)) return !wallCell(ex, ey);
  }
  return true;
}

}  // namespace gcp::core
