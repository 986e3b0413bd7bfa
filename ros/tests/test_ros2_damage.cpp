// Damaged ROS 2 input: a truncated MCAP chunk, a CRC mismatch, a channel without schema,
// an unknown message or compression encoding, a .db3 without a table or with a blob
// shorter than its CDR says. Each gives an error naming the file and the record and its
// offset (or the row); `lvdot run` exits 1 with the tracks so far written; never a crash.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <random>

#include "../../tests/cli_fixtures.hpp"
#include "bag_variants.hpp"
#include "mcap_format.hpp"
#include "mcap_source.hpp"
#include "ros2_fixtures.hpp"

namespace lvdot::ros1::testing {

namespace {

// MCAP records by hand, for files the writer would never produce.
struct McapBytes {
  std::vector<std::uint8_t> b{mcap::kMagic, mcap::kMagic + 8};
  template <typename T>
  static void num(std::vector<std::uint8_t>& v, T x) {
    for (std::size_t i = 0; i < sizeof(T); ++i)
      v.push_back(static_cast<std::uint8_t>(x >> (8 * i)));
  }
  static void str(std::vector<std::uint8_t>& v, const std::string& s) {
    num(v, static_cast<std::uint32_t>(s.size()));
    v.insert(v.end(), s.begin(), s.end());
  }
  static std::vector<std::uint8_t> record(std::uint8_t op, const std::vector<std::uint8_t>& c) {
    std::vector<std::uint8_t> r{op};
    num(r, static_cast<std::uint64_t>(c.size()));
    r.insert(r.end(), c.begin(), c.end());
    return r;
  }
  void add(const std::vector<std::uint8_t>& r) { b.insert(b.end(), r.begin(), r.end()); }
  static std::vector<std::uint8_t> schema(std::uint16_t id) {
    std::vector<std::uint8_t> c;
    num(c, id);
    str(c, "nav_msgs/msg/Odometry");
    str(c, "ros2msg");
    str(c, cdr::ros2Definition("nav_msgs/Odometry"));
    return record(mcap::kSchema, c);
  }
  static std::vector<std::uint8_t> channel(std::uint16_t id, std::uint16_t schema) {
    std::vector<std::uint8_t> c;
    num(c, id);
    num(c, schema);
    str(c, "/odom");
    str(c, "cdr");
    num(c, std::uint32_t{0});
    return record(mcap::kChannel, c);
  }
  static std::vector<std::uint8_t> chunk(const std::vector<std::uint8_t>& records,
                                         const std::string& compression) {
    std::vector<std::uint8_t> c;
    num(c, std::uint64_t{1});
    num(c, std::uint64_t{2});
    num(c, static_cast<std::uint64_t>(records.size()));
    num(c, std::uint32_t{0});
    str(c, compression);
    num(c, static_cast<std::uint64_t>(records.size()));
    c.insert(c.end(), records.begin(), records.end());
    return record(mcap::kChunk, c);
  }
  void finish(const std::string& path) {
    add(record(mcap::kDataEnd, std::vector<std::uint8_t>(4, 0)));
    std::vector<std::uint8_t> footer(20, 0);
    add(record(mcap::kFooter, footer));
    b.insert(b.end(), mcap::kMagic, mcap::kMagic + 8);
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  }
};

std::string openError(const std::string& path) {
  try {
    BagReader reader(path);
  } catch (const BagError& e) {
    return e.what();
  }
  return "";
}

void expectHas(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

std::size_t lines(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

void sql(const std::string& db, const std::string& statement) {
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(h, statement.c_str(), nullptr, nullptr, &error), SQLITE_OK)
      << (error ? error : "");
  sqlite3_free(error);
  sqlite3_close(h);
}

class Ros2Damage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { run_ = new SimulatedRun(simulate(officeRun())); }
  static void TearDownTestSuite() { delete run_; }
  static SimulatedRun* run_;
  TempDir dir_;
};
SimulatedRun* Ros2Damage::run_ = nullptr;

}  // namespace

TEST_F(Ros2Damage, TruncatedChunkEndsTheRunWithTheRecordAndItsOffset) {
  const std::string path = dir_.file("cut.mcap");
  writeBag(path, *run_, false);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size * 6 / 10);  // inside a chunk; no summary left
  std::string error;
  BagReader reader(path);
  EXPECT_FALSE(reader.indexed());
  expectHas(reader.damage(), "Chunk record at byte ");
  const Stamps stamps = readAll(reader, &error);
  EXPECT_GT(stamps.total, 50);
  expectHas(error, "mcap '" + path + "'");
  expectHas(error, "runs past the end of the file");
  const lvdot::test::Result r =
      lvdot::test::run("run --bag " + path + " --out " + dir_.file("out"));
  EXPECT_EQ(r.code, 1) << r.output;
  expectHas(r.output, "Chunk record at byte ");
  EXPECT_GT(lines(dir_.file("out/tracks.jsonl")), 5u);
}

