// det2d.jsonl (docs/formats.md §2): round trip, every kind of bad line, clipping, missing files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "lvdot/io/det2d_jsonl.hpp"

namespace lvdot {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 640, kHeight = 480;

// A fresh folder per test (and per process: other build folders may run these tests too).
class Det2d : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("lvdot_det2d_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string writeFile(const std::string& text) const {
    const std::string p = (dir_ / "det2d.jsonl").string();
    std::ofstream(p) << text;
    return p;
  }

  fs::path dir_;
};

Detection2D box(double x1, double y1, double x2, double y2, double score,
                const std::string& label = "person") {
  return {Box2{x1, y1, x2, y2}, score, label};
}

TEST_F(Det2d, WriterLineIsTheDocumentedFormat) {
  Detections2D f;
  f.stamp = 1.5;
  f.boxes = {box(1, 2, 3, 4.5, 0.5)};
  EXPECT_EQ(toDet2dLine(f), R"({"stamp":1.5,"boxes":[[1.0,2.0,3.0,4.5,0.5,"person"]]})");
  f.boxes.clear();
  EXPECT_EQ(toDet2dLine(f), R"({"stamp":1.5,"boxes":[]})");
}

TEST_F(Det2d, RoundTripIsExact) {
  std::vector<Detections2D> frames(3);
  frames[0].stamp = 1700000000.0667;
  frames[0].boxes = {box(0.1, 1.0 / 3.0, 100.25, 479.9999999, 0.987654321),
                     box(600, 0, 640, 480, 0.3, "dog")};
  frames[1].stamp = 1700000000.1000001;  // 100 ns after the previous ~33 ms
  frames[2].stamp = 1700000000.2;
  frames[2].boxes = {box(17.5, 20, 17.5, 20, 1.0)};  // zero-size boxes are legal
  std::string text;
  for (const Detections2D& f : frames) text += toDet2dLine(f) + "\n";
  const Det2dReadResult r = readDet2d(writeFile(text), kWidth, kHeight);
  EXPECT_EQ(r.lines, 3);
  EXPECT_EQ(r.skipped, 0);
  EXPECT_TRUE(r.warnings.empty());
  ASSERT_EQ(r.frames.size(), 3u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(r.frames[i].stamp, frames[i].stamp);  // bit-exact, not near
    ASSERT_EQ(r.frames[i].boxes.size(), frames[i].boxes.size());
    for (std::size_t k = 0; k < frames[i].boxes.size(); ++k) {
      const Detection2D &a = r.frames[i].boxes[k], &b = frames[i].boxes[k];
      EXPECT_EQ(a.box.x1, b.box.x1);
      EXPECT_EQ(a.box.y1, b.box.y1);
      EXPECT_EQ(a.box.x2, b.box.x2);
      EXPECT_EQ(a.box.y2, b.box.y2);
      EXPECT_EQ(a.score, b.score);
      EXPECT_EQ(a.label, b.label);
    }
  }
}

TEST_F(Det2d, EachBadLineIsSkippedWithItsLineNumber) {
  // {line number, text, expected part of the reason}; line 2 is blank.
  const std::vector<std::tuple<int, std::string, std::string>> bad = {
      {3, "not json", "not valid JSON"},
      {4, R"({"boxes": []})", R"(missing "stamp")"},
      {5, R"({"stamp": "x", "boxes": []})", R"("stamp" must be a finite number)"},
      {6, R"({"stamp": null, "boxes": []})", R"("stamp" must be a finite number)"},
      {7, R"({"stamp": 2})", R"(missing "boxes")"},
      {8, R"({"stamp": 2, "boxes": {}})", R"("boxes" must be an array)"},
      {9, R"({"stamp": 3, "boxes": [[1, 2, 3, 4, 0.5]]})", "boxes[0]: must be [x1"},
      {10, R"({"stamp": 4, "boxes": [[1, 2, 3, "4", 0.5, "person"]]})", "element 3"},
      {11, R"({"stamp": 5, "boxes": [[1, 2, 3, 4, 0.5, 7]]})", "label must be a string"},
      {12, R"({"stamp": 6, "boxes": [[1, 2, 3, 4, null, "person"]]})", "element 4"},
      {13, R"({"stamp": 6, "boxes": [[1, 2, 3, 1e999, 0.5, "person"]]})", "not valid JSON"},
      {14, R"({"stamp": 7, "boxes": [[30, 2, 10, 4, 0.5, "person"]]})", "x2 < x1"},
      {15, R"({"stamp": 8, "boxes": [[1, 20, 3, 4, 0.5, "person"]]})", "y2 < y1"},
      {16, R"({"stamp": 9, "boxes": [[-1.5, 2, 3, 4, 0.5, "person"]]})", "x outside"},
      {17, R"({"stamp": 9, "boxes": [[1, 2, 641.5, 4, 0.5, "person"]]})", "x outside"},
      {18, R"({"stamp": 9, "boxes": [[1, 2, 3, 481.01, 0.5, "person"]]})", "y outside"},
      {19, R"({"stamp": 0.5, "boxes": []})", "stamp not after"},
      {20, R"({"stamp": 1, "boxes": []})", "stamp not after"},  // equal is not after
      {22, "[1, 2, 3]", "not a JSON object"},
      // One good box and one bad: the whole line goes.
      {23, R"({"stamp": 3, "boxes": [[1,2,3,4,0.9,"person"], [5,6,4,8,0.5,"person"]]})",
       "boxes[1]: x2 < x1"},
  };
  std::vector<std::string> lines(23);
  lines[0] = R"({"stamp": 1, "boxes": [[10, 20, 30, 40, 0.9, "person"]]})";
  lines[1] = "   ";
  lines[20] = R"({"stamp": 2, "boxes": []})";  // line 21, after good line 1: kept
  for (const auto& [no, text, why] : bad) lines[no - 1] = text;
  std::string file;
  for (const std::string& l : lines) file += l + "\n";
  const std::string path = writeFile(file);

  const Det2dReadResult r = readDet2d(path, kWidth, kHeight, 100);
  EXPECT_EQ(r.lines, 22);
  EXPECT_EQ(r.skipped, static_cast<long>(bad.size()));
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.frames[0].stamp, 1.0);
  ASSERT_EQ(r.frames[0].boxes.size(), 1u);
  EXPECT_EQ(r.frames[0].boxes[0].box.x2, 30.0);
  EXPECT_EQ(r.frames[1].stamp, 2.0);
  ASSERT_EQ(r.warnings.size(), bad.size());
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const auto& [no, text, why] = bad[i];
    const std::string prefix = path + ":" + std::to_string(no) + ": ";
    EXPECT_EQ(r.warnings[i].rfind(prefix, 0), 0u) << r.warnings[i];
    EXPECT_NE(r.warnings[i].find(why), std::string::npos) << r.warnings[i] << " / " << why;
  }
}

