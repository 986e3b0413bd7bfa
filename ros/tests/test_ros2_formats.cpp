// The same data as a ROS1 bag, an MCAP file, a rosbag2 .db3 and a rosbag2 folder: the
// same messages, the same accounting and byte-identical tracks, whatever the MCAP's chunk
// compression, summary or CDR endianness.
#include <gtest/gtest.h>

#include "bag_variants.hpp"
#include "ros2_fixtures.hpp"

namespace lvdot::ros1::testing {

namespace {

void expectSameCounts(const TrackedBag& a, const TrackedBag& b) {
  ASSERT_EQ(a.counts.size(), b.counts.size());
  for (const auto& [topic, c] : a.counts) {
    ASSERT_TRUE(b.counts.count(topic)) << topic;
    const TopicCounts& d = b.counts.at(topic);
    EXPECT_EQ(c.read, d.read) << topic;
    EXPECT_EQ(c.late, d.late) << topic;
    EXPECT_EQ(c.invalid, d.invalid) << topic;
    EXPECT_EQ(c.unused, d.unused) << topic;
    EXPECT_EQ(c.unreached, d.unreached) << topic;
    EXPECT_EQ(c.unused_reason, d.unused_reason) << topic;
  }
  // The topics' order is the files' (their connections' or channels' order).
  std::map<std::string, std::pair<std::string, std::size_t>> ta, tb;
  for (const TopicInfo& t : a.topics) ta[t.topic] = {t.type, t.messages};
  for (const TopicInfo& t : b.topics) tb[t.topic] = {t.type, t.messages};
  EXPECT_EQ(ta, tb);  // ROS 2 type names read as ROS1's
}

// Every message of every topic read or skipped with a reason.
void expectAccounted(const TrackedBag& t) {
  for (const TopicInfo& info : t.topics) {
    const TopicCounts& c = t.counts.at(info.topic);
    EXPECT_EQ(c.read + c.late + c.invalid + c.unused + c.unreached,
              static_cast<long>(info.messages))
        << info.topic;
    EXPECT_EQ(c.invalid + c.unreached, 0) << info.topic;
  }
}

class Ros2Formats : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { run_ = new SimulatedRun(simulate(officeRun())); }
  static void TearDownTestSuite() { delete run_; }
  static SimulatedRun* run_;
  TempDir dir_;
};
SimulatedRun* Ros2Formats::run_ = nullptr;

}  // namespace

TEST_F(Ros2Formats, BagMcapDb3AndFolderWrittenBySimGiveIdenticalTracks) {
  for (const char* name : {"scene.bag", "scene.mcap", "scene.db3"})
    writeBag(dir_.file(name), *run_, false);
  std::filesystem::create_directories(dir_.file("folder"));
  std::filesystem::copy_file(dir_.file("scene.db3"), dir_.file("folder/part_0.db3"));
  writeRosbag2Metadata(dir_.file("folder"), {"part_0.db3"});
  const TrackedBag bag = track(dir_.file("scene.bag"), dir_.file("bag.jsonl"));
  ASSERT_GT(bag.frames.size(), 10u);
  expectAccounted(bag);
  for (const char* name : {"scene.mcap", "scene.db3", "folder"}) {
    SCOPED_TRACE(name);
    const TrackedBag other = track(dir_.file(name), dir_.file(std::string(name) + ".jsonl"));
    EXPECT_EQ(other.tracks, bag.tracks);
    expectSameCounts(bag, other);
    expectAccounted(other);
  }
}

TEST_F(Ros2Formats, McapChunkCompressionsSummaryAndEndiannessGiveIdenticalTracks) {
  writeBag(dir_.file("scene.bag"), *run_, false);
  const TrackedBag bag = track(dir_.file("scene.bag"), dir_.file("bag.jsonl"));
  struct Case {
    const char* name;
    mcap::Compression compression;
    bool summary, big_endian;
  };
  for (const Case& c : {Case{"zstd", mcap::Compression::kZstd, true, false},
                        Case{"lz4", mcap::Compression::kLz4, true, false},
                        Case{"none", mcap::Compression::kNone, true, false},
                        Case{"zstd_nosummary", mcap::Compression::kZstd, false, false},
                        Case{"lz4_nosummary_big", mcap::Compression::kLz4, false, true},
                        Case{"none_big", mcap::Compression::kNone, true, true}}) {
    SCOPED_TRACE(c.name);
    const std::string path = dir_.file(std::string(c.name) + ".mcap");
    Ros2Copy how;
    how.mcap.compression = c.compression;
    how.mcap.summary = c.summary;
    how.mcap.chunk_bytes = 256 * 1024;  // many chunks, some with one image only
    how.big_endian = c.big_endian;
    copyToRos2(dir_.file("scene.bag"), path, how);
    {
      BagReader reader(path);
      EXPECT_EQ(reader.indexed(), c.summary);
      EXPECT_EQ(reader.damage(), "");
    }
    const TrackedBag other = track(path, path + ".jsonl");
    EXPECT_EQ(other.tracks, bag.tracks);
    expectSameCounts(bag, other);
  }
}

