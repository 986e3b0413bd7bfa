#pragma once
// Points bucketed by cubic cell in flat arrays sorted by cell (a stable radix sort, no
// hash): a cell's points are one contiguous run, and the cells of one column (same x and y,
// consecutive z) are adjacent, so the 27 cells around a cell are 9 index ranges.
#include <array>
#include <cstdint>
#include <vector>

#include "lvdot/core/cloud.hpp"

namespace lvdot {

class CellGrid {
 public:
  // Rebuilds the grid for `points` with cells of side `cell`, reusing its memory. Points
  // keep their input order within a cell.
  void build(const Cloud& points, float cell);

  std::size_t size() const { return order_.size(); }
  int cellCount() const { return static_cast<int>(cell_start_.size()) - 1; }
  // Points at sorted positions [cellBegin(c), cellBegin(c + 1)) lie in cell c.
  int cellBegin(int c) const { return cell_start_[c]; }
  // Sorted position -> input index.
  const std::vector<int>& order() const { return order_; }
  // The points' coordinates in sorted order (structure of arrays, for vectorised scans).
  const std::vector<float>& xs() const { return x_; }
  const std::vector<float>& ys() const { return y_; }
  const std::vector<float>& zs() const { return z_; }
  // The 3 x 3 x 3 cells around cell c (itself included) as 9 ranges of cells [begin, end),
  // one a column, its own column first: pairs at neighbourRanges(c)[0 .. 17]; empty ranges
  // have begin == end. Their points are the sorted positions [cellBegin(begin),
  // cellBegin(end)).
  const int* neighbourRanges(int c) const { return &ranges_[static_cast<std::size_t>(c) * 18]; }

 private:
  void sortByKey();
  void listNeighbourRanges();

  std::vector<std::uint64_t> keys_, key_scratch_, cell_keys_;
  std::vector<int> ix_, iy_, iz_;  // integer cell coordinates, input order
  std::vector<int> order_, order_scratch_, cell_start_, ranges_;
  std::vector<std::array<int, 3>> cell_xyz_;  // a cell's coordinates in the bounding box
  std::vector<float> x_, y_, z_;
  std::int64_t nx_ = 1, ny_ = 1, nz_ = 1;  // cells along each axis of the bounding box
};

}  // namespace lvdot
