#include "lvdot/eval/metrics.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "lvdot/eval/matching.hpp"

namespace lvdot {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ratio(double num, double den) {
  return den > 0.0 ? num / den : 0.0;
}

// Sums of one threshold over all frames.
struct Tally {
  long tp = 0, fp = 0, fn = 0;
  double distance_sum = 0.0;

  void add(const FrameMatch& m) {
    tp += m.tp;
    fp += m.fp;
    fn += m.fn;
    distance_sum += m.distance_sum;
  }
  ThresholdResult result(double iou) const {
    ThresholdResult r;
    r.iou = iou;
    r.tp = tp;
    r.fp = fp;
    r.fn = fn;
    r.precision = ratio(tp, tp + fp);
    r.recall = ratio(tp, tp + fn);
    r.f1 = ratio(2.0 * r.precision * r.recall, r.precision + r.recall);
    r.position_error = tp > 0 ? distance_sum / static_cast<double>(tp) : kNaN;
    return r;
  }
};

long countObservable(const TruthFrame& frame) {
  long n = 0;
  for (const TruthObject& o : frame.objects) n += o.observable ? 1 : 0;
  return n;
}

// The predictions of a scored frame as the matching takes them (id and box; the rest is
// not read).
std::vector<Obstacle> predictionsOf(const ScoredFrame* frame) {
  std::vector<Obstacle> out;
  if (frame == nullptr) return out;
  out.reserve(frame->obstacles.size());
  for (const ScoredObstacle& o : frame->obstacles) {
    Obstacle p;
    p.id = o.id;
    p.box = o.box;
    out.push_back(std::move(p));
  }
  return out;
}

// Identity switches of the true positives of one frame; `last` maps truth id to the
// prediction id of its previous true positive.
long countSwitches(const FrameMatch& m, const std::vector<Obstacle>& predictions,
                   const std::vector<TruthObject>& truth, std::map<int, int>& last) {
  long switches = 0;
  for (const auto& [p, t] : m.pairs) {
    if (!truth[t].observable) continue;
    const auto [it, inserted] = last.try_emplace(truth[t].id, predictions[p].id);
    if (!inserted && it->second != predictions[p].id) {
      ++switches;
      it->second = predictions[p].id;
    }
  }
  return switches;
}

// Truth id -> prediction id of one frame's true positives.
std::map<int, int> truePositiveIds(const FrameMatch& m, const std::vector<Obstacle>& predictions,
                                   const std::vector<TruthObject>& truth) {
  std::map<int, int> ids;
  for (const auto& [p, t] : m.pairs)
    if (truth[t].observable) ids[truth[t].id] = predictions[p].id;
  return ids;
}

nlohmann::json numberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nullptr;
}

nlohmann::json alphaJson(const HotaAlpha& a) {
  return nlohmann::json{{"alpha", a.alpha}, {"hota", a.hota()}, {"deta", a.deta()},
                        {"assa", a.assa()}, {"tp", a.tp},       {"fn", a.fn},
                        {"fp", a.fp}};
}

nlohmann::json thresholdJson(const ThresholdResult& r) {
  return nlohmann::json{{"iou", r.iou},
                        {"precision", r.precision},
                        {"recall", r.recall},
                        {"f1", r.f1},
                        {"position_error", numberOrNull(r.position_error)},
                        {"tp", r.tp},
                        {"fp", r.fp},
                        {"fn", r.fn}};
}

}  // namespace

std::vector<double> EvalOptions::defaultCurve() {
  std::vector<double> taus;
  for (int k = 1; k <= 19; ++k) taus.push_back(k / 20.0);  // exact decimals, no drift
  return taus;
}

ScoredFrame scoredFrame(const ObstacleFrame& frame, bool all_obstacles) {
  ScoredFrame out;
  out.stamp = frame.stamp;
  for (const Obstacle& o : frame.obstacles)
    if (all_obstacles || o.dynamic) out.obstacles.push_back({o.id, o.box});
  return out;
}

EvalResult evaluate(const std::vector<TruthFrame>& truth, const std::vector<ObstacleFrame>& output,
                    const EvalOptions& options) {
  std::vector<ScoredFrame> scored;
  scored.reserve(output.size());
  for (const ObstacleFrame& f : output) scored.push_back(scoredFrame(f, options.all_obstacles));
  return evaluateScored(truth, scored, options);
}

