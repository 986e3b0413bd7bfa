// The video's parts without a file: boxes reprojected into a camera, clipped when behind it,
// the frame's layout, and images paired with the tracks at their stamps.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "lvdot/io/result_sink.hpp"
#include "lvdot/viz/box_projection.hpp"
#include "lvdot/viz/camera_shots.hpp"
#include "lvdot/viz/video_frame.hpp"

namespace lvdot {
namespace {

// 100 × 80 pixels, focal 100 px: a point (x, y, z) of the optical frame lands at
// (50 + 100 x / z, 40 + 100 y / z).
PinholeCamera smallCamera() {
  PinholeCamera c;
  c.fx = c.fy = 100.0;
  c.cx = 50.0;
  c.cy = 40.0;
  c.width = 100;
  c.height = 80;
  return c;
}

Box3 box(const Eigen::Vector3d& center, const Eigen::Vector3d& size) {
  Box3 b;
  b.center = center;
  b.size = size;
  return b;
}

Obstacle obstacle(int id, const Box3& b, bool dynamic) {
  Obstacle o;
  o.id = id;
  o.box = b;
  o.dynamic = dynamic;
  return o;
}

TEST(BoxProjection, BoxInFrontProjectsToItsPixels) {
  // x, y in [-0.5, 0.5] at z 4 and 6: the near face spans u 37.5–62.5, v 27.5–52.5, the
  // far one u 41.67–58.33, v 31.67–48.33; all inside the image, all 12 edges.
  const auto edges = projectBoxEdges(box({0, 0, 5}, {1, 1, 2}), Pose::Identity(), smallCamera());
  ASSERT_EQ(edges.size(), 12u);
  double u_min = 1e9, u_max = -1e9, v_min = 1e9, v_max = -1e9;
  int near_corners = 0;
  for (const Segment2& s : edges)
    for (const cv::Point2d& p : {s.a, s.b}) {
      u_min = std::min(u_min, p.x);
      u_max = std::max(u_max, p.x);
      v_min = std::min(v_min, p.y);
      v_max = std::max(v_max, p.y);
      if (std::abs(std::abs(p.x - 50.0) - 12.5) < 1e-9 &&
          std::abs(std::abs(p.y - 40.0) - 12.5) < 1e-9)
        ++near_corners;
    }
  EXPECT_NEAR(u_min, 37.5, 1e-9);
  EXPECT_NEAR(u_max, 62.5, 1e-9);
  EXPECT_NEAR(v_min, 27.5, 1e-9);
  EXPECT_NEAR(v_max, 52.5, 1e-9);
  EXPECT_EQ(near_corners, 12);  // 4 near corners, each the end of 3 edges
}

TEST(BoxProjection, CameraPoseMovesTheProjection) {
  // The camera 1 m to the right (+x) of the box: the box appears left of centre.
  const Pose world_from_camera = makePose({1, 0, 0}, Eigen::Quaterniond::Identity());
  const auto edges =
      projectBoxEdges(box({0, 0, 5}, {1, 1, 2}), world_from_camera.inverse(), smallCamera());
  ASSERT_EQ(edges.size(), 12u);
  for (const Segment2& s : edges) {
    EXPECT_LT(s.a.x, 50.0);
    EXPECT_LT(s.b.x, 50.0);
  }
  // Near face x in [-1.5, -0.5] at z 4: u from 12.5 to 37.5.
  double u_min = 1e9;
  for (const Segment2& s : edges) u_min = std::min({u_min, s.a.x, s.b.x});
  EXPECT_NEAR(u_min, 12.5, 1e-9);
}

TEST(BoxProjection, BoxBehindTheCameraIsNotDrawn) {
  EXPECT_TRUE(projectBoxEdges(box({0, 0, -5}, {1, 1, 2}), Pose::Identity(), smallCamera()).empty());
  cv::Mat image(80, 100, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_EQ(drawObstacles(image, {obstacle(1, box({0, 0, -5}, {1, 1, 2}), true)}, Pose::Identity(),
                          smallCamera()),
            0);
  EXPECT_EQ(cv::countNonZero(image.reshape(1)), 0);
}

TEST(BoxProjection, BoxAcrossTheCameraPlaneIsClippedToTheImage) {
  // z from -1 to 3: the edges along z are cut at the near plane; whatever is left lies in
  // the image, never mirrored from behind.
  const auto edges =
      projectBoxEdges(box({0.2, 0.1, 1}, {1, 1, 4}), Pose::Identity(), smallCamera());
  ASSERT_FALSE(edges.empty());
  EXPECT_LT(edges.size(), 12u);  // the face behind is gone
  for (const Segment2& s : edges)
    for (const cv::Point2d& p : {s.a, s.b}) {
      EXPECT_GE(p.x, 0.0);
      EXPECT_LE(p.x, 100.0);
      EXPECT_GE(p.y, 0.0);
      EXPECT_LE(p.y, 80.0);
    }
  // The far face (z = 3, x 0.2 ± 0.5, y 0.1 ± 0.5) is whole: its top-left corner is there.
  bool far_corner = false;
  for (const Segment2& s : edges)
    for (const cv::Point2d& p : {s.a, s.b})
      far_corner |=
          std::abs(p.x - (50.0 - 30.0 / 3)) < 1e-9 && std::abs(p.y - (40.0 - 40.0 / 3)) < 1e-9;
  EXPECT_TRUE(far_corner);
}

TEST(BoxProjection, DrawnInTheStatesColour) {
  cv::Mat image(80, 100, CV_8UC3, cv::Scalar(0, 0, 0));
  const Box3 b = box({0, 0, 5}, {1, 1, 2});
  ASSERT_EQ(drawObstacles(image, {obstacle(7, b, true)}, Pose::Identity(), smallCamera()), 1);
  // The near face's left edge at u 37.5 (drawn at 38), v 27.5–52.5: red (BGR 40, 40, 230)
  // at its middle.
  const cv::Vec3b px = image.at<cv::Vec3b>(40, 38);
  EXPECT_GT(px[2], 100);
  EXPECT_LT(px[0], px[2]);
  cv::Mat other(80, 100, CV_8UC3, cv::Scalar(0, 0, 0));
  drawObstacles(other, {obstacle(7, b, false)}, Pose::Identity(), smallCamera());
  const cv::Vec3b blue = other.at<cv::Vec3b>(40, 38);
  EXPECT_GT(blue[0], 100);  // static: blue (BGR 200, 120, 30)
  EXPECT_LT(blue[2], blue[0]);
}

TEST(BoxProjection, ScaledCameraHalvesThePixels) {
  const PinholeCamera c = scaledCamera(smallCamera(), 0.5);
  EXPECT_EQ(c.width, 50);
  EXPECT_EQ(c.height, 40);
  EXPECT_DOUBLE_EQ(c.fx, 50.0);
  EXPECT_DOUBLE_EQ(c.cx, 24.75);  // pixel centres: (50 + 0.5) / 2 - 0.5
}

TEST(VideoFrame, FrameHasTheLayoutsSize) {
  PinholeCamera camera = smallCamera();
  camera.width = 640;
  camera.height = 480;
  VideoConfig config;  // panels 240 high: camera 320 wide, bird's-eye 240, bar 18
  VideoScene scene;
  scene.camera = camera;
  scene.image = cv::Mat(480, 640, CV_32FC1, cv::Scalar(2.0f));
  scene.have_pose = true;
  scene.obstacles.obstacles = {obstacle(1, box({0, 0, 5}, {1, 1, 2}), true)};
  const cv::Mat frame = renderVideoFrame(scene, config);
  EXPECT_EQ(frame.cols, 560);
  EXPECT_EQ(frame.rows, 258);
  EXPECT_EQ(frame.type(), CV_8UC3);
  EXPECT_EQ(videoFrameSize(config, camera), cv::Size(560, 258));
  // Without an image (no camera stream) the frame keeps its size.
  scene.image = cv::Mat();
  const cv::Mat blank = renderVideoFrame(scene, config);
  EXPECT_EQ(blank.size(), frame.size());
  config.height = 361;  // odd heights are made even for the encoder
  EXPECT_EQ(renderVideoFrame(scene, config).size(), videoFrameSize(config, camera));
  EXPECT_EQ(videoFrameSize(config, camera).height % 2, 0);
  EXPECT_EQ(videoFrameSize(config, camera).width % 2, 0);
}

TEST(VideoFrame, DepthIsColouredAndNoReturnIsBlack) {
  cv::Mat depth(2, 2, CV_32FC1, cv::Scalar(0.0f));
  depth.at<float>(0, 1) = 1.0f;
  depth.at<float>(1, 0) = 7.0f;
  depth.at<float>(1, 1) = std::numeric_limits<float>::quiet_NaN();
  const cv::Mat picture = cameraPicture(depth, 8.0);
  ASSERT_EQ(picture.type(), CV_8UC3);
  EXPECT_EQ(picture.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(picture.at<cv::Vec3b>(1, 1), cv::Vec3b(0, 0, 0));
  const auto sum = [](const cv::Vec3b& v) { return v[0] + v[1] + v[2]; };
  EXPECT_GT(sum(picture.at<cv::Vec3b>(0, 1)), sum(picture.at<cv::Vec3b>(1, 0)));  // near brighter
}

ObstacleFrame frameAt(double stamp, int id) {
  ObstacleFrame f;
  f.stamp = stamp;
  f.obstacles = {obstacle(id, box({0, 0, 5}, {1, 1, 1}), false)};
  return f;
}

DepthFrame depthAt(double stamp) {
  DepthFrame d;
  d.stamp = stamp;
  d.depth = cv::Mat(4, 4, CV_32FC1, cv::Scalar(1.0f));
  return d;
}

TEST(CameraShots, ImageWaitsForTheTracksAtItsStampAndTakesTheNewestBefore) {
  CameraShotsConfig config;
  config.max_pose_gap = 0.2;
  CameraShots shots(config);
  shots.message(OdometryMsg{9.9, Pose::Identity()}, 0.0);
  shots.message(OdometryMsg{10.2, makePose(1, 0, 0, 0)}, 0.1);
  shots.frame(frameAt(10.0, 1), nullptr);
  shots.message(depthAt(10.1), 0.2);
  EXPECT_TRUE(shots.take().empty());  // the tracks at 10.1 may still come
  shots.frame(frameAt(10.1, 2), nullptr);
  const auto ready = shots.take();
  ASSERT_EQ(ready.size(), 1u);
  EXPECT_DOUBLE_EQ(ready[0].stamp, 10.1);
  EXPECT_EQ(ready[0].obstacles.obstacles.at(0).id, 2);
  EXPECT_DOUBLE_EQ(ready[0].progress, 0.2);
  ASSERT_TRUE(ready[0].world_from_body);
  EXPECT_NEAR(ready[0].world_from_body->translation().x(), 2.0 / 3.0, 1e-9);  // interpolated
  // An image whose tracks have come already is ready at once, with the newest before it.
  shots.frame(frameAt(10.3, 3), nullptr);
  shots.message(depthAt(10.2), 0.3);
  const auto late = shots.take();
  ASSERT_EQ(late.size(), 1u);
  EXPECT_EQ(late[0].obstacles.obstacles.at(0).id, 2);
  // Color images and other cameras are not this stream's.
  ColorImage color;
  color.stamp = 10.4;
  EXPECT_FALSE(shots.takes(color));
  DepthFrame other = depthAt(10.4);
  other.camera = 1;
  EXPECT_FALSE(shots.takes(other));
  // At the end what waits goes out with the newest tracks; without a pose, none.
  shots.message(depthAt(11.0), 0.9);
  const auto rest = shots.flush();
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].obstacles.obstacles.at(0).id, 3);
  EXPECT_FALSE(rest[0].world_from_body);
}

TEST(CameraShots, WithoutImagesEachFrameIsAShot) {
  CameraShotsConfig config;
  config.images = false;
  config.fixed_body = makePose(1, 2, 0, 0);
  CameraShots shots(config);
  EXPECT_FALSE(shots.takes(depthAt(1.0)));
  shots.frame(frameAt(1.0, 1), nullptr);
  shots.frame(frameAt(1.1, 2), nullptr);
  const auto ready = shots.take();
  ASSERT_EQ(ready.size(), 2u);
  EXPECT_TRUE(ready[0].image.empty());
  ASSERT_TRUE(ready[1].world_from_body);
  EXPECT_DOUBLE_EQ(ready[1].world_from_body->translation().y(), 2.0);
}

}  // namespace
}  // namespace lvdot

