// Depth image decoding: 16UC1 millimetres (kept as units in host order) and 32FC1 metres,
// row padding, byte order, invalid depths, and the errors for malformed data.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "lvdot/core/depth_pixels.hpp"
#include "lvdot/depth/depth_image.hpp"

using namespace lvdot;

namespace {

// Rows of `width` values of type T, each followed by `pad` bytes of 0xAB, in the given
// byte order: the wire form of a sensor_msgs/Image.
template <typename T>
std::vector<std::uint8_t> rows(const std::vector<std::vector<T>>& values, std::size_t pad,
                               bool big_endian) {
  std::vector<std::uint8_t> out;
  for (const auto& row : values) {
    for (const T value : row) {
      std::uint8_t b[sizeof(T)];
      std::memcpy(b, &value, sizeof(T));  // the host (x86) is little-endian
      for (std::size_t i = 0; i < sizeof(T); ++i)
        out.push_back(big_endian ? b[sizeof(T) - 1 - i] : b[i]);
    }
    out.insert(out.end(), pad, 0xAB);
  }
  return out;
}

// The message of the DepthFormatError that `f` throws ("" when it throws nothing).
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const DepthFormatError& e) {
    return e.what();
  }
  return "";
}

const std::vector<std::vector<std::uint16_t>> kMillimetres{{1000, 0, 2500}, {65535, 1, 500}};

}  // namespace

// Width 3, step 8: two bytes of padding per row that must be skipped, not read as depth.
TEST(DepthImage, Decodes16UC1MillimetresWithRowPadding) {
  const auto data = rows(kMillimetres, 2, false);
  ASSERT_EQ(data.size(), 16u);
  const DepthFrame f = decodeDepth("16UC1", 3, 2, 8, data.data(), data.size(), false, 12.5);
  ASSERT_EQ(f.depth.type(), CV_16UC1);  // host order: the units as they came
  ASSERT_EQ(f.depth.cols, 3);
  ASSERT_EQ(f.depth.rows, 2);
  EXPECT_EQ(f.stamp, 12.5);
  EXPECT_EQ(f.metres_per_unit, 0.001f);
  for (int v = 0; v < 2; ++v)
    for (int u = 0; u < 3; ++u) EXPECT_EQ(f.depth.at<std::uint16_t>(v, u), kMillimetres[v][u]);
  const cv::Mat m = depthMetres(f);
  ASSERT_EQ(m.type(), CV_32FC1);
  EXPECT_FLOAT_EQ(m.at<float>(0, 0), 1.0f);
  EXPECT_EQ(m.at<float>(0, 1), 0.0f);
  EXPECT_FLOAT_EQ(m.at<float>(0, 2), 2.5f);
  EXPECT_FLOAT_EQ(m.at<float>(1, 0), 65.535f);
  EXPECT_FLOAT_EQ(m.at<float>(1, 1), 0.001f);
  EXPECT_FLOAT_EQ(m.at<float>(1, 2), 0.5f);
}

// What stays 16-bit and what becomes floats, as decodedDepthType says beforehand, and a
// caller's buffer of that type is decoded into.
TEST(DepthImage, Host16UC1StaysUnitsTheRestBecomesMetres) {
  const auto little = rows(kMillimetres, 0, false);
  const auto big = rows(kMillimetres, 0, true);
  const auto metres = rows<float>({{1.5f, 4.0f, 0.5f}, {1.0f, 2.0f, 3.0f}}, 0, false);
  struct Case {
    const char* encoding;
    const std::vector<std::uint8_t>* data;
    bool big_endian;
    double scale;
    int type;
  };
  for (const Case& c : {Case{"16UC1", &little, false, 0.001, CV_16UC1},
                        Case{"16UC1", &little, false, 1e-4, CV_16UC1},
                        Case{"16UC1", &big, true, 0.001, CV_32FC1},      // byte-swapped
                        Case{"16UC1", &little, false, 1e36, CV_32FC1},   // overflows float
                        Case{"16UC1", &little, false, 1e-60, CV_32FC1},  // 0 as a float
                        Case{"32FC1", &metres, false, 0.001, CV_32FC1}}) {
    const std::size_t step = c.data->size() / 2;
    const DepthFrame f = decodeDepth(c.encoding, 3, 2, step, c.data->data(), c.data->size(),
                                     c.big_endian, 0, c.scale);
    EXPECT_EQ(f.depth.type(), c.type) << c.encoding << " " << c.scale;
    EXPECT_EQ(decodedDepthType(c.encoding, c.big_endian, c.scale), c.type) << c.scale;
    EXPECT_EQ(f.metres_per_unit, c.type == CV_16UC1 ? static_cast<float>(c.scale) : 0.0f);
    cv::Mat into(2, 3, c.type);
    const DepthFrame g = decodeDepth(c.encoding, 3, 2, step, c.data->data(), c.data->size(),
                                     c.big_endian, 0, c.scale, into);
    EXPECT_EQ(g.depth.data, into.data) << c.encoding << " " << c.scale;
    EXPECT_EQ(cv::norm(depthMetres(f), depthMetres(g), cv::NORM_INF), 0.0);
  }
}

