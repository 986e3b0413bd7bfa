#include "bag_run.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "bag_accounting.hpp"
#include "lvdot/color/yolo_detector.hpp"
#include "lvdot/io/det2d_jsonl.hpp"
#include "lvdot/io/run_report.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "prefetch.hpp"
#include "progress.hpp"

namespace lvdot::cli {

namespace {

ros1::BagReaderOptions readerOptions(const Config& config, Mode mode, bool replay_2d) {
  ros1::BagReaderOptions o;
  o.topics = config.topics;
  o.rig = config.rig;
  o.pose_source = ros1::parsePoseSource(config.pipeline.pose_source);
  o.body_frame = config.pipeline.body_frame;
  o.tf_world_frame = config.pipeline.tf_world_frame;
  if (o.pose_source == ros1::PoseSource::kStatic) o.frames.world = config.pipeline.world_frame;
  o.lidar_times.field = config.lidar.time_field;
  o.lidar_times.stamp_at_end = config.lidar.stamp_at == "end";
  o.lidar_times.enabled = config.lidar.deskew;  // off: an odd time field does not stop a run
  using ros1::Use;
  o.lidar = mode == Mode::kCamera ? Use::kIgnore : Use::kRequire;
  o.depth = mode == Mode::kLidar ? Use::kIgnore
                                 : (mode == Mode::kCamera ? Use::kRequire : Use::kIfPresent);
  o.color = mode == Mode::kLidar || replay_2d ? Use::kIgnore : Use::kIfPresent;
  return o;
}

// Reads the camera images the sinks draw into even when the mode does not use them (the
// pipeline counts and ignores them, so the tracks stay the same).
ros1::BagReaderOptions withImages(ros1::BagReaderOptions options, bool images) {
  if (!images) return options;
  if (options.depth == ros1::Use::kIgnore) options.depth = ros1::Use::kIfPresent;
  if (options.color == ros1::Use::kIgnore) options.color = ros1::Use::kIfPresent;
  return options;
}

// The color stage for a bag with color images: YOLO, or off with one warning.
std::unique_ptr<Detector2D> colorDetector(const Config& config, const ros1::BagReader& reader,
                                          bool replay_2d, Mode mode) {
  if (replay_2d || mode == Mode::kLidar || !reader.hasColor()) return nullptr;
  std::string warning;
  auto detector = makeYoloDetector(config.color, &warning);
  if (!detector) std::cerr << "lvdot run: warning: " << warning << "\n";
  return detector;
}

// Each camera's color image size, for checking replayed 2D boxes.
std::vector<std::array<int, 2>> colorSizes(const SensorRig& rig) {
  std::vector<std::array<int, 2>> sizes;
  for (const CameraRig& c : rig.cameras) sizes.push_back({c.color.width, c.color.height});
  return sizes;
}

struct BagRun {
  long frames = 0;
  double read_seconds = 0.0;      // reading and decoding the bag (on the prefetch thread)
  double read_cpu_seconds = 0.0;  // that thread's CPU time (not preempted time)
  double first_stamp = 0.0, last_stamp = 0.0;
  std::string error;
};

}  // namespace

BagRunResult runBagFile(const BagRunOptions& o, const FramesCallback& on_frames,
                        const SinksFactory& make_sinks) {
  Config config = o.config;
  const Mode mode = o.mode;
  const bool replay_2d = !o.det2d.empty();
  ros1::BagReader reader(o.bag, withImages(readerOptions(config, mode, replay_2d), o.images));
  config.rig.update(reader.rig());
  // Output frames are in the world the poses were given in.
  config.pipeline.world_frame = reader.frames().world;
  for (const std::string& w : reader.warnings()) std::cerr << "lvdot run: warning: " << w << "\n";
  if (!reader.damage().empty())
    std::cerr << "lvdot run: warning: " << o.bag << ": " << reader.damage() << "\n";

  Det2dReadResult det2d;
  if (replay_2d) {
    if (reader.rig().cameras.empty())
      throw std::invalid_argument("--det2d needs a camera, but rig.cameras is empty");
    det2d = readDet2d(o.det2d, colorSizes(reader.rig()));
    for (const std::string& w : det2d.warnings) std::cerr << "lvdot run: warning: " << w << "\n";
  }
  std::optional<TracksWriter> tracks;
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    tracks.emplace(o.out + "/tracks.jsonl");
  }
  Pipeline pipeline(config, mode, colorDetector(config, reader, replay_2d, mode));
  RunSinks sinks = make_sinks ? make_sinks(config, reader) : RunSinks{};
  BagRun run;
  const auto take = [&](const std::vector<ObstacleFrame>& frames) {
    if (tracks)
      for (const ObstacleFrame& f : frames) tracks->write(f);
    if (on_frames && !frames.empty()) on_frames(frames, pipeline);
    sinks.frames(frames, pipeline.last());
    run.frames += static_cast<long>(frames.size());
  };
  const auto wall_start = std::chrono::steady_clock::now();
  Progress progress(o.progress);
  StreamSpans spans;
  Det2dReplay replay(std::move(det2d.frames));
  bool first = true;
  try {
    // The bag is read and decoded on a second thread; the topic (for error messages) and
    // progress travel with each message.
    using Item = std::pair<ros1::BagMessage, double>;
    // Its times are taken on that thread and read once the thread has ended.
    Prefetch<Item> messages(
        [&reader, &run]() -> std::optional<Item> {
          const auto start = std::chrono::steady_clock::now();
          auto m = reader.nextMessage();
          run.read_seconds +=
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          if (!m) return std::nullopt;
          return Item{std::move(*m), reader.progress()};
        },
        32, &run.read_cpu_seconds);
    while (auto item = messages.next()) {
      const SensorMessage* msg = &item->first.message;
      const std::string& topic = item->first.topic;
      const double stamp = stampOf(*msg);
      // Replayed 2D boxes join the bag's stream in stamp order.
      replay.until(stamp, [&](const Detections2D& f) { take(pipeline.process(f)); });
      spans.add(*msg);
      sinks.message(*msg, item->second);
      try {
        take(pipeline.process(*msg));
        for (const std::string& note : pipeline.takeNotes())
          std::cerr << "lvdot run: note: " << note << "\n";
      } catch (const std::invalid_argument& e) {  // e.g. an image that does not fit its camera
        throw ros1::BagError(o.bag + ": " + topic + ": " + e.what());
      } catch (const DepthFormatError& e) {
        throw ros1::BagError(o.bag + ": " + topic + ": " + e.what());
      }
      if (!std::holds_alternative<OdometryMsg>(*msg)) {  // odometry may be on another clock
        if (first) run.first_stamp = stamp;
        first = false;
        run.last_stamp = std::max(run.last_stamp, stamp);
      }
      progress.update(item->second, run.frames);
    }
  } catch (const ros1::BagError& e) {
    run.error = e.what();
  }
  replay.rest([&](const Detections2D& f) { take(pipeline.process(f)); });
  take(pipeline.flush());
  try {
    sinks.finish();
  } catch (const std::exception& e) {  // a video or results bag that could not be written
    if (run.error.empty()) run.error = e.what();
  }
  progress.finish();
  warnSkipped(reader, pipeline.counters(), std::cerr);
  warnSync(pipeline.sync(), std::cerr);
  if (run.error.empty())
    if (auto missing = missingStream(reader, mode, pipeline.counters(), spans))
      run.error = o.bag + ": " + *missing;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double span = run.last_stamp - run.first_stamp;