namespace lvdot {
namespace {

TEST(CameraShots, ColorStreamTakesTheCamerasColorImages) {
  CameraShotsConfig config;
  config.color = true;
  config.camera = 1;
  CameraShots shots(config);
  ColorImage color;
  color.stamp = 5.0;
  color.camera = 1;
  color.image = cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3));
  DepthFrame depth = depthAt(5.0);
  depth.camera = 1;
  EXPECT_TRUE(shots.takes(color));
  EXPECT_FALSE(shots.takes(depth));
  shots.message(depth, 0.1);
  shots.message(color, 0.2);
  shots.frame(frameAt(5.0, 4), nullptr);
  const auto ready = shots.take();
  ASSERT_EQ(ready.size(), 1u);
  EXPECT_EQ(ready[0].image.type(), CV_8UC3);
  EXPECT_EQ(ready[0].obstacles.obstacles.at(0).id, 4);
}

// A sink that fails on its second frame.
class FailingSink : public ResultSink {
 public:
  bool takes(const SensorMessage&) const override { return true; }
  void message(const SensorMessage&, double) override {}
  void frame(const ObstacleFrame&, std::shared_ptr<const Cloud>) override {
    if (++frames_ == 2) throw std::runtime_error("out.mp4: disk full");
  }
  void finish() override { finished_ = true; }
  int frames_ = 0;
  bool finished_ = false;
};

TEST(ResultSink, ErrorOnItsThreadComesBackToTheCaller) {
  auto sink = onOwnThread(std::make_unique<FailingSink>(), 2);
  try {
    for (int i = 0; i < 100; ++i) sink->frame(frameAt(i, 1), nullptr);
    sink->finish();
    FAIL() << "the error was lost";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "out.mp4: disk full");
  }
}

}  // namespace
}  // namespace lvdot
