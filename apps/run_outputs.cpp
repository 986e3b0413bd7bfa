#include "run_outputs.hpp"

#include <filesystem>
#include <stdexcept>

#include "lvdot/io/result_recorder.hpp"
#include "result_bag.hpp"
#include "video_writer.hpp"

namespace lvdot::cli {

RunSinks makeRunSinks(const std::string& video, int video_height, const std::string& record,
                      const Config& config, const ros1::BagReader& reader, bool fixed) {
  RunSinks sinks;
  if (video.empty() && record.empty()) return sinks;
  CameraShotsConfig shots;
  shots.camera = 0;
  shots.color = !reader.rig().cameras.empty() && reader.hasColor(0);
  shots.images = !reader.rig().cameras.empty() && (shots.color || reader.hasDepth());
  shots.max_pose_gap = config.pipeline.max_pose_gap;
  if (fixed) shots.fixed_body = Pose(config.pipeline.static_pose);
  if (!video.empty()) {
    VideoOptions o;
    o.path = video;
    o.shots = shots;
    o.frame.max_depth = config.depth.max_depth;
    o.frame.height = video_height;
    sinks.add(makeVideoSink(o, reader.rig()));
  }
  if (!record.empty()) {
    const std::string ext = std::filesystem::path(record).extension().string();
    if (ext != ".bag" && ext != ".mcap")
      throw std::invalid_argument("--record " + record +
                                  ": give a .bag (ROS1) or .mcap (ROS 2, for Foxglove) file");
    RecorderConfig r;
    r.shots = shots;
    r.max_depth = config.depth.max_depth;
    sinks.add(makeResultRecorder(
        ros1::makeResultBag(record, reader.rig(), config.topics, reader.frames()), r,
        reader.rig()));
  }
  return sinks;
}

}  // namespace lvdot::cli
