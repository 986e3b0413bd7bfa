// `lvdot eval`: score tracks.jsonl against truth.json (docs/formats.md §6).
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "lvdot/eval/metrics.hpp"
#include "lvdot/eval/prediction_error.hpp"
#include "lvdot/eval/report.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/io/truth_json.hpp"

namespace lvdot::cli {

namespace {

struct EvalArgs {
  std::string truth, tracks;
  bool json = false;
  bool all_obstacles = false;
  double max_gap = 0.06;
};

int runEval(const EvalArgs& a) {
  const Truth truth = readTruth(a.truth);
  ReadReport report;
  const std::vector<ObstacleFrame> tracks = readTracks(a.tracks, &report);
  for (const std::string& m : report.messages) std::cerr << "lvdot eval: skipped " << m << "\n";
  if (report.skipped > 0)
    std::cerr << "lvdot eval: skipped " << report.skipped << " malformed line(s) of "
              << report.lines << " in " << a.tracks << "\n";
  EvalOptions options;
  options.max_stamp_gap = a.max_gap;
  options.all_obstacles = a.all_obstacles;
  const EvalResult result = evaluate(truth.frames, tracks, options);
  const bool paths = std::any_of(tracks.begin(), tracks.end(), [](const ObstacleFrame& f) {
    return std::any_of(f.obstacles.begin(), f.obstacles.end(),
                       [](const Obstacle& o) { return !o.prediction.empty(); });
  });
  PredictionErrorOptions path_options;
  path_options.max_stamp_gap = a.max_gap;
  path_options.all_obstacles = a.all_obstacles;
  const auto path_errors =
      paths ? predictionError(truth.frames, tracks, path_options) : std::vector<HorizonError>{};
  if (a.json) {
    nlohmann::json j = toJson(result);
    if (paths) j["prediction"] = toJson(path_errors);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << formatTable(result);
    if (paths) std::cout << formatPredictionTable(path_errors);
  }
  return 0;
}

}  // namespace

Command addEvalCommand(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  app.add_option("--truth", a->truth, "truth.json (docs/formats.md §5)")->required();
  app.add_option("--tracks", a->tracks, "tracks.jsonl (docs/formats.md §4)")->required();
  app.add_flag("--json", a->json, "print the metrics as JSON");
  app.add_flag("--all-obstacles", a->all_obstacles,
               "score every obstacle, not only dynamic ones (another detector's boxes)");
  app.add_option("--max-gap", a->max_gap, "s, truth frame to nearest output frame")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return [a] { return runEval(*a); };
}

}  // namespace lvdot::cli
