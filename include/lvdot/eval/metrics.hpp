#pragma once
// Detection and tracking metrics of docs/formats.md §6 (the LV-DOT paper's Table I, Fig. 6),
// with CLEAR-MOT's fragmentations and MT / PT / ML (track_quality.hpp) and HOTA (hota.hpp)
// beside MOTA so that association shows on its own.
//
// Per truth frame the output frame with the nearest stamp within `max_stamp_gap` is used,
// literally: one output frame may serve several truth frames when truth is denser than
// output. Only output obstacles with dynamic == true take part, unless
// EvalOptions::all_obstacles.
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "lvdot/core/types.hpp"
#include "lvdot/eval/hota.hpp"
#include "lvdot/eval/track_quality.hpp"

namespace lvdot {

struct EvalOptions {
  double max_stamp_gap = 0.06;                    // s, truth frame to nearest output frame
  std::vector<double> thresholds{0.3, 0.5, 0.7};  // IoU thresholds of the main table
  std::vector<double> curve = defaultCurve();     // IoU thresholds of the F1 curve
  double mot_iou = 0.3;                           // IoU threshold of MOTA and ID switches
  // Score every output obstacle, not only the dynamic ones: for another detector's boxes
  // (`lvdot run --det3d`), whose dynamic flag says nothing about the truth's objects.
  bool all_obstacles = false;

  static std::vector<double> defaultCurve();  // 0.05, 0.10, ..., 0.95
};

struct ThresholdResult {
  double iou = 0.0;
  long tp = 0, fp = 0, fn = 0;
  double precision = 0.0;       // TP / (TP + FP), 0 when undefined
  double recall = 0.0;          // TP / (TP + FN), 0 when undefined
  double f1 = 0.0;              // 0 when undefined
  double position_error = 0.0;  // mean centre distance of the TPs, m; NaN without TPs
};

struct EvalResult {
  std::vector<ThresholdResult> main;   // one per EvalOptions::thresholds
  std::vector<ThresholdResult> curve;  // one per EvalOptions::curve
  double mot_iou = 0.3;
  double mota = 0.0;  // 1 - (FN + FP + IDSW) / GT at mot_iou; NaN when GT == 0
  long id_switches = 0;
  TrackQuality tracks;  // fragmentations, MT / PT / ML at mot_iou
  HotaResult hota;      // independent of mot_iou
  long gt_objects = 0;  // observable truth objects summed over frames
  long frames = 0;      // truth frames
  long frames_without_output = 0;
};

// What the metrics read of one output frame: its stamp and the obstacles that are scored
// (the dynamic ones, or all of them with EvalOptions::all_obstacles), id and box only. A
// long run keeps these rather than whole frames (paths, covariances, static obstacles) to
// be scored at its end: a few hundred bytes a frame instead of kilobytes.
struct ScoredObstacle {
  int id = 0;
  Box3 box;
};

struct ScoredFrame {
  double stamp = 0.0;
  std::vector<ScoredObstacle> obstacles;
};

ScoredFrame scoredFrame(const ObstacleFrame& frame, bool all_obstacles = false);

// An identity switch is counted when a truth object (by id) is a true positive of a
// different prediction id than at its previous true-positive match. Matches on a
// non-observable object neither count nor change the remembered id.
EvalResult evaluate(const std::vector<TruthFrame>& truth, const std::vector<ObstacleFrame>& output,
                    const EvalOptions& options = {});

// The same on output frames already reduced by scoredFrame (with options.all_obstacles;
// it is not applied again): the same result, bit for bit.
EvalResult evaluateScored(const std::vector<TruthFrame>& truth,
                          const std::vector<ScoredFrame>& output, const EvalOptions& options = {});

// Several runs scored as one (counts summed, rates recomputed): for results over seeds or
// scenarios. The runs must share their thresholds. Their truth tracks and prediction ids
// stay apart (a run's id 3 is not another run's id 3); HOTA is combined as TrackEval
// combines sequences.
EvalResult combine(const std::vector<EvalResult>& runs);

// The result at IoU threshold `iou` from `main` (or `curve`), or nullptr.
const ThresholdResult* findThreshold(const EvalResult& result, double iou);

// Stable field names: {"thresholds": [{"iou", "precision", "recall", "f1",
// "position_error", "tp", "fp", "fn"}], "curve": [...], "mot_iou", "mota", "id_switches",
// "gt_objects", "frames", "frames_without_output", "fragmentations", "mostly_tracked",
// "partially_tracked", "mostly_lost", "truth_tracks", "hota", "deta", "assa",
// "hota_alphas": [{"alpha", "hota", "deta", "assa", "tp", "fn", "fp"}]}. NaN is written
// as null.
nlohmann::json toJson(const EvalResult& result);

}  // namespace lvdot
