#pragma once
// HOTA (Luiten et al. 2020, "HOTA: A Higher Order Metric for Evaluating Multi-Object
// Tracking"), computed as TrackEval's hota.py does, with the 3D box IoU as similarity.
//
// Per localisation threshold alpha (0.05, 0.10, ..., 0.95):
//   DetA = TP / (TP + FN + FP)
//   AssA = (1 / TP) * sum over TPs c of A(c), A(c) = TPA / (TPA + FNA + FPA) of the pair
//          (truth id, prediction id) of c over the whole sequence
//   HOTA = sqrt(DetA * AssA)
// and HOTA, DetA, AssA are the means over the 19 alphas. It does not depend on mot_iou.
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "lvdot/core/types.hpp"

namespace lvdot {

// The sums at one alpha; enough to combine runs exactly.
struct HotaAlpha {
  double alpha = 0.0;
  long tp = 0, fn = 0, fp = 0;
  double association_sum = 0.0;  // sum over the TPs of A(c)

  // TrackEval's guards: 0 instead of 0 / 0.
  double deta() const;
  double assa() const;
  double hota() const;
};

struct HotaResult {
  std::vector<HotaAlpha> alphas;  // one per hotaAlphas()
  // Means over the alphas; NaN when there was nothing to score (no truth, no prediction).
  double hota = std::numeric_limits<double>::quiet_NaN();
  double deta = std::numeric_limits<double>::quiet_NaN();
  double assa = std::numeric_limits<double>::quiet_NaN();
};

// 0.05, 0.10, ..., 0.95 as exact decimals.
std::vector<double> hotaAlphas();

// One truth frame as HOTA sees it: observable truth objects (rows) and the predictions
// (columns) that are not on a hidden object, with their IoUs.
struct HotaFrame {
  std::vector<int> truth_ids, prediction_ids;
  Eigen::MatrixXd similarity;  // truth x prediction IoU, 0 where undefined
};

// Hidden truth objects are set aside as TrackEval sets aside MOTChallenge's distractors:
// a prediction matched to one at IoU >= 0.5 (one-to-one, among all truth objects) is
// removed with it, so it is neither a TP nor an FP; other predictions stay.
HotaFrame hotaFrame(const std::vector<Obstacle>& predictions,
                    const std::vector<TruthObject>& truth);

// HOTA of one sequence of frames in time order.
HotaResult computeHota(const std::vector<HotaFrame>& frames);

// Several sequences as one, as TrackEval combines them: TP / FN / FP and the sums of
// A(c) added per alpha, then the scores recomputed. Ids of different runs never mix.
HotaResult combineHota(const std::vector<const HotaResult*>& runs);

// The sums at `alpha`, or nullptr.
const HotaAlpha* findAlpha(const HotaResult& result, double alpha);

}  // namespace lvdot
