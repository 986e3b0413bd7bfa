#pragma once
// How far the predicted paths land from where the objects went (docs/formats.md §6): the
// final displacement error (FDE, bird's-eye) at fixed horizons, beside the constant-
// velocity extrapolation of the same obstacles as a baseline.
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "lvdot/core/types.hpp"

namespace lvdot {

struct PredictionErrorOptions {
  std::vector<double> horizons{1.0, 2.0};  // s ahead
  double iou = 0.3;             // an obstacle is an object's while matched at this 3D IoU
  double max_stamp_gap = 0.06;  // s, output frame to truth frame (now and at the horizon)
  bool all_obstacles = false;   // score static obstacles' paths too
};

struct HorizonError {
  double t = 0.0;    // s ahead
  long samples = 0;  // matched obstacles whose object is in the truth t later
  double fde_mean = 0.0, fde_median = 0.0;  // m, the predicted path
  double cv_mean = 0.0, cv_median = 0.0;    // m, constant velocity from the same state
};

// Per horizon: for each output frame and each of its obstacles matched to an observable
// truth object, the planar distance from the path's point at the horizon (and from
// centre + velocity × horizon) to that object's centre the horizon later. Obstacles without
// a path point at the horizon are not counted.
std::vector<HorizonError> predictionError(const std::vector<TruthFrame>& truth,
                                          const std::vector<ObstacleFrame>& output,
                                          const PredictionErrorOptions& options = {});

nlohmann::json toJson(const std::vector<HorizonError>& errors);
std::string formatPredictionTable(const std::vector<HorizonError>& errors);

}  // namespace lvdot
