// tracks.jsonl lines are written straight into a string (src/io/json_line.hpp); they must
// be byte for byte what nlohmann::json's dump() writes for the same frame.
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "lvdot/io/tracks_jsonl.hpp"

namespace lvdot {
namespace {

// Numbers of every shape the formatter has a branch for.
double oddNumber(std::mt19937& rng) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  static const double kSpecial[] = {0.0,
                                    -0.0,
                                    1.0,
                                    -1.0,
                                    1e-5,
                                    1.5e-4,
                                    0.001,
                                    1e15,
                                    1e16,
                                    1.23e20,
                                    5e-324,
                                    1e308,
                                    kInf,
                                    -kInf,
                                    std::numeric_limits<double>::quiet_NaN(),
                                    1700000000.1234,
                                    0.1,
                                    123456789012345.0};
  std::uniform_int_distribution<int> pick(0, 3);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-12, 22);
  std::uniform_int_distribution<std::size_t> special(0, std::size(kSpecial) - 1);
  switch (pick(rng)) {
    case 0:
      return kSpecial[special(rng)];
    case 1:
      return mantissa(rng) * std::pow(10.0, exponent(rng));
    case 2:
      return std::round(mantissa(rng) * 1000.0);
    default:
      return mantissa(rng);
  }
}

Eigen::Vector3d oddVector(std::mt19937& rng) {
  return {oddNumber(rng), oddNumber(rng), oddNumber(rng)};
}

ObstacleFrame oddFrame(std::mt19937& rng) {
  static const char* const kFrames[] = {"map",
                                        "",
                                        "odom \"quoted\" \\ slash",
                                        "w\xc3\xa9lt",
                                        "bad \xff utf8",
                                        "tab\tand\nnewline\x01"};
  std::uniform_int_distribution<int> count(0, 4), small(-3, 1000), frame(0, 5), coin(0, 1);
  ObstacleFrame f;
  f.stamp = oddNumber(rng);
  f.frame_id = kFrames[frame(rng)];
  for (int i = count(rng); i > 0; --i) {
    Obstacle o;
    o.id = small(rng);
    o.age = small(rng);
    o.box.center = oddVector(rng);
    o.box.size = oddVector(rng);
    o.velocity = oddVector(rng);
    o.acceleration = oddVector(rng);
    o.dynamic = coin(rng) == 1;
    o.person = coin(rng) == 1;
    for (int k = coin(rng) * count(rng); k > 0; --k) {
      PathPoint p;
      p.t = 0.25 * k;
      p.center = oddVector(rng);
      p.cov << oddNumber(rng), oddNumber(rng), oddNumber(rng), oddNumber(rng);
      o.prediction.push_back(p);
    }
    f.obstacles.push_back(o);
  }
  return f;
}

TEST(TracksLine, ByteForByteNlohmannsDump) {
  std::mt19937 rng(20261225);
  for (int i = 0; i < 3000; ++i) {
    const ObstacleFrame f = oddFrame(rng);
    const std::string expected =
        toJson(f).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    ASSERT_EQ(toJsonLine(f), expected) << "frame " << i;
  }
}

TEST(TracksLine, EmptyFrame) {
  ObstacleFrame f;
  f.stamp = 2.5;
  EXPECT_EQ(toJsonLine(f), R"({"frame_id":"map","obstacles":[],"stamp":2.5})");
}

}  // namespace
}  // namespace lvdot
