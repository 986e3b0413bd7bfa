#include "run_det3d.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <optional>

#include "commands.hpp"
#include "lvdot/core/box_transform.hpp"
#include "lvdot/io/config_yaml.hpp"
#include "lvdot/io/run_report.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/tracking/baseline_tracker.hpp"
#include "lvdot/tracking/tracker.hpp"
#include "lvdot_ros/bag_reader.hpp"

namespace lvdot::cli {

namespace {

// Body poses from a bag's odometry, read as far as each query needs.
class BagPoses {
 public:
  BagPoses(const std::string& path, const Config& config) : reader_(path, options(config)) {}
  std::optional<Pose> at(double stamp, double max_gap) {
    while (!done_ && (poses_.empty() || poses_.newest() < stamp + max_gap)) {
      auto msg = reader_.next();
      if (!msg) {
        done_ = true;
        break;
      }
      if (const auto* odom = std::get_if<OdometryMsg>(&*msg)) poses_.add(odom->stamp, odom->pose);
    }
    return poses_.at(stamp, max_gap);
  }

 private:
  static ros1::BagReaderOptions options(const Config& config) {
    ros1::BagReaderOptions o;
    o.topics = config.topics;
    o.rig = config.rig;
    o.lidar = o.depth = o.color = ros1::Use::kIgnore;
    return o;
  }
  ros1::BagReader reader_;
  PoseBuffer poses_{5.0};
  bool done_ = false;
};

// What is wrong with a box the tracker cannot use, or "" when nothing is.
std::string badBox(const Detection& d) {
  if (!d.box.center.allFinite()) return "centre not finite";
  if (!d.box.size.allFinite()) return "size not finite";
  if ((d.box.size.array() < 0.0).any()) return "negative size";
  if (!std::isfinite(d.score)) return "score not finite";
  return "";
}

// Counts of what the input held that could not be tracked, by reason, each named once on
// stderr with where it first happened.
struct Det3dSkips {
  long stamp_not_increasing = 0, boxes_invalid = 0;
  std::map<std::string, long> invalid_by_reason;
  std::optional<double> last_stamp;  // of the last frame kept

  // Drops the boxes a tracker cannot use; true when the frame itself must be skipped.
  bool check(DetectionFrame& frame, const std::string& file) {
    if (!std::isfinite(frame.stamp) || (last_stamp && frame.stamp <= *last_stamp)) {
      if (stamp_not_increasing++ == 0) {
        std::cerr << "lvdot run: warning: " << file << ": frame at stamp " << frame.stamp
                  << " is not after the previous one (";
        if (last_stamp) std::cerr << *last_stamp;
        std::cerr << "): skipped (frames must come in increasing stamp order)\n";
      }
      return true;
    }
    std::erase_if(frame.detections, [&](const Detection& d) {
      const std::string why = badBox(d);
      if (why.empty()) return false;
      ++boxes_invalid;
      if (invalid_by_reason[why]++ == 0)
        std::cerr << "lvdot run: warning: " << file << ": box at stamp " << frame.stamp << ": "
                  << why << ": skipped\n";
      return true;
    });
    last_stamp = frame.stamp;
    return false;
  }
};

}  // namespace

int runDet3d(const RunOptions& o) {
  const Config config = o.config.empty() ? Config{} : loadConfig(o.config);
  ReadReport report;
  std::vector<DetectionFrame> frames = readDetections3d(o.det3d, &report);
  for (const std::string& m : report.messages) std::cerr << "lvdot run: warning: " << m << "\n";
  std::optional<BagPoses> poses;
  if (!o.bag.empty()) poses.emplace(o.bag, config);
  if (!poses &&
      (config.tracker.coast_output_in_view_s > 0.0 || config.kalman.range_noise_per_m > 0.0))
    std::cerr << "lvdot run: warning: no --bag, so the sensor's position is unknown: "
                 "tracker.coast_output_in_view_s and kalman.range_noise_per_m are off\n";
  std::filesystem::create_directories(o.out);
  TracksWriter tracks(o.out + "/tracks.jsonl");
  Tracker tracker(config.tracker, config.association, config.kalman, config.dynamic);
  BaselineTracker baseline;
  const bool use_baseline = o.tracker == "ab3dmot";
  StageTimings timings;
  long no_pose = 0, moved = 0, out = 0;
  Det3dSkips skips;
  for (DetectionFrame& frame : frames) {
    if (skips.check(frame, o.det3d)) continue;
    const std::optional<Pose> body =
        poses ? poses->at(frame.stamp, config.pipeline.max_pose_gap) : std::nullopt;
    if (frame.frame_id != config.pipeline.world_frame) {
      if (!poses)
        throw std::invalid_argument(o.det3d + ": boxes in frame '" + frame.frame_id +
                                    "', not the world frame '" + config.pipeline.world_frame +
                                    "': give --bag with the odometry to move them");
      if (!body) {
        if (no_pose++ == 0)
          std::cerr << "lvdot run: warning: " << o.det3d << ": no pose of frame '" << frame.frame_id
                    << "' within " << config.pipeline.max_pose_gap << " s of stamp " << frame.stamp
                    << " in the bag: frame skipped\n";
        continue;
      }
      for (Detection& d : frame.detections) d.box = d.visible = transformBox(d.box, *body);
      ++moved;
    }
    // The sensor's position: the body's; unknown (NaN) without poses.
    frame.origin = body ? Eigen::Vector3d(body->translation())
                        : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    ObstacleFrame obstacles;
    {
      ScopedTimer t(timings, "tracking");
      obstacles = use_baseline ? baseline.update(frame) : tracker.update(frame, nullptr);
    }
    obstacles.stamp = frame.stamp;
    obstacles.frame_id = config.pipeline.world_frame;
    addPredictions(obstacles, config.prediction, config.kalman);
    tracks.write(obstacles);
    ++out;
  }
  writeJsonFile(o.out + "/timing.json", toJson(timings));
  writeJsonFile(o.out + "/summary.json",
                {{"det3d", o.det3d},
                 {"lines", report.lines},
                 {"skipped", report.skipped},
                 {"frames_moved_to_world", moved},
                 {"frames_skipped_no_pose", no_pose},
                 {"frames_skipped_stamp_order", skips.stamp_not_increasing},
                 {"boxes_skipped_invalid", skips.invalid_by_reason},
                 {"frames_out", out}});
  std::cout << "lvdot run: " << o.det3d << ": " << frames.size() << " frames (" << report.skipped
            << " bad lines skipped, " << no_pose << " without pose, " << skips.stamp_not_increasing
            << " out of stamp order; " << skips.boxes_invalid << " invalid boxes skipped), " << out
            << " tracked frames written to " << o.out << "/tracks.jsonl\n";
  return 0;
}

}  // namespace lvdot::cli
