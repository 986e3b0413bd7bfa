// sensor_msgs/CompressedImage ↔ DepthFrame / ColorImage: compressedDepth 16UC1 (lossless)
// and 32FC1 (inverse depth, as compressed_depth_image_transport codes it), jpeg and png
// color, damaged data refused by name (bags: test_ros_compressed_bag.cpp).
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
#include "lvdot/core/depth_pixels.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot_ros/compressed_image.hpp"
#include "lvdot_ros/image.hpp"
#include "ros_fixtures.hpp"

using namespace lvdot;
using namespace lvdot::ros1;
using namespace lvdot::ros1::testing;

namespace {

template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const ConversionError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::uint8_t> encoded(const char* ext, const cv::Mat& image) {
  std::vector<std::uint8_t> out;
  EXPECT_TRUE(cv::imencode(ext, image, out));
  return out;
}
std::vector<std::uint8_t> png(const cv::Mat& image) {
  return encoded(".png", image);
}

msg::CompressedImage message(const std::string& format, const std::vector<std::uint8_t>& data) {
  msg::CompressedImage m;
  m.header.stamp = ros::Time(1700000000, 66666667);
  m.format = toRos(format);
  m.data.assign(data.begin(), data.end());
  return m;
}

// A compressedDepth message of `format`: the 12-byte header (format 0, A, B), then `body`.
msg::CompressedImage depthMessage(const std::string& format, const std::vector<std::uint8_t>& body,
                                  float a = 0.0f, float b = 0.0f) {
  std::vector<std::uint8_t> data(kCompressedDepthHeaderBytes, 0);
  std::memcpy(data.data() + 4, &a, 4);
  std::memcpy(data.data() + 8, &b, 4);
  data.insert(data.end(), body.begin(), body.end());
  return message(format, data);
}

// Each case refused with a ConversionError naming `topic` and saying `expect`.
struct Damaged {
  const char* name;
  msg::CompressedImage message;
  std::string expect;
};
template <typename Convert>
void expectRefused(const std::vector<Damaged>& cases, const std::string& topic, Convert convert) {
  for (const Damaged& c : cases) {
    const std::string e = errorOf([&] { convert(c.message, topic); });
    EXPECT_TRUE(contains(e, topic)) << c.name << ": " << e;
    EXPECT_TRUE(contains(e, c.expect)) << c.name << ": " << e;
  }
}

// compressed_depth_image_transport's 32FC1 encoder (codec.cpp), with its defaults
// depth_max 10 m and depth_quantization 100: v = A/z + B truncated, 0 at or beyond max.
msg::CompressedImage inverseDepthMessage(const cv::Mat& depth, float quantization = 100.0f,
                                         float depth_max = 10.0f) {
  const float a = quantization * (quantization + 1.0f);
  const float b = 1.0f - a / depth_max;
  cv::Mat inv(depth.rows, depth.cols, CV_16UC1);
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float z = depth.at<float>(v, u);
      inv.at<std::uint16_t>(v, u) =
          z > 0.0f && z < depth_max ? static_cast<std::uint16_t>(a / z + b) : 0;
    }
  return depthMessage("32FC1; compressedDepth png", png(inv), a, b);
}

}  // namespace

