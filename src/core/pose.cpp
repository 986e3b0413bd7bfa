#include "lvdot/core/pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lvdot {

Pose makePose(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  Pose pose = Pose::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = t;
  return pose;
}

Pose makePose(double x, double y, double z, double yaw) {
  return makePose(Eigen::Vector3d(x, y, z),
                  Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
}

Pose interpolate(const Pose& a, const Pose& b, double alpha) {
  const Eigen::Quaterniond qa(a.rotation()), qb(b.rotation());
  return makePose((1.0 - alpha) * a.translation() + alpha * b.translation(), qa.slerp(alpha, qb));
}

PoseBuffer PoseBuffer::fixedAt(const Pose& pose) {
  PoseBuffer buffer;
  buffer.fixed_ = pose;
  return buffer;
}

double PoseBuffer::newest() const {
  if (fixed_) return std::numeric_limits<double>::infinity();
  return poses_.empty() ? 0.0 : poses_.back().stamp;
}

bool PoseBuffer::add(double stamp, const Pose& pose) {
  if (fixed_) return false;
  if (!std::isfinite(stamp) || !pose.matrix().allFinite()) return false;
  if (!poses_.empty() && stamp <= poses_.back().stamp) return false;
  poses_.push_back({stamp, pose});
  while (poses_.size() > 2 && poses_.front().stamp < stamp - horizon_) poses_.pop_front();
  return true;
}

std::optional<Pose> PoseBuffer::at(double stamp, double max_gap) const {
  if (fixed_) return fixed_;
  if (poses_.empty() || !std::isfinite(stamp)) return std::nullopt;
  const auto after = std::lower_bound(poses_.begin(), poses_.end(), stamp,
                                      [](const StampedPose& p, double t) { return p.stamp < t; });
  if (after == poses_.begin()) {
    if (after->stamp - stamp <= max_gap) return after->pose;
    return std::nullopt;
  }
  if (after == poses_.end()) {
    const StampedPose& last = poses_.back();
    if (stamp - last.stamp <= max_gap) return last.pose;
    return std::nullopt;
  }
  const StampedPose& lo = *(after - 1);
  const StampedPose& hi = *after;
  if (hi.stamp - lo.stamp > 2.0 * max_gap) return std::nullopt;
  const double alpha = (stamp - lo.stamp) / (hi.stamp - lo.stamp);
  return interpolate(lo.pose, hi.pose, alpha);
}

PoseBuffer PoseBuffer::between(double from, double to) const {
  PoseBuffer out(horizon_);
  out.fixed_ = fixed_;
  const auto cmp = [](const StampedPose& p, double t) { return p.stamp < t; };
  auto lo = std::lower_bound(poses_.begin(), poses_.end(), from, cmp);
  auto hi = std::lower_bound(poses_.begin(), poses_.end(), to, cmp);
  if (lo != poses_.begin()) --lo;
  if (hi != poses_.end()) ++hi;
  out.poses_.assign(lo, hi);
  return out;
}

}  // namespace lvdot
