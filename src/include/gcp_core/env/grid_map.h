#pragma once
#include <cmath>
#include <string>

#include "gcp_core/util/rng.h"
#include "gcp_core/util/types.h"

namespace gcp::core {

/// Occupancy map from an ASCII grid ('#' wall, anything else free); row 0 is the top, (0, 0) the bottom-left corner.
class GridMap {
 public:
  GridMap() = default;
  /// Parse rows of equal width; throws UsageError naming the bad row.
  GridMap(const std::string& ascii, double cell_size);

  bool inside(double x, double y) const { return x >= 0 && y >= 0 && x < width() && y < height(); }
  /// True where (x, y) is inside the map and not in a wall cell.
  bool free(double x, double y) const {
    return inside(x, y) && !wallCell(static_cast<int>(std::floor(x / cell_)), static_cast<int>(std::floor(y / cell_)));
  }
  /// True where (x, y) is free and every point within `margin` (checked on 8 directions) is free too.
  bool freeWithMargin(double x, double y, double margin) const;
  /// A point drawn uniformly over the map until one keeps `margin` from walls (freeWithMargin); throws
  /// UsageError when 100000 draws find none.
  Vector sampleFree(Rng& rng, double margin) const;
  /// (x, y) itself where it is free; otherwise the nearest point of a free cell, if one lies within
  /// `max_distance` (a ball centre pushed into a wall by a soft contact); otherwise (x, y) unchanged.
  Vector nearestFree(double x, double y, double max_distance) const;
  /// True where the straight segment a-b crosses no wall cell (exact grid traversal).
  bool segmentFree(double ax, double ay, double bx, double by) const;

  double width() const { return cols_ * cell_; }
  double height() const { return rows_ * cell_; }
  double cellSize() const { return cell_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  /// Wall test by cell index (column from the left, row from the bottom); outside counts as wall.
  bool wallCell(int cx, int cy) const {
    return cx < 0 || cy < 0 || cx >= cols_ || cy >= rows_ || cells_[static_cast<std::size_t>(cy) * cols_ + cx] == '#';
  }

 private:
  int rows_ = 0, cols_ = 0;
  double cell_ = 1.0;
  std::string cells_;  ///< row-major from the bottom row
};

}  // namespace gcp::core
