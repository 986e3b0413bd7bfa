// The node's soak (issue 15): NodeCore under a simulated stream as a played bag delivers
// it, in simulated time (the played clock is the newest stamp delivered), whose camera
// (depth frames and 2D boxes) stops for 20 s and resumes. During the gap every LiDAR scan
// still gives a frame, LiDAR-only; fused frames come back within a second of the camera;
// the latency (LatencyMonitor, the node's stamp-to-publication age) returns to its level
// before the gap; and what waits in the node stays bounded.
//
// 60 s of stream by default (~10 s here); LVDOT_NODE_SOAK_SECONDS=600 runs the 10-minute
// soak (scripts/soak does, and reports its peak memory beside a 60 s run's).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "latency.hpp"
#include "lvdot/sim/simulator.hpp"
#include "node_core.hpp"

namespace lvdot::ros1 {
namespace {

constexpr double kGap = 20.0;  // s the camera is silent

// The stream's length: LVDOT_NODE_SOAK_SECONDS, or 60 s.
double soakSeconds() {
  const char* text = std::getenv("LVDOT_NODE_SOAK_SECONDS");
  if (text == nullptr || *text == '\0') return 60.0;
  char* end = nullptr;
  const double s = std::strtod(text, &end);
  if (*end != '\0' || !(s >= 3.0 * kGap))
    ADD_FAILURE() << "LVDOT_NODE_SOAK_SECONDS='" << text
                  << "': a number of seconds >= " << 3.0 * kGap << " expected";
  return *end == '\0' && s >= 3.0 * kGap ? s : 60.0;
}

bool isCamera(const SensorMessage& m) {
  return std::holds_alternative<DepthFrame>(m) || std::holds_alternative<Detections2D>(m);
}

// The largest count seen in one part of the stream.
struct Peak {
  std::size_t queued = 0, poses = 0;
  void see(const Synchronizer& s) {
    queued = std::max(queued, s.queued());
    poses = std::max(poses, s.poses());
  }
};

}  // namespace

TEST(NodeSoak, CameraGapGivesLidarOnlyFramesThenFusedAgainAtTheSameLatency) {
  const double duration = soakSeconds();
  sim::SimOptions sim_options;
  sim_options.duration = duration;
  const double t0 = sim_options.start_stamp;
  // The gap in the middle: as long a steady state before it as after it.
  const double gap_from = t0 + 0.5 * (duration - kGap), gap_to = gap_from + kGap;

  NodeOptions options;
  options.mode = Mode::kFused;
  const SensorRig rig = options.config.rig.toRig();
  sim::Simulator simulator("office", 1, rig, sim_options);
  NodeCore core(options);
  // What the bag's camera_info and /tf_static tell (the frame names are not given: the
  // configured extrinsics, the simulator's, are used).
  core.setCamera(Sensor::kDepth, rig.cameras.front().depth);
  core.addStatic("base_link", "lidar", rig.body_from_lidar);

  LatencyMonitor latency;
  TimingSummary before, during, after;
  StageTimings gap_latency;  // the gap's frames alone
  std::set<double> scans;    // stamps of the LiDAR scans delivered, the last seconds'
  long scans_delivered = 0;
  long scans_in_gap = 0, lidar_frames_in_gap = 0, fused_in_gap = 0, camera_dropped = 0;
  double clock = -1e300, fused_again = -1.0;
  Peak first, gap, last;  // first: before the gap; last: the stream's last third
  const auto publish = [&](const std::vector<ObstacleFrame>& frames, long visual_ticks) {
    long ticks = 0;
    double newest_tick = -1e300;
    for (const ObstacleFrame& f : frames) {
      latency.add(clock - f.stamp);
      if (!scans.count(f.stamp)) continue;  // a camera-rate frame carried forward
      ++ticks;
      newest_tick = std::max(newest_tick, f.stamp);
      // A scan within max_visual_gap of the gap's edges may still meet a camera frame.
      if (f.stamp >= gap_from && f.stamp < gap_to) {
        ++lidar_frames_in_gap;
        gap_latency.add("gap", 1000.0 * (clock - f.stamp));
        if (visual_ticks > 0 && f.stamp > gap_from + 0.1 && f.stamp < gap_to - 0.1) ++fused_in_gap;
      }
    }
    if (ticks > 0 && visual_ticks > 0 && newest_tick >= gap_to && fused_again < 0)
      fused_again = newest_tick - gap_to;
  };
  while (auto message = simulator.next()) {
    const double stamp = stampOf(*message);
    if (isCamera(*message) && stamp >= gap_from && stamp < gap_to) {
      ++camera_dropped;
      continue;
    }
    if (std::holds_alternative<LidarScan>(*message)) {
      ++scans_delivered;
      scans.insert(stamp);
      // Only the node's memory is to grow, if anything: the harness forgets what it no
      // longer needs (frames come out well within 5 s; the simulator's truth is not used).
      scans.erase(scans.begin(), scans.lower_bound(stamp - 5.0));
      simulator.takeTruth();
      if (stamp >= gap_from && stamp < gap_to) ++scans_in_gap;
    }
    clock = std::max(clock, stamp);
    const long visual = core.started() ? core.pipeline()->counters().ticks_with_visual : 0;
    const std::vector<ObstacleFrame> frames = core.push(std::move(*message));
    ASSERT_TRUE(core.started() || frames.empty());
    if (!core.started()) continue;
    EXPECT_EQ(core.held(), 0u);
    publish(frames, core.pipeline()->counters().ticks_with_visual - visual);
    const Synchronizer& sync = core.pipeline()->synchronizer();
    if (clock < gap_from) {
      first.see(sync);
      before = latency.recent();  // the window just before the gap
    } else if (clock < gap_to) {
      gap.see(sync);
    } else if (clock >= t0 + duration * 2.0 / 3.0) {
      last.see(sync);
    }
  }
  after = latency.recent();  // the stream's last window, well after the gap
  during = gap_latency.summary("gap");
  const PipelineCounters counters = core.pipeline()->counters();

  std::printf(
      "node soak: %.0f s of stream, camera silent %.0f s from t = %.0f s (%ld camera messages "
      "dropped)\n"
      "  gap: %ld scans, %ld frames out (%ld fused); fused again %.3f s after the camera "
      "returned\n"
      "  latency median (p95), ms: before %.1f (%.1f), during %.1f (%.1f), after %.1f (%.1f)\n"
      "  waiting at most: queued %zu / %zu / %zu, poses %zu / %zu / %zu (before / gap / last "
      "third)\n",
      duration, kGap, gap_from - t0, camera_dropped, scans_in_gap, lidar_frames_in_gap,
      fused_in_gap, fused_again, before.median_ms, before.p95_ms, during.median_ms, during.p95_ms,
      after.median_ms, after.p95_ms, first.queued, gap.queued, last.queued, first.poses, gap.poses,
      last.poses);

  // LiDAR-only through the gap: every scan a frame, none of them fused.
  EXPECT_GT(scans_in_gap, 9 * static_cast<long>(kGap));
  EXPECT_EQ(lidar_frames_in_gap, scans_in_gap);
  EXPECT_EQ(fused_in_gap, 0);
  EXPECT_EQ(counters.scans_no_pose, 0);
  EXPECT_EQ(counters.scans_processed, scans_delivered);
  // Fused again within a second of the camera's return.
  EXPECT_GE(fused_again, 0.0) << "no fused frame after the gap";
  EXPECT_LE(fused_again, 1.0);
  // Back to the latency before the gap: the same median within 10 % (or 2 ms).
  ASSERT_GT(before.count, 100u);
  ASSERT_GT(after.count, 100u);
  EXPECT_LE(after.median_ms, std::max(1.1 * before.median_ms, before.median_ms + 2.0));
  EXPECT_LE(after.p95_ms, std::max(1.1 * before.p95_ms, before.p95_ms + 2.0));
  // Nothing grows: what waits in the last third is no more than before the gap.
  EXPECT_GT(first.queued, 0u);
  EXPECT_LE(last.queued, first.queued);
  EXPECT_LE(last.poses, first.poses);
  EXPECT_LE(gap.queued, first.queued);
}

}  // namespace lvdot::ros1