TEST(CompressedDepth, Depth16uc1IsBitExactInMillimetres) {
  const DepthFrame frame = depthFrame(64, 48, 1);
  const msg::CompressedImage m = toCompressedDepth(frame, "camera_depth_optical_frame");
  EXPECT_EQ(m.format, "16UC1; compressedDepth png");
  EXPECT_EQ(m.header.frame_id, "camera_depth_optical_frame");
  ASSERT_GT(m.data.size(), kCompressedDepthHeaderBytes + 8);
  for (std::size_t i = 0; i < kCompressedDepthHeaderBytes; ++i) EXPECT_EQ(m.data[i], 0) << i;
  EXPECT_EQ(m.data[kCompressedDepthHeaderBytes + 1], 'P');  // the PNG's signature

  const DepthFrame want = toDepthFrame(toDepthImage(frame, "f"), "/raw");  // mm rounding
  for (const char* format : {"16UC1; compressedDepth png", "16UC1; compressedDepth", "16UC1"}) {
    msg::CompressedImage variant = m;
    variant.format = format;
    const DepthFrame got = toDepthFrame(variant, kDepthTopic);
    EXPECT_EQ(got.stamp, frame.stamp) << format;
    ASSERT_EQ(got.depth.type(), CV_16UC1) << format;  // the PNG's units, kept
    ASSERT_EQ(want.depth.type(), CV_16UC1) << format;
    EXPECT_EQ(got.metres_per_unit, want.metres_per_unit) << format;
    ASSERT_EQ(got.depth.size(), want.depth.size()) << format;
    EXPECT_EQ(std::memcmp(got.depth.data, want.depth.data, want.depth.total() * 2), 0) << format;
  }
  EXPECT_EQ(depthMetres(toDepthFrame(m, kDepthTopic)).at<float>(0, 1), 0.0f);  // NaN: no return
  // Units of depth_scale: the same PNG read as tenths of millimetres.
  const DepthFrame tenths = toDepthFrame(m, kDepthTopic, 0.0001);
  EXPECT_FLOAT_EQ(depthMetres(tenths).at<float>(0, 2), depthMetres(want).at<float>(0, 2) / 10.0f);
}

TEST(CompressedDepth, InverseDepth32fc1WithinItsQuantisation) {
  const DepthFrame truth = depthFrame(80, 60, 2);
  cv::Mat depth = truth.depth.clone();
  depth.at<float>(1, 1) = 12.0f;  // beyond depth_max: no return
  const DepthFrame got = toDepthFrame(inverseDepthMessage(depth), kDepthTopic);
  ASSERT_EQ(got.depth.size(), depth.size());
  const float a = 100.0f * 101.0f;
  double worst = 0.0, worst_relative = 0.0;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float z = depth.at<float>(v, u), back = got.depth.at<float>(v, u);
      if (!(z > 0.0f && z < 10.0f)) {
        EXPECT_EQ(back, 0.0f) << "at " << u << "," << v << " depth " << z;
        continue;
      }
      // Truncating v = A/z + B moves 1/z by less than 1/A: z ≤ z' < z + z²/(A − z).
      const double err = back - z;
      EXPECT_GE(err, -1e-5 * z) << "at " << u << "," << v;
      EXPECT_LT(err, z * z / (a - z) + 1e-5 * z) << "at " << u << "," << v << " depth " << z;
      worst = std::max(worst, err);
      worst_relative = std::max(worst_relative, err / z);
    }
  std::cout << "32FC1 inverse depth (quantisation 100, max 10 m): worst error " << worst * 1000
            << " mm, " << worst_relative * 100 << " % of depth\n";
  EXPECT_GT(worst, 0.0);  // it is lossy: the test compares the real coding, not 16UC1
}

TEST(CompressedColor, PngIsExactAndJpegWithinTolerance) {
  const ColorImage color = colorImage(96, 64);
  const msg::CompressedImage p = toCompressedColor(color, "camera_color_optical_frame", "png");
  EXPECT_EQ(p.format, "bgr8; png compressed bgr8");
  const ColorImage from_png = toColorImage(p, kColorTopic);
  EXPECT_EQ(from_png.stamp, color.stamp);
  EXPECT_EQ(cv::norm(from_png.image, color.image, cv::NORM_INF), 0.0);

  const msg::CompressedImage j = toCompressedColor(color, "camera_color_optical_frame");
  EXPECT_EQ(j.format, "bgr8; jpeg compressed bgr8");
  EXPECT_EQ(j.data[0], 0xFF);
  const ColorImage from_jpeg = toColorImage(j, kColorTopic);
  ASSERT_EQ(from_jpeg.image.type(), CV_8UC3);
  ASSERT_EQ(from_jpeg.image.size(), color.image.size());
  const double mean = cv::norm(from_jpeg.image, color.image, cv::NORM_L1) / color.image.total() / 3;
  const double psnr = cv::PSNR(from_jpeg.image, color.image);
  std::cout << "jpeg quality 80: mean error " << mean << " levels, PSNR " << psnr << " dB, worst "
            << cv::norm(from_jpeg.image, color.image, cv::NORM_INF) << " (at the disc's edge)\n";
  EXPECT_LT(mean, 4.0);
  EXPECT_GT(psnr, 30.0);
  EXPECT_GT(mean, 0.0);  // jpeg really was used
}

