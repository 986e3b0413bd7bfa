#pragma once
// Axis-aligned boxes moved between frames.
#include "lvdot/core/box.hpp"
#include "lvdot/core/pose.hpp"

namespace lvdot {

// The axis-aligned box around `box` moved by `pose` (its 8 corners transformed): exact
// for rotations about z by multiples of 90°, larger than the object otherwise.
Box3 transformBox(const Box3& box, const Pose& pose);

}  // namespace lvdot