  nlohmann::json summary{
      {"bag", o.bag},
      {"mode", toString(mode)},
      {"topics", topicsJson(reader)},
      {"odometry_topic", reader.odometryTopic()},
      {"pose_source", ros1::toString(reader.poseSource())},  // as resolved from "auto"
      {"frames",
       {{"world", reader.frames().world},
        {"body", reader.frames().body},
        {"lidar", reader.frames().lidar}}},
      {"pipeline", toJson(pipeline.counters())},
      {"sync", toJson(pipeline.sync())},
      {"deskew",
       {{"enabled", config.lidar.deskew},
        {"scans", pipeline.deskew().scans},
        {"points", pipeline.deskew().points},
        {"fallback_points", pipeline.deskew().fallback_points}}},
      {"frames_out", run.frames},
      {"bag_seconds", span},
      {"wall_seconds", wall},
      {"read_seconds", run.read_seconds},
      {"read_cpu_seconds", run.read_cpu_seconds},
      {"threads", pipeline.threads()},
      {"realtime_factor", wall > 0 ? span / wall : 0.0},
      {"error", run.error.empty() ? nlohmann::json() : nlohmann::json(run.error)}};
  if (replay_2d)
    summary["det2d"] = {{"file", o.det2d}, {"lines", det2d.lines}, {"skipped", det2d.skipped}};
  if (!o.out.empty()) {
    writeJsonFile(o.out + "/timing.json", toJson(pipeline.timings()));
    writeJsonFile(o.out + "/summary.json", summary);
  }
  BagRunResult result;
  result.frames = run.frames;
  result.bag_seconds = span;
  result.wall_seconds = wall;
  result.read_seconds = run.read_seconds;
  result.read_cpu_seconds = run.read_cpu_seconds;
  result.threads = pipeline.threads();
  result.counters = pipeline.counters();
  result.timings = pipeline.timings();
  result.summary = std::move(summary);
  result.error = run.error;
  return result;
}

}  // namespace lvdot::cli
