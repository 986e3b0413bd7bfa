#include "lvdot/core/voxel_hash.hpp"

namespace lvdot {

VoxelHash::VoxelHash(std::size_t expected_keys) {
  reset(expected_keys);
}

void VoxelHash::reset(std::size_t expected_keys) {
  std::size_t capacity = 16;
  while (capacity < 2 * expected_keys + 1) capacity <<= 1;
  slots_.assign(capacity, Slot{});  // assign keeps the allocation when it is big enough
  mask_ = capacity - 1;
  shift_ = 64;
  for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
  size_ = 0;
}

}  // namespace lvdot
