// The image and video codecs behind lvdot/media/codecs.hpp: built into this test program,
// and a plugin the `lvdot` executable loads only when it needs one, so that it starts
// without OpenCV's imgcodecs and videoio (and their ~220 libraries).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "cli_fixtures.hpp"
#include "lvdot/media/codecs.hpp"

using lvdot::test::Result;
using lvdot::test::run;
using lvdot::test::tempDir;

namespace {

constexpr const char* kMissing = "LVDOT_MEDIA_PLUGIN=/nonexistent/liblvdot_media.so";

bool exists(const std::string& path) {
  return std::filesystem::exists(path);
}

}  // namespace

TEST(MediaCodecs, PngRoundTripIsLossless) {
  cv::Mat image(7, 5, CV_16UC1);
  cv::randu(image, 0, 65535);
  std::vector<std::uint8_t> png;
  ASSERT_TRUE(lvdot::media::encodeImage(".png", image, png));
  const cv::Mat back = lvdot::media::decodeImage(png.data(), png.size(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_16UC1);
  EXPECT_EQ(cv::norm(image, back, cv::NORM_INF), 0.0);
}

TEST(MediaCodecs, BytesThatAreNoPictureDecodeToNothing) {
  const std::vector<std::uint8_t> junk(64, 0x5a);
  EXPECT_TRUE(lvdot::media::decodeImage(junk.data(), junk.size(), cv::IMREAD_COLOR).empty());
}

TEST(MediaCodecs, FourccAsOpenCvComputesIt) {
  EXPECT_EQ(lvdot::media::fourcc('m', 'p', '4', 'v'), 0x7634706d);
}

TEST(MediaPlugin, LookedForBesideTheExecutableThenInTheInstallTree) {
  unsetenv("LVDOT_MEDIA_PLUGIN");
  const std::vector<std::string> c = lvdot::media::pluginCandidates("/opt/x/bin/lvdot");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0], "/opt/x/bin/liblvdot_media.so");
  EXPECT_EQ(c[1], "/opt/x/lib/lvdot/liblvdot_media.so");
  // The Python module: beside it first.
  EXPECT_EQ(lvdot::media::pluginCandidates("/usr/bin/python3.11",
                                           "/opt/x/lib/python3/dist-packages/lvdot/_lvdot.so")[0],
            "/opt/x/lib/python3/dist-packages/lvdot/liblvdot_media.so");
  EXPECT_EQ(lvdot::media::pluginCandidates("", ""), std::vector<std::string>{"liblvdot_media.so"});
  setenv("LVDOT_MEDIA_PLUGIN", "/elsewhere/p.so", 1);
  EXPECT_EQ(lvdot::media::pluginCandidates("/opt/x/bin/lvdot"),
            std::vector<std::string>{"/elsewhere/p.so"});
  unsetenv("LVDOT_MEDIA_PLUGIN");
}

// The point of the plugin: `lvdot` itself does not link the two OpenCV modules.
TEST(MediaPlugin, CliDoesNotLinkImgcodecsOrVideoio) {
  const std::string cmd = std::string("ldd ") + LVDOT_CLI_PATH + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  ASSERT_NE(out.find("libopencv_core"), std::string::npos) << out;
  EXPECT_EQ(out.find("libopencv_imgcodecs"), std::string::npos) << out;
  EXPECT_EQ(out.find("libopencv_videoio"), std::string::npos) << out;
}

// Without the plugin, what needs no codec runs, and what needs one stops with a message
// naming the file looked for, after writing what it had computed.
TEST(MediaPlugin, MissingPluginStopsThePictureWithAClearErrorAfterTheTracks) {
  const std::string dir = tempDir("media_missing" + std::to_string(getpid()));
  const Result r = run("demo --duration 2 --out " + dir, kMissing);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot load lvdot's image and video codecs"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("/nonexistent/liblvdot_media.so"), std::string::npos) << r.output;
  EXPECT_TRUE(exists(dir + "/tracks.jsonl"));
  EXPECT_FALSE(exists(dir + "/bev.png"));
  std::filesystem::remove_all(dir);
}

TEST(MediaPlugin, MissingPluginIsAnErrorOnACompressedBagNotSkippedMessages) {
  const std::string dir = tempDir("media_compressed" + std::to_string(getpid()));
  ASSERT_EQ(run("sim --scenario office --seed 3 --duration 2 --compressed --out " + dir).code, 0);
  const Result ok = run("run --bag " + dir + "/scene.bag --out " + dir + "/ok");
  EXPECT_EQ(ok.code, 0) << ok.output;
  const Result r = run("run --bag " + dir + "/scene.bag --out " + dir + "/run", kMissing);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot load lvdot's image and video codecs"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("skipped"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

TEST(MediaPlugin, MissingPluginRefusesAVideoBeforeTheRun) {
  const std::string dir = tempDir("media_video" + std::to_string(getpid()));
  ASSERT_EQ(run("sim --scenario office --seed 3 --duration 2 --out " + dir).code, 0);
  const Result r = run(
      "run --bag " + dir + "/scene.bag --out " + dir + "/run --video " + dir + "/v.mp4", kMissing);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("LVDOT_MEDIA_PLUGIN"), std::string::npos) << r.output;
  EXPECT_FALSE(exists(dir + "/v.mp4"));
  std::filesystem::remove_all(dir);
}
