// Bags as real tools write them: topic by topic (dataset converters), poses on /tf, every
// message accounted for. The reader merges by the bag's index in stamp order, so the
// layout of the file changes nothing downstream.
#include <gtest/gtest.h>

#include <iostream>
#include <map>

#include "bag_source.hpp"
#include "bag_variants.hpp"
#include "lvdot/eval/metrics.hpp"
#include "lvdot_ros/tf_poses.hpp"

namespace lvdot::ros1::testing {

namespace {

const SimulatedRun& officeMessages() {
  static const SimulatedRun run = simulate(officeRun());
  return run;
}

// Every message of the bag is read or skipped with a reason.
void expectAccounted(const TrackedBag& bag) {
  for (const TopicInfo& t : bag.topics) {
    ASSERT_TRUE(bag.counts.count(t.topic)) << t.topic;
    const TopicCounts& c = bag.counts.at(t.topic);
    EXPECT_EQ(c.read + c.late + c.invalid + c.unused + c.unreached, static_cast<long>(t.messages))
        << t.topic;
    if (c.unused > 0) {
      EXPECT_FALSE(c.unused_reason.empty()) << t.topic;
    }
  }
}

double f1At(const TrackedBag& bag, double iou) {
  const EvalResult r = evaluate(officeMessages().truth, bag.frames);
  return findThreshold(r, iou)->f1;
}

}  // namespace

TEST(RosBagOrder, TopicOrderedBagGivesTheSameTracksAsStampOrdered) {
  TempDir dir;
  writeBag(dir.file("stamp.bag"), officeMessages(), false);
  writeBag(dir.file("topic.bag"), officeMessages(), true);
  const TrackedBag stamp = track(dir.file("stamp.bag"), dir.file("stamp.jsonl"));
  const TrackedBag topic = track(dir.file("topic.bag"), dir.file("topic.jsonl"));
  ASSERT_FALSE(stamp.frames.empty());
  EXPECT_EQ(topic.tracks, stamp.tracks);  // byte for byte
  for (const TrackedBag* bag : {&stamp, &topic}) {
    expectAccounted(*bag);
    EXPECT_EQ(bag->counts.at("/camera/depth/image_rect_raw").read, 30);
    EXPECT_EQ(bag->counts.at("/camera/depth/image_rect_raw").late, 0);
    EXPECT_EQ(bag->counts.at("/livox/lidar").read, 20);
  }
}

TEST(RosBagOrder, ChunksAreDecodedLazily) {
  // A topic-ordered bag holds each topic's chunks one after another; merging in stamp
  // order keeps only the chunks that overlap the current time decoded, not the bag. The
  // messages point into their chunks: what is held is the chunks still referenced.
  TempDir dir;
  writeBag(dir.file("topic.bag"), officeMessages(), true);
  detail::BagSource source(dir.file("topic.bag"));
  ASSERT_GT(source.summary().chunks.size(), 10u);
  source.stream({"/odom", "/livox/lidar", "/camera/depth/image_rect_raw"});
  std::size_t most = 0, total = 0, count = 0;
  double last = 0.0;
  while (auto m = source.next()) {
    most = std::max(most, source.liveChunkBytes());
    EXPECT_GE(m->bag_time, last);
    last = m->bag_time;
    total += m->size;
    ++count;
  }
  EXPECT_EQ(count, officeMessages().messages.size());
  // About one chunk per topic (rosbag's 768 kB, or one large message) at a time.
  EXPECT_LT(most, total / 5) << "bytes of chunks decoded at once, of " << total;
  EXPECT_EQ(source.liveChunkBytes(), 0u);  // every chunk released at the end
  std::cout << "most bytes of chunks alive: " << most << " of " << total << "\n";
}

TEST(RosBagOrder, PosesFromTfGiveTheTracksOfOdometry) {
  TempDir dir;
  writeBag(dir.file("odom.bag"), officeMessages(), false);
  writeTfBag(dir.file("tf.bag"), officeMessages());
  const TrackedBag odom = track(dir.file("odom.bag"), dir.file("odom.jsonl"));
  BagReader reader(dir.file("tf.bag"));
  EXPECT_EQ(reader.odometryTopic(), "/tf");
  EXPECT_EQ(reader.poseSource(), PoseSource::kTf);
  EXPECT_EQ(reader.frames().world, "map");  // the root of the tree above base_link
  const TrackedBag tf = track(dir.file("tf.bag"), dir.file("tf.jsonl"));
  expectAccounted(tf);
  EXPECT_EQ(tf.odometry, odom.odometry);
  for (double iou : {0.3, 0.5, 0.7}) {
    EXPECT_NEAR(f1At(tf, iou), f1At(odom, iou), 0.01) << iou;
    std::cout << "F1 at " << iou << ": /odom " << f1At(odom, iou) << ", /tf " << f1At(tf, iou)
              << "\n";
  }
}

TEST(RosBagOrder, EachMessageComesWithTheTopicItWasReadFrom) {
  TempDir dir;
  writeTfBag(dir.file("tf.bag"), officeMessages());
  BagReader reader(dir.file("tf.bag"));
  std::map<std::string, long> per_topic;
  while (auto m = reader.nextMessage()) {
    if (std::holds_alternative<OdometryMsg>(m->message)) {
      EXPECT_EQ(m->topic, "/tf");  // the poses are made from /tf
    } else if (std::holds_alternative<LidarScan>(m->message)) {
      EXPECT_EQ(m->topic, "/livox/lidar");
    }
    ++per_topic[m->topic];
  }
  for (const auto& [topic, n] : per_topic) EXPECT_EQ(n, reader.counts().at(topic).read) << topic;
  EXPECT_EQ(per_topic.at("/livox/lidar"), 20);
}

TEST(RosBagOrder, LivoxCustomMsgScansGiveTheTracksOfPointCloud2) {
  TempDir dir;
  writeVariantBag(dir.file("cloud.bag"), officeMessages(), {});
  writeVariantBag(dir.file("livox.bag"), officeMessages(), {false, true});
  const TrackedBag cloud = track(dir.file("cloud.bag"), dir.file("cloud.jsonl"));
  const TrackedBag livox = track(dir.file("livox.bag"), dir.file("livox.jsonl"));
  expectAccounted(livox);
  EXPECT_EQ(livox.counts.at("/livox/lidar").read, 20);
  for (double iou : {0.3, 0.5, 0.7}) {
    EXPECT_NEAR(f1At(livox, iou), f1At(cloud, iou), 0.01) << iou;
    std::cout << "F1 at " << iou << ": PointCloud2 " << f1At(cloud, iou) << ", CustomMsg "
              << f1At(livox, iou) << "\n";
  }
}

TEST(RosBagOrder, TfChainComposesAndHoldsItsSlowLink) {
  StaticTransforms fixed;
  fixed.add("base_link", "livox_frame", Pose::Identity());
  const std::vector<FrameTransform> seen{{"map", "odom", 0.0, mapFromOdom(0.0)},
                                         {"odom", "base_link", 0.0, makePose(1, 0, 0, 0)},
                                         {"map", "odom", 0.2, mapFromOdom(0.2)},
                                         {"odom", "base_link", 0.1, makePose(1.1, 0, 0, 0)}};
  const TfChain chain = findChain("", "base_link", fixed, seen);
  ASSERT_EQ(chain.frames, (std::vector<std::string>{"base_link", "odom", "map"}));
  TfPoses poses(chain, 1.0);
  EXPECT_TRUE(poses.add({seen[0], seen[1]}).size() == 1);
  // map -> odom between its samples is interpolated; past the last one it is held.
  poses.add({seen[2]});
  const auto at = poses.add({{"odom", "base_link", 0.1, makePose(1.1, 0, 0, 0)}});
  ASSERT_EQ(at.size(), 1u);
  EXPECT_TRUE(at[0].pose.isApprox(mapFromOdom(0.1) * makePose(1.1, 0, 0, 0), 1e-9));
  // A link with no sample within the gap: the pose is skipped, counted and named.
  EXPECT_TRUE(poses.add({{"odom", "base_link", 5.0, makePose(2, 0, 0, 0)}}).empty());
  EXPECT_EQ(poses.gaps(), 1);
  EXPECT_NE(poses.firstGap().find("map -> odom"), std::string::npos) << poses.firstGap();
  // A named world frame that is not above the body is an error listing the tree.
  try {
    findChain("world", "base_link", fixed, seen);
    FAIL();
  } catch (const ConversionError& e) {
    EXPECT_NE(std::string(e.what()).find("map"), std::string::npos) << e.what();
  }
}

TEST(RosBagOrder, StaticRigNeedsNoPoses) {
  TempDir dir;
  writeTfBag(dir.file("tf.bag"), officeMessages());
  BagReaderOptions options;
  options.pose_source = PoseSource::kStatic;
  options.frames.world = "lab";
  BagReader reader(dir.file("tf.bag"), options);
  EXPECT_EQ(reader.poseSource(), PoseSource::kStatic);
  EXPECT_EQ(reader.frames().world, "lab");
  const Stamps stamps = readAll(reader);
  EXPECT_TRUE(stamps.of[0].empty());  // no odometry streamed
  EXPECT_EQ(stamps.of[1].size(), 20u);
  const TopicCounts& tf = reader.counts().at("/tf");
  EXPECT_EQ(tf.unused, static_cast<long>(officeMessages().messages.size() - 50));
  EXPECT_NE(tf.unused_reason.find("static"), std::string::npos) << tf.unused_reason;
}

}  // namespace lvdot::ros1::testing
