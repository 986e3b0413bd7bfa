// The simulator's message stream: determinism, order, rates, ground truth, meta.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "lvdot/sim/simulator.hpp"
#include "sim_fixtures.hpp"

using namespace lvdot;
using namespace lvdot::sim;
using namespace lvdot::sim::test;

namespace {

SimOptions shortRun(double seconds) {
  SimOptions o;
  o.duration = seconds;
  return o;
}

// Truth in the true world: the odometry does not drift (truth is in the drifting
// odometry's world otherwise).
SimOptions trueWorldRun(double seconds) {
  SimOptions o = shortRun(seconds);
  o.odometry.position_walk = o.odometry.yaw_walk = 0.0;
  return o;
}

// FNV-1a over raw bytes: a stream fingerprint.
void hashBytes(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ULL;
}

struct Fingerprint {
  std::vector<double> stamps;
  std::vector<std::size_t> kinds;
  std::uint64_t hash = 1469598103934665603ULL;
};

Fingerprint run(const std::string& scenario, std::uint64_t seed, double seconds) {
  Simulator sim(scenario, seed, defaultRig(), shortRun(seconds));
  Fingerprint f;
  while (auto msg = sim.next()) {
    f.stamps.push_back(stampOf(*msg));
    f.kinds.push_back(msg->index());
    if (const auto* l = std::get_if<LidarScan>(&*msg)) {
      hashBytes(f.hash, l->points.data(), l->points.size() * sizeof(Point));
    } else if (const auto* d = std::get_if<DepthFrame>(&*msg)) {
      for (int r = 0; r < d->depth.rows; ++r) {
        hashBytes(f.hash, d->depth.ptr<float>(r), d->depth.cols * sizeof(float));
      }
    } else if (const auto* c = std::get_if<Detections2D>(&*msg)) {
      for (const Detection2D& b : c->boxes) hashBytes(f.hash, &b.box, sizeof(Box2));
    } else if (const auto* o = std::get_if<OdometryMsg>(&*msg)) {
      hashBytes(f.hash, o->pose.matrix().data(), 16 * sizeof(double));
    }
  }
  return f;
}

}  // namespace

TEST(SimSimulator, SameSeedGivesIdenticalStream) {
  const Fingerprint a = run("office", 5, 1.0), b = run("office", 5, 1.0);
  ASSERT_FALSE(a.stamps.empty());
  EXPECT_EQ(a.stamps, b.stamps);
  EXPECT_EQ(a.kinds, b.kinds);
  EXPECT_EQ(a.hash, b.hash);
}

TEST(SimSimulator, DifferentSeedGivesDifferentStream) {
  const Fingerprint a = run("office", 5, 0.5), b = run("office", 6, 0.5);
  // The same schedule (the 2D boxes' delivery, drawn per seed, may interleave otherwise) …
  const auto schedule = [](const Fingerprint& f) {
    std::vector<std::pair<std::size_t, double>> s;
    for (std::size_t i = 0; i < f.stamps.size(); ++i) s.emplace_back(f.kinds[i], f.stamps[i]);
    std::sort(s.begin(), s.end());
    return s;
  };
  EXPECT_EQ(schedule(a), schedule(b));
  EXPECT_NE(a.hash, b.hash);  // … different content
}

// In stamp order, but for the 2D boxes: they come late, each stream's stamps still in order.
TEST(SimSimulator, EveryPresetRunsTwoSecondsInDeliveryOrder) {
  for (const std::string& name : presetNames()) {
    Simulator sim(name, 3, defaultRig(), shortRun(2.0));
    int counts[std::variant_size_v<SensorMessage>] = {};
    double last = 0.0, last_boxes = 0.0;
    std::vector<double> scan_stamps;
    bool first = true;
    while (auto msg = sim.next()) {
      const double stamp = stampOf(*msg);
      if (first) {
        EXPECT_EQ(stamp, 1700000000.0);
      }
      first = false;
      if (std::holds_alternative<Detections2D>(*msg)) {
        EXPECT_GE(stamp, last_boxes);
        EXPECT_LT(stamp, last) << "delivered after later stamps of the other streams";
        last_boxes = stamp;
      } else {
        EXPECT_GE(stamp, last);
        last = stamp;
      }
      ++counts[msg->index()];
      if (std::holds_alternative<LidarScan>(*msg)) scan_stamps.push_back(stamp);
    }
    EXPECT_EQ(counts[0], 200) << name;  // odometry 100 Hz
    EXPECT_EQ(counts[1], 20) << name;   // LiDAR 10 Hz
    EXPECT_EQ(counts[2], 30) << name;   // depth 15 Hz
    EXPECT_EQ(counts[3], 0) << name;    // no color images (the simulated detector gives boxes)
    EXPECT_EQ(counts[4], 30) << name;   // detections 15 Hz
    EXPECT_LT(last, 1700000002.0);
    ASSERT_EQ(sim.truth().size(), 20u);
    for (std::size_t i = 0; i < scan_stamps.size(); ++i)
      EXPECT_EQ(sim.truth()[i].stamp, scan_stamps[i]);
  }
}

