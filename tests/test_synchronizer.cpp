#include "lvdot/pipeline/synchronizer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace lvdot {
namespace {

constexpr double kT0 = 1700000000.0;

OdometryMsg odom(double t) {
  OdometryMsg m;
  m.stamp = t;
  return m;
}
LidarScan scan(double t) {
  LidarScan s;
  s.stamp = t;
  s.points.push_back(Eigen::Vector3f(1, 0, 0));
  return s;
}
DepthFrame depth(double t, int camera = 0) {
  DepthFrame d;
  d.stamp = t;
  d.camera = camera;
  d.depth = cv::Mat(4, 4, CV_32FC1, cv::Scalar(1.0f));
  return d;
}
Detections2D boxes(double t, int camera = 0) {
  Detections2D b;
  b.stamp = t;
  b.camera = camera;
  return b;
}

// A recording's messages: odometry 100 Hz, LiDAR 10 Hz, depth and 2D boxes 15 Hz (a third
// of a period after the LiDAR), each with the delay after its stamp at which it arrives.
struct Timed {
  double arrival;
  SensorMessage message;
};
std::vector<Timed> recording(double seconds, double boxes_delay = 0.0) {
  std::vector<Timed> out;
  for (int i = 0; i * 0.01 < seconds; ++i) out.push_back({kT0 + i * 0.01, odom(kT0 + i * 0.01)});
  for (int i = 0; i * 0.1 < seconds; ++i) out.push_back({kT0 + i * 0.1, scan(kT0 + i * 0.1)});
  for (int i = 0; i / 15.0 < seconds; ++i) {
    const double t = kT0 + 0.022 + i / 15.0;
    out.push_back({t, depth(t)});
    out.push_back({t + boxes_delay, boxes(t)});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Timed& a, const Timed& b) { return a.arrival < b.arrival; });
  return out;
}

struct Released {
  SyncFrame frame;
  double at;  // arrival time of the message that completed it
};
std::vector<Released> run(Synchronizer& sync, const std::vector<Timed>& input) {
  std::vector<Released> out;
  for (const Timed& m : input)
    for (SyncFrame& f : sync.push(m.message)) out.push_back({std::move(f), m.arrival});
  for (SyncFrame& f : sync.flush()) out.push_back({std::move(f), 1e300});
  return out;
}

Synchronizer fused(PipelineConfig config = {}) {
  return Synchronizer(config, Mode::kFused, 1, false, false);
}

TEST(Synchronizer, ReleasesEachTickOnceItsNearestCameraFrameIsIn) {
  Synchronizer sync = fused();
  const auto frames = run(sync, recording(3.0));
  long ticks = 0;
  for (const Released& r : frames) {
    if (r.frame.kind != SyncFrame::Kind::kTick || r.at > 1e299) continue;
    ++ticks;
    ASSERT_EQ(r.frame.depth.size(), 1u);
    ASSERT_EQ(r.frame.boxes.size(), 1u);
    const double chosen = r.frame.depth[0].message.stamp;
    // The nearest depth frame of the 15 Hz stream, and out no later than a depth period
    // after the tick (not a fixed wait).
    EXPECT_LE(std::abs(chosen - r.frame.stamp), 0.5 / 15.0 + 1e-9);
    EXPECT_LE(r.at - r.frame.stamp, 1.0 / 15.0 + 1e-9);
  }
  EXPECT_GE(ticks, 28);
  EXPECT_EQ(sync.counters().depth.waited_out, 0);
  EXPECT_EQ(sync.counters().lidar.late, 0);
}

TEST(Synchronizer, FramesComeOutInStampOrderWithCarriesBetweenTicks) {
  Synchronizer sync = fused();
  const auto frames = run(sync, recording(2.0));
  long carries = 0;
  for (std::size_t i = 1; i < frames.size(); ++i)
    EXPECT_LT(frames[i - 1].frame.stamp, frames[i].frame.stamp);
  for (const Released& r : frames) carries += r.frame.kind == SyncFrame::Kind::kCarry;
  EXPECT_EQ(carries, 30);  // every depth stamp, none of them a LiDAR stamp
}

TEST(Synchronizer, TheSameFramesWhateverTheStreamsInterleaving) {
  // Stamp order, and the 2D boxes arriving 50 ms after their image (a detector's latency).
  Synchronizer a = fused(), b = fused();
  const auto in_order = run(a, recording(2.0));
  const auto delayed = run(b, recording(2.0, 0.05));
  ASSERT_EQ(in_order.size(), delayed.size());
  for (std::size_t i = 0; i < in_order.size(); ++i) {
    const SyncFrame& x = in_order[i].frame;
    const SyncFrame& y = delayed[i].frame;
    EXPECT_EQ(x.stamp, y.stamp);
    ASSERT_EQ(x.boxes.size(), y.boxes.size()) << "frame " << i;
    if (!x.boxes.empty()) {
      EXPECT_EQ(x.boxes[0].message.stamp, y.boxes[0].message.stamp);
    }
  }
  EXPECT_EQ(b.counters().boxes.waited_out, 0);  // waited for, within max_wait
}

