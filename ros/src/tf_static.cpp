#include "lvdot_ros/tf_static.hpp"

#include <cmath>
#include <vector>

namespace lvdot::ros1 {

namespace {

Pose toPose(const geometry_msgs::Transform_<msg::A>& t, const std::string& where) {
  const Eigen::Vector3d p(t.translation.x, t.translation.y, t.translation.z);
  Eigen::Quaterniond q(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z);
  const double norm = q.norm();
  if (!p.allFinite() || !std::isfinite(norm) || norm < 1e-9)
    throw ConversionError(where + ": non-finite translation or zero/non-finite quaternion");
  q.coeffs() /= norm;
  return makePose(p, q);
}

msg::TransformStamped toTransform(const Pose& pose, const ros::Time& stamp,
                                  const std::string& parent, const std::string& child) {
  msg::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = toRos(parent);
  t.child_frame_id = toRos(child);
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Quaterniond q(pose.rotation());
  t.transform.translation.x = p.x();
  t.transform.translation.y = p.y();
  t.transform.translation.z = p.z();
  t.transform.rotation.w = q.w();
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  return t;
}

}  // namespace

FrameTransform toFrameTransform(const msg::TransformStamped& t, const std::string& topic) {
  const std::string parent = stripSlash(toStd(t.header.frame_id));
  const std::string child = stripSlash(toStd(t.child_frame_id));
  const std::string where = "TFMessage on " + topic + " (" + parent + " -> " + child + ")";
  if (parent.empty() || child.empty()) throw ConversionError(where + ": empty frame name");
  return {parent, child, toSeconds(t.header.stamp), toPose(t.transform, where)};
}

std::vector<FrameTransform> toTransforms(const msg::TFMessage& message, const std::string& topic) {
  std::vector<FrameTransform> out;
  for (const msg::TransformStamped& t : message.transforms)
    out.push_back(toFrameTransform(t, topic));
  return out;
}

void StaticTransforms::add(const msg::TFMessage& message, const std::string& topic) {
  for (const msg::TransformStamped& t : message.transforms) {
    const FrameTransform f = toFrameTransform(t, topic);  // the ones before a bad one stay
    add(f.parent, f.child, f.pose);
  }
}

std::vector<std::string> StaticTransforms::pathToRoot(const std::string& frame) const {
  std::vector<std::string> path{stripSlash(frame)};
  while (path.size() <= edges_.size()) {  // more steps than edges: a cycle
    const auto it = edges_.find(path.back());
    if (it == edges_.end()) return path;
    path.push_back(it->second.parent);
  }
  return {stripSlash(frame)};
}

std::map<std::string, std::pair<std::string, Pose>> StaticTransforms::edges() const {
  std::map<std::string, std::pair<std::string, Pose>> out;
  for (const auto& [child, e] : edges_) out.emplace(child, std::pair(e.parent, e.pose));
  return out;
}

std::optional<Pose> StaticTransforms::edge(const std::string& child) const {
  const auto it = edges_.find(stripSlash(child));
  if (it == edges_.end()) return std::nullopt;
  return it->second.pose;
}

void StaticTransforms::add(const std::string& parent, const std::string& child,
                           const Pose& parent_from_child) {
  edges_[stripSlash(child)] = Edge{stripSlash(parent), parent_from_child};
}

std::pair<Pose, std::string> StaticTransforms::toRoot(const std::string& frame) const {
  Pose pose = Pose::Identity();
  std::string at = frame;
  // A tree has at most size() edges above any frame; more steps means a cycle.
  for (std::size_t steps = 0; steps <= edges_.size(); ++steps) {
    const auto it = edges_.find(at);
    if (it == edges_.end()) return {pose, at};
    pose = it->second.pose * pose;
    at = it->second.parent;
  }
  return {Pose::Identity(), ""};  // cycle: connected to nothing
}

std::optional<Pose> StaticTransforms::lookup(const std::string& base,
                                             const std::string& frame) const {
  const std::string b = stripSlash(base), f = stripSlash(frame);
  if (b.empty() || f.empty()) return std::nullopt;
  if (b == f) return Pose::Identity();
  const auto [root_from_base, base_root] = toRoot(b);
  const auto [root_from_frame, frame_root] = toRoot(f);
  if (base_root.empty() || base_root != frame_root) return std::nullopt;
  return root_from_base.inverse() * root_from_frame;
}

msg::TFMessage rigTransforms(const SensorRig& rig, const FrameIds& frames, double stamp) {
  const ros::Time t = toRosTime(stamp, "tf_static stamp");
  msg::TFMessage out;
  out.transforms.push_back(toTransform(rig.body_from_lidar, t, frames.body, frames.lidar));
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const CameraRig& c = rig.cameras[i];
    const CameraFrames f = frames.camera(i, c.name);
    out.transforms.push_back(toTransform(c.body_from_depth, t, frames.body, f.depth));
    if (f.color != f.depth) {
      out.transforms.push_back(toTransform(c.body_from_color, t, frames.body, f.color));
    } else if (!c.body_from_color.isApprox(c.body_from_depth, 1e-12)) {
      throw ConversionError("depth and color of camera '" + c.name + "' share the frame '" +
                            f.color + "' but have different extrinsics");
    }
  }
  return out;
}

}  // namespace lvdot::ros1
