#include "lvdot/tracking/neighbor_grid.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot {

namespace {

constexpr int kBits = 21;  // per axis: 2^21 cells, ±200 km at 0.2 m; farther ones alias
constexpr std::int64_t kHalf = std::int64_t{1} << (kBits - 1);
constexpr std::uint64_t kMask = (std::uint64_t{1} << kBits) - 1;

std::uint64_t pack(std::int64_t i, std::int64_t j, std::int64_t k) {
  return (static_cast<std::uint64_t>(i + kHalf) & kMask) |
         ((static_cast<std::uint64_t>(j + kHalf) & kMask) << kBits) |
         ((static_cast<std::uint64_t>(k + kHalf) & kMask) << (2 * kBits));
}

// Fibonacci hashing: the top bits of the product depend on every bit of the key.
std::size_t hashOf(std::uint64_t key, int shift) {
  return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift);
}

bool finite(const Point& p) {
  return std::isfinite(p.x() + p.y() + p.z());
}

// floor(), clamped before the cast: far-off coordinates alias cells (harmless, distances
// are checked exactly) but must not overflow. Inline: std::floor is a library call on
// baseline x86-64, three per point. NaN never reaches here (points are checked finite).
std::int64_t cellIndex(double v) {
  v = std::clamp(v, -1e15, 1e15);
  const auto i = static_cast<std::int64_t>(v);
  return i - (v < static_cast<double>(i));
}

}  // namespace

std::size_t NeighborGrid::find(std::uint64_t key) const {
  const std::size_t mask = slots_.size() - 1;
  std::size_t i = hashOf(key, shift_);
  while (slots_[i].key != key && slots_[i].key != kEmpty) i = (i + 1) & mask;
  return i;
}

void NeighborGrid::assign(const Cloud& cloud, double cell) {
  cell_ = cell;
  points_.clear();
  // Empties only the slots the last build filled: clearing the whole table (twice the
  // points, 16 bytes a slot) cost as much as filling it.
  for (const std::uint32_t s : order_) slots_[s] = Slot{kEmpty, 0, 0};
  order_.clear();
  if (!(cell > 0.0) || cloud.empty()) return;
  const double inv = 1.0 / cell;
  std::size_t capacity = 16;
  while (capacity < 2 * cloud.size()) capacity *= 2;  // load factor <= 0.5
  // Kept while it is at most 4 times what this cloud needs: a table far larger than the
  // cells spreads them over more cache lines.
  if (slots_.size() < capacity || slots_.size() > 4 * capacity) {
    slots_.assign(capacity, Slot{kEmpty, 0, 0});
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
  }
  // Count points per cell, turn counts into ranges, then scatter: O(N), no sort.
  slot_of_.clear();
  for (const Point& p : cloud) {
    if (!finite(p)) continue;
    const std::uint64_t key =
        pack(cellIndex(p.x() * inv), cellIndex(p.y() * inv), cellIndex(p.z() * inv));
    const std::size_t s = find(key);
    if (slots_[s].key == kEmpty) {
      slots_[s].key = key;
      order_.push_back(static_cast<std::uint32_t>(s));
    }
    ++slots_[s].end;
    slot_of_.push_back(static_cast<std::uint32_t>(s));
  }
  std::uint32_t offset = 0;
  for (const std::uint32_t s : order_) {  // first-seen order: deterministic layout
    const std::uint32_t count = slots_[s].end;
    slots_[s].begin = slots_[s].end = offset;
    offset += count;
  }
  points_.resize(offset);
  std::size_t n = 0;
  for (const Point& p : cloud)
    if (finite(p)) points_[slots_[slot_of_[n++]].end++] = p;
}

bool NeighborGrid::hasNeighbor(const Point& p, double radius) const {
  if (points_.empty() || !finite(p) || !(radius > 0.0)) return false;
  const double inv = 1.0 / cell_;
  const Eigen::Vector3d q = p.cast<double>();
  const float r2 = static_cast<float>(radius * radius);
  std::int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = cellIndex((q[a] - radius) * inv);
    hi[a] = cellIndex((q[a] + radius) * inv);
  }
  if ((hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1) > 1000) {
    // A radius far larger than the cells: scanning everything is cheaper than the cells.
    for (const Point& x : points_)
      if ((x - p).squaredNorm() <= r2) return true;
    return false;
  }
  auto scan = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    const Slot& slot = slots_[find(pack(i, j, k))];
    if (slot.key == kEmpty) return false;
    for (std::uint32_t n = slot.begin; n < slot.end; ++n)
      if ((points_[n] - p).squaredNorm() <= r2) return true;
    return false;
  };
  // The point's own cell first: for a static point that is where its neighbour usually is.
  const std::int64_t ci = cellIndex(q.x() * inv), cj = cellIndex(q.y() * inv),
                     ck = cellIndex(q.z() * inv);
  if (scan(ci, cj, ck)) return true;
  for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
        if ((i != ci || j != cj || k != ck) && scan(i, j, k)) return true;
  return false;
}

}  // namespace lvdot
