// YOLO inside the pipeline on real photographs read from a ROS1 bag, as `lvdot run --mode
// camera` runs it (BagReader, the rig from the bag, Pipeline with makeYoloDetector, a
// tracks.jsonl). The photos are the darknet project's sample images as Debian's darknet
// package installs them (/usr/share/darknet/data): person.jpg (a woman, her dog and a
// horse) and horses.jpg (horses in a field, no one else). Each is the color stream of a
// robot standing still for 2.5 s at 10 Hz, at its own size (the color camera_info is the
// photo's), with a depth image synthesized to match: the photographed person or horse at
// 3 m, a floor, a wall behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "lvdot/color/yolo_detector.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "ros_fixtures.hpp"

using namespace lvdot;
using namespace lvdot::ros1;
using lvdot::ros1::testing::TempDir;

namespace {

constexpr double kDistance = 3.0;  // m, the object's depth along the optical axis
constexpr double kWall = 4.5;      // m, inside the depth range: the wall must be rejected
constexpr double kStart = 100.0, kRate = 10.0;
constexpr int kFrames = 25;

struct Scene {
  std::string photo;
  Box2 object;    // the object's outline in the photo, px, measured by eye
  double height;  // m, its height in the world: fixes the focal length
};

// person.jpg (640 × 424): hat top y 98, boots y 373, jacket x 191 to the glove at x 275
// (as in tests/test_yolo.cpp). A person of 1.75 m.
Scene personScene() {
  return {"/usr/share/darknet/data/person.jpg", {191, 98, 275, 373}, 1.75};
}

// horses.jpg (773 × 512): the grey horse on the right, ears y 210, hooves y 340, tail
// x 440 to the muzzle at x 595. 1.6 m to the ears.
Scene horseScene() {
  return {"/usr/share/darknet/data/horses.jpg", {440, 210, 595, 340}, 1.6};
}

// The photographed camera: the object `height` tall at kDistance, the principal point at
// the image centre, and the object's lowest row where the floor is at kDistance.
struct Camera {
  PinholeCamera color;
  double height = 0.0;  // m, of the optical centre above the floor
};

Camera cameraFor(const Scene& s, const cv::Size& size) {
  Camera c;
  const double f = (s.object.y2 - s.object.y1) * kDistance / s.height;
  c.color = {f, f, 0.5 * size.width, 0.5 * size.height, size.width, size.height};
  c.height = (s.object.y2 - c.color.cy) / f * kDistance;
  return c;
}

// The depth image of the scene: the object's outline at kDistance, the floor below the
// optical centre, the wall behind. Depth and color share a mount (checked by the caller),
// so a depth pixel's ray lands in the photo by the intrinsics alone.
cv::Mat depthImage(const Scene& s, const PinholeCamera& depth, const Camera& cam) {
  cv::Mat image(depth.height, depth.width, CV_32FC1);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const Eigen::Vector3d ray = depth.backProject(u, v, 1.0);
      double z = kWall;
      if (ray.y() > 0) z = std::min(z, cam.height / ray.y());
      const auto px = cam.color.project(ray);
      if (px && px->x() >= s.object.x1 && px->x() <= s.object.x2 && px->y() >= s.object.y1 &&
          px->y() <= s.object.y2)
        z = std::min(z, kDistance);
      image.at<float>(v, u) = static_cast<float>(z);
    }
  }
  return image;
}

struct Written {
  Camera camera;
  Eigen::Vector3d object;  // in the world: its face's centre (x, y), its half height (z)
};

// The bag: odometry at 50 Hz from 0.1 s before the first frame to 1 s after the last, and
// per frame a depth image and the photo.
Written writeBag(const Scene& s, const std::string& path) {
  const cv::Mat photo = cv::imread(s.photo, cv::IMREAD_COLOR);
  if (photo.empty())
    throw std::runtime_error(s.photo + " missing: install package darknet (scripts/install-deps)");
  SensorRig rig = RigConfig{}.toRig();
  CameraRig& cam = rig.cameras.at(0);
  if (!cam.body_from_color.isApprox(cam.body_from_depth))
    throw std::logic_error("the default camera's depth and color mounts differ");
  Written w{cameraFor(s, photo.size()), {}};
  cam.color = w.camera.color;
  const Pose body = makePose(0, 0, w.camera.height, 0);
  const cv::Mat depth = depthImage(s, cam.depth, w.camera);

  BagWriter bag(path, rig);
  for (int i = 0; i <= (kFrames + 10) * 5; ++i) {
    const double t = kStart - 0.1 + i / (5 * kRate);
    bag.write(OdometryMsg{t, body});
    if (i % 5 == 0 && i >= 5 && i < 5 * (kFrames + 1)) {
      bag.write(DepthFrame{t, depth.clone(), 0});
      bag.write(ColorImage{t, photo.clone(), 0});
    }
  }
  bag.close();
  // The outline's centre on its face at kDistance, half way up: the whole-object box
  // reaches the floor.
  const double u = 0.5 * (s.object.x1 + s.object.x2);
  const Eigen::Vector3d centre = w.camera.color.backProject(u, w.camera.color.cy, kDistance);
  w.object = body * cam.body_from_color * centre;
  w.object.z() = 0.5 * s.height;
  return w;
}

