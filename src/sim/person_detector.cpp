#include "lvdot/sim/person_detector.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "lvdot/sim/silhouette.hpp"

namespace lvdot::sim {

double visibleFraction(const Scene& scene, int owner, const Cylinder& body,
                       const Pose& world_from_cam, const PinholeCamera& camera) {
  constexpr int kHeights = 6, kAngles = 5;
  const Eigen::Vector3d eye = world_from_cam.translation();
  const Eigen::Vector2d to_eye = eye.head<2>() - body.center;
  const double facing = std::atan2(to_eye.y(), to_eye.x());
  const Pose cam_from_world = world_from_cam.inverse();
  int visible = 0;
  for (int i = 0; i < kHeights; ++i) {
    const double z = body.z_min + (i + 0.5) / kHeights * (body.z_max - body.z_min);
    for (int j = 0; j < kAngles; ++j) {
      const double phi = facing + (j - 2) * (std::numbers::pi / 6.0);  // -60°…+60°
      // Slightly inside the surface, so an unobstructed ray meets this body first.
      const Eigen::Vector2d xy =
          body.center + 0.97 * body.radius * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      const Eigen::Vector3d p(xy.x(), xy.y(), z);
      const auto px = camera.project(cam_from_world * p);
      if (!px || !camera.inImage(px->x(), px->y())) continue;
      const Hit hit = scene.cast(eye, p - eye);
      if (hit.owner == owner && hit.t <= 1.0) ++visible;
    }
  }
  return static_cast<double>(visible) / (kHeights * kAngles);
}

std::vector<Cylinder> personLikeStatics(const World& world, double decoy_height) {
  std::vector<Cylinder> out;
  for (const StaticCylinder& c : world.cylinders) {
    const Cylinder& s = c.cylinder;
    if (s.radius > 0.4 || s.z_max - s.z_min < 1.2) continue;
    out.push_back({s.center, s.radius, s.z_min, std::min(s.z_max, s.z_min + decoy_height)});
  }
  return out;
}

namespace {

Box2 clipped(Box2 b, const PinholeCamera& cam) {
  b.x1 = std::clamp(b.x1, 0.0, double(cam.width));
  b.x2 = std::clamp(b.x2, 0.0, double(cam.width));
  b.y1 = std::clamp(b.y1, 0.0, double(cam.height));
  b.y2 = std::clamp(b.y2, 0.0, double(cam.height));
  return b;
}

Box2 jittered(const Box2& b, double jitter, const PinholeCamera& cam, Rng& rng) {
  const double sw = jitter * b.width(), sh = jitter * b.height();
  return clipped({b.x1 + rng.normal(0, sw), b.y1 + rng.normal(0, sh), b.x2 + rng.normal(0, sw),
                  b.y2 + rng.normal(0, sh)},
                 cam);
}

// Four standard normals, drawn in order whether or not they are used.
using Corners = std::array<double, 4>;
Corners drawCorners(Rng& rng) {
  Corners n{};
  for (double& x : n) x = rng.normal();
  return n;
}

Box2 jittered(const Box2& b, double jitter, const PinholeCamera& cam, const Corners& n) {
  const double sw = jitter * b.width(), sh = jitter * b.height();
  return clipped({b.x1 + sw * n[0], b.y1 + sh * n[1], b.x2 + sw * n[2], b.y2 + sh * n[3]}, cam);
}

double logistic(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

// The earlier near-oracle, unchanged draw for draw (its figures reproduce).
Detections2D oracleDetections(const Scene& scene, const std::vector<ActorState>& actors,
                              const Pose& world_from_cam, const PinholeCamera& cam,
                              const DetectorOptions& o, Rng& rng) {
  Detections2D out;
  const Pose cam_from_world = world_from_cam.inverse();
  for (int i = 0; i < static_cast<int>(actors.size()); ++i) {
    const ActorState& a = actors[i];
    if (a.cls != "person" || !a.is_cylinder) continue;
    // Fixed draws per person, whatever happens below, keep the stream aligned.
    const double miss = rng.uniform(), score_noise = rng.uniform();
    const auto rect = cam.projectBox(a.box, cam_from_world);
    if (!rect || rect->height() < o.min_height_px) continue;
    const double f = visibleFraction(scene, i, a.cylinder, world_from_cam, cam);
    if (f < o.min_visible || miss < o.miss_rate) continue;
    const Box2 box = jittered(*rect, o.jitter, cam, rng);
    if (!box.valid()) continue;
    const double score = 0.5 + 0.49 * std::clamp(0.6 * f + 0.4 * score_noise, 0.0, 1.0);
    out.boxes.push_back({box, score, "person"});
  }
  if (rng.bernoulli(o.false_positive_rate)) {
    // A person-shaped box somewhere in the image.
    const double h = rng.uniform(0.15, 0.6) * cam.height, w = rng.uniform(0.3, 0.5) * h;
    const double x = rng.uniform(0.0, std::max(1.0, cam.width - w));
    const double y = rng.uniform(0.0, std::max(1.0, cam.height - h));
    const Box2 box{x, y, std::min(x + w, double(cam.width)), std::min(y + h, double(cam.height))};
    if (box.valid()) out.boxes.push_back({box, rng.uniform(0.5, 0.7), "person"});
  }
  return out;
}

// Chance that a person of whole pixel height `height_px`, `visible` of it in view, is
// found (DetectorOptions::smooth_misses).
double detectionChance(const DetectorOptions& o, double height_px, double visible) {
  return (1.0 - o.miss_rate) * logistic((height_px - o.range_half_px) / o.range_width_px) *
         logistic((visible - o.occlusion_half) / o.occlusion_width);
}

// The frame's one false positive: on a person-like static object in view (picked by
// `pick` in [0, 1)), else a person-shaped box anywhere (`place`: four uniforms).
std::optional<Box2> falsePositive(const Scene& scene, const std::vector<Cylinder>& decoys,
                                  const Pose& world_from_cam, const PinholeCamera& cam,
                                  const DetectorOptions& o, double pick,
                                  const std::array<double, 4>& place) {
  std::vector<Box2> in_view;
  if (o.static_false_positives) {
    for (const Cylinder& c : decoys) {
      const Silhouette s = visibleSilhouette(scene, c, world_from_cam, cam);
      if (s.box && s.box->height() >= o.min_height_px) in_view.push_back(*s.box);
    }
  }
  if (!in_view.empty()) {
    const auto k = std::min(in_view.size() - 1, static_cast<std::size_t>(pick * in_view.size()));
    return in_view[k];
  }
  const double h = (0.15 + 0.45 * place[0]) * cam.height, w = (0.3 + 0.2 * place[1]) * h;
  const double x = place[2] * std::max(1.0, cam.width - w);
  const double y = place[3] * std::max(1.0, cam.height - h);
  return Box2{x, y, std::min(x + w, double(cam.width)), std::min(y + h, double(cam.height))};
}

}  // namespace

Detections2D detectPeople(const Scene& scene, const std::vector<ActorState>& actors,
                          const std::vector<Cylinder>& decoys, const Pose& world_from_cam,
                          const PinholeCamera& cam, const DetectorOptions& o, Rng& rng) {
  if (!cam.valid()) return {};
  if (!o.realistic()) return oracleDetections(scene, actors, world_from_cam, cam, o, rng);
  Detections2D out;
  const Pose cam_from_world = world_from_cam.inverse();
  for (int i = 0; i < static_cast<int>(actors.size()); ++i) {
    const ActorState& a = actors[i];
    if (a.cls != "person" || !a.is_cylinder) continue;
    // Fixed draws per person, whatever happens below, keep the stream aligned.
    const double miss = rng.uniform(), score_noise = rng.uniform();
    const Corners corners = drawCorners(rng);
    const Eigen::Vector3d centre =
        cam_from_world * Eigen::Vector3d(a.cylinder.center.x(), a.cylinder.center.y(),
                                         0.5 * (a.cylinder.z_min + a.cylinder.z_max));
    if (centre.z() <= 0.0) continue;
    const Silhouette s = visibleSilhouette(scene, a.cylinder, world_from_cam, cam);
    const auto whole = cam.projectBox(a.box, cam_from_world);
    const std::optional<Box2> rect = o.visible_part ? s.box : whole;
    if (!s.box || !rect || rect->height() < o.min_height_px) continue;
    const double f = s.fraction;
    const double height_px = cam.fy * (a.cylinder.z_max - a.cylinder.z_min) / centre.z();
    const bool found = o.smooth_misses ? miss < detectionChance(o, height_px, f)
                                       : f >= o.min_visible && miss >= o.miss_rate;
    if (!found) continue;
    const Box2 box = jittered(*rect, o.jitter, cam, corners);
    if (!box.valid()) continue;
    const double score = 0.5 + 0.49 * std::clamp(0.6 * f + 0.4 * score_noise, 0.0, 1.0);
    out.boxes.push_back({box, score, "person"});
  }
  const double fire = rng.uniform(), pick = rng.uniform(), score = rng.uniform(0.5, 0.7);
  std::array<double, 4> place{};
  for (double& p : place) p = rng.uniform();
  const Corners corners = drawCorners(rng);
  if (fire < o.false_positive_rate) {
    const auto fp = falsePositive(scene, decoys, world_from_cam, cam, o, pick, place);
    if (fp) {
      const Box2 box = jittered(*fp, o.jitter, cam, corners);
      if (box.valid()) out.boxes.push_back({box, score, "person"});
    }
  }
  return out;
}

}  // namespace lvdot::sim
