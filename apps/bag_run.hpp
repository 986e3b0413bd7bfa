#pragma once
// `lvdot run --bag`: the pipeline over every message of a bag, and what it wrote. Shared by
// the command line and the Python module (lvdot.run_bag, lvdot.batch), so both give the
// same tracks.jsonl and summary.json for the same bag.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lvdot/config.hpp"
#include "lvdot/pipeline/mode.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot_ros/bag_reader.hpp"
#include "run_sinks.hpp"

namespace lvdot::cli {

struct BagRunOptions {
  std::string bag;           // ROS1 bag, MCAP, rosbag2 .db3 or folder
  Config config;             // with --static already applied
  Mode mode = Mode::kFused;  //
  std::string det2d;         // replayed 2D boxes (det2d.jsonl); "" = none
  std::string out;           // folder of tracks.jsonl, timing.json, summary.json; "" = none
  bool images = false;       // read the camera images even when the mode does not use them
  bool progress = true;      // the terminal's progress bar (silent when not a terminal)
};

struct BagRunResult {
  long frames = 0;
  double bag_seconds = 0.0, wall_seconds = 0.0;
  double read_seconds = 0.0, read_cpu_seconds = 0.0;
  int threads = 1;  // the detectors' (Pipeline::threads)
  PipelineCounters counters;
  StageTimings timings;
  nlohmann::json summary;  // summary.json
  std::string error;       // the bag's error (tracks up to it were written); "" = none
};

// The frames just out of the pipeline (the pipeline for its newest tick).
using FramesCallback = std::function<void(const std::vector<ObstacleFrame>&, const Pipeline&)>;
// The sinks of a run (video, results bag), made once the bag is open.
using SinksFactory = std::function<RunSinks(const Config&, const ros1::BagReader&)>;

// Runs the bag. An error inside the bag ends the run with `error` set; a bag, det2d file or
// output folder that cannot be opened throws (ros1::BagError, std::runtime_error,
// std::invalid_argument), naming it.
BagRunResult runBagFile(const BagRunOptions& options, const FramesCallback& on_frames = {},
                        const SinksFactory& make_sinks = {});

}  // namespace lvdot::cli
