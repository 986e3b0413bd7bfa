// The "meta" block of truth.json: enough to reproduce the run and draw the room.
#include <nlohmann/json.hpp>

#include "lvdot/sim/simulator.hpp"

namespace lvdot::sim {

namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json matrix(const Pose& p) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) {
    rows.push_back(
        json::array({p.matrix()(r, 0), p.matrix()(r, 1), p.matrix()(r, 2), p.matrix()(r, 3)}));
  }
  return rows;
}

json camera(const PinholeCamera& c) {
  return {{"fx", c.fx}, {"fy", c.fy},       {"cx", c.cx},
          {"cy", c.cy}, {"width", c.width}, {"height", c.height}};
}

json staticGeometry(const World& w) {
  json items = json::array();
  for (const StaticBox& b : w.boxes) {
    items.push_back({{"kind", b.kind},
                     {"shape", "box"},
                     {"center", vec(b.box.center)},
                     {"size", vec(b.box.size)}});
  }
  for (const StaticCylinder& c : w.cylinders) {
    const Box3 box = c.cylinder.bounds();
    items.push_back({{"kind", c.kind},
                     {"shape", "cylinder"},
                     {"center", vec(box.center)},
                     {"radius", c.cylinder.radius},
                     {"height", box.size.z()}});
  }
  return items;
}

json actors(const World& w) {
  json out = json::array();
  for (const Person& p : w.people) {
    out.push_back({{"id", p.id}, {"class", "person"}, {"radius", p.radius}, {"height", p.height}});
  }
  for (const Cart& c : w.carts) {
    const int pusher =
        (c.pusher >= 0 && c.pusher < int(w.people.size())) ? w.people[c.pusher].id : -1;
    out.push_back({{"id", c.id}, {"class", "cart"}, {"size", vec(c.size)}, {"pusher", pusher}});
  }
  return out;
}

json robot(const RobotMotion& r) {
  if (r.mode == RobotMotion::Mode::kLoop) {
    return {{"mode", "loop"},
            {"center", vec(r.home)},
            {"half_extent", {r.loop_half.x(), r.loop_half.y()}},
            {"corner_radius", r.corner_radius},
            {"speed", r.speed}};
  }
  return {{"mode", "hover"},   {"home", vec(r.home)},      {"yaw", r.yaw},
          {"drift", r.drift},  {"yaw_drift", r.yaw_drift}, {"tilt", r.tilt},
          {"jitter", r.jitter}};
}

json options(const SimOptions& o) {
  const LidarOptions& l = o.lidar;
  const DepthOptions& d = o.depth;
  const DetectorOptions& c = o.color;
  json out = {
      {"duration", o.duration},
      {"start_stamp", o.start_stamp},
      {"observable_min_lidar_points", o.observable_min_lidar_points},
      {"observable_min_depth_pixels", o.observable_min_depth_pixels},
      {"lidar",
       {{"enabled", l.enabled},
        {"rate", l.rate},
        {"points", l.points},
        {"min_elevation_deg", l.fov.min_elevation_deg},
        {"max_elevation_deg", l.fov.max_elevation_deg},
        {"range_sigma", l.range_sigma},
        {"dropout", l.dropout},
        {"min_range", l.min_range},
        {"max_range", l.max_range}}},
      {"depth",
       {{"enabled", d.enabled},
        {"rate", d.rate},
        {"stamp_offset", d.stamp_offset},
        {"noise_coeff", d.noise_coeff},
        {"hole_rate", d.hole_rate},
        {"edge_hole_prob", d.edge_hole_prob},
        {"edge_jump", d.edge_jump},
        {"flying_pixel_prob", d.flying_pixel_prob},
        {"min_range", d.min_range},
        {"max_range", d.max_range}}},
      {"color",
       {{"enabled", c.enabled},
        {"rate", c.rate},
        {"stamp_offset", c.stamp_offset},
        {"jitter", c.jitter},
        {"miss_rate", c.miss_rate},
        {"false_positive_rate", c.false_positive_rate},
        {"min_visible", c.min_visible},
        {"min_height_px", c.min_height_px},
        {"visible_part", c.visible_part},
        {"smooth_misses", c.smooth_misses},
        {"range_half_px", c.range_half_px},
        {"range_width_px", c.range_width_px},
        {"occlusion_half", c.occlusion_half},
        {"occlusion_width", c.occlusion_width},
        {"static_false_positives", c.static_false_positives},
        {"decoy_height", c.decoy_height},
        {"latency_min", c.latency_min},
        {"latency_max", c.latency_max}}},
      {"odometry",
       {{"enabled", o.odometry.enabled},
        {"rate", o.odometry.rate},
        {"position_sigma", o.odometry.position_sigma},
        {"yaw_sigma", o.odometry.yaw_sigma},
        {"position_walk", o.odometry.position_walk},
        {"yaw_walk", o.odometry.yaw_walk},
        {"world_z_offset", o.odometry.world_z_offset}}},
      {"calibration",
       {{"translation", o.calibration.translation}, {"rotation_deg", o.calibration.rotation_deg}}},
  };
  // Only when on: instantaneous scans keep the meta of every earlier run.
  if (l.sweep_time > 0.0) {
    out["lidar"]["sweep_time"] = l.sweep_time;
    out["lidar"]["sweep_slices"] = l.sweep_slices;
  }
  return out;
}

nlohmann::json cameras(const SensorRig& rig) {
  nlohmann::json out = nlohmann::json::array();
  for (const CameraRig& c : rig.cameras)
    out.push_back({{"name", c.name},
                   {"body_from_depth", matrix(c.body_from_depth)},
                   {"body_from_color", matrix(c.body_from_color)},
                   {"depth", camera(c.depth)},
                   {"color", camera(c.color)}});
  return out;
}

}  // namespace

nlohmann::json simulationMeta(const World& world, const SensorRig& rig, const SimOptions& o,
                              const SensorRig* true_rig) {
  const Box3 room = world.room.interior();
  nlohmann::json out = {
      {"generator", "lvdot::sim::Simulator"},
      {"scenario", world.scenario},
      {"seed", world.seed},
      {"duration", o.duration},
      {"start_stamp", o.start_stamp},
      {"room", {{"min", vec(room.min())}, {"max", vec(room.max())}}},
      {"static", staticGeometry(world)},
      {"actors", actors(world)},
      {"robot", robot(world.robot)},
      {"options", options(o)},
      {"rig", {{"body_from_lidar", matrix(rig.body_from_lidar)}, {"cameras", cameras(rig)}}},
  };
  // The mounts the sensors were rendered with, when they differ from the reported ones.
  if (true_rig) out["true_rig"] = {{"cameras", cameras(*true_rig)}};
  return out;
}

}  // namespace lvdot::sim