TEST_F(Ros2Formats, BigEndianDb3GivesIdenticalTracks) {
  writeBag(dir_.file("scene.bag"), *run_, false);
  Ros2Copy how;
  how.big_endian = true;
  copyToRos2(dir_.file("scene.bag"), dir_.file("big.db3"), how);
  const TrackedBag bag = track(dir_.file("scene.bag"), dir_.file("bag.jsonl"));
  const TrackedBag other = track(dir_.file("big.db3"), dir_.file("big.jsonl"));
  EXPECT_EQ(other.tracks, bag.tracks);
  expectSameCounts(bag, other);
}

TEST_F(Ros2Formats, PosesOnTfAndLivoxScansFromMcapGiveIdenticalTracks) {
  for (const Variant v : {Variant{true, false}, Variant{false, true}}) {
    SCOPED_TRACE(v.tf ? "tf" : "livox");
    writeVariantBag(dir_.file("v.bag"), *run_, v);
    copyToRos2(dir_.file("v.bag"), dir_.file("v.mcap"));
    BagReaderOptions options;
    const TrackedBag bag = track(dir_.file("v.bag"), dir_.file("v.jsonl"), Mode::kFused, options);
    const TrackedBag other =
        track(dir_.file("v.mcap"), dir_.file("v2.jsonl"), Mode::kFused, options);
    ASSERT_GT(bag.frames.size(), 10u);
    EXPECT_EQ(other.tracks, bag.tracks);
    expectSameCounts(bag, other);
    expectAccounted(other);
  }
}

TEST_F(Ros2Formats, FolderOfTwoFilesReadsAsOne) {
  // The run split at its middle into a .db3 and an .mcap, listed in that order.
  std::vector<SensorMessage> all = run_->messages;
  const std::size_t half = all.size() / 2;
  SimulatedRun first = *run_, second = *run_;
  first.messages.assign(all.begin(), all.begin() + static_cast<long>(half));
  second.messages.assign(all.begin() + static_cast<long>(half), all.end());
  std::filesystem::create_directories(dir_.file("split"));
  writeBag(dir_.file("split/a.db3"), first, false);
  writeBag(dir_.file("split/b.mcap"), second, false);
  writeRosbag2Metadata(dir_.file("split"), {"a.db3", "b.mcap"});
  writeBag(dir_.file("whole.mcap"), *run_, false);
  const TrackedBag whole = track(dir_.file("whole.mcap"), dir_.file("whole.jsonl"));
  const TrackedBag split = track(dir_.file("split"), dir_.file("split.jsonl"));
  // Each part has its own /tf_static (the writer starts with one): one more message.
  EXPECT_EQ(split.tracks, whole.tracks);
  expectAccounted(split);
  EXPECT_EQ(split.counts.at("/tf_static").unused, 2);
}

TEST_F(Ros2Formats, FolderProblemsAreErrorsNamingTheFolder) {
  const std::string folder = dir_.file("bag2");
  std::filesystem::create_directories(folder);
  const auto error = [&] {
    try {
      BagReader reader(folder);
    } catch (const BagError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error().find("rosbag2 folder '" + folder + "': no metadata.yaml"), std::string::npos)
      << error();
  writeBag(folder + "/bag2_0.db3", *run_, false);
  writeRosbag2Metadata(folder, {"bag2_0.db3"});
  std::filesystem::remove(folder + "/bag2_0.db3");
  EXPECT_NE(error().find("lists 'bag2_0.db3', which is not there"), std::string::npos) << error();
  std::ofstream(folder + "/metadata.yaml")
      << "rosbag2_bagfile_information:\n  compression_format: zstd\n  relative_file_paths: "
         "[bag2_0.db3.zstd]\n";
  EXPECT_NE(error().find("compressed with 'zstd'"), std::string::npos) << error();
}

TEST_F(Ros2Formats, FolderListingItsFilesUnderTheFolderNameReads) {
  // Early rosbag2 wrote relative_file_paths as "bag/bag_0.db3".
  const std::string folder = dir_.file("old");
  std::filesystem::create_directories(folder);
  writeBag(folder + "/old_0.db3", *run_, false);
  std::ofstream(folder + "/metadata.yaml")
      << "rosbag2_bagfile_information:\n  version: 3\n  storage_identifier: sqlite3\n"
         "  relative_file_paths:\n    - old/old_0.db3\n";
  BagReader reader(folder);
  EXPECT_EQ(readAll(reader).total, static_cast<long>(run_->messages.size()));
  BagReader by_yaml(folder + "/metadata.yaml");  // the folder named by its metadata.yaml
  EXPECT_EQ(readAll(by_yaml).total, static_cast<long>(run_->messages.size()));
}

}  // namespace lvdot::ros1::testing
