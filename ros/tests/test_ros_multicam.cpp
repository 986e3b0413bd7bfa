// Two RGB-D cameras through a bag: each camera on its own topics and frames, its
// intrinsics and mount read back, a camera the bag lacks taken from the configuration,
// and the pipeline tracking from the bag exactly as from the simulator.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <opencv2/core.hpp>

#include "camera_expect.hpp"
#include "lvdot/core/depth_pixels.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "ros_fixtures.hpp"

using namespace lvdot;
using namespace lvdot::ros1;
using namespace lvdot::ros1::testing;

namespace {

using test::expectSameCamera;

constexpr double kT0 = 1700000000.0;

CameraTopics topicsOf(const std::string& name) {
  return {"/" + name + "/depth/image_rect_raw", "/" + name + "/depth/camera_info",
          "/" + name + "/color/image_raw", "/" + name + "/color/camera_info"};
}

// The configuration: a front and a rear camera, both with the default mount and
// intrinsics, so that nothing the bag provides can be mistaken for the fallback.
RigConfig twoCameraConfig() {
  RigConfig rig;
  rig.cameras.resize(2);
  rig.cameras[0].name = "front";
  rig.cameras[0].topics = topicsOf("front");
  rig.cameras[1].name = "rear";
  rig.cameras[1].topics = topicsOf("rear");
  return rig;
}

// What the simulator renders and the bag records: the front camera with other intrinsics
// than the configuration's, and a rear camera of 424×240 depth looking back. Rotations by
// quarter turns survive the quaternions of /tf_static exactly.
SensorRig writtenRig() {
  SensorRig rig = sim::defaultRig();
  CameraRig& front = rig.cameras[0];
  front.depth = PinholeCamera{390.5, 391.25, 321.0, 238.5, 640, 480};
  front.color = PinholeCamera{610.0, 611.0, 322.0, 241.0, 640, 480};
  front.body_from_color.translation().y() = -0.015;
  CameraRig rear;
  rear.name = "rear";
  Eigen::Matrix3d back;  // optical z along body -x, x along body +y, y down
  back << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  rear.body_from_depth.linear() = back;
  rear.body_from_depth.translation() = Eigen::Vector3d(-0.12, 0.0, 0.05);
  rear.depth = PinholeCamera{211.5, 212.25, 212.0, 120.5, 424, 240};
  rear.body_from_color = rear.body_from_depth;
  rear.body_from_color.translation().y() = 0.015;
  rear.color = PinholeCamera{305.0, 306.0, 160.0, 120.0, 320, 240};
  rig.cameras.push_back(rear);
  return rig;
}

sim::Simulator twoCameraRun() {
  sim::SimOptions options;
  options.duration = 2.0;
  return sim::Simulator("office", 1, writtenRig(), options);
}

// The two-camera run written once per process (ctest runs each test in its own), removed
// at exit.
struct TwoCameraBag {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("lvdot_ros_multicam_" + std::to_string(::getpid()));
  std::string path = (dir / "two.bag").string();
  SimulationBagSummary summary;
  std::vector<Detections2D> detections;

