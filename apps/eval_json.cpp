#include "eval_json.hpp"

#include <algorithm>

namespace lvdot::cli {

EvalReport evaluateRun(const std::vector<TruthFrame>& truth,
                       const std::vector<ObstacleFrame>& tracks, const EvalRunOptions& options) {
  EvalReport report;
  EvalOptions eval;
  eval.max_stamp_gap = options.max_gap;
  eval.all_obstacles = options.all_obstacles;
  report.result = evaluate(truth, tracks, eval);
  report.paths = std::any_of(tracks.begin(), tracks.end(), [](const ObstacleFrame& f) {
    return std::any_of(f.obstacles.begin(), f.obstacles.end(),
                       [](const Obstacle& o) { return !o.prediction.empty(); });
  });
  if (report.paths) {
    PredictionErrorOptions path_options;
    path_options.max_stamp_gap = options.max_gap;
    path_options.all_obstacles = options.all_obstacles;
    report.path_errors = predictionError(truth, tracks, path_options);
  }
  return report;
}

nlohmann::json toJson(const EvalReport& report) {
  nlohmann::json j = toJson(report.result);
  if (report.paths) j["prediction"] = toJson(report.path_errors);
  return j;
}

}  // namespace lvdot::cli
