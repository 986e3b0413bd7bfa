// `lvdot demo`: simulate a scenario, run the pipeline on it, write and score the tracks.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "lvdot/eval/metrics.hpp"
#include "lvdot/eval/report.hpp"
#include "lvdot/io/config_yaml.hpp"
#include "lvdot/io/run_report.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/io/truth_json.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot/sim/simulator.hpp"
#include "lvdot/viz/bev.hpp"
#include "lvdot/viz/depth_debug.hpp"
#include "scenario_run.hpp"
#include "video_writer.hpp"

namespace lvdot::cli {

namespace {

struct DemoOptions {
  std::string scenario = "office";
  std::uint64_t seed = 1;
  std::string mode = "fused";
  std::string out = "lvdot-demo";
  std::string config;
  double duration = 20.0;
  bool debug_images = false;
  bool ablation = false;
  std::string video;        // --video FILE
  std::string video_still;  // --video-still FILE
  int video_height = VideoConfig{}.height;
  SensorRates rates;
  int threads = -1;  // --threads N
};

// --video: the primary camera's depth frames (the simulator renders no color images), or
// in LiDAR mode one frame per output frame.
RunSinks demoSinks(const DemoOptions& o, const Config& config, Mode mode) {
  RunSinks sinks;
  if (o.video.empty() && !o.video_still.empty())
    throw std::invalid_argument("demo: --video-still needs --video");
  if (o.video.empty()) return sinks;
  VideoOptions v;
  v.path = o.video;
  v.frame.height = o.video_height;
  v.frame.max_depth = config.depth.max_depth;
  v.shots.images = mode != Mode::kLidar && !config.rig.cameras.empty();
  v.shots.max_pose_gap = config.pipeline.max_pose_gap;
  v.title = o.scenario + " seed " + std::to_string(o.seed) + ": ";
  v.still = o.video_still;
  v.still_stamp = sim::SimOptions{}.start_stamp + 0.5 * o.duration;
  sinks.add(makeVideoSink(v, config.rig.toRig()));
  sinks.add(std::make_unique<ProgressSink>());  // writing a video takes a while
  return sinks;
}

std::vector<Box3> structureOf(const sim::World& world) {
  std::vector<Box3> out;
  for (const auto& b : world.boxes) out.push_back(b.box);
  for (const auto& c : world.cylinders) out.push_back(c.cylinder.bounds());
  return out;
}

const TruthFrame* truthAt(const std::vector<TruthFrame>& truth, double stamp) {
  for (const TruthFrame& f : truth)
    if (std::abs(f.stamp - stamp) < 1e-6) return &f;
  return nullptr;
}

// The three modes on the same scenario and seed, as the paper's Table I compares them.
int runAblation(const DemoOptions& o) {
  Config config = o.config.empty() ? Config{} : loadConfig(o.config);
  applyThreads(o.threads, config.pipeline.threads);
  std::filesystem::create_directories(o.out);
  std::vector<std::pair<std::string, EvalResult>> rows;
  nlohmann::json report = nlohmann::json::object();
  for (const Mode mode : {Mode::kCamera, Mode::kLidar, Mode::kFused}) {
    const ScenarioRun run = runScenario(config, o.scenario, o.seed, mode, o.duration, o.rates);
    const EvalResult metrics = evaluateScored(run.truth, run.scored, EvalOptions{});
    rows.emplace_back(toString(mode), metrics);
    report[toString(mode)] = {{"metrics", toJson(metrics)}, {"timing", toJson(run.timings)}};
  }
  writeJsonFile(o.out + "/ablation.json", report);
  std::cout << "lvdot demo --ablation: scenario " << o.scenario << ", seed " << o.seed << ", "
            << o.duration << " s simulated per mode\n\n"
            << "Accuracy against whole-object truth, per mode (the paper's Table I)\n"
            << formatComparison(rows) << "\nwrote " << o.out << "/ablation.json\n";
  return 0;
}

int runDemo(const DemoOptions& o) {
  if (o.ablation) return runAblation(o);
  Config config = o.config.empty() ? Config{} : loadConfig(o.config);
  applyThreads(o.threads, config.pipeline.threads);
  const Mode mode = parseMode(o.mode);
  if (o.debug_images) config.udepth.keep_map = true;
  std::filesystem::create_directories(o.out);
  TracksWriter tracks(o.out + "/tracks.jsonl");
  RunSinks sinks = demoSinks(o, config, mode);
  const ScenarioRun run = runScenario(
      config, o.scenario, o.seed, mode, o.duration, o.rates,
      [&](const ObstacleFrame& f) { tracks.write(f); }, &sinks);
  const std::vector<TruthFrame>& truth = run.truth;
  writeTruth(o.out + "/truth.json", truth, run.meta);
  writeJsonFile(o.out + "/timing.json", toJson(run.timings));
  const EvalResult metrics = evaluateScored(truth, run.scored, EvalOptions{});
  writeJsonFile(o.out + "/metrics.json", toJson(metrics));
  const FrameSnapshot& picture = run.picture;
  const double start = run.meta.value("start_stamp", 0.0);

  BevScene scene;
  scene.bounds = run.world.room.interior();
  scene.structure = structureOf(run.world);
  scene.cloud = picture.cloud;
  if (const TruthFrame* t = truthAt(truth, picture.stamp)) scene.truth = t->objects;
  scene.obstacles = picture.obstacles;
  scene.robot = picture.body;
  scene.title = o.scenario + " seed " + std::to_string(o.seed) + ", mode " + o.mode +
                ", t = " + std::to_string(picture.stamp - start).substr(0, 4) + " s";
  writeBev(o.out + "/bev.png", scene);
  std::string debug_note;
  if (o.debug_images && !picture.depth.depth.empty()) {
    writeImage(o.out + "/depth_boxes.png",
               renderDepthBoxes(picture.depth, config.rig.toRig().cameras.front().depth,
                                config.depth.max_depth));
    writeImage(o.out + "/udepth.png", renderUDepthMap(picture.depth));
    debug_note = ", depth_boxes.png, udepth.png";
  } else if (o.debug_images) {
    debug_note = " (no depth frame in this mode: no debug images)";
  }

  const PipelineCounters& c = run.counters;
  std::cout << "lvdot demo: scenario " << o.scenario << ", seed " << o.seed << ", mode " << o.mode
            << ", " << o.duration << " s simulated\n"
            << "input: " << c.scans << " LiDAR scans (" << c.scans_processed << " processed, "
            << c.scans_no_pose << " skipped without pose), " << c.odometry << " odometry, "
            << c.non_finite_points << " non-finite points dropped; " << c.depth_frames
            << " depth frames (" << c.depth_processed << " processed, " << c.depth_no_pose
            << " skipped without pose)\n";
  if (c.boxes_frames > 0 || c.color_images > 0)
    std::cout << "color: " << c.boxes_processed << " frames of 2D boxes, " << c.persons
              << " person confirmations, " << c.splits << " boxes split\n";
  if (run.pipeline_mode == Mode::kFused)
    std::cout << "fusion: " << c.visual_fused << " visual boxes fused, " << c.visual_dropped
              << " dropped as unconfirmed, " << c.visual_kept << " kept outside LiDAR coverage; "
              << c.frames_out << " frames out (" << c.frames_extrapolated
              << " camera-rate frames carried forward)\n";
  std::cout << "\n"
            << "Per-stage timing (this machine; the detectors on " << run.threads
            << (run.threads == 1 ? " thread" : " threads") << ")\n"
            << formatTimingTable(run.timings) << "\n"
            << "Accuracy against whole-object truth (" << truth.size() << " frames)\n"
            << formatTable(metrics) << "\n"
            << "wrote " << o.out << "/{tracks.jsonl, truth.json, timing.json, metrics.json, bev.png"
            << debug_note << "}" << (o.video.empty() ? "" : " and " + o.video) << "\n";
  return 0;
}

}  // namespace

Command addDemoCommand(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  app.add_option("--scenario", o->scenario, "office, corridor, crowd, moving_robot or groups")
      ->capture_default_str();
  app.add_option("--seed", o->seed, "seed of the simulated world and sensors")
      ->capture_default_str();
  app.add_option("--mode", o->mode, "lidar, camera or fused")->capture_default_str();
  app.add_option("--out", o->out, "output folder")->capture_default_str();
  app.add_option("--config", o->config, "YAML configuration read over the defaults");
  app.add_flag("--debug-images", o->debug_images,
               "also write depth_boxes.png and udepth.png (camera modes)");
  app.add_flag("--ablation", o->ablation,
               "run camera, lidar and fused modes on the scenario and compare them");
  app.add_option("--video", o->video,
                 "also write a video (.mp4): the depth camera with the tracked boxes beside "
                 "the bird's-eye view");
  app.add_option("--video-still", o->video_still,
                 "with --video: also write its frame at half the duration as a PNG");
  app.add_option("--video-height", o->video_height, "height of the video's panels (px)")
      ->capture_default_str()
      ->check(CLI::Range(120, 1080));
  app.add_option("--duration", o->duration, "seconds to simulate")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 3600.0));
  addRateOptions(app, o->rates);
  addThreadsOption(app, o->threads);
  return [o] { return runDemo(*o); };
}

}  // namespace lvdot::cli
