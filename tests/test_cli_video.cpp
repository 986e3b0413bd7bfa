// `lvdot run --video` and `lvdot demo --video` as a user runs them: the file OpenCV reads
// back has a frame per depth image at the layout's size, and the tracks are the same
// byte for byte with or without --video and --record.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "cli_fixtures.hpp"

using lvdot::test::Result;
using lvdot::test::run;
using lvdot::test::tempDir;

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A 3 s simulated bag of this test's own.
struct SimBag {
  std::string dir;
  explicit SimBag(const std::string& name) : dir(tempDir(name + std::to_string(getpid()))) {
    const Result r = run("sim --scenario office --seed 2 --duration 3 --out " + dir);
    EXPECT_EQ(r.code, 0) << r.output;
  }
  ~SimBag() { std::filesystem::remove_all(dir); }
  std::string bag() const { return dir + "/scene.bag"; }
};

struct VideoFile {
  int frames = 0, width = 0, height = 0;
};

// Decodes every frame (the container's frame count alone could be an estimate).
VideoFile readVideo(const std::string& path) {
  cv::VideoCapture capture(path);
  VideoFile v;
  if (!capture.isOpened()) return v;
  cv::Mat frame;
  while (capture.read(frame)) {
    ++v.frames;
    v.width = frame.cols;
    v.height = frame.rows;
  }
  return v;
}

TEST(CliVideo, RunWritesAFramePerDepthImageAndTheSameTracks) {
  const SimBag sim("video_run_");
  const std::string plain = sim.dir + "/plain", with = sim.dir + "/with";
  const Result a =
      run("run --bag " + sim.bag() + " --det2d " + sim.dir + "/det2d.jsonl --out " + plain);
  ASSERT_EQ(a.code, 0) << a.output;
  const std::string video = sim.dir + "/out.mp4";
  const Result b = run("run --bag " + sim.bag() + " --det2d " + sim.dir + "/det2d.jsonl --out " +
                       with + " --video " + video + " --record " + sim.dir + "/results.bag");
  ASSERT_EQ(b.code, 0) << b.output;
  const std::string tracks = readFile(plain + "/tracks.jsonl");
  ASSERT_FALSE(tracks.empty());
  EXPECT_EQ(tracks, readFile(with + "/tracks.jsonl"));  // the sinks feed nothing back

  std::ifstream in(with + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  const long depth_frames = summary["pipeline"]["depth_frames"].get<long>();
  ASSERT_GT(depth_frames, 30);
  const VideoFile v = readVideo(video);
  EXPECT_EQ(v.frames, depth_frames);  // the camera's rate: one frame per depth image
  EXPECT_EQ(v.width, 560);            // 640 × 480 camera at 240 px beside a 240 px square
  EXPECT_EQ(v.height, 258);           // and the 18 px progress bar
}

TEST(CliVideo, DemoWritesAFramePerDepthImage) {
  const std::string dir = tempDir("video_demo_" + std::to_string(getpid()));
  const Result r = run("demo --duration 2 --out " + dir + " --video " + dir +
                       "/demo.mp4 --video-height 180 --video-still " + dir + "/still.png");
  ASSERT_EQ(r.code, 0) << r.output;
  // "…; N depth frames": the count before the words (no std::regex: GCC 12 warns inside it
  // under the sanitizers).
  const std::size_t words = r.output.find(" depth frames");
  ASSERT_NE(words, std::string::npos) << r.output;
  std::size_t digits = words;
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(r.output[digits - 1]))) --digits;
  ASSERT_LT(digits, words) << r.output;
  ASSERT_GE(digits, 2u);
  ASSERT_EQ(r.output.substr(digits - 2, 2), "; ") << r.output;
  const VideoFile v = readVideo(dir + "/demo.mp4");
  EXPECT_EQ(v.frames, std::stol(r.output.substr(digits, words - digits)));
  EXPECT_EQ(v.width, 240 + 180);
  EXPECT_EQ(v.height, 180 + 18);
  const cv::Mat still = cv::imread(dir + "/still.png");
  EXPECT_EQ(still.cols, v.width);
  EXPECT_EQ(still.rows, v.height);
  std::filesystem::remove_all(dir);
}

TEST(CliVideo, UnwritableVideoFailsBeforeTheRunNamingTheFile) {
  const SimBag sim("video_bad_");
  const std::string path = sim.dir + "/no/such/folder/out.mp4";
  const Result r = run("run --bag " + sim.bag() + " --out " + sim.dir + "/out --video " + path);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find(path), std::string::npos) << r.output;
  const Result det3d = run("run --det3d " + sim.dir + "/det3d.jsonl --video " + sim.dir + "/a.mp4");
  EXPECT_EQ(det3d.code, 2) << det3d.output;
}

}  // namespace
