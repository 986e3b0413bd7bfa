// U-depth detector on simulated office depth frames, scored against the simulator's
// whole-object truth.
#include <gtest/gtest.h>

#include "lvdot/config.hpp"
#include "lvdot/depth/udepth_detector.hpp"
#include "lvdot/sim/simulator.hpp"

using namespace lvdot;
using namespace lvdot::sim;

namespace {

struct SimFrame {
  DepthFrame frame;
  Pose world_from_camera;
  std::vector<ActorState> actors;
  std::vector<int> pixels;  // valid depth pixels on each actor
};

struct OfficeRun {
  World world;
  std::vector<SimFrame> frames;
};

// Every 10th depth frame of 20 s of office seed 1 (30 frames), rendered once.
const OfficeRun& office() {
  static const OfficeRun run = [] {
    const SensorRig rig = Config{}.rig.toRig();
    SimOptions options;
    options.lidar.enabled = false;
    options.color.enabled = false;
    const Simulator sim("office", 1, rig, options);
    OfficeRun out{sim.world(), {}};
    for (std::int64_t k = 0; k < sim.frameCount(Simulator::kDepth); k += 10) {
      DepthResult r = sim.depthFrame(k);
      const double t = sim.timeOf(Simulator::kDepth, k);
      out.frames.push_back({std::move(r.frame),
                            sim.world().robotPose(t) * rig.cameras[0].body_from_depth,
                            sim.world().actorsAt(t), std::move(r.pixels_per_actor)});
    }
    return out;
  }();
  return run;
}

// A person is in clear view when most of them is seen (≥ 8000 valid pixels, about a
// third of a person at 3 m) and their centre lies 1.2–4.5 m along the optical axis:
// nearer, the 58° view cuts head or legs; further, the 5 m range cuts their back.
bool inClearView(const SimFrame& f, std::size_t actor) {
  const double z = (f.world_from_camera.inverse() * f.actors[actor].box.center).z();
  return f.actors[actor].cls == "person" && f.pixels[actor] >= 8000 && z >= 1.2 && z <= 4.5;
}

// Does the box touch anything solid that is not floor, wall or ceiling: an actor, clutter?
bool onSomething(const Box3& box, const SimFrame& f, const World& w) {
  for (const ActorState& a : f.actors)
    if (intersectionVolume(box, a.box) > 0) return true;
  for (const StaticBox& b : w.boxes)
    if (intersectionVolume(box, b.box) > 0) return true;
  for (const StaticCylinder& c : w.cylinders)
    if (intersectionVolume(box, c.cylinder.bounds()) > 0) return true;
  return false;
}

struct Score {
  int people = 0, found = 0;  // in clear view; matched at IoU ≥ 0.3
  double iou_sum = 0.0;       // best IoU per person in view (0 when none)
  int detections = 0, on_nothing = 0;
};

Score scoreOffice(const UDepthConfig& config) {
  const UDepthDetector detector(config, Config{}.whole_box);
  const PinholeCamera camera = Config{}.rig.toRig().cameras[0].depth;
  Score s;
  for (const SimFrame& f : office().frames) {
    const UDepthResult out = detector.detect(f.frame, camera, f.world_from_camera);
    for (std::size_t a = 0; a < f.actors.size(); ++a) {
      if (!inClearView(f, a)) continue;
      double best = 0.0;
      for (const Detection& d : out.detections) best = std::max(best, iou(d.box, f.actors[a].box));
      ++s.people;
      s.found += best >= 0.3;
      s.iou_sum += best;
    }
    for (const Detection& d : out.detections) {
      ++s.detections;
      s.on_nothing += !onSomething(d.visible, f, office().world);
    }
  }
  return s;
}

}  // namespace

TEST(UDepthSim, FindsThePeopleInClearViewOfTheOfficeCamera) {
  const Score s = scoreOffice(UDepthConfig{});
  ASSERT_GE(s.people, 40);  // the run has enough to judge by (58 here)
  // Measured: every one of them found, mean best IoU 0.82.
  EXPECT_GE(s.found, 0.95 * s.people) << s.found << " of " << s.people;
  EXPECT_GE(s.iou_sum / s.people, 0.7);
  // Every box sits on a person or on clutter; none on bare wall or floor (measured: 0).
  EXPECT_LE(s.on_nothing, 0.02 * s.detections) << s.on_nothing << " of " << s.detections;
}

// The whole-object step: boxes from the region's pixels through estimateWholeBox against
// the reference's box (the 2D box at the U-map depth span, extended to the floor).
TEST(UDepthSim, WholeBoxesFromPointsBeatTheReferenceBoxes) {
  UDepthConfig reference;
  reference.box_from_points = false;
  const Score points = scoreOffice(UDepthConfig{});
  const Score extent = scoreOffice(reference);
  ASSERT_EQ(points.people, extent.people);
  const double points_iou = points.iou_sum / points.people;
  const double extent_iou = extent.iou_sum / extent.people;
  // Measured: 0.82 against 0.34; recall at IoU 0.3 100 % against 79 %.
  EXPECT_GT(points_iou, extent_iou + 0.25) << points_iou << " vs " << extent_iou;
  EXPECT_GT(points.found, extent.found);
}

TEST(UDepthSim, ResultsDependOnlyOnTheFrame) {
  const auto& frames = office().frames;
  const UDepthDetector detector(UDepthConfig{}, WholeBoxConfig{});
  const PinholeCamera camera = Config{}.rig.toRig().cameras[0].depth;
  const UDepthResult first =
      detector.detect(frames[15].frame, camera, frames[15].world_from_camera);
  detector.detect(frames[3].frame, camera, frames[3].world_from_camera);  // reuses the scratch
  const UDepthResult again =
      detector.detect(frames[15].frame, camera, frames[15].world_from_camera);
  ASSERT_FALSE(first.detections.empty());
  ASSERT_EQ(first.detections.size(), again.detections.size());
  for (std::size_t i = 0; i < first.detections.size(); ++i) {
    EXPECT_EQ(first.detections[i].box.center, again.detections[i].box.center);
    EXPECT_EQ(first.detections[i].points.size(), again.detections[i].points.size());
    EXPECT_EQ(first.image_boxes[i].x1, again.image_boxes[i].x1);
    EXPECT_EQ(first.image_boxes[i].y2, again.image_boxes[i].y2);
  }
}
