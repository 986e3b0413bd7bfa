#include "lvdot/eval/hota.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>

#include "lvdot/core/assignment.hpp"
#include "lvdot/core/box.hpp"
#include "lvdot/eval/matching.hpp"

namespace lvdot {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// IoU at which a prediction belongs to a hidden truth object (TrackEval's MOTChallenge
// preprocessing uses 0.5 for its distractors).
constexpr double kHiddenIou = 0.5;
// TrackEval tests similarity >= alpha - machine epsilon: an IoU that is alpha up to the
// last bit still counts.
constexpr double kAlphaSlack = std::numeric_limits<double>::epsilon();

double safeRatio(double num, double den) {
  return num / std::max(1.0, den);
}

// Truth and prediction ids as dense indices, per frame.
struct IndexedFrame {
  std::vector<int> truth, prediction;
  const Eigen::MatrixXd* similarity = nullptr;
};

// Everything about (truth id, prediction id) pairs is kept sparse: over a long run there
// are thousands of prediction ids but few pairs that ever overlap.
using PairKey = std::uint64_t;
PairKey pairKey(int truth, int prediction) {
  return (static_cast<std::uint64_t>(truth) << 32) | static_cast<std::uint32_t>(prediction);
}

struct Sequence {
  std::vector<IndexedFrame> frames;
  std::vector<double> truth_dets, prediction_dets;  // frames in which each id appears
};

int denseIndex(std::map<int, int>& index, std::vector<double>& counts, int id) {
  const auto [it, inserted] = index.try_emplace(id, static_cast<int>(counts.size()));
  if (inserted) counts.push_back(0.0);
  counts[it->second] += 1.0;
  return it->second;
}

Sequence indexFrames(const std::vector<HotaFrame>& frames) {
  Sequence s;
  std::map<int, int> truth_index, prediction_index;
  for (const HotaFrame& f : frames) {
    IndexedFrame g;
    g.similarity = &f.similarity;
    for (int id : f.truth_ids) g.truth.push_back(denseIndex(truth_index, s.truth_dets, id));
    for (int id : f.prediction_ids)
      g.prediction.push_back(denseIndex(prediction_index, s.prediction_dets, id));
    s.frames.push_back(std::move(g));
  }
  return s;
}

// TrackEval's global alignment score: how well two ids agree over the whole sequence,
// from every potential match (not only the chosen ones), each normalised like a Jaccard
// index within its frame so that one box overlapping many does not count many times.
std::unordered_map<PairKey, double> globalAlignment(const Sequence& s) {
  std::unordered_map<PairKey, double> potential;
  for (const IndexedFrame& f : s.frames) {
    const Eigen::MatrixXd& sim = *f.similarity;
    // No truth or no prediction: nothing to align, and Eigen's row sums of an empty matrix
    // offset its null data pointer (UBSan under clang).
    if (sim.size() == 0) continue;
    const Eigen::VectorXd rows = sim.rowwise().sum(), cols = sim.colwise().sum().transpose();
    for (Eigen::Index i = 0; i < sim.rows(); ++i) {
      for (Eigen::Index j = 0; j < sim.cols(); ++j) {
        if (sim(i, j) <= 0.0) continue;
        potential[pairKey(f.truth[i], f.prediction[j])] +=
            sim(i, j) / (rows(i) + cols(j) - sim(i, j));
      }
    }
  }
  for (auto& [key, value] : potential) {
    const double truth = s.truth_dets[key >> 32], pred = s.prediction_dets[key & 0xffffffffu];
    value /= truth + pred - value;
  }
  return potential;
}

// The frame's one-to-one matching that maximises similarity x alignment, as TrackEval's
// Hungarian step (all pairs allowed; those of zero similarity fail every alpha later).
std::vector<std::pair<int, int>> matchHotaFrame(const IndexedFrame& f,
                                                const std::unordered_map<PairKey, double>& align) {
  const Eigen::MatrixXd& sim = *f.similarity;
  Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(sim.rows(), sim.cols());
  for (Eigen::Index i = 0; i < sim.rows(); ++i) {
    for (Eigen::Index j = 0; j < sim.cols(); ++j) {
      if (sim(i, j) <= 0.0) continue;
      cost(i, j) = -sim(i, j) * align.at(pairKey(f.truth[i], f.prediction[j]));
    }
  }
  return solveAssignment(cost, std::numeric_limits<double>::infinity());
}

// Means over the alphas of the per-alpha scores.
void summarize(HotaResult& r) {
  long dets = 0;
  for (const HotaAlpha& a : r.alphas) dets += a.tp + a.fn + a.fp;
  if (dets == 0) {
    r.hota = r.deta = r.assa = kNaN;
    return;
  }
  double hota = 0.0, deta = 0.0, assa = 0.0;
  for (const HotaAlpha& a : r.alphas) {
    hota += a.hota();
    deta += a.deta();
    assa += a.assa();
  }
  const double n = static_cast<double>(r.alphas.size());
  r.hota = hota / n;
  r.deta = deta / n;
  r.assa = assa / n;
}

}  // namespace