TEST_F(Det2d, WarningsAreCappedButEveryLineCounted) {
  std::string file;
  for (int i = 0; i < 15; ++i) file += "garbage\n";
  const std::string path = writeFile(file);
  const Det2dReadResult r = readDet2d(path, kWidth, kHeight);
  EXPECT_EQ(r.skipped, 15);
  ASSERT_EQ(r.warnings.size(), 10u);
  EXPECT_EQ(r.warnings[9].rfind(path + ":10: ", 0), 0u);
  EXPECT_TRUE(readDet2d(path, kWidth, kHeight, 0).warnings.empty());
}

TEST_F(Det2d, ClipsWithinOnePixel) {
  const std::string path =
      writeFile(R"({"stamp": 1, "boxes": [[-0.5, -1.0, 640.9, 481.0, 0.8, "person"]]})"
                "\n"
                R"({"stamp": 2, "boxes": [[-1.01, 0, 10, 10, 0.8, "person"]]})"
                "\n");
  const Det2dReadResult r = readDet2d(path, kWidth, kHeight);
  ASSERT_EQ(r.frames.size(), 1u);
  ASSERT_EQ(r.frames[0].boxes.size(), 1u);
  const Box2& b = r.frames[0].boxes[0].box;
  EXPECT_EQ(b.x1, 0.0);
  EXPECT_EQ(b.y1, 0.0);
  EXPECT_EQ(b.x2, 640.0);
  EXPECT_EQ(b.y2, 480.0);
  EXPECT_EQ(r.skipped, 1);  // 1.01 px outside is too far
}

TEST_F(Det2d, NonFiniteValuesFromTheWriterAreRejected) {
  Detections2D f;
  f.stamp = 1.0;
  f.boxes = {box(1, 2, 3, 4, std::nan(""))};
  const std::string line = toDet2dLine(f);
  EXPECT_NE(line.find("null"), std::string::npos);
  const Det2dReadResult r = readDet2d(writeFile(line + "\n"), kWidth, kHeight);
  EXPECT_TRUE(r.frames.empty());
  EXPECT_EQ(r.skipped, 1);
}

TEST_F(Det2d, EmptyFileAndMissingFile) {
  const Det2dReadResult empty = readDet2d(writeFile("\n\n"), kWidth, kHeight);
  EXPECT_TRUE(empty.frames.empty());
  EXPECT_EQ(empty.lines, 0);
  EXPECT_EQ(empty.skipped, 0);

  const std::string missing = (dir_ / "nope.jsonl").string();
  try {
    readDet2d(missing, kWidth, kHeight);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  try {
    readDet2d(dir_.string(), kWidth, kHeight);  // a folder is not a readable file
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir_.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(readDet2d(writeFile(""), 0, kHeight), std::invalid_argument);
}

}  // namespace
}  // namespace lvdot

namespace lvdot {

// Replayed frames join a stream in stamp order: each once, those at a message's own stamp
// before it, the rest at the end.
TEST(Det2dReplay, HandsOutEachFrameOnceInStampOrder) {
  std::vector<Detections2D> frames(4);
  const double stamps[] = {1.0, 2.0, 2.0, 5.0};
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i].stamp = stamps[i];
  Det2dReplay replay(frames);
  std::vector<double> seen;
  const auto take = [&](const Detections2D& f) { seen.push_back(f.stamp); };
  replay.until(0.5, take);
  EXPECT_TRUE(seen.empty());
  replay.until(2.0, take);
  EXPECT_EQ(seen, (std::vector<double>{1.0, 2.0, 2.0}));
  replay.until(2.0, take);  // nothing twice
  EXPECT_EQ(seen.size(), 3u);
  replay.rest(take);
  EXPECT_EQ(seen, (std::vector<double>{1.0, 2.0, 2.0, 5.0}));
  replay.rest(take);
  EXPECT_EQ(seen.size(), 4u);
  EXPECT_EQ(replay.size(), 4u);
}

}  // namespace lvdot
