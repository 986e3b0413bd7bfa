#include "lvdot/core/beam_edge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lvdot {

double beamEdgeHeight(const Eigen::Vector3d& origin, const Eigen::Matrix3d& world_from_sensor,
                      const Eigen::Vector2d& at, const double elevation_deg) {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d h = at - origin.head<2>();
  const double range = h.norm();
  if (!(range > 1e-9)) return origin.z();  // straight above or below: as a level sensor
  // A direction of the vertical plane through `at` at angle phi above the horizontal,
  // u = cos(phi) h/|h| + sin(phi) up, has sensor elevation asin(n·u), n the sensor's z axis
  // in the world: n·u = a cos(phi) + b sin(phi) = m cos(phi - delta), increasing for
  // phi < delta. The edge is the root on that side.
  const Eigen::Vector3d n = world_from_sensor.col(2);
  const double a = n.head<2>().dot(h / range), b = n.z();
  const double m = std::hypot(a, b), delta = std::atan2(b, a);
  const double s = std::sin(elevation_deg * kPi / 180.0) / m;
  if (s > 1.0) return kInf;
  if (s < -1.0) return -kInf;
  const double phi = delta - std::acos(s);
  if (phi <= -0.5 * kPi) return -kInf;
  if (phi >= 0.5 * kPi) return kInf;
  return origin.z() + range * std::tan(phi);
}

}  // namespace lvdot
