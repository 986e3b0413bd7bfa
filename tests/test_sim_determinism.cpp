// The simulator's scenes are the same bit for bit under every compiler: a checksum of every
// message, truth frame and det3d box of a short run of each preset, against the values the
// scenes are made of. Random draws in one expression (a constructor's arguments, a sum) are
// evaluated in the compiler's order: clang drew them otherwise than gcc, so its scenes, and
// every figure measured on them, were other scenes. If a change to the simulator alters the
// scenes on purpose, the printed checksums are the new values.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <iostream>
#include <map>
#include <variant>

#include "lvdot/sim/box_detector.hpp"
#include "lvdot/sim/simulator.hpp"

using namespace lvdot;

namespace {

// FNV-1a over the bytes of what it is given.
class Checksum {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ bytes[i]) * 0x100000001b3ULL;
  }
  void add(double x) { add(&x, sizeof x); }
  void add(const Eigen::Vector3d& v) { add(v.data(), 3 * sizeof(double)); }
  void add(const Box3& b) {
    add(b.center);
    add(b.size);
  }
  void add(const cv::Mat& m) {
    for (int r = 0; r < m.rows; ++r) add(m.ptr(r), m.cols * m.elemSize());
  }
  void add(const SensorMessage& m) {
    add(stampOf(m));
    if (const auto* o = std::get_if<OdometryMsg>(&m)) add(o->pose.matrix().data(), 16 * 8);
    if (const auto* s = std::get_if<LidarScan>(&m)) {
      add(s->points.data(), s->points.size() * sizeof(Point));
      add(s->times.data(), s->times.size() * sizeof(double));
    }
    if (const auto* d = std::get_if<DepthFrame>(&m)) add(d->depth);
    if (const auto* c = std::get_if<ColorImage>(&m)) add(c->image);
    if (const auto* d = std::get_if<Detections2D>(&m))
      for (const Detection2D& b : d->boxes) {
        add(&b.box, sizeof b.box);
        add(b.score);
      }
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

// The sensors, the truth and the det3d boxes of 1.5 s of a preset, seed 2.
std::uint64_t sceneChecksum(const std::string& preset) {
  sim::SimOptions options;
  options.duration = 1.5;
  sim::Simulator sim(preset, 2, sim::defaultRig(), options);
  Checksum sum;
  while (const auto m = sim.next()) sum.add(*m);
  sim::BoxDetector detector(sim::BoxDetectorOptions{}, 2);
  for (const TruthFrame& t : sim.truth()) {
    for (const TruthObject& o : t.objects) {
      sum.add(o.box);
      sum.add(o.velocity);
    }
    for (const Detection& d : detector.detect(t, Eigen::Vector3d::Zero()).detections) {
      sum.add(d.box);
      sum.add(d.score);
    }
  }
  return sum.value();
}

}  // namespace

TEST(SimDeterminism, ScenesAreTheSameUnderEveryCompiler) {
  const std::map<std::string, std::uint64_t> expected = {
      {"office", 0xac77b920f13714d3},
      {"corridor", 0x3a35cb40a9ae94da},
      {"crowd", 0x93e6db94717d9066},
      {"moving_robot", 0x25ac5c78c34e5140},
  };
  for (const auto& [preset, value] : expected) {
    const std::uint64_t got = sceneChecksum(preset);
    std::cout << preset << ": 0x" << std::hex << got << std::dec << "\n";
    EXPECT_EQ(got, value) << preset;
  }
}
