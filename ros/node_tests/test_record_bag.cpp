// `lvdot run --record results.bag` as a user runs it, read back with rosbag's C++ API: the
// expected topics and counts, the results on the stamps of the tracks and the input, and a
// bag `rosbag info` accepts.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <map>

#include "lvdot/io/tracks_jsonl.hpp"
#include "markers.hpp"
#include "obstacle_msg.hpp"
#include "record_fixtures.hpp"
#include "result_bag.hpp"

namespace lvdot::ros1 {
namespace {

using testing::lvdot;
using testing::Recorded;
using testing::Result;
using testing::shell;

template <typename M>
std::vector<M> readTopic(rosbag::Bag& bag, const std::string& topic,
                         std::vector<double>* bag_times = nullptr) {
  std::vector<M> out;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topic))) {
    const auto p = m.instantiate<M>();
    if (!p) continue;
    out.push_back(*p);
    if (bag_times) bag_times->push_back(toSeconds(m.getTime()));
  }
  return out;
}

TEST(RecordBag, ResultsOnTheTracksAndInputStampsReadBackAndRosbagInfoAcceptsThem) {
  const Recorded r;
  const Result sim = lvdot("sim --scenario office --seed 2 --duration 3 --out " + r.dir);
  ASSERT_EQ(sim.code, 0) << sim.output;
  const std::string results = r.dir + "/results.bag";
  const Result run = lvdot("run --bag " + r.dir + "/scene.bag --det2d " + r.dir +
                           "/det2d.jsonl --out " + r.dir + "/out --record " + results);
  ASSERT_EQ(run.code, 0) << run.output;
  const std::vector<ObstacleFrame> tracks = readTracks(r.dir + "/out/tracks.jsonl");
  ASSERT_GT(tracks.size(), 30u);

  // The input's stamps, by topic.
  std::map<std::string, std::vector<double>> input;
  {
    rosbag::Bag in(r.dir + "/scene.bag");
    for (const rosbag::MessageInstance& m : rosbag::View(in))
      input[m.getTopic()].push_back(toSeconds(m.getTime()));
  }
  ASSERT_FALSE(input["/camera/depth/image_rect_raw"].empty());

  rosbag::Bag bag(results);
  std::map<std::string, long> counts;
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) ++counts[m.getTopic()];
  EXPECT_EQ(counts.size(), 7u);
  EXPECT_EQ(counts["/tf_static"], 1);
  EXPECT_EQ(counts["/odom"], static_cast<long>(input["/odom"].size()));
  EXPECT_EQ(counts["/tf"], static_cast<long>(input["/odom"].size()));
  EXPECT_EQ(counts["/livox/lidar"], static_cast<long>(input["/livox/lidar"].size()));

  // One obstacle array and one marker array per output frame, on its stamp.
  std::vector<double> times;
  const auto arrays = readTopic<msg::ObstacleArray>(bag, kObstaclesTopic, &times);
  ASSERT_EQ(arrays.size(), tracks.size());
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const ObstacleFrame f = fromObstacleArray(arrays[i]);
    EXPECT_EQ(f.stamp, tracks[i].stamp);
    EXPECT_EQ(times[i], tracks[i].stamp);
    ASSERT_EQ(f.obstacles.size(), tracks[i].obstacles.size());
    for (std::size_t k = 0; k < f.obstacles.size(); ++k) {
      EXPECT_EQ(f.obstacles[k].id, tracks[i].obstacles[k].id);
      EXPECT_TRUE(f.obstacles[k].box.center == tracks[i].obstacles[k].box.center);
      EXPECT_EQ(f.obstacles[k].dynamic, tracks[i].obstacles[k].dynamic);
    }
  }
  const auto markers = readTopic<msg::MarkerArray>(bag, kMarkersTopic, &(times = {}));
  ASSERT_EQ(markers.size(), tracks.size());
  long boxes = 0;
  for (std::size_t i = 0; i < markers.size(); ++i) {
    EXPECT_EQ(times[i], tracks[i].stamp);
    ASSERT_FALSE(markers[i].markers.empty());
    EXPECT_EQ(markers[i].markers[0].action, msg::Marker::DELETEALL);  // stale boxes vanish
    for (const msg::Marker& m : markers[i].markers) boxes += toStd(m.ns) == kBoxNs ? 1 : 0;
  }
  long obstacles = 0;
  for (const ObstacleFrame& f : tracks) obstacles += static_cast<long>(f.obstacles.size());
  EXPECT_EQ(boxes, obstacles);

  // A picture per depth image, on its stamp, half its size, in the depth camera's frame.
  const auto images = readTopic<msg::Image>(bag, kImageTopic, &(times = {}));
  ASSERT_EQ(images.size(), input["/camera/depth/image_rect_raw"].size());
  for (std::size_t i = 0; i < images.size(); ++i) {
    EXPECT_EQ(times[i], input["/camera/depth/image_rect_raw"][i]);
    EXPECT_EQ(toSeconds(images[i].header.stamp), times[i]);
  }
  EXPECT_EQ(images[0].width, 320u);
  EXPECT_EQ(images[0].height, 240u);
  EXPECT_EQ(toStd(images[0].encoding), "bgr8");
  EXPECT_EQ(toStd(images[0].header.frame_id), "camera_depth_optical_frame");
  bag.close();

  const Result info = shell("rosbag info " + results);
  EXPECT_EQ(info.code, 0) << info.output;
  EXPECT_NE(info.output.find("lvdot_msgs/ObstacleArray"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("visualization_msgs/MarkerArray"), std::string::npos) << info.output;
}

TEST(RecordBag, OtherSuffixOrUnwritableFileFailsNamingIt) {
  const Recorded r;
  const Result sim = lvdot("sim --scenario office --seed 2 --duration 1 --out " + r.dir);
  ASSERT_EQ(sim.code, 0) << sim.output;
  const Result mcap = lvdot("run --bag " + r.dir + "/scene.bag --out " + r.dir + "/out --record " +
                            r.dir + "/results.txt");
  EXPECT_EQ(mcap.code, 2) << mcap.output;
  EXPECT_NE(mcap.output.find("results.txt"), std::string::npos) << mcap.output;
  const std::string bad = r.dir + "/no/folder/results.bag";
  const Result missing =
      lvdot("run --bag " + r.dir + "/scene.bag --out " + r.dir + "/out --record " + bad);
  EXPECT_EQ(missing.code, 1) << missing.output;
  EXPECT_NE(missing.output.find(bad), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace lvdot::ros1
