#include "lvdot/sim/simulator.hpp"

#include "lvdot/config.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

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
  // Camera 0 keeps the one-camera streams (and so every earlier figure) unchanged.
  const std::uint64_t cam = camera == 0 ? 0 : mix(static_cast<std::uint64_t>(camera));
  return Rng(mix(mix(world_.seed) ^
                 mix((static_cast<std::uint64_t>(s) << 48) ^ static_cast<std::uint64_t>(index))) ^
             cam);
}

const CameraRig& Simulator::cameraAt(int camera) const {
  if (camera < 0 || static_cast<std::size_t>(camera) >= rig_.cameras.size())
    throw std::out_of_range("simulator: no camera " + std::to_string(camera));
  return rig_.cameras[static_cast<std::size_t>(camera)];
}

LidarResult Simulator::lidarScan(std::int64_t index) const {
  const double t = timeOf(kLidar, index);
  Rng rng = rngFor(kLidar, index);
  if (options_.lidar.sweep_time > 0.0) {  // the robot and the people move during the sweep
    const SweepAt view_at = [&](double dt) {
      const std::vector<ActorState> actors = world_.actorsAt(t + dt);
      return SweepView{world_.sceneOf(actors), static_cast<int>(actors.size()),
                       world_.robotPose(t + dt) * rig_.body_to_lidar};
    };
    return simulateLidarSweep(view_at, index, options_.lidar, rng);
  }
  const std::vector<ActorState> actors = world_.actorsAt(t);
  return simulateLidar(world_.sceneOf(actors), static_cast<int>(actors.size()),
                       world_.robotPose(t) * rig_.body_to_lidar, index, options_.lidar, rng);
}

DepthResult Simulator::depthFrame(std::int64_t index, int camera) const {
  const CameraRig& c = cameraAt(camera);
  const double t = timeOf(kDepth, index);
  const std::vector<ActorState> actors = world_.actorsAt(t);
  Rng rng = rngFor(kDepth, index, camera);
  DepthResult r = renderDepth(world_.sceneOf(actors), static_cast<int>(actors.size()),
                              world_.robotPose(t) * c.body_to_depth, c.depth, options_.depth, rng);
  r.frame.camera = camera;
  return r;
}

Detections2D Simulator::detections(std::int64_t index, int camera) const {
  const CameraRig& c = cameraAt(camera);
  const double t = timeOf(kColor, index);
  const std::vector<ActorState> actors = world_.actorsAt(t);
  Rng rng = rngFor(kColor, index, camera);
  Detections2D d =
      detectPeople(world_.sceneOf(actors), actors, world_.robotPose(t) * c.body_to_color, c.color,
                   options_.color, rng);
  d.stamp = stampOf(kColor, index);
  d.camera = camera;
  return d;
}

OdometryMsg Simulator::odometry(std::int64_t index) const {
  OdometryMsg msg{stampOf(kOdometry, index), world_.robotPose(timeOf(kOdometry, index))};
  const OdometryOptions& o = options_.odometry;
  if (o.position_sigma > 0.0 || o.yaw_sigma > 0.0) {
    Rng rng = rngFor(kOdometry, index);
    msg.pose.translation() +=
        Eigen::Vector3d(rng.normal(0, o.position_sigma), rng.normal(0, o.position_sigma),
                        rng.normal(0, o.position_sigma));
    msg.pose.linear() =
        Eigen::AngleAxisd(rng.normal(0, o.yaw_sigma), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        msg.pose.linear();
  }
  return msg;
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
  for (const ActorState& a : world_.actorsAt(timeOf(kLidar, index))) {
    p.frame.objects.push_back({a.id, a.cls, a.box, a.velocity, false});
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

std::optional<SensorMessage> Simulator::next() {
  int best = -1;
  for (int s = 0; s < kNumStreams; ++s) {
    const Schedule& sc = schedule_[s];
    if (sc.next >= sc.count) continue;
    if (best < 0 || timeNs(Stream(s), sc.next) < timeNs(Stream(best), schedule_[best].next))
      best = s;
  }
  if (best < 0) {
    finalizeTruth(true);
    return std::nullopt;
  }
  // Depth and color frames come from every camera in turn, at the same stamp.
  Schedule& sc = schedule_[best];
  const bool per_camera = best == kDepth || best == kColor;
  SensorMessage msg = emit(Stream(best), sc.next, sc.camera);
  if (!per_camera || static_cast<std::size_t>(++sc.camera) >= rig_.cameras.size()) {
    sc.camera = 0;
    ++sc.next;
  }
  finalizeTruth(false);
  return msg;
}

nlohmann::json Simulator::meta() const {
  return simulationMeta(world_, rig_, options_);
}

}  // namespace lvdot::sim
