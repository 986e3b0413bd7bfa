#include "lvdot/eval/prediction_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "lvdot/eval/matching.hpp"

namespace lvdot {

namespace {

// Truth frames by stamp, for "where is object k at time s".
class TruthIndex {
 public:
  explicit TruthIndex(const std::vector<TruthFrame>& truth) : truth_(truth) {
    for (std::size_t i = 0; i < truth.size(); ++i) sorted_.emplace_back(truth[i].stamp, i);
    std::stable_sort(sorted_.begin(), sorted_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  const TruthFrame* nearest(double stamp, double max_gap) const {
    auto it =
        std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(stamp, std::size_t{0}),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
    const TruthFrame* best = nullptr;
    double gap = max_gap + 1e-6;
    for (auto c : {it, it == sorted_.begin() ? it : std::prev(it)}) {
      if (c == sorted_.end()) continue;
      const double d = std::abs(c->first - stamp);
      if (d <= gap) {
        gap = d;
        best = &truth_[c->second];
      }
    }
    return best;
  }

 private:
  const std::vector<TruthFrame>& truth_;
  std::vector<std::pair<double, std::size_t>> sorted_;
};

const PathPoint* pointAt(const Obstacle& o, double t) {
  for (const PathPoint& p : o.prediction)
    if (std::abs(p.t - t) < 1e-6) return &p;
  return nullptr;
}

const TruthObject* objectOf(const TruthFrame* frame, int id) {
  if (!frame) return nullptr;
  for (const TruthObject& o : frame->objects)
    if (o.id == id) return &o;
  return nullptr;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

std::vector<HorizonError> predictionError(const std::vector<TruthFrame>& truth,
                                          const std::vector<ObstacleFrame>& output,
                                          const PredictionErrorOptions& options) {
  const TruthIndex index(truth);
  std::vector<std::vector<double>> fde(options.horizons.size()), cv(options.horizons.size());
  for (const ObstacleFrame& frame : output) {
    const TruthFrame* now = index.nearest(frame.stamp, options.max_stamp_gap);
    if (!now) continue;
    std::vector<Obstacle> scored;
    for (const Obstacle& o : frame.obstacles)
      if (options.all_obstacles || o.dynamic) scored.push_back(o);
    const FrameMatch match = matchFrame(scored, now->objects, options.iou);
    for (const auto& [i, j] : match.pairs) {
      const Obstacle& o = scored[static_cast<std::size_t>(i)];
      const TruthObject& object = now->objects[static_cast<std::size_t>(j)];
      if (!object.observable) continue;
      for (std::size_t h = 0; h < options.horizons.size(); ++h) {
        const double t = options.horizons[h];
        const PathPoint* p = pointAt(o, t);
        const TruthObject* later =
            objectOf(index.nearest(frame.stamp + t, options.max_stamp_gap), object.id);
        if (!p || !later) continue;
        const Eigen::Vector2d there = later->box.center.head<2>();
        fde[h].push_back((p->center.head<2>() - there).norm());
        cv[h].push_back((o.box.center.head<2>() + o.velocity.head<2>() * t - there).norm());
      }
    }
  }
  std::vector<HorizonError> out;
  for (std::size_t h = 0; h < options.horizons.size(); ++h) {
    HorizonError e;
    e.t = options.horizons[h];
    e.samples = static_cast<long>(fde[h].size());
    e.fde_mean = mean(fde[h]);
    e.fde_median = median(fde[h]);
    e.cv_mean = mean(cv[h]);
    e.cv_median = median(cv[h]);
    out.push_back(e);
  }
  return out;
}

nlohmann::json toJson(const std::vector<HorizonError>& errors) {
  nlohmann::json out = nlohmann::json::array();
  for (const HorizonError& e : errors)
    out.push_back({{"t", e.t},
                   {"samples", e.samples},
                   {"fde_mean", e.fde_mean},
                   {"fde_median", e.fde_median},
                   {"cv_mean", e.cv_mean},
                   {"cv_median", e.cv_median}});
  return out;
}

std::string formatPredictionTable(const std::vector<HorizonError>& errors) {
  std::string out = "prediction  samples  FDE mean  FDE median  CV mean  CV median\n";
  char line[160];
  for (const HorizonError& e : errors) {
    std::snprintf(line, sizeof line, "%8.2f s  %7ld  %8.3f  %10.3f  %7.3f  %9.3f\n", e.t, e.samples,
                  e.fde_mean, e.fde_median, e.cv_mean, e.cv_median);
    out += line;
  }
  return out;
}

}  // namespace lvdot