TEST(SimSimulator, TiesFollowAFixedOrderAndStreamsHaveOwnStamps) {
  Simulator sim("office", 1, defaultRig(), shortRun(0.2));
  std::vector<SensorMessage> msgs;
  while (auto m = sim.next()) msgs.push_back(std::move(*m));
  ASSERT_GE(msgs.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<OdometryMsg>(msgs[0]));  // odometry before the scan
  EXPECT_TRUE(std::holds_alternative<LidarScan>(msgs[1]));
  EXPECT_EQ(stampOf(msgs[0]), stampOf(msgs[1]));
  for (const SensorMessage& m : msgs) {
    if (std::holds_alternative<DepthFrame>(m)) {
      EXPECT_NEAR(std::fmod(stampOf(m) - 1700000000.0 - 0.02 + 1e-6, 1.0 / 15.0), 1e-6, 1e-5);
    }
  }
}

TEST(SimSimulator, RatesAndSensorsAreConfigurable) {
  SimOptions o = shortRun(1.0);
  o.depth.rate = 30.0;
  o.color.enabled = false;
  o.odometry.enabled = false;
  Simulator sim("office", 1, defaultRig(), o);
  int counts[4] = {0, 0, 0, 0};
  while (auto m = sim.next()) ++counts[m->index()];
  EXPECT_EQ(counts[0], 0);
  EXPECT_EQ(counts[1], 10);
  EXPECT_EQ(counts[2], 30);
  EXPECT_EQ(counts[3], 0);
  SimOptions bad = shortRun(1.0);
  bad.lidar.rate = 0.0;
  EXPECT_THROW(Simulator("office", 1, defaultRig(), bad), std::invalid_argument);
  SimOptions none = shortRun(std::nan(""));
  Simulator empty("office", 1, defaultRig(), none);
  EXPECT_FALSE(empty.next().has_value());
  EXPECT_TRUE(empty.truth().empty());
}

TEST(SimSimulator, OracleOdometryIsTheRobotsTruePose) {
  SimOptions o = SimOptions::oracle();  // the default odometry errs (test_sim_realism.cpp)
  o.duration = 0.5;
  Simulator sim("moving_robot", 4, defaultRig(), o);
  int n = 0;
  while (auto m = sim.next()) {
    if (const auto* o = std::get_if<OdometryMsg>(&*m)) {
      const Pose truth = sim.world().robotPose(0.01 * n++);
      EXPECT_LT((o->pose.matrix() - truth.matrix()).norm(), 1e-9);
    }
  }
  EXPECT_EQ(n, 50);
}

TEST(SimSimulator, TruthArrivesIncrementally) {
  Simulator sim("office", 2, defaultRig(), shortRun(2.0));
  int scans = 0;
  while (scans < 6) {
    auto m = sim.next();
    ASSERT_TRUE(m.has_value());
    if (std::holds_alternative<LidarScan>(*m)) ++scans;
  }
  EXPECT_GE(sim.truth().size(), 5u);
  EXPECT_LE(sim.truth().size(), 6u);
  while (sim.next()) {
  }
  EXPECT_EQ(sim.truth().size(), 20u);
}

TEST(SimSimulator, TruthBoxesAreWholeObjectsOnTheFloor) {
  int carts = 0;
  for (const std::uint64_t seed : {1, 2, 7, 10}) {  // office seeds 7 and 10 have a cart
    Simulator sim("office", seed, defaultRig(), trueWorldRun(1.0));
    while (sim.next()) {
    }
    std::set<int> ids;
    for (const Person& p : sim.world().people) ids.insert(p.id);
    for (const Cart& c : sim.world().carts) ids.insert(c.id);
    for (const TruthFrame& f : sim.truth()) {
      ASSERT_EQ(f.objects.size(), ids.size());
      for (const TruthObject& o : f.objects) {
        EXPECT_TRUE(ids.count(o.id));
        EXPECT_NEAR(o.box.min().z(), 0.0, 1e-12);
        EXPECT_NEAR(o.box.center.z(), 0.5 * o.box.size.z(), 1e-12);
        EXPECT_EQ(o.velocity.z(), 0.0);
        EXPECT_LE(o.velocity.norm(), 1.5 + 1e-9);
        if (o.cls == "person") {
          const Person& p = sim.world().people[o.id - 1];
          EXPECT_NEAR(o.box.size.x(), 2 * p.radius, 1e-12);
          EXPECT_NEAR(o.box.size.y(), 2 * p.radius, 1e-12);
          EXPECT_NEAR(o.box.size.z(), p.height, 1e-12);
        } else {
          ASSERT_EQ(o.cls, "cart");
          ++carts;
          EXPECT_NEAR(o.box.size.z(), 0.9, 1e-12);
          EXPECT_NEAR(o.box.size.x() * o.box.size.y(), 0.9 * 0.6, 1e-12);
          EXPECT_NEAR(std::max(o.box.size.x(), o.box.size.y()), 0.9, 1e-12);
        }
      }
    }
  }
  EXPECT_GT(carts, 0) << "pick seeds with a cart";
}

