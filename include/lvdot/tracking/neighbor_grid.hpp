#pragma once
// Fixed-radius "is anything near?" queries on a point cloud through a voxel hash grid.
// A query scans only the cells its box [p - r, p + r] overlaps: with cell = 2r that is 2
// cells per axis, 8 lookups (27 with cell = r, for no fewer distance checks).
#include <cstdint>
#include <vector>

#include "lvdot/core/cloud.hpp"

namespace lvdot {

class NeighborGrid {
 public:
  NeighborGrid() = default;
  // Builds in O(N); non-finite points are skipped. `cell` <= 0 gives an empty grid.
  NeighborGrid(const Cloud& cloud, double cell) { assign(cloud, cell); }
  // Rebuilds from another cloud, reusing the storage (no allocation in steady state).
  void assign(const Cloud& cloud, double cell);

  // True when some point of the cloud lies within `radius` of p (any radius > 0).
  bool hasNeighbor(const Point& p, double radius) const;
  std::size_t size() const { return points_.size(); }
  double cell() const { return cell_; }

 private:
  struct Slot {
    std::uint64_t key;
    std::uint32_t begin, end;  // range in points_
  };
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  std::size_t find(std::uint64_t key) const;  // slot index, or the empty slot it would take

  double cell_ = 0.0;
  std::vector<Slot> slots_;  // open addressing, power-of-two size, linear probing
  int shift_ = 64;           // 64 - log2(slots_.size()): the hash's top bits index slots_
  Cloud points_;             // grouped by cell
  std::vector<std::uint32_t> slot_of_, order_;  // build scratch, kept for reuse
};

}  // namespace lvdot
