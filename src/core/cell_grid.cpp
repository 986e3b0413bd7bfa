#include "lvdot/core/cell_grid.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <utility>

#include "lvdot/core/voxel_hash.hpp"

namespace lvdot {

namespace {

// Cell coordinates are clamped to 21 bits an axis so that a box's dense key fits 63 bits;
// far points then share border cells, which costs distance checks, never a wrong answer.
constexpr int kMaxCell = (1 << 20) - 1;

int clampCell(int v) {
  return std::clamp(v, -kMaxCell, kMaxCell);
}

}  // namespace

void CellGrid::build(const Cloud& points, float cell) {
  const std::size_t n = points.size();
  const float inv = 1.0f / cell;
  ix_.resize(n);
  iy_.resize(n);
  iz_.resize(n);
  std::array<int, 3> lo{kMaxCell, kMaxCell, kMaxCell}, hi{-kMaxCell, -kMaxCell, -kMaxCell};
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3i v = voxelOf(points[i], inv);
    ix_[i] = clampCell(v.x());
    iy_[i] = clampCell(v.y());
    iz_[i] = clampCell(v.z());
    lo = {std::min(lo[0], ix_[i]), std::min(lo[1], iy_[i]), std::min(lo[2], iz_[i])};
    hi = {std::max(hi[0], ix_[i]), std::max(hi[1], iy_[i]), std::max(hi[2], iz_[i])};
  }
  nx_ = n ? std::int64_t{hi[0]} - lo[0] + 1 : 1;
  ny_ = n ? std::int64_t{hi[1]} - lo[1] + 1 : 1;
  nz_ = n ? std::int64_t{hi[2]} - lo[2] + 1 : 1;
  // Dense keys in (x, y, z) order: a column's cells are consecutive keys.
  keys_.resize(n);
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    keys_[i] = static_cast<std::uint64_t>(
        ((std::int64_t{ix_[i]} - lo[0]) * ny_ + (iy_[i] - lo[1])) * nz_ + (iz_[i] - lo[2]));
    order_[i] = static_cast<int>(i);
  }
  sortByKey();
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Point& p = points[static_cast<std::size_t>(order_[k])];
    x_[k] = p.x();
    y_[k] = p.y();
    z_[k] = p.z();
  }
  cell_keys_.clear();
  cell_start_.clear();
  cell_xyz_.clear();
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0 && keys_[k] == keys_[k - 1]) continue;
    const auto i = static_cast<std::size_t>(order_[k]);
    cell_keys_.push_back(keys_[k]);
    cell_start_.push_back(static_cast<int>(k));
    cell_xyz_.push_back({ix_[i] - lo[0], iy_[i] - lo[1], iz_[i] - lo[2]});
  }
  cell_start_.push_back(static_cast<int>(n));
  listNeighbourRanges();
}

void CellGrid::sortByKey() {
  // Stable LSD radix sort on as many 11-bit digits as the largest key needs: linear in
  // the points, and equal keys keep their input order.
  constexpr int kBits = 11;
  constexpr std::size_t kBuckets = std::size_t{1} << kBits;
  const auto max_key = static_cast<std::uint64_t>(nx_ * ny_ * nz_ - 1);
  const int bits = 64 - std::countl_zero(max_key);
  const std::size_t n = keys_.size();
  key_scratch_.resize(n);
  order_scratch_.resize(n);
  std::array<int, kBuckets> count{};
  for (int shift = 0; shift < bits; shift += kBits) {
    count.fill(0);
    for (std::size_t k = 0; k < n; ++k) ++count[(keys_[k] >> shift) & (kBuckets - 1)];
    int sum = 0;
    for (int& c : count) sum += std::exchange(c, sum);
    for (std::size_t k = 0; k < n; ++k) {
      const int to = count[(keys_[k] >> shift) & (kBuckets - 1)]++;
      key_scratch_[static_cast<std::size_t>(to)] = keys_[k];
      order_scratch_[static_cast<std::size_t>(to)] = order_[k];
    }
    keys_.swap(key_scratch_);
    order_.swap(order_scratch_);
  }
}

void CellGrid::listNeighbourRanges() {
  const int cells = cellCount();
  ranges_.assign(static_cast<std::size_t>(cells) * 18, 0);
  // For each of the 9 columns around a cell, the first cell at or after the column's lowest
  // key: that key grows with the cell's own key, so each cursor only moves forward.
  std::array<int, 9> cursor{};
  for (int c = 0; c < cells; ++c) {
    const auto& [x, y, z] = cell_xyz_[static_cast<std::size_t>(c)];
    int* out = &ranges_[static_cast<std::size_t>(c) * 18];
    for (int j = 0; j < 9; ++j) {
      const std::int64_t cx = x + j / 3 - 1, cy = y + j % 3 - 1;  // constants once unrolled
      if (cx < 0 || cx >= nx_ || cy < 0 || cy >= ny_) continue;
      const std::int64_t base = (cx * ny_ + cy) * nz_;
      const auto first = static_cast<std::uint64_t>(base + std::max(0, z - 1));
      const auto last = static_cast<std::uint64_t>(base + std::min<std::int64_t>(nz_ - 1, z + 1));
      int& from = cursor[static_cast<std::size_t>(j)];
      while (from < cells && cell_keys_[static_cast<std::size_t>(from)] < first) ++from;
      int to = from;
      while (to < cells && cell_keys_[static_cast<std::size_t>(to)] <= last) ++to;
      const int at = (j + 5) % 9;  // the cell's own column (j = 4) first: counts stop sooner
      out[2 * at] = from;
      out[2 * at + 1] = to;
    }
  }
}

}  // namespace lvdot
