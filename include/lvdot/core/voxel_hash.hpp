#pragma once
// A flat open-addressing hash from integer voxel coordinates to an int, for voxel filters
// and fixed-radius neighbour search (cell = radius: a query visits 27 cells).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace lvdot {

// Integer voxel coordinates packed into 63 bits (21 bits per axis, ±1e6 voxels).
inline std::uint64_t voxelKey(int x, int y, int z) {
  constexpr std::uint64_t kMask = (1ULL << 21) - 1;
  const auto u = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & kMask; };
  return (u(x) << 42) | (u(y) << 21) | u(z);
}

// floor() for values well inside the int range; std::floor is a library call on
// baseline x86-64 and dominated the voxel filter's time.
inline int floorToInt(float x) {
  // Clamped so absurd coordinates cannot overflow the cast; far voxels then share keys,
  // which costs distance checks but never a wrong answer (callers check distances).
  // NaN fails both comparisons' negations and lands at the low clamp.
  x = !(x >= -1e9f) ? -1e9f : (x > 1e9f ? 1e9f : x);
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i));
}

inline Eigen::Vector3i voxelOf(const Eigen::Vector3f& p, float inv_cell) {
  return Eigen::Vector3i(floorToInt(p.x() * inv_cell), floorToInt(p.y() * inv_cell),
                         floorToInt(p.z() * inv_cell));
}

// Maps keys to values; `find` returns -1 for an absent key. The table starts sized for
// the expected number of keys and doubles when it is half full: a voxel filter expects few
// voxels for many points (110,000 points of a 262k-ray scan fill 7,800 voxels), and a
// table sized by the points outgrew the cache. The look-ups are inline: a filter makes
// one per point.
class VoxelHash {
 public:
  explicit VoxelHash(std::size_t expected_keys = 0);
  // Empties the table for `expected_keys` keys before it grows, keeping its memory when it
  // is large enough (fresh pages cost a fault each, which dominated small clouds' filter
  // time).
  void reset(std::size_t expected_keys);
  // Value stored for `key`, inserting `value` first if the key is new.
  int insert(std::uint64_t key, int value) {
    std::size_t i = slot(key);
    while (slots_[i].key != kEmpty) {
      if (slots_[i].key == key) return slots_[i].value;
      i = (i + 1) & mask_;
    }
    if (2 * (size_ + 1) > slots_.size()) {
      grow();
      i = slot(key);
      while (slots_[i].key != kEmpty) i = (i + 1) & mask_;
    }
    slots_[i] = Slot{key, value};
    ++size_;
    return value;
  }
  // Starts loading the slot of `key`: a table larger than the cache misses on every
  // look-up, and the look-ups of a loop overlap only when issued ahead.
  void prefetch(std::uint64_t key) const { __builtin_prefetch(&slots_[slot(key)]); }
  int find(std::uint64_t key) const {
    std::size_t i = slot(key);
    while (slots_[i].key != kEmpty) {
      if (slots_[i].key == key) return slots_[i].value;
      i = (i + 1) & mask_;
    }
    return -1;
  }
  std::size_t size() const { return size_; }

 private:
  static constexpr std::uint64_t kEmpty = ~0ULL;
  // Key and value side by side: a look-up in a table larger than the cache misses once,
  // not twice.
  struct Slot {
    std::uint64_t key = kEmpty;
    int value = -1;
  };
  // Fibonacci hashing: the top bits of the product depend on every bit of the key.
  std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift_);
  }
  void resize(std::size_t capacity);  // empty, `capacity` a power of two
  void grow();                        // twice the capacity, keys kept
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  int shift_ = 60;
  std::size_t size_ = 0;
};

}  // namespace lvdot
