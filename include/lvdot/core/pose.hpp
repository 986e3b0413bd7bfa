#pragma once
// Rigid poses and a time-indexed buffer that interpolates the body pose at a sensor stamp.
// Transforms are named a_from_b: p_a = a_from_b * p_b (docs/design.md, "Poses").
#include <Eigen/Geometry>
#include <deque>
#include <optional>

namespace lvdot {

using Pose = Eigen::Isometry3d;

// Pose from translation and quaternion (w, x, y, z order as Eigen's constructor).
Pose makePose(const Eigen::Vector3d& t, const Eigen::Quaterniond& q);
// Pose from a yaw angle about z and a translation: the common planar robot pose.
Pose makePose(double x, double y, double z, double yaw);
// Linear interpolation of translation and slerp of rotation, alpha in [0, 1].
Pose interpolate(const Pose& a, const Pose& b, double alpha);

struct StampedPose {
  double stamp = 0.0;
  Pose pose = Pose::Identity();
};

// Holds recent body poses in stamp order and answers "where was the body at time t".
// Bounded: poses older than `horizon` seconds behind the newest are dropped.
class PoseBuffer {
 public:
  explicit PoseBuffer(double horizon = 5.0) : horizon_(horizon) {}
  // A sensor that does not move: `pose` at every stamp; add() takes nothing.
  static PoseBuffer fixedAt(const Pose& pose);

  // Adds a pose; returns false (and ignores it) when its stamp is not after the newest.
  bool add(double stamp, const Pose& pose);
  // The pose at `stamp`, interpolated between neighbours. Queries slightly outside the
  // buffered span are answered by the nearest pose if it lies within `max_gap` seconds;
  // otherwise (or between two poses further apart than 2·max_gap) there is no answer.
  std::optional<Pose> at(double stamp, double max_gap) const;
  // The poses that answer at() for stamps in [from, to]: those inside, and one on each
  // side (a fixed buffer copies itself).
  PoseBuffer between(double from, double to) const;
  bool empty() const { return !fixed_ && poses_.empty(); }
  double newest() const;
  std::size_t size() const { return poses_.size(); }

 private:
  double horizon_;
  std::deque<StampedPose> poses_;
  std::optional<Pose> fixed_;
};

}  // namespace lvdot
