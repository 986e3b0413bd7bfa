#pragma once
// Where a sensor's beams of one elevation cross a vertical line. Elevation is measured in
// the sensor's own frame (a Mid-360's band is -7° to 52° about its own z axis), so a
// pitched or rolled sensor's band is lower on one side and higher on the other.
#include <Eigen/Core>

namespace lvdot {

// World z at which the beams of `elevation_deg` (sensor frame) pass above the point `at`
// (world x, y) for a sensor at `origin` turned by `world_from_sensor`; -inf / +inf when
// every / no direction to that vertical line is above that elevation. A level sensor
// gives origin.z + range · tan(elevation). The sensor must be within 90° of upright.
double beamEdgeHeight(const Eigen::Vector3d& origin, const Eigen::Matrix3d& world_from_sensor,
                      const Eigen::Vector2d& at, double elevation_deg);

}  // namespace lvdot