// A person right behind a floor-to-ceiling pillar gets no LiDAR return and no depth pixel.
TEST(SimSimulator, PersonHiddenBehindPillarIsNotObservable) {
  World w = bareWorld(5.0);
  w.cylinders.push_back({"pillar", Cylinder{Eigen::Vector2d(2.5, 0.0), 0.4, 0.0, 2.8}});
  w.people.push_back(standing(1, 4.0, 0.0));  // hidden: 3.2° half-width behind 9.2°
  w.people.push_back(standing(2, 3.0, 2.0));  // in plain view
  Simulator sim(w, defaultRig(), trueWorldRun(0.5));
  while (sim.next()) {
  }
  ASSERT_EQ(sim.truth().size(), 5u);
  for (const TruthFrame& f : sim.truth()) {
    ASSERT_EQ(f.objects.size(), 2u);
    EXPECT_EQ(f.objects[0].id, 1);
    EXPECT_FALSE(f.objects[0].observable);
    EXPECT_TRUE(f.objects[1].observable);
    EXPECT_NEAR(f.objects[0].box.center.x(), 4.0, 1e-12);
  }
  EXPECT_EQ(sim.lidarScan(0).points_per_actor[0], 0);
  EXPECT_EQ(sim.depthFrame(0).pixels_per_actor[0], 0);
  EXPECT_GT(sim.lidarScan(0).points_per_actor[1], 50);
}

TEST(SimSimulator, TruthMovesWithTheOdometrysDrift) {
  Simulator drifting("office", 1, defaultRig(), shortRun(10.0));
  Simulator exact("office", 1, defaultRig(), trueWorldRun(10.0));
  while (drifting.next()) {
  }
  while (exact.next()) {
  }
  ASSERT_EQ(drifting.truth().size(), exact.truth().size());
  const auto offset = [&](std::size_t frame) {
    return (drifting.truth()[frame].objects[0].box.center -
            exact.truth()[frame].objects[0].box.center)
        .norm();
  };
  EXPECT_LT(offset(0), 1e-3);  // no drift yet
  const double last = offset(drifting.truth().size() - 1);
  EXPECT_GT(last, 1e-3);  // a 1 cm/sqrt(s) walk after 10 s
  EXPECT_LT(last, 0.2);
}

TEST(SimSimulator, ObservableByDepthAloneCounts) {
  // LiDAR thresholds out of reach: observability then rests on the depth pixels.
  World w = bareWorld(5.0);
  w.people.push_back(standing(1, 3.0, 0.0));   // in front of the camera
  w.people.push_back(standing(2, -3.0, 0.0));  // behind it: LiDAR only
  SimOptions o = shortRun(0.3);
  o.observable_min_lidar_points = 1000000;
  Simulator sim(w, defaultRig(), o);
  while (sim.next()) {
  }
  ASSERT_EQ(sim.truth().size(), 3u);
  for (const TruthFrame& f : sim.truth()) {
    EXPECT_TRUE(f.objects[0].observable);
    EXPECT_FALSE(f.objects[1].observable);
  }
}

TEST(SimSimulator, MetaDescribesTheRun) {
  Simulator sim("office", 9, defaultRig(), shortRun(2.0));
  const nlohmann::json m = sim.meta();
  EXPECT_EQ(m["scenario"], "office");
  EXPECT_EQ(m["seed"], 9);
  EXPECT_EQ(m["options"]["lidar"]["points"], 20000);
  EXPECT_EQ(m["options"]["duration"], 2.0);
  EXPECT_EQ(m["static"].size(), sim.world().boxes.size() + sim.world().cylinders.size());
  EXPECT_EQ(m["actors"].size(), sim.world().people.size() + sim.world().carts.size());
  ASSERT_EQ(m["rig"]["cameras"].size(), 1u);
  EXPECT_EQ(m["rig"]["cameras"][0]["name"], "front");
  EXPECT_EQ(m["rig"]["cameras"][0]["depth"]["fx"], 337.2);
  EXPECT_EQ(m["room"]["max"][2], sim.world().room.height);
}
