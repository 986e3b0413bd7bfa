#pragma once
// Field-by-field equality of two pinhole cameras, for the ROS and node test binaries.
#include <gtest/gtest.h>

#include <string>

#include "lvdot/core/camera.hpp"

namespace lvdot::test {

inline void expectSameCamera(const PinholeCamera& a, const PinholeCamera& b,
                             const std::string& what) {
  EXPECT_EQ(a.fx, b.fx) << what;
  EXPECT_EQ(a.fy, b.fy) << what;
  EXPECT_EQ(a.cx, b.cx) << what;
  EXPECT_EQ(a.cy, b.cy) << what;
  EXPECT_EQ(a.width, b.width) << what;
  EXPECT_EQ(a.height, b.height) << what;
}

}  // namespace lvdot::test
