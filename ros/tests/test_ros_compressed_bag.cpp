// Bags written with compressed images: image_transport topics, and lossless
// compressedDepth tracked as raw depth.
#include <gtest/gtest.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "compressed_fixtures.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot_ros/compressed_image.hpp"
#include "lvdot_ros/image.hpp"
#include "ros_fixtures.hpp"

using namespace lvdot;
using namespace lvdot::ros1;
using namespace lvdot::ros1::testing;

namespace {

// Per topic of a bag: type and count, straight from rosbag's index.
std::map<std::string, std::pair<std::string, int>> topicsOf(const std::string& path) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  std::map<std::string, std::pair<std::string, int>> out;
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
    auto& [type, count] = out[m.getTopic()];
    type = m.getDataType();
    ++count;
  }
  return out;
}

template <typename M>
M firstOn(const std::string& path, const std::string& topic) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topic)))
    if (const auto p = m.instantiate<M>()) return *p;
  ADD_FAILURE() << "no message on " << topic;
  return {};
}

// Tracks.jsonl as `lvdot run --bag --det2d` makes it (camera mode), and the depth frames
// the pipeline took.
std::pair<std::string, long> trackBag(const std::string& path,
                                      const std::vector<Detections2D>& boxes) {
  BagReader reader(path);
  Config config;
  config.rig.update(reader.rig());
  Pipeline pipeline(config, Mode::kCamera);
  std::string jsonl;
  const auto add = [&](const std::vector<ObstacleFrame>& frames) {
    for (const ObstacleFrame& f : frames) jsonl += toJsonLine(f) + "\n";
  };
  std::size_t next = 0;
  while (const auto m = reader.next()) {
    while (next < boxes.size() && boxes[next].stamp <= stampOf(*m))
      add(pipeline.process(boxes[next++]));
    add(pipeline.process(*m));
  }
  while (next < boxes.size()) add(pipeline.process(boxes[next++]));
  add(pipeline.flush());
  return {jsonl, pipeline.counters().depth_processed};
}

}  // namespace

TEST(CompressedBag, WriterPutsImagesOnImageTransportTopics) {
  TempDir dir;
  const DepthFrame depth = depthFrame(64, 48, 7);
  ColorImage color = colorImage(64, 48);
  color.stamp = depth.stamp;
  for (const ColorTransport codec : {ColorTransport::kJpeg, ColorTransport::kPng}) {
    const std::string path = dir.file("images.bag");
    BagWriter writer(path, sim::defaultRig(), {}, {}, RigConfig{}.cameraTopics(),
                     {DepthTransport::kCompressedDepth, codec});
    EXPECT_EQ(writer.depthTopic(0), "/camera/depth/image_rect_raw/compressedDepth");
    EXPECT_EQ(writer.colorTopic(0), "/camera/color/image_raw/compressed");
    writer.write(depth);
    writer.write(color);
    writer.close();

    const auto topics = topicsOf(path);
    using Row = std::pair<std::string, int>;
    EXPECT_EQ(topics.at(kDepthTopic), Row("sensor_msgs/CompressedImage", 1));
    EXPECT_EQ(topics.at(kColorTopic), Row("sensor_msgs/CompressedImage", 1));
    EXPECT_EQ(topics.at("/camera/depth/camera_info"), Row("sensor_msgs/CameraInfo", 1));
    EXPECT_EQ(topics.at("/camera/color/camera_info"), Row("sensor_msgs/CameraInfo", 1));
    EXPECT_EQ(topics.count("/camera/depth/image_rect_raw"), 0u);
    EXPECT_EQ(topics.count("/camera/color/image_raw"), 0u);

    const auto d = firstOn<msg::CompressedImage>(path, kDepthTopic);
    EXPECT_EQ(d.header.frame_id, "camera_depth_optical_frame");
    const cv::Mat want = toDepthFrame(toDepthImage(depth, "f"), "/raw").depth;
    EXPECT_EQ(cv::norm(toDepthFrame(d, kDepthTopic).depth, want, cv::NORM_INF), 0.0);
    const auto c = firstOn<msg::CompressedImage>(path, kColorTopic);
    const double error = cv::norm(toColorImage(c, kColorTopic).image, color.image, cv::NORM_INF);
    EXPECT_EQ(error == 0.0, codec == ColorTransport::kPng) << error;  // png lossless, jpeg not
  }
}

TEST(CompressedBag, SimulatedBagHasCompressedDepthTopics) {
  TempDir dir;
  const std::string path = dir.file("office.bag");
  sim::Simulator simulator = officeRun();
  writeSimulationBag(path, simulator, {}, {}, {}, RigConfig{}.cameraTopics(),
                     {DepthTransport::kCompressedDepth, ColorTransport::kJpeg});
  const BagReader reader(path);
  std::map<std::string, TopicInfo> topics;
  for (const TopicInfo& t : reader.topics()) topics[t.topic] = t;
  ASSERT_EQ(topics.count(kDepthTopic), 1u) << describeTopics(reader.topics());
  EXPECT_EQ(topics[kDepthTopic].type, "sensor_msgs/CompressedImage");
  EXPECT_EQ(topics[kDepthTopic].messages, 30u);
  EXPECT_EQ(topics["/camera/depth/camera_info"].messages, 30u);
  EXPECT_EQ(topics.count("/camera/depth/image_rect_raw"), 0u);
}

// Needs the reader to take T/compressedDepth when the bag lacks T.
TEST(CompressedBag, LosslessCompressedDepthGivesTheSameTracksAsRawDepth) {
  TempDir dir;
  std::vector<Detections2D> boxes;
  sim::Simulator raw_run = officeRun();
  writeSimulationBag(dir.file("raw.bag"), raw_run, {}, {},
                     [&](const Detections2D& d) { boxes.push_back(d); });
  sim::Simulator compressed_run = officeRun();
  writeSimulationBag(dir.file("compressed.bag"), compressed_run, {}, {}, {},
                     RigConfig{}.cameraTopics(),
                     {DepthTransport::kCompressedDepth, ColorTransport::kPng});
  EXPECT_EQ(topicsOf(dir.file("compressed.bag")).count("/camera/depth/image_rect_raw"), 0u);
  std::cout << "office 2 s bag: raw " << std::filesystem::file_size(dir.file("raw.bag")) / 1000
            << " kB, compressedDepth "
            << std::filesystem::file_size(dir.file("compressed.bag")) / 1000 << " kB\n";

  const auto [raw_tracks, raw_depth] = trackBag(dir.file("raw.bag"), boxes);
  const auto [tracks, depth] = trackBag(dir.file("compressed.bag"), boxes);
  EXPECT_EQ(raw_depth, 30);
  ASSERT_EQ(depth, raw_depth) << "depth frames taken from the compressedDepth bag";
  EXPECT_TRUE(contains(raw_tracks, "\"id\"")) << "no obstacles: the comparison is of nothing";
  // Line by line, so that a difference names its frame rather than printing both files.
  std::istringstream want(raw_tracks), got(tracks);
  std::string a, b;
  for (int frame = 0; std::getline(want, a); ++frame) {
    ASSERT_TRUE(std::getline(got, b)) << "compressed run ends before frame " << frame;
    ASSERT_EQ(b, a) << "frame " << frame;
  }
  EXPECT_FALSE(std::getline(got, b)) << "compressed run has more frames";
}