// `lvdot run --mode camera` on the bag, tracks.jsonl read back.
struct BagRun {
  PipelineCounters counters;
  std::vector<ObstacleFrame> frames;
  std::string warning;  // of makeYoloDetector
};

BagRun runCameraMode(const std::string& bag, const std::string& tracks) {
  Config config;
  BagReaderOptions o;
  o.topics = config.topics;
  o.rig = config.rig;
  o.lidar = Use::kIgnore;
  o.depth = Use::kRequire;
  o.color = Use::kRequire;
  BagReader reader(bag, o);
  config.rig.update(reader.rig());
  BagRun run;
  Pipeline pipeline(config, Mode::kCamera, makeYoloDetector(config.color, &run.warning));
  {
    TracksWriter out(tracks);
    while (const auto m = reader.next())
      for (const ObstacleFrame& f : pipeline.process(*m)) out.write(f);
    for (const ObstacleFrame& f : pipeline.flush()) out.write(f);
  }
  run.counters = pipeline.counters();
  ReadReport report;
  run.frames = readTracks(tracks, &report);
  EXPECT_EQ(report.skipped, 0) << tracks;
  return run;
}

// The one obstacle of frame `i`: at the photographed object, still.
void expectObject(const ObstacleFrame& f, std::size_t i, const Scene& s, const Written& w) {
  ASSERT_EQ(f.obstacles.size(), 1u) << "frame " << i << " at " << f.stamp;
  const Obstacle& o = f.obstacles[0];
  // The face the camera sees; how deep the object is, it cannot see.
  EXPECT_NEAR(o.box.center.x() - 0.5 * o.box.size.x(), w.object.x(), 0.15) << "frame " << i;
  EXPECT_NEAR(o.box.center.y(), w.object.y(), 0.15) << "frame " << i;
  EXPECT_NEAR(o.box.center.z(), w.object.z(), 0.2) << "frame " << i;
  EXPECT_NEAR(o.box.size.z(), s.height, 0.2) << "frame " << i;
  EXPECT_LT(o.velocity.norm(), 0.3) << "frame " << i;  // a photo stands still
}

}  // namespace

TEST(RosYoloBag, PersonPhotoBecomesADynamicPersonTrack) {
  TempDir dir;
  const Scene scene = personScene();
  const Written w = writeBag(scene, dir.file("person.bag"));
  const BagRun run = runCameraMode(dir.file("person.bag"), dir.file("tracks.jsonl"));
  ASSERT_TRUE(run.warning.empty()) << run.warning;
  EXPECT_EQ(run.counters.color_images, kFrames);
  EXPECT_EQ(run.counters.color_images_undetected, 0);
  EXPECT_EQ(run.counters.depth_processed, kFrames);
  EXPECT_EQ(run.counters.ticks_with_boxes, kFrames);
  EXPECT_GE(run.counters.persons, kFrames - 1);  // the 2D check matched (almost) every frame
  ASSERT_EQ(run.frames.size(), static_cast<std::size_t>(kFrames));

  // From the frame that can hold the last vote needed on: the person, dynamic, one
  // identity to the end.
  int id = -1;
  const DynamicConfig dynamic;
  const int needed = framesNeeded(dynamic.person_fraction, dynamic.person_window_s, 1.0 / kRate);
  for (std::size_t i = static_cast<std::size_t>(needed - 1); i < run.frames.size(); ++i) {
    const ObstacleFrame& f = run.frames[i];
    expectObject(f, i, scene, w);
    if (f.obstacles.size() != 1) continue;
    const Obstacle& o = f.obstacles[0];
    EXPECT_TRUE(o.person) << "frame " << i;
    EXPECT_TRUE(o.dynamic) << "frame " << i;
    if (id < 0) id = o.id;
    EXPECT_EQ(o.id, id) << "frame " << i;
  }
}

TEST(RosYoloBag, HorsePhotoGivesAStaticObstacleAndNoPerson) {
  TempDir dir;
  const Scene scene = horseScene();
  const Written w = writeBag(scene, dir.file("horse.bag"));
  const BagRun run = runCameraMode(dir.file("horse.bag"), dir.file("tracks.jsonl"));
  ASSERT_TRUE(run.warning.empty()) << run.warning;
  EXPECT_EQ(run.counters.color_images, kFrames);
  EXPECT_EQ(run.counters.color_images_undetected, 0);
  EXPECT_EQ(run.counters.persons, 0);
  ASSERT_EQ(run.frames.size(), static_cast<std::size_t>(kFrames));
  // YOLO ran on every frame and found no person: the horse is an obstacle, not a person.
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const ObstacleFrame& f = run.frames[i];
    expectObject(f, i, scene, w);
    for (const Obstacle& o : f.obstacles) {
      EXPECT_FALSE(o.person) << "frame " << i;
      EXPECT_FALSE(o.dynamic) << "frame " << i;
    }
  }
}
