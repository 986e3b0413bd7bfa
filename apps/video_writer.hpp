#pragma once
// `--video FILE`: the run as a video (OpenCV's VideoWriter, ffmpeg's MPEG-4 encoder), one
// frame per image of the primary camera (lvdot/viz/video_frame.hpp).
#include <memory>
#include <string>

#include "lvdot/core/rig.hpp"
#include "lvdot/io/result_sink.hpp"
#include "lvdot/viz/camera_shots.hpp"
#include "lvdot/viz/video_frame.hpp"

namespace lvdot::cli {

struct VideoOptions {
  std::string path;
  VideoConfig frame;
  CameraShotsConfig shots;  // which images; with shots.images false, one per output frame
  std::string title;        // before the time on the progress bar
  std::string still;        // not empty: the first frame at or after still_stamp as a PNG
  double still_stamp = 0.0;
};

// Checks at once that the file can be written (throws std::runtime_error naming it, e.g.
// for a folder that does not exist or a suffix ffmpeg knows no container for), then
// encodes on a thread of its own. The frame rate is the images' (the median step of the
// first stamps).
std::unique_ptr<ResultSink> makeVideoSink(const VideoOptions& options, const SensorRig& rig);

}  // namespace lvdot::cli
