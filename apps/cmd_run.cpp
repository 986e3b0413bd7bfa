// `lvdot run`: the pipeline on a recorded ROS1 bag (read directly, no ROS master), or the
// tracker alone on another detector's boxes (--det3d).
#include <iostream>
#include <memory>

#include "bag_run.hpp"
#include "commands.hpp"
#include "lvdot/io/config_yaml.hpp"
#include "lvdot/io/run_report.hpp"
#include "run_det3d.hpp"
#include "run_outputs.hpp"

namespace lvdot::cli {

namespace {

int runBag(const RunOptions& o) {
  BagRunOptions options;
  options.bag = o.bag;
  options.config = o.config.empty() ? Config{} : loadConfig(o.config);
  if (o.fixed) options.config.pipeline.pose_source = "static";
  applyThreads(o.threads, options.config.pipeline.threads);
  options.mode = parseMode(o.mode);
  options.det2d = o.det2d;
  options.out = o.out;
  options.images = !o.video.empty() || !o.record.empty();
  const BagRunResult run =
      runBagFile(options, {}, [&](const Config& config, const ros1::BagReader& reader) {
        return makeRunSinks(o.video, o.video_height, o.record, config, reader, o.fixed);
      });
  const double wall = run.wall_seconds, span = run.bag_seconds;
  const PipelineCounters& c = run.counters;
  std::cout << "lvdot run: " << o.bag << ", mode " << toString(options.mode) << ", " << span
            << " s of bag in " << wall << " s (" << (wall > 0 ? span / wall : 0.0)
            << "x real time); reading and decoding the bag " << run.read_seconds << " s, "
            << run.read_cpu_seconds << " s of CPU ("
            << (wall > 0 ? 100.0 * run.read_cpu_seconds / wall : 0.0)
            << " % of the wall time, on a second thread)\n"
            << "input: " << c.scans << " LiDAR scans (" << c.scans_processed << " processed), "
            << c.depth_frames << " depth frames (" << c.depth_processed << " processed), "
            << c.boxes_processed << " frames of 2D boxes, " << c.odometry << " odometry\n"
            << "Per-stage timing (this machine; the detectors on " << run.threads
            << (run.threads == 1 ? " thread" : " threads") << ")\n"
            << formatTimingTable(run.timings) << "wrote " << run.frames << " frames to " << o.out
            << "/{tracks.jsonl, timing.json, summary.json}\n";
  if (!run.error.empty()) {
    std::cerr << "lvdot run: error: " << run.error << " (tracks up to it were written)\n";
    return kExitFailure;
  }
  return 0;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  app.add_option("--bag", o->bag,
                 "ROS1 bag, MCAP file, rosbag2 .db3 or rosbag2 folder to read (topics from the "
                 "configuration)");
  app.add_option("--config", o->config, "YAML configuration read over the defaults");
  app.add_option("--mode", o->mode, "lidar, camera or fused")->capture_default_str();
  app.add_option("--det2d", o->det2d, "2D boxes of an outside detector (det2d.jsonl)");
  app.add_option("--det3d", o->det3d, "3D boxes of an outside detector: track them alone");
  app.add_option("--tracker", o->tracker,
                 "with --det3d: lvdot, or ab3dmot (3D IoU + constant velocity, for comparison)")
      ->capture_default_str()
      ->check(CLI::IsMember({"lvdot", "ab3dmot"}));
  app.add_option("--out", o->out, "output folder")->capture_default_str();
  app.add_option("--video", o->video,
                 "also write a video (.mp4): the camera with the tracked boxes beside the "
                 "bird's-eye view");
  app.add_option("--video-height", o->video_height, "height of the video's panels (px)")
      ->capture_default_str()
      ->check(CLI::Range(120, 1080));
  app.add_option("--record", o->record,
                 "also write the results as a ROS1 bag (.bag) or a ROS 2 MCAP (.mcap, for "
                 "Foxglove): cloud, obstacles, markers, image with boxes, tf");
  app.add_flag("--static", o->fixed,
               "the sensors do not move: the body pose is pipeline.static_pose (identity) at "
               "every stamp, no odometry needed");
  addThreadsOption(app, o->threads);
  return [o] {
    if (!o->det3d.empty() && (!o->video.empty() || !o->record.empty()))
      throw std::invalid_argument("run: --video and --record need --bag, not --det3d");
    if (!o->det3d.empty()) return runDet3d(*o);
    if (o->bag.empty()) throw std::invalid_argument("run: give --bag FILE or --det3d FILE");
    return runBag(*o);
  };
}

}  // namespace lvdot::cli
