// A simulated run written to a bag and read back: the same messages and stamps per stream,
// points and depths within the wire format's precision, the same rig from the bag.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <opencv2/core.hpp>

#include "lvdot/core/depth_pixels.hpp"
#include "ros_fixtures.hpp"

using namespace lvdot;
using namespace lvdot::ros1;
using namespace lvdot::ros1::testing;

namespace {

// What the simulator sends, kept for comparison (a second, identical simulator).
struct Expected {
  Stamps stamps;
  std::map<double, Cloud> scans;
  std::map<double, cv::Mat> depth;
};

Expected expectedRun() {
  Expected out;
  sim::Simulator simulator = officeRun();
  while (const auto m = simulator.next()) {
    out.stamps.add(*m);
    if (const auto* s = std::get_if<LidarScan>(&*m)) out.scans[s->stamp] = s->points;
    if (const auto* d = std::get_if<DepthFrame>(&*m)) out.depth[d->stamp] = d->depth;
  }
  return out;
}

bool samePoint(const Point& a, const Point& b) {
  for (int i = 0; i < 3; ++i)
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  return true;
}

}  // namespace

TEST(RosBag, SimulatedRunRoundTrip) {
  TempDir dir;
  const std::string path = dir.file("office.bag");
  sim::Simulator simulator = officeRun();
  std::vector<double> det_stamps;
  const SimulationBagSummary summary = writeSimulationBag(
      path, simulator, {}, {}, [&](const Detections2D& d) { det_stamps.push_back(d.stamp); });
  const Expected expected = expectedRun();
  EXPECT_EQ(summary.odometry, 200);
  EXPECT_EQ(summary.scans, 20);
  EXPECT_EQ(summary.depth_frames, 30);
  EXPECT_EQ(summary.detections, 30);
  EXPECT_EQ(det_stamps, expected.stamps.of[4]);  // Detections2D went to the callback

  BagReader reader(path);
  EXPECT_TRUE(reader.indexed());
  EXPECT_TRUE(reader.hasLidar());
  EXPECT_TRUE(reader.hasDepth());
  EXPECT_FALSE(reader.hasColor());  // simulated color frames are detections only
  EXPECT_EQ(reader.odometryTopic(), "/odom");
  EXPECT_TRUE(reader.warnings().empty()) << reader.warnings().front();

  Stamps got;
  double last_stamp = 0.0, last_progress = 0.0;
  std::size_t scans_checked = 0, depth_checked = 0;
  while (const auto m = reader.next()) {
    got.add(*m);
    EXPECT_GE(stampOf(*m), last_stamp);  // header-stamp order
    last_stamp = stampOf(*m);
    EXPECT_GE(reader.progress(), last_progress);
    last_progress = reader.progress();
    if (const auto* s = std::get_if<LidarScan>(&*m)) {
      const Cloud& want = expected.scans.at(s->stamp);
      ASSERT_EQ(s->points.size(), want.size());
      for (std::size_t i = 0; i < want.size(); ++i)
        ASSERT_TRUE(samePoint(s->points[i], want[i])) << "scan " << s->stamp << " point " << i;
      ++scans_checked;
    }
    if (const auto* d = std::get_if<DepthFrame>(&*m)) {
      const cv::Mat& want = expected.depth.at(d->stamp);
      ASSERT_EQ(d->depth.size(), want.size());
      EXPECT_EQ(d->depth.type(), CV_16UC1);  // the bag's millimetres, kept as they are
      EXPECT_EQ(d->metres_per_unit, 0.001f);
      EXPECT_LE(cv::norm(depthMetres(*d), want, cv::NORM_INF), 0.0005 + 1e-6);  // mm rounding
      ++depth_checked;
    }
  }
  EXPECT_EQ(reader.progress(), 1.0);
  for (int s = 0; s < 4; ++s) EXPECT_EQ(got.of[s], expected.stamps.of[s]) << "stream " << s;
  EXPECT_TRUE(got.of[4].empty());
  EXPECT_EQ(scans_checked, 20u);
  EXPECT_EQ(depth_checked, 30u);
  const TopicCounts& odom = reader.counts().at("/odom");
  EXPECT_EQ(odom.read, 200);
  EXPECT_EQ(odom.late + odom.invalid, 0);
  EXPECT_EQ(reader.counts().at("/livox/lidar").read, 20);
  EXPECT_EQ(reader.counts().at("/camera/depth/image_rect_raw").read, 30);
}