TEST(DepthImage, DepthScaleIsConfigurable) {
  const auto data = rows(kMillimetres, 0, false);
  const DepthFrame f = decodeDepth("16UC1", 3, 2, 6, data.data(), data.size(), false, 0, 1e-4);
  EXPECT_FLOAT_EQ(depthMetres(f).at<float>(0, 0), 0.1f);
  EXPECT_FLOAT_EQ(depthMetres(f).at<float>(0, 2), 0.25f);
  EXPECT_NE(errorOf([&] { decodeDepth("16UC1", 3, 2, 6, data.data(), data.size(), false, 0, 0); }),
            "");
}

// 1000 = 0x03E8: read in the wrong order it would be 0xE803 = 59.395 m.
TEST(DepthImage, BigEndianDataIsByteSwapped) {
  const auto big16 = rows(kMillimetres, 2, true);
  const DepthFrame a = decodeDepth("16UC1", 3, 2, 8, big16.data(), big16.size(), true, 0);
  EXPECT_FLOAT_EQ(a.depth.at<float>(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(a.depth.at<float>(0, 2), 2.5f);
  EXPECT_FLOAT_EQ(a.depth.at<float>(1, 2), 0.5f);
  const DepthFrame wrong = decodeDepth("16UC1", 3, 2, 8, big16.data(), big16.size(), false, 0);
  EXPECT_FLOAT_EQ(depthMetres(wrong).at<float>(0, 0), 59.395f);

  const auto big32 = rows<float>({{1.5f, 4.0f}}, 0, true);
  const DepthFrame b = decodeDepth("32FC1", 2, 1, 8, big32.data(), big32.size(), true, 0);
  EXPECT_EQ(b.depth.at<float>(0, 0), 1.5f);
  EXPECT_EQ(b.depth.at<float>(0, 1), 4.0f);
}

// Width 2, step 12: four bytes of padding per row. NaN, ±inf and negative mean no return.
TEST(DepthImage, Decodes32FC1MetresAndZeroesInvalidDepths) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const auto data = rows<float>({{1.5f, nan}, {-2.0f, inf}, {0.25f, -inf}}, 4, false);
  const DepthFrame f = decodeDepth("32FC1", 2, 3, 12, data.data(), data.size(), false, 0);
  ASSERT_EQ(f.depth.rows, 3);
  EXPECT_EQ(f.depth.at<float>(0, 0), 1.5f);
  EXPECT_EQ(f.depth.at<float>(0, 1), 0.0f);
  EXPECT_EQ(f.depth.at<float>(1, 0), 0.0f);
  EXPECT_EQ(f.depth.at<float>(1, 1), 0.0f);
  EXPECT_EQ(f.depth.at<float>(2, 0), 0.25f);
  EXPECT_EQ(f.depth.at<float>(2, 1), 0.0f);
}

TEST(DepthImage, UnsupportedEncodingsAreRejectedByName) {
  const std::vector<std::uint8_t> data(64, 0);
  for (const std::string enc : {"rgb8", "mono8", "bgr8", ""}) {
    const std::string msg =
        errorOf([&] { decodeDepth(enc, 2, 2, 8, data.data(), data.size(), false, 0); });
    EXPECT_NE(msg.find("unsupported encoding '" + enc + "'"), std::string::npos) << msg;
  }
}

TEST(DepthImage, MalformedLayoutsAreRejectedWithTheSizesNamed) {
  const auto data = rows(kMillimetres, 2, false);  // 16 bytes: 3x2 with step 8
  const std::string short_buffer =
      errorOf([&] { decodeDepth("16UC1", 3, 2, 8, data.data(), 15, false, 0); });
  EXPECT_NE(short_buffer.find("15 bytes"), std::string::npos) << short_buffer;
  EXPECT_NE(short_buffer.find("needs 16"), std::string::npos) << short_buffer;
  const std::string short_step =
      errorOf([&] { decodeDepth("16UC1", 3, 2, 5, data.data(), data.size(), false, 0); });
  EXPECT_NE(short_step.find("step 5"), std::string::npos) << short_step;
  EXPECT_NE(short_step.find("6 bytes"), std::string::npos) << short_step;
  const std::string zero =
      errorOf([&] { decodeDepth("32FC1", 0, 2, 8, data.data(), data.size(), false, 0); });
  EXPECT_NE(zero.find("0x2"), std::string::npos) << zero;
  EXPECT_NE(errorOf([&] { decodeDepth("16UC1", 3, -1, 8, data.data(), 16, false, 0); }), "");
  EXPECT_NE(errorOf([&] { decodeDepth("16UC1", 3, 2, 8, nullptr, 16, false, 0); }), "");
  // The exact size is enough.
  EXPECT_EQ(errorOf([&] { decodeDepth("16UC1", 3, 2, 8, data.data(), 16, false, 0); }), "");
}

TEST(DepthImage, IntrinsicsMismatchIsRejectedWithBothSizes) {
  const PinholeCamera cam{337.2, 432.9, 320, 240, 640, 480};
  DepthFrame f;
  f.depth = cv::Mat(240, 320, CV_32FC1, cv::Scalar(1.0));
  const std::string msg = errorOf([&] { checkIntrinsics(f, cam); });
  EXPECT_NE(msg.find("320x240"), std::string::npos) << msg;
  EXPECT_NE(msg.find("640x480"), std::string::npos) << msg;
  f.depth = cv::Mat(480, 640, CV_32FC1, cv::Scalar(1.0));
  EXPECT_EQ(errorOf([&] { checkIntrinsics(f, cam); }), "");
  f.depth = cv::Mat(480, 640, CV_16UC1, cv::Scalar(1000));
  EXPECT_NE(errorOf([&] { checkIntrinsics(f, cam); }), "");  // units of no scale
  f.metres_per_unit = 0.001f;
  EXPECT_EQ(errorOf([&] { checkIntrinsics(f, cam); }), "");
  f.depth = cv::Mat(480, 640, CV_8UC1, cv::Scalar(1));
  EXPECT_NE(errorOf([&] { checkIntrinsics(f, cam); }), "");
  EXPECT_NE(errorOf([&] { checkIntrinsics(f, PinholeCamera{}); }), "");
}

// The units kept (host order 16UC1) and the general decoding agree value for value, with the
// data at an odd address and an odd step (a row in a bag has no alignment), and a scale
// whose product overflows float goes the checked way: no return, not infinity.
TEST(DepthImage, HostOrder16UC1MatchesTheSwappedDecodingAtOddAddresses) {
  const auto little = rows(kMillimetres, 1, false);
  const auto big = rows(kMillimetres, 1, true);
  std::vector<std::uint8_t> odd(little.size() + 1);
  std::memcpy(odd.data() + 1, little.data(), little.size());
  const DepthFrame fast = decodeDepth("16UC1", 3, 2, 7, odd.data() + 1, little.size(), false, 0);
  const DepthFrame slow = decodeDepth("16UC1", 3, 2, 7, big.data(), big.size(), true, 0);
  ASSERT_EQ(fast.depth.type(), CV_16UC1);
  ASSERT_EQ(slow.depth.type(), CV_32FC1);
  const cv::Mat m = depthMetres(fast);
  for (int v = 0; v < 2; ++v)
    for (int u = 0; u < 3; ++u)
      EXPECT_EQ(m.at<float>(v, u), slow.depth.at<float>(v, u)) << v << "," << u;
  EXPECT_FLOAT_EQ(m.at<float>(1, 0), 65.535f);
  const DepthFrame huge =
      decodeDepth("16UC1", 3, 2, 7, little.data(), little.size(), false, 0, 1e36);
  EXPECT_EQ(huge.depth.at<float>(0, 0), 0.0f);  // 1000 * 1e36 m: beyond float, no return
  EXPECT_EQ(huge.depth.at<float>(0, 1), 0.0f);
}
