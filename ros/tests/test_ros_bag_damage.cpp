// Truncated and unindexed bags: the messages before the damage come out, then a BagError
// naming the file (or a clean end); never a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>

#include "ros_fixtures.hpp"

using namespace lvdot;
using namespace lvdot::ros1;
using namespace lvdot::ros1::testing;

namespace {

std::vector<char> bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::string& path, const std::vector<char>& bytes, std::size_t n) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(n));
}

// Where the index starts: the bag header record's index_pos field (format 2.0).
std::uint64_t indexPos(const std::vector<char>& bytes) {
  const std::string key = "index_pos=";
  const auto it = std::search(bytes.begin(), bytes.begin() + 4096, key.begin(), key.end());
  std::uint64_t pos = 0;
  std::memcpy(&pos, &*(it + static_cast<long>(key.size())), 8);  // little-endian host
  return pos;
}

bool isPrefix(const std::vector<double>& part, const std::vector<double>& whole) {
  return part.size() <= whole.size() && std::equal(part.begin(), part.end(), whole.begin());
}

struct Full {
  std::string path;
  std::vector<char> bytes;
  Stamps stamps;
};

Full writeFull(const TempDir& dir) {
  Full f;
  f.path = dir.file("full.bag");
  sim::Simulator simulator = officeRun();
  writeSimulationBag(f.path, simulator);
  BagReader reader(f.path);
  f.stamps = readAll(reader);
  f.bytes = bytesOf(f.path);
  return f;
}

}  // namespace

TEST(RosBagDamage, TruncatedBagsGiveTheirFirstMessagesThenBagError) {
  TempDir dir;
  const Full full = writeFull(dir);
  ASSERT_EQ(full.stamps.total, 250);  // 200 odometry, 20 scans, 30 depth frames
  const std::size_t size = full.bytes.size();
  const std::size_t index = indexPos(full.bytes);
  long previous = 0;
  for (std::size_t cut :
       {std::size_t{5}, std::size_t{13}, std::size_t{2000}, std::size_t{4200}, size / 10, size / 3,
        size / 2 + 7, size * 9 / 10, index - 3, index + 1, size - 1}) {
    SCOPED_TRACE("cut at " + std::to_string(cut) + " of " + std::to_string(size));
    const std::string path = dir.file("cut.bag");
    writeBytes(path, full.bytes, cut);
    std::string error;
    Stamps got;
    try {
      BagReader reader(path);
      EXPECT_FALSE(reader.indexed());
      EXPECT_FALSE(reader.damage().empty());
      got = readAll(reader, &error);
      EXPECT_EQ(reader.progress(), 1.0);
    } catch (const BagError& e) {  // at open: nothing usable before the damage
      error = e.what();
    }
    EXPECT_NE(error.find(path), std::string::npos) << error;
    for (int s = 0; s < 4; ++s) EXPECT_TRUE(isPrefix(got.of[s], full.stamps.of[s])) << s;
    EXPECT_GE(got.total, previous);  // a longer piece gives at least as much
    previous = got.total;
    if (cut >= size / 10) {
      EXPECT_GT(got.total, 0);
    }
    if (cut >= index) {
      EXPECT_EQ(got.total, full.stamps.total);  // only the index is lost
    }
  }
}

TEST(RosBagDamage, UnindexedBagIsReadInFullByScanning) {
  TempDir dir;
  const Full full = writeFull(dir);
  // A recording stopped before its index was written ends exactly where the index begins.
  const std::string path = dir.file("unindexed.bag");
  writeBytes(path, full.bytes, indexPos(full.bytes));
  BagReader reader(path);
  EXPECT_FALSE(reader.indexed());
  EXPECT_EQ(reader.damage(), "");
  EXPECT_TRUE(reader.rigSources().lidar_extrinsics);  // tf_static found by the scan
  EXPECT_TRUE(reader.rigSources().cameras.at(0).depth_intrinsics);
  const Stamps got = readAll(reader);  // no BagError: the records end cleanly
  for (int s = 0; s < 4; ++s) EXPECT_EQ(got.of[s], full.stamps.of[s]) << s;
  EXPECT_EQ(reader.counts().at("/livox/lidar").read, 20);
}

TEST(RosBagDamage, CorruptRecordHeadersNeverCrash) {
  TempDir dir;
  const Full full = writeFull(dir);
  // Garble a few bytes next to record header fields (lengths, op codes, connection ids,
  // the index) — what breaks parsers — at 24 places spread over the file.
  std::vector<std::size_t> marks;
  for (const std::string key : {"op=", "conn=", "index_pos=", "chunk_pos=", "count="})
    for (auto it = full.bytes.begin();
         (it = std::search(it, full.bytes.end(), key.begin(), key.end())) != full.bytes.end(); ++it)
      marks.push_back(static_cast<std::size_t>(it - full.bytes.begin()));
  std::sort(marks.begin(), marks.end());
  ASSERT_GT(marks.size(), 100u);
  const std::set<double> stamps(full.stamps.of[0].begin(), full.stamps.of[0].end());
  const std::string path = dir.file("corrupt.bag");
  for (int k = 0; k < 24; ++k) {
    const std::size_t at = marks[marks.size() * k / 24] - 4 + k % 8;
    SCOPED_TRACE("garbled at " + std::to_string(at));
    std::vector<char> bytes = full.bytes;
    for (std::size_t i = at; i < at + 3; ++i) bytes[i] = static_cast<char>(0xF7 - 13 * k);
    writeBytes(path, bytes, bytes.size());
    Stamps got;
    try {
      BagReader reader(path);
      std::string error;
      got = readAll(reader, &error);
    } catch (const BagError&) {  // at open
    }
    EXPECT_LE(got.total, full.stamps.total);
    for (double t : got.of[0]) EXPECT_TRUE(stamps.count(t)) << t;  // no made-up odometry
  }
}