TEST(CompressedColor, ChannelOrderFollowsImageTransport) {
  const ColorImage color = colorImage(32, 24);
  cv::Mat rgb;  // the bytes an old publisher handed to the encoder of an rgb8 image
  cv::cvtColor(color.image, rgb, cv::COLOR_BGR2RGB);
  const std::map<std::string, cv::Mat> stored = {
      {"rgb8; png compressed bgr8", color.image},  // converted to bgr8 before encoding
      {"bgr8; png compressed bgr8", color.image},
      {"png", color.image},  // no ';': OpenCV's order
      {"rgb8; png compressed rgb8", rgb},
  };
  for (const auto& [format, data] : stored)
    EXPECT_EQ(cv::norm(toColorImage(message(format, png(data)), kColorTopic).image, color.image,
                       cv::NORM_INF),
              0.0)
        << format;
  const cv::Mat grey(24, 32, CV_8UC1, cv::Scalar(77));  // mono8: replicated to three channels
  const ColorImage out = toColorImage(message("mono8; png compressed mono8", png(grey)), "/c");
  EXPECT_EQ(out.image.at<cv::Vec3b>(3, 4), cv::Vec3b(77, 77, 77));
}

TEST(CompressedDepth, DamagedDataIsRefusedByName) {
  const msg::CompressedImage good = toCompressedDepth(depthFrame(64, 48, 3), "f");
  const std::vector<std::uint8_t> body(good.data.begin() + kCompressedDepthHeaderBytes,
                                       good.data.end());
  std::vector<std::uint8_t> huge = png(cv::Mat(2, 2, CV_16UC1, cv::Scalar(1000)));
  huge[16] = 0x7F;  // IHDR width ≈ 2^31 (the CRC no longer matches: refused before that)
  std::mt19937 rng(4);
  std::vector<std::uint8_t> noise(4000);
  for (auto& byte : noise) byte = static_cast<std::uint8_t>(rng());
  const std::vector<std::uint8_t> jpeg = encoded(".jpg", cv::Mat(8, 8, CV_8UC1, cv::Scalar(9)));
  const auto png16 = [](const std::vector<std::uint8_t>& data) {
    return depthMessage("16UC1; compressedDepth png", data);
  };
  const auto head = [&](std::size_t n) {
    return std::vector<std::uint8_t>(body.begin(), body.begin() + static_cast<long>(n));
  };
  expectRefused(
      {
          {"empty", msg::CompressedImage(), "depth encoding ''"},
          {"no data", message("16UC1; compressedDepth png", {}), "0 bytes of data: no PNG"},
          {"short header", message("16UC1; compressedDepth png", {0, 0, 0, 0, 0}), "5 bytes"},
          {"header only", png16({}), "12 bytes of data: no PNG"},
          {"truncated", png16(head(body.size() / 2)), "does not decode"},
          {"no IHDR", png16(head(10)), "readable image size"},
          {"8-bit", png16(png(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)))), "an 8-bit grey PNG"},
          {"color", png16(png(cv::Mat(4, 4, CV_16UC3, cv::Scalar(0)))), "16-bit RGB PNG"},
          {"jpeg", png16(jpeg), "JPEG where"},
          {"noise", png16(noise), "neither a PNG nor"},
          {"huge", png16(huge), "more than 8192x8192"},
          {"format", depthMessage("16UC1; compressedDepth zstd", body), "not a compressedDepth"},
          {"rvl", depthMessage("16UC1; compressedDepth rvl", body), "RVL is not supported"},
          {"encoding", depthMessage("8UC3; compressedDepth png", body), "'8UC3'"},
          {"parameters", depthMessage("32FC1; compressedDepth png", body, 0.0f, 1.0f),
           "inverse-depth parameters"},
      },
      kDepthTopic, [](const msg::CompressedImage& m, const std::string& t) { toDepthFrame(m, t); });
}

