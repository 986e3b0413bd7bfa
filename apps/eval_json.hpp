#pragma once
// `lvdot eval`'s scoring (docs/formats.md §6): the metrics and, when the tracks carry
// predicted paths, their errors. Shared by the command line and the Python module
// (lvdot.evaluate), so both give the same metrics JSON.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lvdot/core/types.hpp"
#include "lvdot/eval/metrics.hpp"
#include "lvdot/eval/prediction_error.hpp"

namespace lvdot::cli {

struct EvalRunOptions {
  double max_gap = 0.06;       // s, truth frame to nearest output frame
  bool all_obstacles = false;  // score every obstacle, not only dynamic ones
};

struct EvalReport {
  EvalResult result;
  bool paths = false;  // some obstacle carried a predicted path
  std::vector<HorizonError> path_errors;
};

EvalReport evaluateRun(const std::vector<TruthFrame>& truth,
                       const std::vector<ObstacleFrame>& tracks, const EvalRunOptions& options);
// `lvdot eval --json`: the metrics, with "prediction" when the tracks had paths.
nlohmann::json toJson(const EvalReport& report);

}  // namespace lvdot::cli
