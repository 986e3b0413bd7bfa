#include "lvdot/core/box_transform.hpp"

namespace lvdot {

Box3 transformBox(const Box3& box, const Pose& pose) {
  // The half extents of the rotated box are |R| · half size (per axis, summed).
  const Eigen::Vector3d center = pose * box.center;
  const Eigen::Vector3d half = pose.linear().cwiseAbs() * (0.5 * box.size);
  return Box3{center, 2.0 * half};
}

}  // namespace lvdot
