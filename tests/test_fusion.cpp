#include <gtest/gtest.h>

#include "lvdot/fusion/fusion.hpp"
#include "lvdot/fusion/person_split.hpp"

using namespace lvdot;

namespace {

// A camera 1 m above the world origin looking along +x, and the default color intrinsics.
CameraView forwardView(std::vector<Box2> boxes) {
  CameraView view;
  view.camera = PinholeCamera{615.0, 615.0, 320.0, 240.0, 640, 480};
  Pose world_from_camera = Pose::Identity();
  world_from_camera.linear() = bodyToOpticalRotation();  // optical axes in the body frame
  world_from_camera.translation() = Eigen::Vector3d(0, 0, 1.0);
  view.camera_from_world = world_from_camera.inverse();
  for (const Box2& b : boxes) view.boxes.push_back(Detection2D{b, 0.9, "person"});
  return view;
}

// The near half of a standing person's cylinder (radius 0.25 m) at (x, y), seen from the
// origin: points every 5 cm in height and 15° around.
Cloud personPoints(double x, double y) {
  Cloud pts;
  for (double z = 0.05; z < 1.75; z += 0.05)
    for (int a = -6; a <= 6; ++a) {
      const double angle = 3.14159265 + a * 3.14159265 / 12.0;  // facing the origin (-x)
      pts.emplace_back(static_cast<float>(x + 0.25 * std::cos(angle)),
                       static_cast<float>(y + 0.25 * std::sin(angle)), static_cast<float>(z));
    }
  return pts;
}

Detection detectionOf(Cloud pts, std::uint8_t source) {
  Detection d;
  d.visible = boundingBox(pts);
  d.box = estimateWholeBox(pts, Eigen::Vector3d::Zero(), WholeBoxConfig{});
  d.points = std::move(pts);
  d.sources = source;
  return d;
}

Detection boxOnly(const Box3& box, std::uint8_t source) {
  Detection d;
  d.box = d.visible = box;
  d.sources = source;
  return d;
}

// Columns of a person 0.5 m wide at (x, y) in forwardView: u = 320 - 615 y / x.
Box2 personBox(double x, double y) {
  const double u = 320.0 - 615.0 * y / x, half = 615.0 * 0.25 / x;
  return Box2{u - half, 240.0 - 615.0 * 0.8 / x, u + half, 240.0 + 615.0 * 1.0 / x};
}

}  // namespace

TEST(LidarCoverage, RangeAndBeamBand) {
  LidarCoverage c;
  c.origin = Eigen::Vector3d(0, 0, 0.5);
  const Eigen::Vector3d person(0.5, 0.5, 1.7);
  EXPECT_TRUE(c.covers(Box3{{3, 0, 0.85}, person}));
  EXPECT_FALSE(c.covers(Box3{{20, 0, 0.85}, person}));   // beyond max range
  EXPECT_FALSE(c.covers(Box3{{0.1, 0, 0.85}, person}));  // around the sensor
  // A 0.3 m box on the floor 1 m away: the -7° edge passes 0.38 m above the floor there.
  EXPECT_FALSE(c.covers(Box3{{1.15, 0, 0.15}, Eigen::Vector3d(0.3, 0.3, 0.3)}));
  EXPECT_TRUE(c.covers(Box3{{6.15, 0, 0.15}, Eigen::Vector3d(0.3, 0.3, 0.3)}));
  EXPECT_FALSE(c.covers(Box3{{3, 0, 0.85}, Eigen::Vector3d(NAN, 0.5, 1.7)}));
  // With a lower edge at -30° (rig.lidar_fov) the beams reach that box's whole height.
  c.fov.min_elevation_deg = -30.0;
  EXPECT_TRUE(c.covers(Box3{{1.15, 0, 0.15}, Eigen::Vector3d(0.3, 0.3, 0.3)}));
  EXPECT_NEAR(LidarFov{}.solidAngle(), 5.72, 0.005);  // the Mid-360's band
}

TEST(Fusion, MatchedVisualAndLidarBoxesBecomeOneEnclosingBox) {
  FusionInput in;
  in.lidar.push_back(boxOnly(Box3{{3, 0, 0.9}, {0.5, 0.5, 1.8}}, kFromLidar));
  in.visual.push_back(boxOnly(Box3{{3.1, 0.05, 0.85}, {0.5, 0.5, 1.7}}, kFromDepth));
  FusionConfig config;
  config.fused_box = FusedBox::kEnclosing;
  const FusionResult r = fuse(in, config, WholeBoxConfig{});
  ASSERT_EQ(r.detections.size(), 1u);
  EXPECT_EQ(r.stats.fused, 1);
  const Box3 expected = enclosing(in.lidar[0].box, in.visual[0].box);
  EXPECT_TRUE(r.detections[0].box.center.isApprox(expected.center));
  EXPECT_TRUE(r.detections[0].box.size.isApprox(expected.size));
  EXPECT_EQ(r.detections[0].sources, kFromLidar | kFromDepth);
  config.fused_box = FusedBox::kLidar;
  EXPECT_TRUE(fuse(in, config, {}).detections[0].box.size.isApprox(in.lidar[0].box.size));
}

