#include "lvdot/sim/box_detector.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

Detection box(const Eigen::Vector3d& center, const Eigen::Vector3d& size, double score) {
  Detection d;
  d.box = d.visible = Box3{center, size};
  d.score = std::clamp(score, 0.01, 0.99);
  d.cls = "person";
  d.person = true;
  return d;
}

// A person-sized box, as a detector that mistakes clutter for a person reports it.
Eigen::Vector3d personSize(Rng& rng) {
  return {rng.uniform(0.4, 0.7), rng.uniform(0.4, 0.7), rng.uniform(1.4, 1.8)};
}

// Knuth's method: fine for the small means of false positives per frame.
int poisson(double mean, Rng& rng) {
  const double limit = std::exp(-mean);
  int k = 0;
  for (double p = rng.uniform(); p > limit; p *= rng.uniform()) ++k;
  return k;
}

Eigen::Vector3d around(const Eigen::Vector3d& sensor, double radius, Rng& rng) {
  const double r = radius * std::sqrt(rng.uniform(0.04, 1.0));  // uniform over the disc
  const double a = rng.uniform(0.0, 2.0 * kPi);
  return {sensor.x() + r * std::cos(a), sensor.y() + r * std::sin(a), 0.8};
}

}  // namespace

BoxDetector::BoxDetector(const BoxDetectorOptions& options, std::uint64_t seed)
    : options_(options), rng_(seed ^ 0xb0c5de7ec7ull) {}

bool BoxDetector::missed(int id) {
  bool& bad = bad_[id];
  bad = bad ? !rng_.bernoulli(options_.p_leave_bad) : rng_.bernoulli(options_.p_enter_bad);
  return rng_.bernoulli(bad ? options_.miss_bad : options_.miss_good);
}

void BoxDetector::placeClutter(const Eigen::Vector3d& sensor) {
  // Sized once from a generator of their own: the same pole looks the same each time.
  for (int i = 0; i < options_.clutter_sites; ++i) {
    Rng shape(0x5173 + static_cast<std::uint64_t>(i));
    sites_.push_back({around(sensor, options_.clutter_radius, rng_), personSize(shape)});
  }
}

void BoxDetector::addClutter(const Eigen::Vector3d& sensor, DetectionFrame& out) {
  for (const ClutterSite& site : sites_) {
    if (!rng_.bernoulli(options_.clutter_rate)) continue;
    Eigen::Vector3d c = site.center;
    c.x() += rng_.normal(0.0, options_.center_sigma);
    c.y() += rng_.normal(0.0, options_.center_sigma);
    out.detections.push_back(box(c, site.size, options_.clutter_score + rng_.uniform(-0.1, 0.1)));
  }
  for (int k = poisson(options_.random_fp_per_frame, rng_); k > 0; --k) {
    // Sequenced draws, last argument first (the order they were first drawn in).
    const double score = options_.random_fp_score + rng_.uniform(-0.1, 0.1);
    const Eigen::Vector3d size = personSize(rng_);
    out.detections.push_back(box(around(sensor, options_.clutter_radius, rng_), size, score));
  }
}

DetectionFrame BoxDetector::detect(const TruthFrame& truth, const Eigen::Vector3d& sensor) {
  if (sites_.empty()) placeClutter(sensor);
  DetectionFrame out;
  out.stamp = truth.stamp;
  out.frame_id = "map";
  out.origin = sensor;
  for (const TruthObject& o : truth.objects) {
    const double range = (o.box.center - sensor).head<2>().norm();
    if (missed(o.id) || (!o.observable && !options_.detect_unobservable) ||
        range > options_.max_range)
      continue;
    const double sigma = options_.center_sigma + options_.center_sigma_per_m * range;
    // Sequenced draws, last axis first (the order the detector first drew them in).
    const double dz = rng_.normal(0.0, 0.5 * sigma);
    const double dy = rng_.normal(0.0, sigma);
    const double dx = rng_.normal(0.0, sigma);
    const Eigen::Vector3d center = o.box.center + Eigen::Vector3d(dx, dy, dz);
    Eigen::Vector3d size = o.box.size;
    for (int a = 0; a < 3; ++a)
      size[a] *= std::max(0.3, 1.0 + rng_.normal(0.0, options_.size_sigma));
    double score =
        options_.score_near - options_.score_per_m * range + rng_.normal(0.0, options_.score_sigma);
    if (bad_[o.id]) score -= options_.score_bad_drop;
    out.detections.push_back(box(center, size, score));
    if (rng_.bernoulli(options_.duplicate_rate)) {
      const double a = rng_.uniform(0.0, 2.0 * kPi), r = rng_.uniform(0.2, 0.4);
      out.detections.push_back(
          box(center + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0), size, score - 0.2));
    }
  }
  addClutter(sensor, out);
  return out;
}

DetectionFrame truthBoxes(const TruthFrame& truth) {
  DetectionFrame out;
  out.stamp = truth.stamp;
  out.frame_id = "map";
  for (const TruthObject& o : truth.objects)
    if (o.observable) out.detections.push_back(box(o.box.center, o.box.size, 0.99));
  return out;
}

}  // namespace lvdot::sim
