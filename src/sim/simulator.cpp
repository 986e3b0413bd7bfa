#include "lvdot/sim/simulator.hpp"

#include "lvdot/config.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <tuple>

namespace lvdot::sim {

namespace {

std::uint64_t mix(std::uint64_t x) {  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::int64_t toNs(double seconds) {
  if (!std::isfinite(seconds) || seconds <= 0.0) return 0;
  return static_cast<std::int64_t>(std::llround(std::min(seconds, 1e9) * 1e9));
}

void requireRate(bool enabled, double rate, const char* name) {
  if (enabled && !(std::isfinite(rate) && rate > 0.0 && rate <= 1e4)) {
    throw std::invalid_argument(std::string("simulator: invalid ") + name + " rate");
  }
}

}  // namespace

// The configuration's default mounts, so simulated data and the pipeline agree by default.
SensorRig defaultRig() {
  return RigConfig{}.toRig();
}

SimOptions SimOptions::oracle() {
  SimOptions o;
  o.odometry.position_sigma = o.odometry.yaw_sigma = 0.0;
  o.odometry.position_walk = o.odometry.yaw_walk = 0.0;
  o.calibration.translation = o.calibration.rotation_deg = 0.0;
  o.depth.flying_pixel_prob = 0.0;
  o.color.visible_part = o.color.smooth_misses = o.color.static_false_positives = false;
  o.color.latency_min = o.color.latency_max = 0.0;
  return o;
}

Simulator::Simulator(World world, SensorRig rig, SimOptions options)
    : world_(std::move(world)), rig_(std::move(rig)), options_(std::move(options)) {
  const SimOptions& o = options_;
  requireRate(o.odometry.enabled, o.odometry.rate, "odometry");
  requireRate(o.lidar.enabled, o.lidar.rate, "lidar");
  requireRate(o.depth.enabled, o.depth.rate, "depth");
  requireRate(o.color.enabled, o.color.rate, "color");
  // A sweep longer than the scan period would overlap the next scan.
  if (o.lidar.enabled && !(o.lidar.sweep_time >= 0.0 && o.lidar.sweep_time * o.lidar.rate <= 1.0 &&
                           o.lidar.sweep_slices >= 1))
    throw std::invalid_argument(
        "simulator: lidar sweep_time must lie in [0, 1/rate] s, with "
        "sweep_slices >= 1");
  for (const CameraRig& c : rig_.cameras) {
    if (o.depth.enabled && !c.depth.valid())
      throw std::invalid_argument("simulator: invalid depth camera '" + c.name + "'");
    if (o.color.enabled && !c.color.valid())
      throw std::invalid_argument("simulator: invalid color camera '" + c.name + "'");
  }
  const bool cameras = !rig_.cameras.empty();
  const bool enabled[kNumStreams] = {o.odometry.enabled, o.lidar.enabled,
                                     o.depth.enabled && cameras, o.color.enabled && cameras};
  const double rates[kNumStreams] = {o.odometry.rate, o.lidar.rate, o.depth.rate, o.color.rate};
  const double offsets[kNumStreams] = {0.0, 0.0, o.depth.stamp_offset, o.color.stamp_offset};
  const std::int64_t end_ns = toNs(o.duration);
  for (int s = 0; s < kNumStreams; ++s) {
    Schedule& sc = schedule_[s];
    if (!enabled[s]) continue;
    sc.period_ns = std::max<std::int64_t>(1, std::llround(1e9 / rates[s]));
    sc.offset_ns = toNs(offsets[s]);
    sc.count = end_ns > sc.offset_ns ? (end_ns - sc.offset_ns - 1) / sc.period_ns + 1 : 0;
  }
  if (!(o.color.latency_min >= 0.0 && o.color.latency_max >= o.color.latency_min &&
        o.color.latency_max <= 10.0))
    throw std::invalid_argument("simulator: color latency must satisfy 0 <= min <= max <= 10 s");
  true_rig_ = miscalibrated(rig_, o.calibration,
                            [&](int camera) { return rngFor(kCalibration, 0, camera); });
  odometry_error_ = OdometryError(
      o.odometry, o.duration, [&](std::int64_t knot) { return rngFor(kOdometryDrift, knot, 0); });
  decoys_ = personLikeStatics(world_, o.color.decoy_height);
}

Simulator::Simulator(const std::string& scenario, std::uint64_t seed, const SensorRig& rig,
                     const SimOptions& options)
    : Simulator(makeWorld(scenario, seed, options.duration), rig, options) {}

std::int64_t Simulator::timeNs(Stream s, std::int64_t index) const {
  return schedule_[s].offset_ns + index * schedule_[s].period_ns;
}

double Simulator::timeOf(Stream s, std::int64_t index) const {
  return 1e-9 * timeNs(s, index);
}

double Simulator::stampOf(Stream s, std::int64_t index) const {
  return options_.start_stamp + timeOf(s, index);
}

std::int64_t Simulator::frameCount(Stream s) const {
  return schedule_[s].count;
}

Rng Simulator::rngFor(Stream s, std::int64_t index, int camera) const {
  return rngFor(static_cast<std::uint64_t>(s), index, camera);
}

Rng Simulator::rngFor(std::uint64_t stream, std::int64_t index, int camera) const {
  // Camera 0 keeps the one-camera streams (and so every earlier figure) unchanged.
  const std::uint64_t cam = camera == 0 ? 0 : mix(static_cast<std::uint64_t>(camera));
  return Rng(mix(mix(world_.seed) ^ mix((stream << 48) ^ static_cast<std::uint64_t>(index))) ^ cam);
}

// The true rig's camera: what the sensors see from (rig_ is what is reported).
const CameraRig& Simulator::cameraAt(int camera) const {
  if (camera < 0 || static_cast<std::size_t>(camera) >= true_rig_.cameras.size())
    throw std::out_of_range("simulator: no camera " + std::to_string(camera));
  return true_rig_.cameras[static_cast<std::size_t>(camera)];
}

std::int64_t Simulator::deliveryNs(std::int64_t index, int camera) const {
  const DetectorOptions& o = options_.color;
  const std::int64_t t = timeNs(kColor, index);
  if (!(o.latency_max > 0.0)) return t;
  Rng rng = rngFor(kColorLatency, index, camera);
  return t + std::llround(1e9 * rng.uniform(o.latency_min, o.latency_max));
}

double Simulator::deliveryOf(std::int64_t index, int camera) const {
  return options_.start_stamp + 1e-9 * deliveryNs(index, camera);
}

LidarResult Simulator::lidarScan(std::int64_t index) const {
  const double t = timeOf(kLidar, index);
  Rng rng = rngFor(kLidar, index);
  if (options_.lidar.sweep_time > 0.0) {  // the robot and the people move during the sweep
    const SweepAt view_at = [&](double dt) {
      const std::vector<ActorState> actors = world_.actorsAt(t + dt);
      return SweepView{world_.sceneOf(actors), static_cast<int>(actors.size()),
                       world_.robotPose(t + dt) * rig_.body_from_lidar};
    };
    return simulateLidarSweep(view_at, index, options_.lidar, rng);
  }
  const std::vector<ActorState> actors = world_.actorsAt(t);
  return simulateLidar(world_.sceneOf(actors), static_cast<int>(actors.size()),
                       world_.robotPose(t) * rig_.body_from_lidar, index, options_.lidar, rng);
}

DepthResult Simulator::depthFrame(std::int64_t index, int camera) const {
  const CameraRig& c = cameraAt(camera);
  const double t = timeOf(kDepth, index);
  const std::vector<ActorState> actors = world_.actorsAt(t);
  Rng rng = rngFor(kDepth, index, camera);
  DepthResult r =
      renderDepth(world_.sceneOf(actors), static_cast<int>(actors.size()),
                  world_.robotPose(t) * c.body_from_depth, c.depth, options_.depth, rng);
  r.frame.camera = camera;
  return r;
}

Detections2D Simulator::detections(std::int64_t index, int camera) const {
  const CameraRig& c = cameraAt(camera);
  const double t = timeOf(kColor, index);
  const std::vector<ActorState> actors = world_.actorsAt(t);
  Rng rng = rngFor(kColor, index, camera);
  Detections2D d =
      detectPeople(world_.sceneOf(actors), actors, decoys_, world_.robotPose(t) * c.body_from_color,
                   c.color, options_.color, rng);
  d.stamp = stampOf(kColor, index);
  d.camera = camera;
  return d;
}

OdometryMsg Simulator::odometry(std::int64_t index) const {
  const double t = timeOf(kOdometry, index);
  Rng rng = rngFor(kOdometry, index);
  return {stampOf(kOdometry, index), odometry_error_.apply(world_.robotPose(t), t, rng)};
}

std::int64_t Simulator::nearestDepthFrame(std::int64_t t_ns) const {
  const Schedule& d = schedule_[kDepth];
  if (d.count == 0) return -1;
  const std::int64_t k =
      t_ns <= d.offset_ns ? 0 : std::min((t_ns - d.offset_ns) / d.period_ns, d.count - 1);
  if (k + 1 < d.count &&
      std::abs(timeNs(kDepth, k + 1) - t_ns) < std::abs(timeNs(kDepth, k) - t_ns)) {
    return k + 1;
  }
  return k;
}

SensorMessage Simulator::emit(Stream s, std::int64_t index, int camera) {
  if (s == kOdometry) return odometry(index);
  if (s == kColor) return detections(index, camera);
  if (s == kDepth) {
    DepthResult r = depthFrame(index, camera);
    // An actor is as observable as the camera that sees most of it.
    std::vector<int>& pixels = depth_pixels_[index];
    pixels.resize(std::max(pixels.size(), r.pixels_per_actor.size()), 0);
    for (std::size_t i = 0; i < r.pixels_per_actor.size(); ++i)
      pixels[i] = std::max(pixels[i], r.pixels_per_actor[i]);
    if (static_cast<std::size_t>(camera) + 1 == rig_.cameras.size()) last_depth_ = index;
    r.frame.stamp = stampOf(kDepth, index);
    return std::move(r.frame);
  }
  LidarResult r = lidarScan(index);
  r.scan.stamp = stampOf(kLidar, index);
  for (double& time : r.scan.times) time += r.scan.stamp;
  PendingTruth p;
  p.frame.stamp = r.scan.stamp;
  const double t = timeOf(kLidar, index);
  const Pose body = world_.robotPose(t);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(odometry_error_.drift(t)[3], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (const ActorState& a : world_.actorsAt(t)) {
    Box3 box = a.box;  // in the odometry's world (odometry_error.hpp)
    box.center = odometry_error_.toOdometryWorld(box.center, body, t);
    p.frame.objects.push_back({a.id, a.cls, box, turn * a.velocity, false});
  }
  p.lidar_points = std::move(r.points_per_actor);
  p.depth_index = nearestDepthFrame(timeNs(kLidar, index));
  pending_.push_back(std::move(p));
  return std::move(r.scan);
}

void Simulator::finalizeTruth(bool all) {
  while (!pending_.empty() && (all || pending_.front().depth_index <= last_depth_)) {
    PendingTruth& p = pending_.front();
    const auto it = depth_pixels_.find(p.depth_index);
    for (std::size_t i = 0; i < p.frame.objects.size(); ++i) {
      const int lidar = i < p.lidar_points.size() ? p.lidar_points[i] : 0;
      const int pixels = (it != depth_pixels_.end() && i < it->second.size()) ? it->second[i] : 0;
      p.frame.objects[i].observable = lidar >= options_.observable_min_lidar_points ||
                                      pixels >= options_.observable_min_depth_pixels;
    }
    truth_.push_back(std::move(p.frame));
    pending_.pop_front();
  }
  // Keep only depth frames a later scan may still be nearest to.
  while (!depth_pixels_.empty() && depth_pixels_.begin()->first + 2 < last_depth_ &&
         (pending_.empty() || depth_pixels_.begin()->first < pending_.front().depth_index)) {
    depth_pixels_.erase(depth_pixels_.begin());
  }
}

// The color frame delivered next, taken off the queue. Frames join the queue at their
// stamp (every camera in turn); one that joins later is delivered no earlier than its
// stamp, so the queue's first is final once it is not after the next frame's stamp.
std::optional<Simulator::Delivery> Simulator::nextDelivery() {
  Schedule& sc = schedule_[kColor];
  const auto first = [this] {
    return std::min_element(color_queue_.begin(), color_queue_.end(), [](auto& a, auto& b) {
      return std::tie(a.ns, a.index, a.camera) < std::tie(b.ns, b.index, b.camera);
    });
  };
  while (sc.next < sc.count && (color_queue_.empty() || first()->ns > timeNs(kColor, sc.next))) {
    color_queue_.push_back({deliveryNs(sc.next, sc.camera), sc.next, sc.camera});
    if (static_cast<std::size_t>(++sc.camera) >= rig_.cameras.size()) {
      sc.camera = 0;
      ++sc.next;
    }
  }
  if (color_queue_.empty()) return std::nullopt;
  return *first();
}

std::optional<SensorMessage> Simulator::next() {
  int best = -1;
  std::int64_t best_ns = 0;
  for (int s = 0; s < kColor; ++s) {
    const Schedule& sc = schedule_[s];
    if (sc.next >= sc.count) continue;
    if (best < 0 || timeNs(Stream(s), sc.next) < best_ns) {
      best = s;
      best_ns = timeNs(Stream(s), sc.next);
    }
  }
  // Color comes last in a tie, as its stream index says.
  const std::optional<Delivery> color = nextDelivery();
  if (color && (best < 0 || color->ns < best_ns)) {
    color_queue_.erase(std::find_if(color_queue_.begin(), color_queue_.end(), [&](auto& d) {
      return d.index == color->index && d.camera == color->camera;
    }));
    SensorMessage msg = emit(kColor, color->index, color->camera);
    finalizeTruth(false);
    return msg;
  }
  if (best < 0) {
    finalizeTruth(true);
    return std::nullopt;
  }
  // Depth frames come from every camera in turn, at the same stamp.
  Schedule& sc = schedule_[best];
  SensorMessage msg = emit(Stream(best), sc.next, sc.camera);
  if (best != kDepth || static_cast<std::size_t>(++sc.camera) >= rig_.cameras.size()) {
    sc.camera = 0;
    ++sc.next;
  }
  finalizeTruth(false);
  return msg;
}

nlohmann::json Simulator::meta() const {
  const CalibrationErrorOptions& c = options_.calibration;
  const bool exact = !(c.translation > 0.0) && !(c.rotation_deg > 0.0);
  return simulationMeta(world_, rig_, options_, exact ? nullptr : &true_rig_);
}

}  // namespace lvdot::sim