EvalResult evaluateScored(const std::vector<TruthFrame>& truth,
                          const std::vector<ScoredFrame>& output, const EvalOptions& options) {
  EvalResult result;
  result.mot_iou = options.mot_iou;
  std::vector<Tally> main(options.thresholds.size()), curve(options.curve.size());
  Tally mot;
  std::map<int, int> last_match;      // truth id -> prediction id of its last true positive
  std::map<int, int> previous_match;  // the same for the previous truth frame's alone
  TrackQualityCounter quality;
  std::vector<HotaFrame> hota_frames;
  hota_frames.reserve(truth.size());
  std::vector<double> stamps;
  stamps.reserve(output.size());
  for (const ScoredFrame& f : output) stamps.push_back(f.stamp);
  const StampIndex index(stamps);
  for (const TruthFrame& frame : truth) {
    ++result.frames;
    result.gt_objects += countObservable(frame);
    const int k = index.nearest(frame.stamp, options.max_stamp_gap);
    if (k < 0) ++result.frames_without_output;
    // Without an output frame the prediction list is empty: every observable object is a
    // miss and nothing else counts.
    const std::vector<Obstacle> predictions = predictionsOf(k < 0 ? nullptr : &output[k]);
    for (std::size_t i = 0; i < main.size(); ++i)
      main[i].add(matchFrame(predictions, frame.objects, options.thresholds[i]));
    for (std::size_t i = 0; i < curve.size(); ++i)
      curve[i].add(matchFrame(predictions, frame.objects, options.curve[i]));
    const FrameMatch m =
        matchFrameKeeping(predictions, frame.objects, options.mot_iou, previous_match);
    mot.add(m);
    result.id_switches += countSwitches(m, predictions, frame.objects, last_match);
    previous_match = truePositiveIds(m, predictions, frame.objects);
    quality.addFrame(m, frame.objects);
    hota_frames.push_back(hotaFrame(predictions, frame.objects));
  }
  result.tracks = quality.result();
  result.hota = computeHota(hota_frames);
  for (std::size_t i = 0; i < main.size(); ++i)
    result.main.push_back(main[i].result(options.thresholds[i]));
  for (std::size_t i = 0; i < curve.size(); ++i)
    result.curve.push_back(curve[i].result(options.curve[i]));
  result.mota = result.gt_objects > 0
                    ? 1.0 - static_cast<double>(mot.fn + mot.fp + result.id_switches) /
                                static_cast<double>(result.gt_objects)
                    : kNaN;
  return result;
}

namespace {

ThresholdResult sumThresholds(const std::vector<const ThresholdResult*>& parts) {
  ThresholdResult r;
  double distance = 0.0;
  for (const ThresholdResult* p : parts) {
    r.iou = p->iou;
    r.tp += p->tp;
    r.fp += p->fp;
    r.fn += p->fn;
    if (p->tp > 0) distance += p->position_error * static_cast<double>(p->tp);
  }
  const auto ratio = [](long a, long b) { return b > 0 ? double(a) / double(b) : 0.0; };
  r.precision = ratio(r.tp, r.tp + r.fp);
  r.recall = ratio(r.tp, r.tp + r.fn);
  r.f1 = r.precision + r.recall > 0 ? 2 * r.precision * r.recall / (r.precision + r.recall) : 0;
  r.position_error = r.tp > 0 ? distance / static_cast<double>(r.tp) : kNaN;
  return r;
}

std::vector<ThresholdResult> sumLists(const std::vector<EvalResult>& runs,
                                      std::vector<ThresholdResult> EvalResult::*list) {
  std::vector<ThresholdResult> out;
  if (runs.empty()) return out;
  for (std::size_t i = 0; i < (runs.front().*list).size(); ++i) {
    std::vector<const ThresholdResult*> parts;
    for (const EvalResult& r : runs)
      if (i < (r.*list).size()) parts.push_back(&(r.*list)[i]);
    out.push_back(sumThresholds(parts));
  }
  return out;
}

}  // namespace

EvalResult combine(const std::vector<EvalResult>& runs) {
  EvalResult out;
  if (runs.empty()) return out;
  out.mot_iou = runs.front().mot_iou;
  out.main = sumLists(runs, &EvalResult::main);
  out.curve = sumLists(runs, &EvalResult::curve);
  long errors = 0;
  std::vector<const HotaResult*> hota;
  for (const EvalResult& r : runs) {
    out.id_switches += r.id_switches;
    out.tracks = out.tracks + r.tracks;
    hota.push_back(&r.hota);
    out.gt_objects += r.gt_objects;
    out.frames += r.frames;
    out.frames_without_output += r.frames_without_output;
    if (const ThresholdResult* t = findThreshold(r, r.mot_iou)) errors += t->fn + t->fp;
  }
  out.mota = out.gt_objects > 0 ? 1.0 - static_cast<double>(errors + out.id_switches) /
                                            static_cast<double>(out.gt_objects)
                                : kNaN;
  out.hota = combineHota(hota);
  return out;
}

const ThresholdResult* findThreshold(const EvalResult& result, double iou) {
  for (const auto* list : {&result.main, &result.curve})
    for (const ThresholdResult& r : *list)
      if (std::abs(r.iou - iou) < 1e-9) return &r;
  return nullptr;
}

nlohmann::json toJson(const EvalResult& result) {
  nlohmann::json main = nlohmann::json::array(), curve = nlohmann::json::array(),
                 alphas = nlohmann::json::array();
  for (const ThresholdResult& r : result.main) main.push_back(thresholdJson(r));
  for (const ThresholdResult& r : result.curve) curve.push_back(thresholdJson(r));
  for (const HotaAlpha& a : result.hota.alphas) alphas.push_back(alphaJson(a));
  const TrackQuality& q = result.tracks;
  return nlohmann::json{{"thresholds", main},
                        {"curve", curve},
                        {"mot_iou", result.mot_iou},
                        {"mota", numberOrNull(result.mota)},
                        {"id_switches", result.id_switches},
                        {"gt_objects", result.gt_objects},
                        {"frames", result.frames},
                        {"frames_without_output", result.frames_without_output},
                        {"fragmentations", q.fragmentations},
                        {"mostly_tracked", q.mostly_tracked},
                        {"partially_tracked", q.partially_tracked},
                        {"mostly_lost", q.mostly_lost},
                        {"truth_tracks", q.truth_tracks},
                        {"hota", numberOrNull(result.hota.hota)},
                        {"deta", numberOrNull(result.hota.deta)},
                        {"assa", numberOrNull(result.hota.assa)},
                        {"hota_alphas", alphas}};
}

}  // namespace lvdot