  TwoCameraBag() {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    sim::Simulator simulator = twoCameraRun();
    summary = writeSimulationBag(
        path, simulator, {}, {}, [&](const Detections2D& d) { detections.push_back(d); },
        twoCameraConfig().cameraTopics());
  }
  ~TwoCameraBag() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

const TwoCameraBag& twoCameraBag() {
  static const TwoCameraBag bag;
  return bag;
}

std::map<std::string, std::size_t> topicCounts(const BagReader& reader) {
  std::map<std::string, std::size_t> out;
  for (const TopicInfo& t : reader.topics()) out[t.topic] = t.messages;
  return out;
}

std::string errorOf(const std::string& path, const BagReaderOptions& options) {
  try {
    BagReader reader(path, options);
  } catch (const BagError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

void append(std::vector<ObstacleFrame>& out, std::vector<ObstacleFrame> frames) {
  for (ObstacleFrame& f : frames) out.push_back(std::move(f));
}

}  // namespace

TEST(RosMultiCamera, EachCameraRoundTripsOnItsOwnTopicsAndFrames) {
  const TwoCameraBag& bag = twoCameraBag();
  EXPECT_EQ(bag.summary.odometry, 200);
  EXPECT_EQ(bag.summary.scans, 20);
  EXPECT_EQ(bag.summary.depth_frames, 60);  // 30 per camera
  EXPECT_EQ(bag.summary.detections, 60);
  BagReaderOptions options;
  options.rig = twoCameraConfig();
  BagReader reader(bag.path, options);
  EXPECT_TRUE(reader.warnings().empty()) << reader.warnings().front();

  const auto topics = topicCounts(reader);
  for (const char* camera : {"front", "rear"}) {
    const CameraTopics t = topicsOf(camera);
    for (const std::string& topic : {t.depth, t.depth_info, t.color_info})
      EXPECT_EQ(topics.count(topic) ? topics.at(topic) : 0u, 30u) << topic;
    EXPECT_EQ(topics.count(t.color), 0u);  // simulated color frames are detections only
  }
  EXPECT_EQ(topics.count(CameraTopics{}.depth), 0u);  // nothing on the default topics
  EXPECT_TRUE(reader.hasDepth(0) && reader.hasDepth(1));
  EXPECT_FALSE(reader.hasDepth(2));
  EXPECT_FALSE(reader.hasColor(0) || reader.hasColor(1));

  // Intrinsics from each camera's camera_info, mounts from tf_static.
  const SensorRig want = writtenRig();
  const SensorRig& got = reader.rig();
  const RigSources& from = reader.rigSources();
  ASSERT_EQ(got.cameras.size(), 2u);
  ASSERT_EQ(from.cameras.size(), 2u);
  EXPECT_TRUE(from.lidar_extrinsics);
  EXPECT_TRUE(got.body_from_lidar.isApprox(want.body_from_lidar, 1e-12));
  for (std::size_t i = 0; i < 2; ++i) {
    const CameraSources& s = from.cameras[i];
    EXPECT_TRUE(s.depth_extrinsics && s.color_extrinsics) << i;
    EXPECT_TRUE(s.depth_intrinsics && s.color_intrinsics) << i;
    EXPECT_EQ(got.cameras[i].name, want.cameras[i].name);
    EXPECT_TRUE(got.cameras[i].body_from_depth.isApprox(want.cameras[i].body_from_depth, 1e-12))
        << i;
    EXPECT_TRUE(got.cameras[i].body_from_color.isApprox(want.cameras[i].body_from_color, 1e-12))
        << i;
    expectSameCamera(got.cameras[i].depth, want.cameras[i].depth, "depth " + std::to_string(i));
    expectSameCamera(got.cameras[i].color, want.cameras[i].color, "color " + std::to_string(i));
  }
  // The writer's frames: the list's for camera 0, named after the camera past it.
  ASSERT_EQ(reader.frames().cameras.size(), 2u);
  EXPECT_EQ(reader.frames().cameras[0].depth, "camera_depth_optical_frame");
  EXPECT_EQ(reader.frames().cameras[0].color, "camera_color_optical_frame");
  EXPECT_EQ(reader.frames().cameras[1].depth, "rear_depth_optical_frame");
  EXPECT_EQ(reader.frames().cameras[1].color, "rear_color_optical_frame");

  // Depth frames: each camera's, in its size, at the simulator's stamps and depths.
  const sim::Simulator expected = twoCameraRun();
  std::vector<double> stamps[2];
  while (const auto m = reader.next()) {
    const auto* d = std::get_if<DepthFrame>(&*m);
    if (!d) continue;
    ASSERT_TRUE(d->camera == 0 || d->camera == 1) << d->camera;
    auto& mine = stamps[d->camera];
    const auto index = static_cast<std::int64_t>(mine.size());
    mine.push_back(d->stamp);
    const PinholeCamera& k = want.cameras[static_cast<std::size_t>(d->camera)].depth;
    ASSERT_EQ(d->depth.cols, k.width) << d->camera;
    ASSERT_EQ(d->depth.rows, k.height) << d->camera;
    EXPECT_EQ(d->stamp, expected.stampOf(sim::Simulator::kDepth, index));
    const cv::Mat want_depth = expected.depthFrame(index, d->camera).frame.depth;
    EXPECT_EQ(cv::norm(depthMetres(*d), want_depth, cv::NORM_INF), 0.0)  // both whole mm
        << "camera " << d->camera << " frame " << index;
  }
  EXPECT_EQ(stamps[0].size(), 30u);
  EXPECT_EQ(stamps[1], stamps[0]);
  EXPECT_EQ(reader.counts().at("/rear/depth/image_rect_raw").read, 30);
  EXPECT_EQ(reader.counts().at("/rear/depth/image_rect_raw").invalid, 0);
}

TEST(RosMultiCamera, ACameraTheBagLacksComesFromTheConfiguration) {
  TempDir dir;
  const std::string path = dir.file("front_only.bag");
  SensorRig front_only = writtenRig();
  front_only.cameras.resize(1);
  {
    BagWriter writer(path, front_only, {}, {}, {topicsOf("front")});
    writer.write(OdometryMsg{kT0, Pose::Identity()});
    writer.write(LidarScan{kT0 + 0.05, {{1, 2, 3}}, {}});
    writer.write(DepthFrame{kT0 + 0.06, cv::Mat(480, 640, CV_32FC1, cv::Scalar(1.5)), 0});
    writer.writeColorInfo(kT0 + 0.07, 0);
    writer.write(OdometryMsg{kT0 + 0.1, Pose::Identity()});
  }
  BagReaderOptions options;
  options.rig = twoCameraConfig();
  BagReader reader(path, options);  // Use::kIfPresent: an absent camera is not used
  EXPECT_TRUE(reader.hasDepth(0));
  EXPECT_FALSE(reader.hasDepth(1));
  EXPECT_FALSE(reader.hasColor(1));
  const RigSources& from = reader.rigSources();
  ASSERT_EQ(from.cameras.size(), 2u);
  const CameraSources& front = from.cameras[0];
  const CameraSources& rear = from.cameras[1];
  EXPECT_TRUE(front.depth_extrinsics && front.color_extrinsics);
  EXPECT_TRUE(front.depth_intrinsics && front.color_intrinsics);
  EXPECT_FALSE(rear.depth_extrinsics || rear.color_extrinsics);
  EXPECT_FALSE(rear.depth_intrinsics || rear.color_intrinsics);
  ASSERT_EQ(reader.rig().cameras.size(), 2u);
  const CameraRig& got = reader.rig().cameras[1];
  const CameraRig fallback = options.rig.toRig().cameras[1];
  EXPECT_EQ(got.name, "rear");
  EXPECT_EQ(got.body_from_depth.matrix(), fallback.body_from_depth.matrix());
  EXPECT_EQ(got.body_from_color.matrix(), fallback.body_from_color.matrix());
  expectSameCamera(got.depth, fallback.depth, "rear depth");
  expectSameCamera(got.color, fallback.color, "rear color");
  expectSameCamera(reader.rig().cameras[0].depth, front_only.cameras[0].depth, "front depth");
  const Stamps stamps = readAll(reader);
  EXPECT_EQ(stamps.of[2].size(), 1u);

  // Required, the missing camera is an error that names it, its topic and the bag's topics.
  options.depth = Use::kRequire;
  const std::string e = errorOf(path, options);
  EXPECT_TRUE(contains(e, path)) << e;
  EXPECT_TRUE(contains(e, "no camera 'rear' depth topic '/rear/depth/image_rect_raw'")) << e;
  EXPECT_TRUE(contains(e, "/front/depth/image_rect_raw  sensor_msgs/Image  (1 messages)")) << e;
  options.rig.cameras.resize(1);  // the front camera alone is there
  EXPECT_EQ(errorOf(path, options), "");
  options.color = Use::kRequire;  // …but it has no color images
  EXPECT_TRUE(
      contains(errorOf(path, options), "camera 'front' color topic '/front/color/image_raw'"));
}

TEST(RosMultiCamera, WriterChecksCamerasAndTheirFrames) {
  TempDir dir;
  const SensorRig rig = writtenRig();
  const std::vector<CameraTopics> topics = twoCameraConfig().cameraTopics();
  FrameIds frames;
  frames.cameras = {{"f_depth", "f_color"}, {"r_depth", "r_color"}};
  const std::string path = dir.file("frames.bag");
  {
    BagWriter writer(path, rig, {}, frames, topics);
    writer.write(OdometryMsg{kT0, Pose::Identity()});
    writer.write(DepthFrame{kT0 + 0.01, cv::Mat(240, 424, CV_32FC1, cv::Scalar(2.0)), 1});
    writer.writeColorInfo(kT0 + 0.02, 1);
    EXPECT_EQ(writer.messages(), 5);  // tf_static, odometry, depth + info, color info
    EXPECT_THROW(
        writer.write(DepthFrame{kT0 + 0.03, cv::Mat(480, 640, CV_32FC1, cv::Scalar(1.0)), 2}),
        BagError);
    EXPECT_THROW(writer.writeColorInfo(kT0 + 0.03, -1), BagError);
    EXPECT_EQ(writer.messages(), 5);
    writer.write(OdometryMsg{kT0 + 0.1, Pose::Identity()});
  }
  BagReaderOptions options;
  options.rig = twoCameraConfig();
  BagReader reader(path, options);
  EXPECT_FALSE(reader.hasDepth(0));  // camera 0 wrote nothing
  EXPECT_TRUE(reader.hasDepth(1));
  EXPECT_EQ(reader.frames().cameras[1].depth, "r_depth");
  EXPECT_EQ(reader.frames().cameras[1].color, "r_color");
  EXPECT_TRUE(reader.rigSources().cameras[1].depth_extrinsics);
  EXPECT_TRUE(
      reader.rig().cameras[1].body_from_depth.isApprox(rig.cameras[1].body_from_depth, 1e-12));
  EXPECT_TRUE(
      reader.rig().cameras[1].body_from_color.isApprox(rig.cameras[1].body_from_color, 1e-12));
  const Stamps stamps = readAll(reader);
  EXPECT_EQ(stamps.of[2].size(), 1u);
  EXPECT_EQ(reader.counts().at("/rear/depth/image_rect_raw").read, 1);

  // Fewer topic sets than cameras; one frame for a camera whose depth and color differ.
  EXPECT_THROW(BagWriter(dir.file("few.bag"), rig, {}, {}, {topics[0]}), BagError);
  frames.cameras[1] = {"r_both", "r_both"};
  BagWriter shared(dir.file("shared.bag"), rig, {}, frames, topics);
  try {
    shared.write(OdometryMsg{kT0, Pose::Identity()});
    ADD_FAILURE() << "no error";
  } catch (const BagError& e) {
    EXPECT_TRUE(contains(e.what(), "'rear' share the frame 'r_both'")) << e.what();
  }
}

TEST(RosMultiCamera, CamerasNeedFramesAndTopicsOfTheirOwn) {
  TempDir dir;
  const SensorRig rig = writtenRig();
  std::vector<CameraTopics> topics = twoCameraConfig().cameraTopics();
  // A second camera named "camera" would default to the first one's frames.
  SensorRig clash = rig;
  clash.cameras[1].name = "camera";
  FrameIds one;
  one.cameras.resize(1);
  try {
    BagWriter(dir.file("clash.bag"), clash, {}, one, topics);
    ADD_FAILURE() << "no error";
  } catch (const BagError& e) {
    EXPECT_TRUE(contains(e.what(), "'camera_depth_optical_frame'")) << e.what();
  }
  FrameIds lidar_frame;
  lidar_frame.cameras = {{"f_depth", "f_color"}, {"livox_frame", "r_color"}};
  EXPECT_THROW(BagWriter(dir.file("lidar.bag"), rig, {}, lidar_frame, topics), BagError);
  std::vector<CameraTopics> same = topics;
  same[1].depth = same[0].depth;
  EXPECT_THROW(BagWriter(dir.file("topics.bag"), rig, {}, {}, same), BagError);
  // The reader refuses two cameras on one topic rather than give one's frames to the other.
  BagReaderOptions options;
  options.rig = twoCameraConfig();
  options.rig.cameras[1].topics.depth = options.rig.cameras[0].topics.depth;
  const std::string error = errorOf(twoCameraBag().path, options);
  EXPECT_TRUE(contains(error, "camera 'front' depth and camera 'rear' depth")) << error;
}

TEST(RosMultiCamera, PipelineFromTheBagTracksAsFromTheSimulator) {
  const TwoCameraBag& bag = twoCameraBag();
  Config config;
  config.rig = twoCameraConfig();

  sim::Simulator simulator = twoCameraRun();
  Config direct_config = config;
  direct_config.rig.update(simulator.rig());
  Pipeline direct(direct_config, Mode::kCamera);
  std::vector<ObstacleFrame> want;
  while (const auto m = simulator.next()) append(want, direct.process(*m));
  append(want, direct.flush());

  // As `lvdot run --bag --det2d` does: the 2D boxes join the bag's messages by stamp.
  BagReaderOptions options;
  options.rig = config.rig;
  BagReader reader(bag.path, options);
  Config bag_config = config;
  bag_config.rig.update(reader.rig());
  Pipeline replay(bag_config, Mode::kCamera);
  std::vector<ObstacleFrame> got;
  std::size_t next = 0;
  const std::vector<Detections2D>& boxes = bag.detections;
  while (const auto m = reader.next()) {
    while (next < boxes.size() && boxes[next].stamp <= stampOf(*m))
      append(got, replay.process(boxes[next++]));
    append(got, replay.process(*m));
  }
  while (next < boxes.size()) append(got, replay.process(boxes[next++]));
  append(got, replay.flush());

  EXPECT_EQ(replay.counters().depth_processed, 60);  // both cameras' frames
  EXPECT_EQ(replay.counters().boxes_processed, 60);
  EXPECT_EQ(direct.counters().depth_processed, 60);
  // The same frames and tracks; the boxes within rounding, as the odometry's pose went
  // through a quaternion (1e-17 apart).
  ASSERT_EQ(got.size(), want.size());
  std::size_t obstacles = 0;
  double worst = 0.0;
  for (std::size_t f = 0; f < want.size(); ++f) {
    ASSERT_EQ(got[f].stamp, want[f].stamp) << f;
    ASSERT_EQ(got[f].obstacles.size(), want[f].obstacles.size()) << "frame " << f;
    for (std::size_t i = 0; i < want[f].obstacles.size(); ++i) {
      const Obstacle& a = got[f].obstacles[i];
      const Obstacle& b = want[f].obstacles[i];
      EXPECT_EQ(a.id, b.id) << "frame " << f << " obstacle " << i;
      EXPECT_EQ(a.dynamic, b.dynamic) << "frame " << f << " obstacle " << i;
      EXPECT_EQ(a.person, b.person) << "frame " << f << " obstacle " << i;
      EXPECT_EQ(a.age, b.age) << "frame " << f << " obstacle " << i;
      for (const auto& [x, y] :
           {std::pair(a.box.center, b.box.center), std::pair(a.box.size, b.box.size),
            std::pair(a.velocity, b.velocity)})
        worst = std::max(worst, (x - y).cwiseAbs().maxCoeff());
    }
    obstacles += want[f].obstacles.size();
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_GT(obstacles, 0u);  // the comparison is of something
}
