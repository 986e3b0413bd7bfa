#pragma once
// The one list of configuration keys: each visitor (YAML loader, dumper) walks it, so a
// parameter is named, documented and range-checked in exactly one place.
#include "config_fields_tracking.hpp"
#include "config_range.hpp"
#include "lvdot/config.hpp"

namespace lvdot::config_detail {

template <class V>
void visitTopics(TopicsConfig& c, V& v) {
  v.field("lidar", c.lidar, "sensor_msgs/PointCloud2, x y z float32 in the LiDAR frame");
  v.field("odom", c.odom, "nav_msgs/Odometry: body pose in the world frame");
  v.field("pose", c.pose, "geometry_msgs/PoseStamped, used when there is no odometry");
  v.field("tf", c.tf, "tf2_msgs/TFMessage, the body pose when there is no odometry");
}

template <class V>
void visitCamera(CameraConfig& c, V& v) {
  v.field("name", c.name, "unique name of the camera");
  v.field("depth_topic", c.topics.depth, "sensor_msgs/Image, 16UC1 mm or 32FC1 m");
  v.field("depth_info_topic", c.topics.depth_info, "sensor_msgs/CameraInfo of the depth stream");
  v.field("color_topic", c.topics.color, "sensor_msgs/Image, rgb8 or bgr8");
  v.field("color_info_topic", c.topics.color_info, "sensor_msgs/CameraInfo of the color stream");
  v.field("body_from_depth", c.body_from_depth,
          "row-major 4x4 pose of the depth optical frame in the body frame");
  v.field("depth_intrinsics", c.depth_intrinsics, "[fx, fy, cx, cy] pixels", kPositive);
  v.field("depth_size", c.depth_size, "[width, height] pixels", Range{1, 16384});
  v.field("body_from_color", c.body_from_color,
          "row-major 4x4 pose of the color optical frame in the body frame");
  v.field("color_intrinsics", c.color_intrinsics, "[fx, fy, cx, cy] pixels", kPositive);
  v.field("color_size", c.color_size, "[width, height] pixels", Range{1, 16384});
}

template <class V>
void visitRig(RigConfig& c, V& v) {
  v.field("body_from_lidar", c.body_from_lidar,
          "row-major 4x4 pose of the LiDAR in the body frame");
  v.section("lidar_fov", [&] {
    v.field("min_elevation_deg", c.lidar_fov.min_elevation_deg,
            "deg, lower edge of the LiDAR's beams (its frame)", Range{-90, 90});
    v.field("max_elevation_deg", c.lidar_fov.max_elevation_deg,
            "deg, upper edge of the LiDAR's beams", Range{-90, 90});
  });
  v.list("cameras", c.cameras, "RGB-D cameras, the primary first ([] for none)",
         [&](CameraConfig& camera) { visitCamera(camera, v); });
  v.field("floor_z", c.floor_z,
          "m, world z of the floor (pipeline.floor fixed; auto: until a fit)");
}

template <class V>
void visitPipeline(PipelineConfig& c, V& v) {
  v.field("world_frame", c.world_frame, "frame of the output boxes when the poses name none");
  v.field("pose_source", c.pose_source, "auto, odometry, tf or static");
  v.field("static_pose", c.static_pose, "row-major 4x4 body pose in the world (static)");
  v.field("body_frame", c.body_frame, "tf frame of the body (pose_source tf)");
  v.field("tf_world_frame", c.tf_world_frame, "tf world frame; \"\" = root above body_frame");
  v.field("max_pose_gap", c.max_pose_gap, "s, skip sensor messages with no pose this close",
          kPositive);
  v.field("max_wait", c.max_wait, "s, a frame waits at most this long for a lagging camera",
          kNonNegative);
  v.field("max_pose_wait", c.max_pose_wait, "s, a frame waits at most this long for its pose",
          kNonNegative);
  v.field("silent_after", c.silent_after, "s, a stream this quiet is no longer waited for",
          kPositive);
  v.field("max_stamp_jump", c.max_stamp_jump, "s, stamps further from the clock are wrong",
          kPositive);
  v.field("max_visual_gap", c.max_visual_gap, "s, a depth frame this close joins a LiDAR tick",
          kNonNegative);
  v.field("boxes_lifetime", c.boxes_lifetime, "s, older 2D boxes are stale and ignored",
          kNonNegative);
  v.field("floor", c.floor, "fixed (rig.floor_z) or auto (fitted per scan): height bands' zero");
  v.field("threads", c.threads,
          "threads of a tick's detectors: 1 single-threaded, 0 one per detector and core",
          Range{0, 64});
}

template <class V>
void visitFloor(FloorConfig& c, V& v) {
  v.field("cell_size", c.cell_size, "m, grid cells of the floor fit", kPositive);
  v.field("min_radius", c.min_radius, "m, nearest horizontal distance of the returns used",
          kNonNegative);
  v.field("max_radius", c.max_radius, "m, farthest horizontal distance of the returns used",
          kPositive);
  v.field("cell_points", c.cell_points, "a cell's floor is its n-th lowest return", Range{1, 1e6});
  v.field("layer", c.layer, "m, a cell's low layer: returns this close to that low", kPositive);
  v.field("min_spread", c.min_spread, "m, a flat cell's low layer spreads this much both ways",
          kNonNegative);
  v.field("min_cells", c.min_cells, "flat cells on the plane a fit needs", Range{3, 1e6});
  v.field("inlier_distance", c.inlier_distance, "m, a cell this close to the plane is on it",
          kPositive);
  v.field("max_slope_deg", c.max_slope_deg, "deg, steeper planes are no floor", Range{0.0, 45.0});
  v.field("iterations", c.iterations, "RANSAC samples per scan", Range{1, 1e6});
  v.field("smoothing_s", c.smoothing_s, "s, time constant of the smoothing over scans",
          kNonNegative);
}

template <class V>
void visitSplit(ClusterSplitConfig& c, V& v) {
  v.field("enabled", c.enabled, "split a person from the low object they touch");
  v.field("split_height", c.split_height, "m, only the person reaches above it");
  v.field("margin", c.margin, "m, beyond the person's radius a low point is not theirs",
          kNonNegative);
  v.field("min_points", c.min_points, "each part keeps at least this many points", Range{1, 1e6});
}

template <class V>
void visitWalls(WallStripConfig& c, V& v) {
  v.field("enabled", c.enabled, "take the walls out of structure-sized clusters, cluster again");
  v.field("inlier_distance", c.inlier_distance, "m from a wall's plane a point is on it",
          kPositive);
  v.field("min_length", c.min_length, "m along its plane a wall's points must span", kPositive);
  v.field("min_fraction", c.min_fraction, "of the cluster's points a wall must hold", kUnit);
  v.field("max_planes", c.max_planes, "walls taken out of one cluster", Range{1, 16});
  v.field("iterations", c.iterations, "RANSAC trials per wall", Range{1, 1e5});
}

template <class V>
void visitGroupSplit(GroupSplitConfig& c, V& v) {
  v.field("enabled", c.enabled, "split people walking side by side into persons");
  v.field("min_top", c.min_top, "m above the floor a group's top reaches", kNonNegative);
  v.field("band_depth", c.band_depth, "m, the top band: points this close below the top",
          kPositive);
  v.field("band_floor", c.band_floor, "m above the floor, and above this", kNonNegative);
  v.field("max_people", c.max_people, "most persons one cluster is split into", Range{2, 16});
  v.field("min_separation", c.min_separation, "m, persons' band centres at least this far apart",
          kPositive);
  v.field("min_dip", c.min_dip, "m, below neighbours' lower top the band may rise between them",
          kNonNegative);
  v.field("min_gap", c.min_gap, "m, empty stretch of the band above that between neighbours",
          kPositive);
  v.field("min_band_points", c.min_band_points, "top-band points each person keeps", Range{1, 1e6});
  v.field("min_thickness", c.min_thickness,
          "m, RMS of a person's band points off their line (walls are straight)", kNonNegative);
  v.field("min_points", c.min_points, "points each part keeps, or no split", Range{1, 1e6});
}

template <class V>
void visitStructure(StructureConfig& c, V& v) {
  v.field("ground_height", c.ground_height, "m above the floor: at or below, points are floor");
  v.field("roof_height", c.roof_height, "m above the floor: at or above, points are ceiling");
  v.field("top_margin", c.top_margin,
          "m, clusters reaching this close to roof_height are structure (< 0: off)");
  v.field("max_object_size", c.max_object_size, "m, larger visible boxes are structure", kPositive);
  v.field("min_object_height", c.min_object_height, "m, flatter visible boxes are clutter",
          kNonNegative);
  v.section("split", [&] { visitSplit(c.split, v); });
  v.section("group_split", [&] { visitGroupSplit(c.group_split, v); });
}

template <class V>
void visitLidar(LidarDetectorConfig& c, V& v) {
  v.field("min_range", c.min_range, "m, closer returns (the robot itself) are dropped",
          kNonNegative);
  v.field("max_range", c.max_range, "m, farther returns are dropped", kPositive);
  v.field("sigma_dist", c.sigma_dist, "m, thinning keeps a point with probability exp(-d/sigma^2)",
          kPositive);
  v.field("max_points", c.max_points, "N_max: the voxel filter caps the cloud at this size",
          Range{1, 1e7});
  v.field("voxel_size", c.voxel_size, "m, starting voxel of that cap", kPositive);
  v.field("reference_density", c.reference_density,
          "1/sr, returns a steradian DBSCAN's counts were tuned on (sparser: scaled; <= 0: off)");
  v.field("integration_s", c.integration_s,
          "s of scans clustered together (a 20 Hz scan with the one before; <= 0: one scan)");
  v.section("dbscan", [&] {
    v.field("radius", c.dbscan.radius, "m, neighbourhood radius (a distance, not squared)",
            kPositive);
    v.field("min_points", c.dbscan.min_points, "neighbours that make a core point", Range{1, 1e6});
    v.field("density_range", c.dbscan.density_range,
            "m, beyond it min_points falls with range squared (0: constant)", kNonNegative);
    v.field("min_points_far", c.dbscan.min_points_far, "least min_points far away", Range{1, 1e6});
  });
  v.field("keep_fov_cut", c.keep_fov_cut,
          "keep flat clusters cut by the lower edge of rig.lidar_fov");
  v.section("walls", [&] { visitWalls(c.walls, v); });
  v.field("seed", c.seed, "thinning seed (the scan stamp is mixed in)");
  v.field("deskew", c.deskew, "move each point with the body pose at its own capture time");
  v.field("stamp_at", c.stamp_at, "start or end: the sweep end the header stamp marks");
  v.field("time_field", c.time_field, "per-point time field; \"\" = recognise drivers'");
}

template <class V>
void visitWholeBox(WholeBoxConfig& c, V& v) {
  v.field("enabled", c.enabled, "estimate whole objects; false = boxes of the visible points");
  v.field("floor_height", c.floor_height,
          "m above the floor (pipeline.floor) of what obstacles stand on");
  v.field("max_floor_gap", c.max_floor_gap, "m, extend to the floor boxes whose bottom is lower",
          kNonNegative);
  v.field("person_diameter", c.person_diameter, "m, footprint prior of person-like clusters",
          kPositive);
  v.field("person_max_width", c.person_max_width, "m, widest person-like visible chord", kPositive);
  v.field("person_min_height", c.person_min_height, "m, shortest person-like cluster",
          kNonNegative);
  v.field("prior_weight", c.prior_weight, "0 = measured footprint, 1 = prior footprint", kUnit);
  v.field("max_hidden_depth", c.max_hidden_depth, "m, most depth added behind other objects",
          kNonNegative);
}

template <class V>
void visitDepth(DepthDetectorConfig& c, V& v) {
  v.field("min_depth", c.min_depth, "m, nearer pixels are ignored", kNonNegative);
  v.field("max_depth", c.max_depth, "m, farther pixels are ignored", kPositive);
  v.field("margin", c.margin, "px, image border left out", Range{0, 10000});
  v.field("stride", c.stride, "px, every stride-th row and column", Range{1, 64});
  v.field("voxel_size", c.voxel_size, "m, voxel filter", kPositive);
  v.field("voxel_min_points", c.voxel_min_points, "voxels with fewer samples are speckle",
          Range{1, 1e6});
  v.field("max_points", c.max_points, "cap after the voxel filter", Range{1, 1e7});
  v.section("dbscan", [&] {
    v.field("radius", c.dbscan.radius, "m, neighbourhood radius", kPositive);
    v.field("min_points", c.dbscan.min_points, "neighbours that make a core point", Range{1, 1e6});
  });
  v.section("walls", [&] { visitWalls(c.walls, v); });
}

template <class V>
void visitUDepth(UDepthConfig& c, V& v) {
  v.field("min_depth", c.min_depth, "m, nearer pixels are ignored", kNonNegative);
  v.field("max_depth", c.max_depth, "m, farther pixels are ignored", kPositive);
  v.field("depth_bins", c.depth_bins, "U-map rows up to max_depth", Range{2, 10000});
  v.field("column_bin", c.column_bin, "image columns per U-map column", Range{1, 64});
  v.field("row_stride", c.row_stride, "every row_stride-th image row is counted", Range{1, 64});
  v.field("blur_columns", c.blur_columns, "smoothing kernel width (odd)", Range{1, 99});
  v.field("blur_bins", c.blur_bins, "smoothing kernel height (odd)", Range{1, 99});
  v.field("blur_sigma_columns", c.blur_sigma_columns, "smoothing sigma across columns", kPositive);
  v.field("blur_sigma_bins", c.blur_sigma_bins, "smoothing sigma across bins", kPositive);
  v.field("min_obstacle_height", c.min_obstacle_height, "m, the obstacle-cell threshold's height",
          kPositive);
  v.field("threshold_factor", c.threshold_factor, "fraction of that height's pixel count",
          kPositive);
  v.field("min_line_columns", c.min_line_columns, "runs longer than this are line segments",
          Range{0, 10000});
  v.field("occlusion_allowance", c.occlusion_allowance, "depth span stretch for pixel gating",
          Range{1.0, 10.0});
  v.field("depth_noise", c.depth_noise, "depth noise sigma per z^2 (1/m), widens the gate",
          kNonNegative);
  v.field("gate_sigmas", c.gate_sigmas, "noise sigmas added to the depth gate", kNonNegative);
  v.field("min_run_rows", c.min_run_rows, "shortest vertical run that is the object",
          Range{1, 10000});
  v.field("max_gap_rows", c.max_gap_rows, "rows of holes a run may bridge", Range{0, 10000});
  v.field("search_column_step", c.search_column_step, "image columns sampled by the height search",
          Range{1, 64});
  v.field("max_points", c.max_points, "region pixels turned into points for the box",
          Range{1, 1e6});
  v.field("box_from_points", c.box_from_points,
          "whole box from region points (else reference box)");
  v.field("keep_map", c.keep_map, "keep the U-map for debug pictures");
}

template <class V>
void visitEnsemble(EnsembleConfig& c, V& v) {
  v.field("enabled", c.enabled, "keep only boxes both depth detectors agree on");
  v.field("iou_threshold", c.iou_threshold, "3D IoU a pair must exceed to agree", kUnit);
  v.field("use_whole_boxes", c.use_whole_boxes, "IoU of the whole boxes (else visible boxes)");
}

template <class V>
void visitColor(YoloConfig& c, V& v) {
  v.field("model_dir", c.model_dir,
          "folder of the darknet files; \"\" = $LVDOT_MODEL_DIR, then the standard places");
  v.field("cfg", c.cfg, "darknet network file, in model_dir");
  v.field("weights", c.weights, "darknet weights file, in model_dir");
  v.field("names", c.names, "class names, one per line, in model_dir");
  v.field("input_size", c.input_size, "square network input, a multiple of 32", Range{32, 4096});
  v.field("confidence", c.confidence, "minimum objectness x class probability", kUnit);
  v.field("nms", c.nms, "IoU above which a lower-scored box is dropped", kUnit);
  v.field("classes", c.classes, "the dynamic classes kept (names of the names file)");
  v.field("threads", c.threads, "OpenCV threads (process-wide); 0 leaves OpenCV's setting",
          Range{0, 256});
}

template <class V>
void visitFusion(FusionConfig& c, V& v) {
  v.field("iou_threshold", c.iou_threshold, "3D IoU a visual and a LiDAR box must exceed", kUnit);
  v.field("keep_unconfirmed_visual", c.keep_unconfirmed_visual,
          "keep visual boxes no LiDAR box confirms inside its coverage (the reference)");
  v.field("fused_box", c.fused_box, "enclosing (the paper), points (re-estimated) or lidar");
  v.field("person_iou", c.person_iou, "2D IoU of a reprojected box and a person box", kUnit);
  v.field("split_coverage", c.split_coverage,
          "fraction of a person box inside a reprojected box for the split", kUnit);
  v.field("split_max_overlap", c.split_max_overlap,
          "column overlap above which a person box is behind another (no split)", kUnit);
  v.field("split_min_points", c.split_min_points, "points each split part keeps", Range{1, 1e6});
  LidarCoverage& l = c.lidar_coverage;  // its elevation band is rig.lidar_fov
  v.field("lidar_min_range", l.min_range, "m, nearer boxes are outside the LiDAR's coverage",
          kNonNegative);
  v.field("lidar_max_range", l.max_range, "m, farther boxes are outside its coverage", kPositive);
  v.field("lidar_min_visible_height", l.min_visible_height,
          "m of a box's height in the beams for the LiDAR to see it", kNonNegative);
}

template <class V>
void visitConfig(Config& c, V& v) {
  v.section("topics", [&] { visitTopics(c.topics, v); });
  v.section("rig", [&] { visitRig(c.rig, v); });
  v.section("pipeline", [&] { visitPipeline(c.pipeline, v); });
  v.section("floor", [&] { visitFloor(c.floor, v); });
  v.section("structure", [&] { visitStructure(c.structure, v); });
  v.section("lidar", [&] { visitLidar(c.lidar, v); });
  v.section("whole_box", [&] { visitWholeBox(c.whole_box, v); });
  v.section("depth", [&] { visitDepth(c.depth, v); });
  v.section("udepth", [&] { visitUDepth(c.udepth, v); });
  v.section("ensemble", [&] { visitEnsemble(c.ensemble, v); });
  v.section("color", [&] { visitColor(c.color, v); });
  v.section("fusion", [&] { visitFusion(c.fusion, v); });
  v.section("tracker", [&] { visitTracker(c.tracker, v); });
  v.section("association", [&] { visitAssociation(c.association, v); });
  v.section("kalman", [&] { visitKalman(c.kalman, v); });
  v.section("dynamic", [&] { visitDynamic(c.dynamic, v); });
  v.section("prediction", [&] { visitPrediction(c.prediction, v); });
}

}  // namespace lvdot::config_detail