TEST(RosBag, RigAndFramesComeFromTheBag) {
  TempDir dir;
  const std::string path = dir.file("rig.bag");
  // A rig unlike the configuration's defaults, so nothing can come from the fallback.
  SensorRig rig = sim::defaultRig();
  rig.body_from_lidar = makePose(0.05, -0.02, 0.3, 0.1);
  rig.cameras[0].body_from_color.translation().y() = -0.035;
  rig.cameras[0].depth = PinholeCamera{390.5, 391.25, 321.0, 238.5, 640, 480};
  rig.cameras[0].color = PinholeCamera{610.0, 611.0, 330.0, 250.0, 1280, 720};
  FrameIds frames;
  frames.body = "body";
  frames.lidar = "mid360";
  {
    BagWriter writer(path, rig, {}, frames);
    writer.write(OdometryMsg{1700000000.0, Pose::Identity()});
    writer.write(LidarScan{1700000000.05, {{1, 2, 3}}, {}});
    writer.write(DepthFrame{1700000000.06, cv::Mat(480, 640, CV_32FC1, cv::Scalar(1.5))});
    writer.writeColorInfo(1700000000.07);
    writer.write(OdometryMsg{1700000000.1, Pose::Identity()});
    EXPECT_FALSE(writer.write(Detections2D{}));
    EXPECT_EQ(writer.messages(), 7);  // tf_static, 2 odometry, scan, depth + info, color info
  }
  BagReader reader(path);
  EXPECT_EQ(reader.frames().body, "body");  // the odometry's child frame
  EXPECT_EQ(reader.frames().world, "map");
  EXPECT_EQ(reader.frames().lidar, "mid360");
  EXPECT_EQ(reader.frames().cameras[0].depth, "camera_depth_optical_frame");
  EXPECT_EQ(reader.frames().cameras[0].color, "camera_color_optical_frame");
  const RigSources& from = reader.rigSources();
  ASSERT_EQ(from.cameras.size(), 1u);
  const CameraSources& cam = from.cameras[0];
  EXPECT_TRUE(from.lidar_extrinsics && cam.depth_extrinsics && cam.color_extrinsics);
  EXPECT_TRUE(cam.depth_intrinsics && cam.color_intrinsics);
  const SensorRig& got = reader.rig();
  EXPECT_TRUE(got.body_from_lidar.isApprox(rig.body_from_lidar, 1e-12));
  EXPECT_TRUE(got.cameras[0].body_from_depth.isApprox(rig.cameras[0].body_from_depth, 1e-12));
  EXPECT_TRUE(got.cameras[0].body_from_color.isApprox(rig.cameras[0].body_from_color, 1e-12));
  for (const auto& [a, b] : {std::pair(got.cameras[0].depth, rig.cameras[0].depth),
                             std::pair(got.cameras[0].color, rig.cameras[0].color)}) {
    EXPECT_EQ(a.fx, b.fx);
    EXPECT_EQ(a.fy, b.fy);
    EXPECT_EQ(a.cx, b.cx);
    EXPECT_EQ(a.cy, b.cy);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
  }
  // Ignored sensors are not streamed; a frame name given as an option wins.
  BagReaderOptions options;
  options.depth = Use::kIgnore;
  options.frames.lidar = "elsewhere";
  BagReader partial(path, options);
  EXPECT_FALSE(partial.hasDepth());
  EXPECT_FALSE(partial.rigSources().lidar_extrinsics);  // no chain body → elsewhere
  EXPECT_TRUE(partial.rig().body_from_lidar.isApprox(RigConfig{}.toRig().body_from_lidar));
  ASSERT_EQ(partial.warnings().size(), 1u);
  EXPECT_NE(partial.warnings()[0].find("'elsewhere'"), std::string::npos);
  const Stamps stamps = readAll(partial);
  EXPECT_EQ(stamps.of[1].size(), 1u);
  EXPECT_TRUE(stamps.of[2].empty());
  EXPECT_EQ(stamps.total, 3);
}
