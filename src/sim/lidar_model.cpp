#include "lvdot/sim/lidar_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lvdot::sim {

namespace {

// A primitive with a bounding cone seen from the sensor: rays outside the cone skip it.
struct Candidate {
  Eigen::Vector3d axis;
  double cos_half_angle;  // -1: the sensor is inside the bounding sphere, always test
  const SceneBox* box = nullptr;
  const SceneCylinder* cylinder = nullptr;
};

Candidate makeCandidate(const Box3& bounds, const Eigen::Vector3d& origin) {
  Candidate c;
  const Eigen::Vector3d v = bounds.center - origin;
  const double dist = v.norm(), radius = 0.5 * bounds.size.norm();
  if (dist <= radius + 1e-6) {
    c.axis = Eigen::Vector3d::UnitX();
    c.cos_half_angle = -1.0;
  } else {
    c.axis = v / dist;
    const double s = radius / dist;
    c.cos_half_angle = std::sqrt(1.0 - s * s);
  }
  return c;
}

std::vector<Candidate> candidates(const Scene& scene, const Eigen::Vector3d& origin) {
  std::vector<Candidate> out;
  for (const SceneBox& b : scene.boxes) {
    out.push_back(makeCandidate(b.box, origin));
    out.back().box = &b;
  }
  for (const SceneCylinder& c : scene.cylinders) {
    out.push_back(makeCandidate(c.cylinder.bounds(), origin));
    out.back().cylinder = &c;
  }
  return out;
}

// One ray's random fate, drawn for every ray so one ray's fate never shifts the others'.
struct Draw {
  bool dropped = false;
  double noise = 0.0;  // metres added to the range
};

Draw drawRay(const LidarOptions& o, Rng& rng) {
  const bool dropped = rng.bernoulli(o.dropout);
  return {dropped, rng.normal(0.0, o.range_sigma)};
}

// The sensor at one pose: its origin, rotation and the primitives worth testing.
struct Viewpoint {
  Viewpoint(const Scene& s, int actors, const Pose& world_from_lidar)
      : scene(s),
        num_actors(actors),
        origin(world_from_lidar.translation()),
        rot(world_from_lidar.rotation()),
        cands(candidates(s, origin)) {}
  const Scene& scene;
  int num_actors;
  Eigen::Vector3d origin;
  Eigen::Matrix3d rot;
  std::vector<Candidate> cands;
};

// Casts ray `dir_l` (LiDAR frame); a return is appended to `result`. Returns whether one was.
bool castRay(const Viewpoint& v, const Eigen::Vector3d& dir_l, const Draw& draw,
             const LidarOptions& o, LidarResult& result) {
  const Eigen::Vector3d d = v.rot * dir_l;
  const Eigen::Vector3d inv = safeInverse(d);
  Hit hit;
  const double t_room = exitRoom(v.scene.room, v.origin, inv);
  if (std::isfinite(t_room)) hit = {t_room, kStatic};
  for (const Candidate& c : v.cands) {
    if (c.axis.dot(d) < c.cos_half_angle) continue;
    const double t = c.box ? intersectBox(c.box->box, v.origin, inv)
                           : intersectCylinder(c.cylinder->cylinder, v.origin, d);
    if (t < hit.t) hit = {t, c.box ? c.box->owner : c.cylinder->owner};
  }
  const double range = hit.t + draw.noise;
  if (draw.dropped || hit.owner == kNoHit || !(range >= o.min_range) || !(range <= o.max_range) ||
      hit.t > o.max_range) {
    return false;
  }
  result.scan.points.push_back((dir_l * range).cast<float>());
  if (hit.owner >= 0 && hit.owner < v.num_actors) ++result.points_per_actor[hit.owner];
  return true;
}

}  // namespace

// The pattern with its elevation band precomputed (sin() per ray would double the cost).
class Pattern {
 public:
  explicit Pattern(const LidarOptions& o) {
    constexpr double deg = std::numbers::pi / 180.0;
    s_lo_ = std::sin(o.fov.min_elevation_deg * deg);
    s_hi_ = std::sin(o.fov.max_elevation_deg * deg);
  }
  // R2 sequence (Roberts 2018): alpha = (1/g, 1/g²) with g the plastic number.
  static constexpr double g = 1.32471795724474602596;
  static constexpr double a1 = 1.0 / g, a2 = 1.0 / (g * g);

  // The ray's azimuth as a fraction of the turn, in [0, 1).
  static double azimuthFraction(std::int64_t index) {
    const double x = 0.5 + a1 * static_cast<double>(index);
    return x - std::floor(x);
  }
  Eigen::Vector3d direction(std::int64_t index) const {
    const double n = static_cast<double>(index);
    const double x = 0.5 + a1 * n, y = 0.5 + a2 * n;
    const double u = x - std::floor(x), v = y - std::floor(y);
    const double sin_el = s_lo_ + v * (s_hi_ - s_lo_);  // uniform in sin(elevation): equal area
    const double cos_el = std::sqrt(std::max(0.0, 1.0 - sin_el * sin_el));
    const double az = 2.0 * std::numbers::pi * u;
    return {cos_el * std::cos(az), cos_el * std::sin(az), sin_el};
  }

 private:
  double s_lo_, s_hi_;
};

Eigen::Vector3d lidarDirection(std::int64_t index, const LidarOptions& o) {
  return Pattern(o).direction(index);
}

LidarResult simulateLidar(const Scene& scene, int num_actors, const Pose& world_from_lidar,
                          std::int64_t scan_index, const LidarOptions& o, Rng& rng) {
  LidarResult result;
  result.points_per_actor.assign(std::max(0, num_actors), 0);
  const int n = std::max(0, o.points);
  result.scan.points.reserve(n);
  const Viewpoint view(scene, num_actors, world_from_lidar);
  const std::int64_t first = scan_index * static_cast<std::int64_t>(n);
  const Pattern pattern(o);
  for (int i = 0; i < n; ++i)
    castRay(view, pattern.direction(first + i), drawRay(o, rng), o, result);
  return result;
}

LidarResult simulateLidarSweep(const SweepAt& view_at, std::int64_t scan_index,
                               const LidarOptions& o, Rng& rng) {
  const int n = std::max(0, o.points);
  const int slices = std::max(1, o.sweep_slices);
  const std::int64_t first = scan_index * static_cast<std::int64_t>(n);
  // Draws in ray order, as simulateLidar's, though the rays are cast in time order.
  std::vector<Draw> draws;
  draws.reserve(n);
  std::vector<std::vector<int>> rays(slices);
  for (int i = 0; i < n; ++i) {
    draws.push_back(drawRay(o, rng));
    const double u = Pattern::azimuthFraction(first + i);
    rays[std::min(slices - 1, static_cast<int>(u * slices))].push_back(i);
  }
  LidarResult result;
  result.scan.points.reserve(n);
  result.scan.times.reserve(n);
  const Pattern pattern(o);
  for (int s = 0; s < slices; ++s) {
    if (rays[s].empty()) continue;
    const double t = o.sweep_time * (s + 0.5) / slices;
    const SweepView sv = view_at(t);
    result.points_per_actor.resize(
        std::max<std::size_t>(result.points_per_actor.size(), std::max(0, sv.num_actors)), 0);
    const Viewpoint view(sv.scene, sv.num_actors, sv.world_from_lidar);
    for (const int i : rays[s])
      if (castRay(view, pattern.direction(first + i), draws[i], o, result))
        result.scan.times.push_back(t);
  }
  return result;
}

}  // namespace lvdot::sim