TEST(Fusion, UnconfirmedVisualBoxInsideLidarCoverageIsDropped) {
  FusionInput in;
  in.lidar.push_back(boxOnly(Box3{{3, 0, 0.9}, {0.5, 0.5, 1.8}}, kFromLidar));
  in.visual.push_back(boxOnly(Box3{{2.5, 1.5, 0.8}, {0.6, 0.6, 1.6}}, kFromDepth));  // no LiDAR
  in.visual.push_back(boxOnly(Box3{{0.8, 0, 0.15}, {0.3, 0.3, 0.3}}, kFromDepth));   // below beams
  in.viewpoint = Eigen::Vector3d(0, 0, 0.5);  // the LiDAR, 0.5 m up
  FusionConfig config;
  const FusionResult r = fuse(in, config, WholeBoxConfig{});
  EXPECT_EQ(r.stats.dropped_visual, 1);
  EXPECT_EQ(r.stats.kept_visual, 1);
  ASSERT_EQ(r.detections.size(), 2u);  // the LiDAR box and the box the LiDAR cannot see
  EXPECT_NEAR(r.detections[1].box.center.x(), 0.8, 1e-12);
  config.keep_unconfirmed_visual = true;  // the reference's behaviour
  EXPECT_EQ(fuse(in, config, WholeBoxConfig{}).detections.size(), 3u);
  in.have_lidar = false;  // camera mode: nothing to confirm with
  config.keep_unconfirmed_visual = false;
  EXPECT_EQ(fuse(in, config, WholeBoxConfig{}).detections.size(), 3u);
}

TEST(Fusion, BoxCoveringTwoPeopleSideBySideIsSplitByTheirPersonBoxes) {
  Cloud both = personPoints(4.0, 0.35);
  const Cloud right = personPoints(4.0, -0.35);
  both.insert(both.end(), right.begin(), right.end());
  FusionInput in;
  in.lidar.push_back(detectionOf(both, kFromLidar));
  in.views.push_back(forwardView({personBox(4.0, 0.35), personBox(4.0, -0.35)}));
  const FusionResult r = fuse(in, FusionConfig{}, WholeBoxConfig{});
  EXPECT_EQ(r.stats.split, 1);
  ASSERT_EQ(r.detections.size(), 2u);
  std::vector<double> ys{r.detections[0].box.center.y(), r.detections[1].box.center.y()};
  std::sort(ys.begin(), ys.end());
  EXPECT_NEAR(ys[0], -0.35, 0.08);
  EXPECT_NEAR(ys[1], 0.35, 0.08);
  for (const Detection& d : r.detections) {
    EXPECT_TRUE(d.person);
    EXPECT_NEAR(d.box.size.y(), 0.5, 0.15);  // one person wide, not two
  }
  // One 2D box only: no split, the box is kept whole.
  in.views[0].boxes.resize(1);
  EXPECT_EQ(fuse(in, FusionConfig{}, WholeBoxConfig{}).detections.size(), 1u);
}

TEST(Fusion, PersonBehindAnotherDoesNotSplitTheFrontOne) {
  FusionInput in;
  in.lidar.push_back(detectionOf(personPoints(3.0, 0.0), kFromLidar));
  // The front person's box, and a farther person's smaller box in the same columns.
  in.views.push_back(forwardView({personBox(3.0, 0.0), personBox(6.0, 0.05)}));
  const FusionResult r = fuse(in, FusionConfig{}, WholeBoxConfig{});
  EXPECT_EQ(r.stats.split, 0);
  ASSERT_EQ(r.detections.size(), 1u);
  EXPECT_TRUE(r.detections[0].person);
}

TEST(Fusion, EachPersonBoxConfirmsOneBoxOnly) {
  FusionInput in;
  in.lidar.push_back(detectionOf(personPoints(3.0, 0.0), kFromLidar));  // the person
  in.lidar.push_back(detectionOf(personPoints(3.6, 0.1), kFromLidar));  // a pillar behind
  in.views.push_back(forwardView({personBox(3.0, 0.0)}));
  FusionConfig config;
  config.split_coverage = 1.0;  // judge the person check alone
  const FusionResult r = fuse(in, config, WholeBoxConfig{});
  ASSERT_EQ(r.detections.size(), 2u);
  EXPECT_TRUE(r.detections[0].person);
  EXPECT_FALSE(r.detections[1].person);
  EXPECT_EQ(r.stats.persons, 1);
}

TEST(Fusion, SecondCameraConfirmsWhatTheFirstDoesNotSee) {
  FusionInput in;
  in.lidar.push_back(detectionOf(personPoints(3.0, 0.0), kFromLidar));
  in.views.push_back(forwardView({}));                     // sees nobody
  in.views.push_back(forwardView({personBox(3.0, 0.0)}));  // a second camera that does
  const FusionResult r = fuse(in, FusionConfig{}, WholeBoxConfig{});
  ASSERT_EQ(r.detections.size(), 1u);
  EXPECT_TRUE(r.detections[0].person);
  EXPECT_TRUE(r.detections[0].sources & kFromColor);
}

TEST(Fusion, EmptyInputsGiveNoBoxes) {
  EXPECT_TRUE(fuse(FusionInput{}, FusionConfig{}, WholeBoxConfig{}).detections.empty());
  FusionInput in;
  in.views.push_back(forwardView({Box2{0, 0, 10, 10}}));
  EXPECT_TRUE(fuse(in, FusionConfig{}, WholeBoxConfig{}).detections.empty());
}