TEST_F(Ros2Damage, CrcMismatchNamesTheChunkAndItsOffset) {
  writeBag(dir_.file("scene.bag"), *run_, false);
  const std::string path = dir_.file("crc.mcap");
  Ros2Copy how;
  how.mcap.compression = mcap::Compression::kNone;
  how.mcap.chunk_bytes = 256 * 1024;
  copyToRos2(dir_.file("scene.bag"), path, how);
  std::uint64_t pos = 0;
  {
    detail::McapSource source(path);
    ASSERT_GT(source.summary().chunks.size(), 6u);
    pos = source.summary().chunks[5].pos;
  }
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(pos + 9 + 8 + 8 + 8 + 4 + 4 + 8 + 100));
    f.put('\x5a');
  }
  std::string error;
  BagReader reader(path);
  const Stamps stamps = readAll(reader, &error);
  EXPECT_GT(stamps.total, 10);
  expectHas(error, "mcap '" + path + "': Chunk record at byte " + std::to_string(pos));
  expectHas(error, "CRC mismatch");
  // Every message still accounted for: read, or never reached past the damage.
  long unreached = 0;
  for (const TopicInfo& t : reader.topics()) {
    const TopicCounts& c = reader.counts().at(t.topic);
    EXPECT_EQ(c.read + c.late + c.invalid + c.unused + c.unreached, static_cast<long>(t.messages));
    unreached += c.unreached;
  }
  EXPECT_GT(unreached, 0);
  const lvdot::test::Result r =
      lvdot::test::run("run --bag " + path + " --out " + dir_.file("out"));
  EXPECT_EQ(r.code, 1) << r.output;
  expectHas(r.output, "CRC mismatch");
  EXPECT_GT(lines(dir_.file("out/tracks.jsonl")), 0u);
}

TEST_F(Ros2Damage, ChannelWithoutSchemaIsAnErrorNamingTheRecord) {
  McapBytes m;
  m.add(McapBytes::record(mcap::kHeader, {0, 0, 0, 0, 0, 0, 0, 0}));
  const std::size_t at = m.b.size();
  m.add(McapBytes::channel(1, 7));
  const std::string path = dir_.file("noschema.mcap");
  m.finish(path);
  const std::string error = openError(path);
  expectHas(error, "mcap '" + path + "': record at byte " + std::to_string(at));
  expectHas(error, "channel 1 (/odom) has no schema");
  const lvdot::test::Result r = lvdot::test::run("run --bag " + path + " --out " + dir_.file("o"));
  EXPECT_EQ(r.code, 1) << r.output;
  expectHas(r.output, "has no schema");
}

TEST_F(Ros2Damage, UnknownMessageEncodingIsAnError) {
  const std::string path = dir_.file("json.mcap");
  {
    mcap::Writer w(path);
    const auto c = w.channel("/odom", "nav_msgs/msg/Odometry", "", "json");
    const std::uint8_t text[] = "{}";
    w.write(c, 1700000000000000000ull, text, 2);
  }
  const std::string error = openError(path);
  expectHas(error, "mcap '" + path + "': record at byte ");
  expectHas(error, "message encoding 'json'");
}

TEST_F(Ros2Damage, UnknownCompressionIsAnErrorNamingTheChunk) {
  McapBytes m;
  m.add(McapBytes::record(mcap::kHeader, {0, 0, 0, 0, 0, 0, 0, 0}));
  m.add(McapBytes::schema(1));
  m.add(McapBytes::channel(1, 1));
  const std::size_t at = m.b.size();
  m.add(McapBytes::chunk(std::vector<std::uint8_t>(40, 1), "brotli"));
  const std::string path = dir_.file("brotli.mcap");
  m.finish(path);
  const std::string error = openError(path);
  expectHas(error, "'" + path + "': no complete message");
  expectHas(error, "Chunk record at byte " + std::to_string(at));
  expectHas(error, "compressed with 'brotli'");
}

TEST_F(Ros2Damage, Db3WithoutATableIsAnErrorNamingIt) {
  for (const char* table : {"topics", "messages"}) {
    const std::string path = dir_.file(std::string("no_") + table + ".db3");
    writeBag(path, *run_, false);
    sql(path, std::string("DROP TABLE ") + table);
    const std::string error = openError(path);
    expectHas(error, "db3 '" + path + "': no table '" + table + "'");
  }
}

