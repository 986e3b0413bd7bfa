#include "lvdot_ros/rig_resolve.hpp"

namespace lvdot::ros1 {

namespace {

// The mount of `frame` in the body from `tf`, else the configured `pose` (said why).
void extrinsics(const StaticTransforms& tf, const std::string& body, const std::string& frame,
                const std::string& what, Pose& pose, bool& from_topics, ResolvedRig& out) {
  if (frame.empty() || tf.empty()) {
    out.notes.push_back(what + " extrinsics from the configuration (no " +
                        (frame.empty() ? "frame name" : "static transforms") + ")");
    return;
  }
  if (const auto found = tf.lookup(body, frame)) {
    pose = *found;
    from_topics = true;
    return;
  }
  out.warnings.push_back(what + ": no chain of static transforms from '" + body + "' to '" + frame +
                         "'; using the configured extrinsics");
}

void resolveCamera(const SeenCamera& seen, const std::string& body, const StaticTransforms& tf,
                   CameraRig& rig, CameraSources& from, ResolvedRig& out) {
  if (seen.depth) rig.depth = *seen.depth;
  if (seen.color) rig.color = *seen.color;
  from.depth_intrinsics = seen.depth.has_value();
  from.color_intrinsics = seen.color.has_value();
  if (seen.depth_used)
    extrinsics(tf, body, seen.depth_frame, rig.name + " depth camera", rig.body_from_depth,
               from.depth_extrinsics, out);
  if (seen.color_used)
    extrinsics(tf, body, seen.color_frame, rig.name + " color camera", rig.body_from_color,
               from.color_extrinsics, out);
}

}  // namespace

ResolvedRig resolveRig(const RigConfig& config, const SeenRig& seen, const StaticTransforms& tf) {
  ResolvedRig out;
  out.rig = config.toRig();
  extrinsics(tf, seen.body_frame, seen.lidar_frame, "LiDAR", out.rig.body_from_lidar,
             out.sources.lidar_extrinsics, out);
  out.sources.cameras.resize(out.rig.cameras.size());
  for (std::size_t i = 0; i < out.rig.cameras.size(); ++i)
    resolveCamera(i < seen.cameras.size() ? seen.cameras[i] : SeenCamera{}, seen.body_frame, tf,
                  out.rig.cameras[i], out.sources.cameras[i], out);
  return out;
}

}  // namespace lvdot::ros1
