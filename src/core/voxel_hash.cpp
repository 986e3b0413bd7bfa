#include "lvdot/core/voxel_hash.hpp"

#include <utility>

namespace lvdot {

VoxelHash::VoxelHash(std::size_t expected_keys) {
  reset(expected_keys);
}

void VoxelHash::reset(std::size_t expected_keys) {
  std::size_t capacity = 16;
  while (capacity < 2 * expected_keys + 1) capacity <<= 1;
  resize(capacity);
}

void VoxelHash::resize(std::size_t capacity) {
  slots_.assign(capacity, Slot{});  // assign keeps the allocation when it is big enough
  mask_ = capacity - 1;
  shift_ = 64;
  for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
  size_ = 0;
}

void VoxelHash::grow() {
  const std::vector<Slot> old = std::move(slots_);
  resize(2 * old.size());
  for (const Slot& s : old) {
    if (s.key == kEmpty) continue;
    std::size_t i = slot(s.key);
    while (slots_[i].key != kEmpty) i = (i + 1) & mask_;
    slots_[i] = s;
    ++size_;
  }
}

}  // namespace lvdot