// Bits flipped anywhere in a valid message: an image or a ConversionError, never a crash
// (run under ASan) or another exception. The depth PNG keeps its size (the CRC guards its
// header); a JPEG has no checksum, so a flipped size byte gives another (bounded) size.
TEST(CompressedImage, FlippedBytesNeverCrash) {
  const msg::CompressedImage depth = toCompressedDepth(depthFrame(64, 48, 5), "f");
  const msg::CompressedImage jpeg = toCompressedColor(colorImage(64, 48), "f", "jpeg");
  std::mt19937 rng(6);
  int refused = 0, decoded = 0;
  for (int trial = 0; trial < 400; ++trial) {
    msg::CompressedImage m = trial % 2 ? depth : jpeg;
    for (int k = 0; k < 1 + trial % 4; ++k)
      m.data[rng() % m.data.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    try {
      if (trial % 2) {
        const cv::Mat depth = toDepthFrame(m, kDepthTopic).depth;
        EXPECT_EQ(depth.size(), cv::Size(64, 48));
      } else {
        const cv::Mat color = toColorImage(m, kColorTopic).image;
        EXPECT_EQ(color.type(), CV_8UC3);
        EXPECT_LE(color.total(), 8192u * 8192u);
      }
      ++decoded;
    } catch (const ConversionError& e) {
      EXPECT_TRUE(contains(e.what(), trial % 2 ? kDepthTopic : kColorTopic)) << e.what();
      ++refused;
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(decoded, 0);
}

TEST(CompressedColor, DamagedDataIsRefusedByName) {
  const msg::CompressedImage good = toCompressedColor(colorImage(64, 48), "f");
  const std::vector<std::uint8_t> bytes(good.data.begin(), good.data.end());
  std::vector<std::uint8_t> huge = bytes;  // SOF0 of 65535x65535: refused before decoding
  for (std::size_t i = 2; i + 9 <= huge.size(); ++i)
    if (huge[i] == 0xFF && huge[i + 1] == 0xC0) {
      huge[i + 5] = huge[i + 6] = huge[i + 7] = huge[i + 8] = 0xFF;
      break;
    }
  const std::vector<std::uint8_t> third(bytes.begin(), bytes.begin() + bytes.size() / 3);
  expectRefused(
      {
          {"empty", message("jpeg", {}), "neither a PNG nor a JPEG"},
          {"noise", message("jpeg", {1, 2, 3, 4, 5, 6, 7, 8, 9}), "neither a PNG nor a JPEG"},
          {"no frame", message("jpeg", {0xFF, 0xD8, 0xFF, 0xD9}), "readable image size"},
          {"truncated", message("jpeg", third), "does not decode"},
          {"huge", message("jpeg", huge), "65535x65535"},
          {"depth", message("16UC1; compressedDepth png", bytes), "compressedDepth image"},
      },
      kColorTopic, [](const msg::CompressedImage& m, const std::string& t) { toColorImage(m, t); });
}

TEST(CompressedImage, WriterRefusesWrongImagesAndCodecs) {
  DepthFrame depth;
  depth.depth = cv::Mat(4, 4, CV_16UC1);
  EXPECT_TRUE(contains(errorOf([&] { toCompressedDepth(depth, "f"); }), "CV_32FC1"));
  ColorImage color = colorImage(8, 8);
  EXPECT_TRUE(contains(errorOf([&] { toCompressedColor(color, "f", "tiff"); }), "'tiff'"));
  color.stamp = -1.0;
  EXPECT_TRUE(contains(errorOf([&] { toCompressedColor(color, "f"); }), "stamp"));
  color.image = cv::Mat(8, 8, CV_8UC1);
  EXPECT_TRUE(contains(errorOf([&] { toCompressedColor(color, "f"); }), "CV_8UC3"));
}