double HotaAlpha::deta() const {
  return safeRatio(static_cast<double>(tp), static_cast<double>(tp + fn + fp));
}

double HotaAlpha::assa() const {
  return safeRatio(association_sum, static_cast<double>(tp));
}

double HotaAlpha::hota() const {
  return std::sqrt(deta() * assa());
}

std::vector<double> hotaAlphas() {
  std::vector<double> alphas;
  for (int k = 1; k <= 19; ++k) alphas.push_back(k / 20.0);
  return alphas;
}

HotaFrame hotaFrame(const std::vector<Obstacle>& predictions,
                    const std::vector<TruthObject>& truth) {
  std::vector<bool> removed(predictions.size(), false);
  const bool any_hidden =
      std::any_of(truth.begin(), truth.end(), [](const TruthObject& o) { return !o.observable; });
  if (any_hidden) {
    for (const auto& [p, t] : matchFrame(predictions, truth, kHiddenIou).pairs)
      if (!truth[t].observable) removed[p] = true;
  }
  HotaFrame f;
  std::vector<const Box3*> truth_boxes, prediction_boxes;
  for (const TruthObject& o : truth) {
    if (!o.observable) continue;
    f.truth_ids.push_back(o.id);
    truth_boxes.push_back(&o.box);
  }
  for (std::size_t p = 0; p < predictions.size(); ++p) {
    if (removed[p]) continue;
    f.prediction_ids.push_back(predictions[p].id);
    prediction_boxes.push_back(&predictions[p].box);
  }
  f.similarity.resize(static_cast<Eigen::Index>(truth_boxes.size()),
                      static_cast<Eigen::Index>(prediction_boxes.size()));
  for (std::size_t i = 0; i < truth_boxes.size(); ++i) {
    for (std::size_t j = 0; j < prediction_boxes.size(); ++j) {
      const double v = iou(*truth_boxes[i], *prediction_boxes[j]);
      f.similarity(i, j) = v > 0.0 ? v : 0.0;  // NaN boxes overlap nothing
    }
  }
  return f;
}

HotaResult computeHota(const std::vector<HotaFrame>& frames) {
  HotaResult r;
  for (double alpha : hotaAlphas()) r.alphas.push_back(HotaAlpha{alpha});
  const std::size_t n = r.alphas.size();
  const Sequence s = indexFrames(frames);
  const std::unordered_map<PairKey, double> align = globalAlignment(s);
  // TPA per pair and alpha; ordered, so that A(c) is summed in the same order everywhere.
  std::map<PairKey, std::vector<long>> matches;
  for (const IndexedFrame& f : s.frames) {
    std::vector<long> tp(n, 0);
    if (!f.truth.empty() && !f.prediction.empty()) {
      for (const auto& [i, j] : matchHotaFrame(f, align)) {
        const double sim = (*f.similarity)(i, j);
        std::vector<long>& counts = matches[pairKey(f.truth[i], f.prediction[j])];
        counts.resize(n, 0);
        for (std::size_t a = 0; a < n; ++a) {
          if (sim < r.alphas[a].alpha - kAlphaSlack) continue;
          ++tp[a];
          ++counts[a];
        }
      }
    }
    for (std::size_t a = 0; a < n; ++a) {
      r.alphas[a].tp += tp[a];
      r.alphas[a].fn += static_cast<long>(f.truth.size()) - tp[a];
      r.alphas[a].fp += static_cast<long>(f.prediction.size()) - tp[a];
    }
  }
  // A(c) is the same for every TP of a pair: add it once per TP.
  for (const auto& [key, counts] : matches) {
    const double truth = s.truth_dets[key >> 32], pred = s.prediction_dets[key & 0xffffffffu];
    for (std::size_t a = 0; a < n; ++a) {
      const double tpa = static_cast<double>(counts[a]);
      if (tpa > 0.0) r.alphas[a].association_sum += tpa * tpa / (truth + pred - tpa);
    }
  }
  summarize(r);
  return r;
}

HotaResult combineHota(const std::vector<const HotaResult*>& runs) {
  HotaResult out;
  for (double alpha : hotaAlphas()) out.alphas.push_back(HotaAlpha{alpha});
  for (HotaAlpha& sum : out.alphas) {
    for (const HotaResult* run : runs) {
      const HotaAlpha* a = findAlpha(*run, sum.alpha);
      if (a == nullptr) continue;  // e.g. a default EvalResult: nothing scored
      sum.tp += a->tp;
      sum.fn += a->fn;
      sum.fp += a->fp;
      sum.association_sum += a->association_sum;
    }
  }
  summarize(out);
  return out;
}

const HotaAlpha* findAlpha(const HotaResult& result, double alpha) {
  for (const HotaAlpha& a : result.alphas)
    if (std::abs(a.alpha - alpha) < 1e-9) return &a;
  return nullptr;
}

}  // namespace lvdot