TEST(Synchronizer, ADeadCameraIsWaitedForBrieflyThenNotAtAll) {
  PipelineConfig config;
  Synchronizer sync = fused(config);
  auto input = recording(4.0);
  // The camera stops after 1 s.
  input.erase(std::remove_if(input.begin(), input.end(),
                             [](const Timed& m) {
                               return m.arrival > kT0 + 1.0 &&
                                      (std::holds_alternative<DepthFrame>(m.message) ||
                                       std::holds_alternative<Detections2D>(m.message));
                             }),
              input.end());
  const auto frames = run(sync, input);
  long late_ticks = 0, ticks_after = 0;
  for (const Released& r : frames) {
    if (r.frame.kind != SyncFrame::Kind::kTick || r.frame.stamp < kT0 + 1.0) continue;
    ++ticks_after;
    if (r.at - r.frame.stamp > config.max_wait - 1e-9) ++late_ticks;
    if (r.frame.stamp > kT0 + 1.0 + config.silent_after + 0.2) {
      EXPECT_LE(r.at - r.frame.stamp, 0.011) << "silent camera still waited for";
    }
  }
  EXPECT_EQ(ticks_after, 30);  // every scan still gives a frame
  EXPECT_GT(late_ticks, 0);    // the first second of silence waited max_wait each
  EXPECT_EQ(sync.counters().depth.silences, 1);
  const auto notes = sync.takeNotes();
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.find("no depth of camera 0") != std::string::npos;
  }));
}

TEST(Synchronizer, OneStreamStampedHoursOffIsSkippedAndCounted) {
  Synchronizer sync = fused();
  auto input = recording(2.0);
  // Every tenth 2D boxes message stamped 3 hours ahead.
  int n = 0;
  for (Timed& m : input)
    if (auto* b = std::get_if<Detections2D>(&m.message); b && ++n % 10 == 0) b->stamp += 3 * 3600;
  const auto frames = run(sync, input);
  EXPECT_EQ(sync.counters().boxes.far_stamp, 3);
  EXPECT_EQ(sync.counters().epochs, 0);
  for (const Released& r : frames) EXPECT_LT(r.frame.stamp, kT0 + 10);
  EXPECT_EQ(sync.counters().ticks, 20);
}

TEST(Synchronizer, EveryStreamJumpingTogetherStartsANewClock) {
  Synchronizer sync = fused();
  auto input = recording(1.0);
  auto later = recording(1.0);
  for (Timed& m : later) {  // the same recording again, an hour later
    m.arrival += 3600;
    std::visit([](auto& msg) { msg.stamp += 3600; }, m.message);
  }
  input.insert(input.end(), later.begin(), later.end());
  const auto frames = run(sync, input);
  EXPECT_EQ(sync.counters().epochs, 1);
  EXPECT_EQ(sync.counters().ticks, 20);  // both recordings' scans
  for (std::size_t i = 1; i < frames.size(); ++i)
    EXPECT_LT(frames[i - 1].frame.stamp, frames[i].frame.stamp);
}

TEST(Synchronizer, AScanStampedBeforeAReleasedFrameIsLate) {
  PipelineConfig config;
  config.max_wait = 0.03;
  Synchronizer sync = fused(config);
  auto input = recording(1.0);
  // The scan of 0.4 s arrives at 0.495 s, after the carry of 0.422 s waited 0.03 s of
  // input time for it (the depth frame of 0.489 s showed the time) and went out without it.
  for (Timed& m : input)
    if (auto* s = std::get_if<LidarScan>(&m.message); s && std::abs(s->stamp - kT0 - 0.4) < 1e-6)
      m.arrival = kT0 + 0.495;
  std::stable_sort(input.begin(), input.end(),
                   [](const Timed& a, const Timed& b) { return a.arrival < b.arrival; });
  run(sync, input);
  EXPECT_EQ(sync.counters().lidar.late, 1);
  EXPECT_EQ(sync.counters().ticks, 9);
  EXPECT_GE(sync.counters().lidar.waited_out, 1);  // the carry that went without it
}

TEST(Synchronizer, WithoutOdometryTicksWaitThenGoWithoutAPose) {
  PipelineConfig config;
  Synchronizer sync(config, Mode::kLidar, 0, false, false);
  std::vector<Timed> input;
  for (int i = 0; i < 10; ++i) input.push_back({kT0 + i * 0.1, scan(kT0 + i * 0.1)});
  const auto frames = run(sync, input);
  EXPECT_TRUE(frames.empty());
  EXPECT_EQ(sync.counters().lidar.no_pose, 10);
}

TEST(Synchronizer, StaticPoseNeedsNoOdometry) {
  PipelineConfig config;
  config.pose_source = "static";
  Synchronizer sync(config, Mode::kLidar, 0, false, false);
  const auto frames = sync.push(scan(kT0));
  ASSERT_EQ(frames.size(), 1u);  // at once: nothing to wait for
  EXPECT_TRUE(frames[0].scan.has_value());
}

TEST(Synchronizer, CameraModeTicksOnThePrimaryDepthFrame) {
  Synchronizer sync(PipelineConfig{}, Mode::kCamera, 1, false, false);
  const auto frames = run(sync, recording(1.0));
  long ticks = 0;
  for (const Released& r : frames) {
    EXPECT_EQ(r.frame.kind, SyncFrame::Kind::kTick);
    EXPECT_FALSE(r.frame.scan.has_value());
    ASSERT_FALSE(r.frame.depth.empty());
    EXPECT_EQ(r.frame.depth[0].message.stamp, r.frame.stamp);
    ++ticks;
  }
  EXPECT_EQ(ticks, 15);
  EXPECT_EQ(sync.counters().lidar.received, 10);  // counted, not used
}

}  // namespace
}  // namespace lvdot
