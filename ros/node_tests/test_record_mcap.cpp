// `lvdot run --record results.mcap` as a user runs it, read back with lvdot's own MCAP
// reader: the topics and counts of the bag the same run records, a marker array on every
// output frame, and every message decoding to the bag's (ROS1 fields compared by their ROS1
// serialization). Errors: a file that cannot be created, or a disk that fills up.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <map>

#include "lvdot/io/tracks_jsonl.hpp"
#include "mcap_source.hpp"
#include "record_fixtures.hpp"
#include "result_bag.hpp"
#include "result_cdr.hpp"

namespace lvdot::ros1 {
namespace {

using testing::lvdot;
using testing::Recorded;
using testing::Result;

// Every message of the MCAP by topic, in stamp order (their chunks kept alive).
std::map<std::string, std::vector<detail::RawMessage>> readMcap(detail::MessageSource& source) {
  std::vector<std::string> topics;
  for (const TopicInfo& t : source.summary().topics) topics.push_back(t.topic);
  source.stream(topics);
  std::map<std::string, std::vector<detail::RawMessage>> out;
  while (const auto raw = source.next()) out[raw->connection->topic].push_back(*raw);
  return out;
}

// The MCAP's messages on `topic` decode to the bag's, at the same times; `max` at most.
template <typename M>
void expectSame(rosbag::Bag& bag, const std::vector<detail::RawMessage>& mcap,
                const std::string& topic, std::size_t max = 1000000) {
  std::size_t i = 0;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topic))) {
    if (i == max || i == mcap.size()) break;
    const auto expected = m.instantiate<M>();
    ASSERT_TRUE(expected) << topic;
    M got;
    cdr::read(mcap[i].bytes, mcap[i].size, got);
    EXPECT_EQ(mcap[i].bag_time, toSeconds(m.getTime())) << topic << " message " << i;
    EXPECT_TRUE(serializeMessage(got).bytes == serializeMessage(*expected).bytes)
        << topic << " message " << i << " differs from the bag's";
    ++i;
  }
  EXPECT_EQ(i, std::min(max, mcap.size())) << topic;
}

TEST(RecordMcap, SameTopicsCountsAndMessagesAsTheBagOfTheSameRun) {
  const Recorded r;
  const Result sim = lvdot("sim --scenario office --seed 2 --duration 3 --out " + r.dir);
  ASSERT_EQ(sim.code, 0) << sim.output;
  const std::string run = "run --bag " + r.dir + "/scene.bag --det2d " + r.dir + "/det2d.jsonl";
  const Result to_bag = lvdot(run + " --out " + r.dir + "/bag --record " + r.dir + "/r.bag");
  ASSERT_EQ(to_bag.code, 0) << to_bag.output;
  const Result to_mcap = lvdot(run + " --out " + r.dir + "/mcap --record " + r.dir + "/r.mcap");
  ASSERT_EQ(to_mcap.code, 0) << to_mcap.output;
  const std::vector<ObstacleFrame> tracks = readTracks(r.dir + "/mcap/tracks.jsonl");
  ASSERT_GT(tracks.size(), 30u);

  detail::McapSource source(r.dir + "/r.mcap");
  EXPECT_TRUE(source.indexed());
  EXPECT_EQ(source.damage(), "");
  std::map<std::string, std::size_t> mcap_counts, bag_counts;
  for (const TopicInfo& t : source.summary().topics) mcap_counts[t.topic] = t.messages;
  rosbag::Bag bag(r.dir + "/r.bag");
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) ++bag_counts[m.getTopic()];
  EXPECT_EQ(mcap_counts, bag_counts);
  EXPECT_EQ(mcap_counts.size(), 7u);

  const auto messages = readMcap(source);
  for (const auto& [topic, n] : mcap_counts) EXPECT_EQ(messages.at(topic).size(), n) << topic;
  // A marker array (and an obstacle array) on every output frame, on its stamp.
  const auto& markers = messages.at(kMarkersTopic);
  ASSERT_EQ(markers.size(), tracks.size());
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    EXPECT_EQ(markers[i].bag_time, tracks[i].stamp);
    msg::MarkerArray m;
    cdr::read(markers[i].bytes, markers[i].size, m);
    ASSERT_FALSE(m.markers.empty());
    EXPECT_EQ(m.markers[0].action, msg::Marker::DELETEALL);
  }
  expectSame<msg::ObstacleArray>(bag, messages.at(kObstaclesTopic), kObstaclesTopic);
  expectSame<msg::MarkerArray>(bag, markers, kMarkersTopic);
  expectSame<msg::TFMessage>(bag, messages.at(kTfTopic), kTfTopic);
  expectSame<msg::TFMessage>(bag, messages.at("/tf_static"), "/tf_static");
  expectSame<msg::Odometry>(bag, messages.at("/odom"), "/odom");
  expectSame<msg::Image>(bag, messages.at(kImageTopic), kImageTopic, 5);
  expectSame<msg::PointCloud2>(bag, messages.at("/livox/lidar"), "/livox/lidar", 3);
}

TEST(RecordMcap, UncreatableOrFullFileFailsNamingItAndKeepsTheTracks) {
  const Recorded r;
  const Result sim = lvdot("sim --scenario office --seed 2 --duration 1 --out " + r.dir);
  ASSERT_EQ(sim.code, 0) << sim.output;
  const std::string run = "run --bag " + r.dir + "/scene.bag --det2d " + r.dir + "/det2d.jsonl";
  const std::string missing = r.dir + "/no/folder/results.mcap";
  const Result none = lvdot(run + " --out " + r.dir + "/none --record " + missing);
  EXPECT_EQ(none.code, 1) << none.output;
  EXPECT_NE(none.output.find(missing), std::string::npos) << none.output;
  // Named once, by the MCAP writer (not "bag '…': cannot create it: mcap '…': …").
  EXPECT_EQ(none.output.find(missing), none.output.rfind(missing)) << none.output;
  EXPECT_TRUE(std::filesystem::exists(r.dir + "/none/tracks.jsonl"));

  // A file the disk cannot take (/dev/full): the error names it, the tracks are all there.
  const Result ok = lvdot(run + " --out " + r.dir + "/ok");
  ASSERT_EQ(ok.code, 0) << ok.output;
  const std::string full = r.dir + "/full.mcap";
  std::filesystem::create_symlink("/dev/full", full);
  const Result fails = lvdot(run + " --out " + r.dir + "/full --record " + full);
  EXPECT_EQ(fails.code, 1) << fails.output;
  EXPECT_NE(fails.output.find("'" + full + "'"), std::string::npos) << fails.output;
  const std::vector<ObstacleFrame> all = readTracks(r.dir + "/ok/tracks.jsonl");
  const std::vector<ObstacleFrame> kept = readTracks(r.dir + "/full/tracks.jsonl");
  ASSERT_FALSE(kept.empty());
  ASSERT_LE(kept.size(), all.size());
  for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept[i].stamp, all[i].stamp);
}

}  // namespace
}  // namespace lvdot::ros1
