// The simulator's sweep timing: off by default (instantaneous scans, no times); on, the
// rays of a scan are fired over the sweep from the poses of their times, with the same
// directions and random draws, and deskewing with the true poses undoes the motion.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "lvdot/eval/metrics.hpp"
#include "lvdot/lidar/deskew.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot/sim/simulator.hpp"

using namespace lvdot;
using namespace lvdot::sim;

namespace {

// An empty room and a robot that stands still (hover without drift), or turns on the spot.
World emptyRoom(double yaw_rate) {
  World w;
  w.robot.drift = w.robot.yaw_drift = w.robot.tilt = w.robot.jitter = 0.0;
  if (yaw_rate != 0.0) {  // a loop of radius 0 would not turn: a tiny one at speed r·ω
    w.robot.mode = RobotMotion::Mode::kLoop;
    w.robot.loop_half = Eigen::Vector2d(0.05, 0.05);
    w.robot.corner_radius = 0.05;
    w.robot.speed = 0.05 * yaw_rate;
  }
  return w;
}

SimOptions lidarOnly(double sweep_time) {
  SimOptions o;
  o.duration = 1.0;
  o.depth.enabled = o.color.enabled = false;
  o.lidar.sweep_time = sweep_time;
  return o;
}

bool lexicographic(const Point& a, const Point& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

// Distance of a world point from the nearest wall, floor or ceiling of the room.
double offRoom(const Room& room, const Eigen::Vector3d& p) {
  const double dx = std::min(std::abs(p.x() - room.min.x()), std::abs(p.x() - room.max.x()));
  const double dy = std::min(std::abs(p.y() - room.min.y()), std::abs(p.y() - room.max.y()));
  const double dz = std::min(std::abs(p.z()), std::abs(p.z() - room.height));
  return std::min({dx, dy, dz});
}

}  // namespace

TEST(SimSweep, OffByDefaultScansHaveNoTimes) {
  Simulator sim(emptyRoom(0.0), defaultRig(), lidarOnly(0.0));
  const LidarResult r = sim.lidarScan(3);
  EXPECT_FALSE(r.scan.points.empty());
  EXPECT_TRUE(r.scan.times.empty());
  EXPECT_FALSE(sim.meta()["options"]["lidar"].contains("sweep_time"));
}

TEST(SimSweep, AStillSensorSeesTheSameReturnsInTimeOrder) {
  const Simulator still(emptyRoom(0.0), defaultRig(), lidarOnly(0.0));
  Simulator swept(emptyRoom(0.0), defaultRig(), lidarOnly(0.1));
  LidarResult a = still.lidarScan(4);
  const LidarResult b = swept.lidarScan(4);
  ASSERT_EQ(b.scan.times.size(), b.scan.points.size());
  EXPECT_TRUE(std::is_sorted(b.scan.times.begin(), b.scan.times.end()));
  EXPECT_GE(b.scan.times.front(), 0.0);
  EXPECT_LE(b.scan.times.back(), 0.1);
  Cloud pa = a.scan.points, pb = b.scan.points;
  std::sort(pa.begin(), pa.end(), lexicographic);
  std::sort(pb.begin(), pb.end(), lexicographic);
  EXPECT_TRUE(pa == pb);  // the same rays and draws, fired in another order
  // The streamed scan carries absolute times from its stamp.
  const auto msg = [&] {
    while (auto m = swept.next())
      if (std::holds_alternative<LidarScan>(*m)) return std::get<LidarScan>(*m);
    return LidarScan{};
  }();
  ASSERT_FALSE(msg.times.empty());
  EXPECT_GE(msg.times.front(), msg.stamp);
  EXPECT_LE(msg.times.back(), msg.stamp + 0.1);
  EXPECT_DOUBLE_EQ(swept.meta()["options"]["lidar"]["sweep_time"].get<double>(), 0.1);
}

TEST(SimSweep, ASweepLongerThanTheScanPeriodIsRejected) {
  EXPECT_THROW(Simulator(emptyRoom(0.0), defaultRig(), lidarOnly(0.2)), std::invalid_argument);
  EXPECT_THROW(Simulator(emptyRoom(0.0), defaultRig(), lidarOnly(-0.1)), std::invalid_argument);
}

TEST(SimSweep, DeskewingWithTheTruePosesPutsReturnsBackOnTheRoom) {
  const World world = emptyRoom(2.0);  // turning at 2 rad/s
  const Simulator sim(world, defaultRig(), lidarOnly(0.1));
  const Pose body_from_lidar = defaultRig().body_from_lidar;
  LidarResult r = sim.lidarScan(2);
  const double t0 = sim.timeOf(Simulator::kLidar, 2);
  for (double& t : r.scan.times) t += t0;
  r.scan.stamp = t0;
  const Pose at_stamp = world.robotPose(t0) * body_from_lidar;
  const LidarPoseAt truth = [&](double t) -> std::optional<Pose> {
    return world.robotPose(t) * body_from_lidar;
  };
  const LidarScan fixed = deskewScan(r.scan, at_stamp, truth);
  const auto worst = [&](const LidarScan& scan) {
    double w = 0.0;
    for (const Point& p : scan.points)
      w = std::max(w, offRoom(world.room, at_stamp * p.cast<double>()));
    return w;
  };
  // Range noise is 2 cm (σ): 10 cm bounds it; the undeskewed scan is off by far more.
  EXPECT_LT(worst(fixed), 0.1);
  EXPECT_GT(worst(r.scan), 0.5);
}

// The moving_robot preset (seeds 1-3, 20 s) with a 0.1 s sweep, LiDAR mode, scored with
// and without deskew: the robot turns at up to 0.5 rad/s, so the boxes of the raw scans
// are smeared, which shows at the tightest IoU.
TEST(SimSweep, MovingRobotDeskewedBoxesAreTighter) {
  const auto run = [](bool deskew) {
    Config config;
    config.lidar.deskew = deskew;
    SimOptions options = lidarOnly(0.1);
    options.duration = 20.0;
    std::vector<EvalResult> runs;
    for (const std::uint64_t seed : {1, 2, 3}) {
      Simulator sim("moving_robot", seed, config.rig.toRig(), options);
      Pipeline pipeline(config, Mode::kLidar);
      std::vector<ObstacleFrame> frames;
      while (auto m = sim.next())
        for (auto& f : pipeline.process(*m)) frames.push_back(std::move(f));
      for (auto& f : pipeline.flush()) frames.push_back(std::move(f));
      runs.push_back(evaluate(sim.truth(), frames));
      EXPECT_EQ(pipeline.deskew().scans, deskew ? pipeline.counters().scans_processed : 0);
      EXPECT_EQ(pipeline.deskew().fallback_points, 0);  // odometry covers every sweep
    }
    return combine(runs);
  };
  const EvalResult on = run(true), off = run(false);
  for (std::size_t i = 0; i < on.main.size(); ++i)
    std::cout << "[ figures  ] moving_robot seeds 1-3, lidar, 0.1 s sweep: F1 at IoU "
              << on.main[i].iou << ": " << on.main[i].f1 << " deskewed, " << off.main[i].f1
              << " not\n";
  EXPECT_GT(findThreshold(on, 0.7)->f1, findThreshold(off, 0.7)->f1);
}
