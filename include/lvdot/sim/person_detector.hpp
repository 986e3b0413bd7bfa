#pragma once
// A simulated 2D person detector on the color camera (a stand-in for YOLO-Fastest). By
// default an honest one: it boxes the visible part of each person (occlusion, image
// edge), misses more with range and with occlusion (smooth probabilities), fires now and
// then on a person-like static object, jitters the box corners, and delivers its boxes
// 30–60 ms after the image (see Simulator::next). With every realism option off it is the
// earlier near-oracle, draw for draw: whole projected truth boxes, random misses, random
// false positives, no latency.
#include <vector>

#include "lvdot/core/camera.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot/core/rng.hpp"
#include "lvdot/core/types.hpp"
#include "lvdot/sim/scene.hpp"
#include "lvdot/sim/world.hpp"

namespace lvdot::sim {

struct DetectorOptions {
  bool enabled = true;
  double rate = 15.0;                 // frames per second
  double stamp_offset = 0.045;        // seconds after the LiDAR's stamps
  double jitter = 0.03;               // box corner noise, fraction of the box size
  double miss_rate = 0.03;            // chance to miss a clearly visible, near person
  double false_positive_rate = 0.05;  // chance of one spurious box per frame
  double min_visible = 0.35;          // hard misses (smooth_misses off): fewer visible
  double min_height_px = 12.0;        // smaller boxes: too small to detect

  // Realism (each on by default; SimOptions::oracle() turns them all off).
  // The box of the visible part of a person (off: its whole projected truth box).
  bool visible_part = true;
  // Smooth misses (off: hard min_visible and random miss_rate only). The chance to detect
  // is (1 − miss_rate) · L((h − range_half_px) / range_width_px) · L((f − occlusion_half)
  // / occlusion_width), L the logistic function, h the person's whole height in pixels and
  // f the visible share of the silhouette. A tiny network at 320 × 320 sees a 640 × 480
  // image at half size: at 60 px (30 px to the network; 17 m for 1.7 m at fy 615) it
  // finds half the people, at 105 px (10 m) 95 %. Half a person visible: 78 % found.
  bool smooth_misses = true;
  double range_half_px = 60.0;
  double range_width_px = 15.0;
  double occlusion_half = 0.4;
  double occlusion_width = 0.08;
  // False positives on person-like static objects (pillars, up to decoy_height) when one
  // is in view; off or none in view: a person-shaped box anywhere in the image.
  bool static_false_positives = true;
  double decoy_height = 1.9;  // m, the part of a pillar a detector takes for a person
  // Delivery latency, uniform per frame in [latency_min, latency_max] s after the image
  // (inference plus transport); the boxes keep the image's stamp. 0, 0: none.
  double latency_min = 0.03;
  double latency_max = 0.06;

  bool realistic() const { return visible_part || smooth_misses || static_false_positives; }
};

// Fraction of sample points on the front half of the actor's cylinder (6 heights × 5
// angles) that are inside the image and not hidden by anything else (the near-oracle's
// visibility; the honest detector uses visibleSilhouette).
double visibleFraction(const Scene& scene, int owner, const Cylinder& body,
                       const Pose& world_from_cam, const PinholeCamera& camera);

// The static objects of `world` a person detector may take for a person: cylinders up to
// 0.4 m in radius and at least 1.2 m tall (pillars), cut at `decoy_height`. Static boxes
// never qualify in the presets (shelves are 1.5 m wide, tables and boxes under 1 m tall)
// and are left out.
std::vector<Cylinder> personLikeStatics(const World& world, double decoy_height);

// Detections for one color frame; `scene` owners index `actors`, `decoys` are
// personLikeStatics. Stamp left at 0.
Detections2D detectPeople(const Scene& scene, const std::vector<ActorState>& actors,
                          const std::vector<Cylinder>& decoys, const Pose& world_from_cam,
                          const PinholeCamera& camera, const DetectorOptions& options, Rng& rng);

}  // namespace lvdot::sim