TEST_F(Ros2Damage, Db3BlobShorterThanItsCdrNamesTheRowAndKeepsTheTracksSoFar) {
  const std::string path = dir_.file("short.db3");
  writeBag(path, *run_, false);
  sql(path,
      "UPDATE messages SET data = substr(data, 1, 200) WHERE id = (SELECT m.id FROM messages m "
      "JOIN topics t ON m.topic_id = t.id WHERE t.name = '/livox/lidar' ORDER BY m.timestamp "
      "LIMIT 1 OFFSET 12)");
  std::string error;
  BagReader reader(path);
  const Stamps stamps = readAll(reader, &error);
  EXPECT_GT(stamps.total, 50);
  expectHas(error, "db3 '" + path + "': table messages, row id ");
  expectHas(error, "/livox/lidar: CDR message of 200 bytes");
  const TopicCounts& lidar = reader.counts().at("/livox/lidar");
  EXPECT_EQ(lidar.invalid, 1);
  EXPECT_GT(lidar.unreached, 0);
  for (const TopicInfo& t : reader.topics()) {
    const TopicCounts& c = reader.counts().at(t.topic);
    EXPECT_EQ(c.read + c.late + c.invalid + c.unused + c.unreached, static_cast<long>(t.messages));
  }
  const lvdot::test::Result r =
      lvdot::test::run("run --bag " + path + " --out " + dir_.file("out"));
  EXPECT_EQ(r.code, 1) << r.output;
  expectHas(r.output, "table messages, row id ");
  EXPECT_GT(lines(dir_.file("out/tracks.jsonl")), 5u);
}

TEST_F(Ros2Damage, RandomlyDamagedMcapFilesErrOrReadNeverCrash) {
  // A short run: the first 0.3 s, uncompressed and zstd.
  SimulatedRun small = *run_;
  std::erase_if(small.messages, [&](const SensorMessage& m) {
    return stampOf(m) > stampOf(run_->messages.front()) + 0.3;
  });
  writeBag(dir_.file("small.bag"), small, false);
  std::mt19937 rng(11);
  for (const auto compression : {mcap::Compression::kNone, mcap::Compression::kZstd}) {
    Ros2Copy how;
    how.mcap.compression = compression;
    how.mcap.chunk_bytes = 64 * 1024;
    copyToRos2(dir_.file("small.bag"), dir_.file("clean.mcap"), how);
    std::ifstream in(dir_.file("clean.mcap"), std::ios::binary);
    const std::vector<char> clean((std::istreambuf_iterator<char>(in)), {});
    for (int trial = 0; trial < 60; ++trial) {
      std::vector<char> b = clean;
      const int flips = 1 + static_cast<int>(rng() % 8);
      for (int k = 0; k < flips; ++k) b[rng() % b.size()] = static_cast<char>(rng());
      if (trial % 3 == 0) b.resize(rng() % b.size());
      const std::string path = dir_.file("fuzz.mcap");
      std::ofstream(path, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
      try {
        BagReader reader(path);
        std::string error;
        readAll(reader, &error);
      } catch (const BagError&) {
      }
    }
  }
}

TEST_F(Ros2Damage, RandomlyDamagedDb3FilesErrOrReadNeverCrash) {
  SimulatedRun small = *run_;
  std::erase_if(small.messages, [&](const SensorMessage& m) {
    return stampOf(m) > stampOf(run_->messages.front()) + 0.3;
  });
  writeBag(dir_.file("clean.db3"), small, false);
  std::ifstream in(dir_.file("clean.db3"), std::ios::binary);
  const std::vector<char> clean((std::istreambuf_iterator<char>(in)), {});
  std::mt19937 rng(5);
  int errors = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<char> b = clean;
    const int flips = 1 + static_cast<int>(rng() % 16);
    for (int k = 0; k < flips; ++k) b[rng() % b.size()] = static_cast<char>(rng());
    if (trial % 4 == 0) b.resize(rng() % b.size());
    const std::string path = dir_.file("fuzz.db3");
    std::ofstream(path, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
    try {
      BagReader reader(path);
      std::string error;
      readAll(reader, &error);
      errors += error.empty() ? 0 : 1;
    } catch (const BagError& e) {
      ++errors;
      expectHas(e.what(), path);
    }
  }
  EXPECT_GT(errors, 0);  // the damage was seen, at least some of the time
}

}  // namespace lvdot::ros1::testing
