#pragma once
// A PointCloud2 field entry of one value, for the tests that lay out clouds by hand.
#include <cstdint>

#include "lvdot_ros/pointcloud.hpp"

namespace lvdot::ros1::test_util {

inline msg::PointField field(const char* name, std::uint32_t offset, std::uint8_t type) {
  msg::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = type;
  f.count = 1;
  return f;
}

}  // namespace lvdot::ros1::test_util
