// Simulated world: presets, walker safety and motion, the robot, carts.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "lvdot/sim/simulator.hpp"

using namespace lvdot;
using namespace lvdot::sim;

namespace {

std::vector<Footprint> actorFootprints(const std::vector<ActorState>& actors) {
  std::vector<Footprint> out;
  for (const ActorState& a : actors) {
    out.push_back(a.is_cylinder ? Footprint::of(a.cylinder) : Footprint::of(a.box));
  }
  return out;
}

}  // namespace

TEST(SimWorld, UnknownPresetThrowsListingValidNames) {
  try {
    makeWorld("warehouse", 1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("warehouse"), std::string::npos);
    for (const std::string& name : presetNames())
      EXPECT_NE(msg.find(name), std::string::npos) << name;
  }
  EXPECT_THROW(Simulator("nope", 1), std::invalid_argument);
  EXPECT_EQ(presetNames().size(), 5u);
}

TEST(SimWorld, PresetsHaveTheirRoomsPeopleAndRobots) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const World office = makeWorld("office", seed);
    const Eigen::Vector2d size = office.room.max - office.room.min;
    EXPECT_NEAR(size.x(), 10.0, 0.51);
    EXPECT_NEAR(size.y(), 8.0, 0.41);
    EXPECT_GE(office.room.height, 2.6);
    EXPECT_LE(office.room.height, 3.0);
    const std::size_t clutter = office.boxes.size() + office.cylinders.size();
    EXPECT_GE(clutter, 4u);
    EXPECT_LE(clutter, 6u);
    EXPECT_GE(office.people.size(), 3u);
    EXPECT_LE(office.people.size(), 4u);
    EXPECT_EQ(office.robot.mode, RobotMotion::Mode::kHover);

    const World corridor = makeWorld("corridor", seed);
    EXPECT_NEAR((corridor.room.max - corridor.room.min).x(), 30.0, 1.51);
    EXPECT_NEAR((corridor.room.max - corridor.room.min).y(), 3.0, 0.16);
    EXPECT_GE(corridor.people.size(), 2u);
    EXPECT_LE(corridor.people.size(), 4u);

    const World crowd = makeWorld("crowd", seed);
    EXPECT_EQ(crowd.people.size(), 8u);
    EXPECT_LE(crowd.boxes.size() + crowd.cylinders.size(), 2u);

    const World moving = makeWorld("moving_robot", seed);
    EXPECT_EQ(moving.people.size(), 4u);
    EXPECT_EQ(moving.robot.mode, RobotMotion::Mode::kLoop);
  }
}

TEST(SimWorld, SomePresetSeedsHaveACart) {
  int carts = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) carts += makeWorld("office", seed).carts.size();
  EXPECT_GT(carts, 0);
  EXPECT_LT(carts, 8);
}

// People never overlap walls, clutter, carts, the robot or each other, checked every 5 ms.
TEST(SimWorld, PeopleNeverOverlapAnythingAtFineSteps) {
  for (const std::string& name : presetNames()) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const World w = makeWorld(name, seed);
      const std::vector<Footprint> statics = w.staticFootprints();
      for (double t = 0.0; t <= w.duration; t += 0.005) {
        const std::vector<Footprint> f = actorFootprints(w.actorsAt(t));
        const Footprint robot =
            Footprint::disc(w.robot.planarPosition(t), RobotMotion::kBodyRadius);
        for (std::size_t i = 0; i < f.size(); ++i) {
          ASSERT_GT(wallClearance(f[i], w.room.min, w.room.max), 0.0) << name << seed << " t=" << t;
          ASSERT_GT(clearance(f[i], robot), 0.0) << name << seed << " t=" << t;
          for (const Footprint& s : statics) ASSERT_GT(clearance(f[i], s), 0.0) << name << seed;
          for (std::size_t j = i + 1; j < f.size(); ++j) {
            ASSERT_GT(clearance(f[i], f[j]), 0.0) << name << " seed " << seed << " t=" << t;
          }
        }
      }
    }
  }
}

TEST(SimWorld, WalkersKeepToStatedSpeedsAndSizes) {
  for (const std::string& name : presetNames()) {
    const World w = makeWorld(name, 7);
    for (const Person& p : w.people) {
      EXPECT_GE(p.radius, 0.22);
      EXPECT_LE(p.radius, 0.28);
      EXPECT_GE(p.height, 1.5);
      EXPECT_LE(p.height, 1.9);
      int moves = 0;
      for (const Piece& piece : p.path.pieces()) {
        const double length = (piece.p1 - piece.p0).norm();
        if (length == 0.0) continue;
        ++moves;
        const double speed = length / (piece.t1 - piece.t0);
        EXPECT_GE(speed, 0.3 - 1e-9);
        EXPECT_LE(speed, 1.5 + 1e-9);
      }
      EXPECT_GE(moves, 1) << name;
      EXPECT_GE(p.path.endTime(), w.duration);
    }
  }
}

// Crossings happen: in every crowd and office world some pair passes within 0.5 m.
TEST(SimWorld, PathsComeCloseSomewhere) {
  for (const std::string name : {"crowd", "office"}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const World w = makeWorld(name, seed);
      double closest = 1e9;
      for (double t = 0.0; t <= w.duration; t += 0.05) {
        const auto f = actorFootprints(w.actorsAt(t));
        for (std::size_t i = 0; i < f.size(); ++i) {
          for (std::size_t j = i + 1; j < f.size(); ++j)
            closest = std::min(closest, clearance(f[i], f[j]));
        }
      }
      EXPECT_LT(closest, 0.5) << name << " seed " << seed;
    }
  }
}

TEST(SimWorld, RobotHoversOrFliesTheLoop) {
  const World office = makeWorld("office", 2);
  for (double t = 0.0; t < 20.0; t += 0.1) {
    const Pose p = office.robotPose(t);
    EXPECT_LT((p.translation() - office.robot.home).norm(), 0.15);
    EXPECT_NEAR(p.translation().z(), 1.0, 0.1);
  }
  const World moving = makeWorld("moving_robot", 2);
  for (double t = 0.0; t < 20.0; t += 0.5) {
    const Pose a = moving.robotPose(t), b = moving.robotPose(t + 0.01);
    const Eigen::Vector3d v = (b.translation() - a.translation()) / 0.01;
    EXPECT_NEAR(v.norm(), 0.5, 1e-3);
    const Eigen::Vector3d forward = a.rotation().col(0);
    EXPECT_GT(forward.dot(v.normalized()), std::cos(0.02)) << "yaw follows the heading";
    // The loop keeps clear of every static obstacle.
    for (const Footprint& s : moving.staticFootprints()) {
      EXPECT_GT(clearance(Footprint::disc(a.translation().head<2>(), RobotMotion::kBodyRadius), s),
                0.5);
    }
  }
}

TEST(SimWorld, CorridorWalkersGoBothWays) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const World w = makeWorld("corridor", seed);
    bool forward = false, backward = false;
    for (double t = 0.0; t < w.duration; t += 0.1) {
      for (const ActorState& a : w.actorsAt(t)) {
        if (a.cls != "person" || a.velocity.norm() < 0.1) continue;
        EXPECT_GT(std::abs(a.velocity.x()), std::abs(a.velocity.y())) << "walks along the corridor";
        forward |= a.velocity.x() > 0.0;
        backward |= a.velocity.x() < 0.0;
      }
    }
    EXPECT_TRUE(forward && backward) << "seed " << seed;
  }
}

TEST(SimWorld, CartRollsInFrontOfItsPusher) {
  const World w = makeWorld("office", 7);  // a seed with a cart
  ASSERT_EQ(w.carts.size(), 1u);
  const Cart& cart = w.carts[0];
  const Person& pusher = w.people[cart.pusher];
  int moving = 0;
  for (double t = 0.0; t < w.duration; t += 0.1) {
    const std::vector<ActorState> actors = w.actorsAt(t);
    const ActorState& p = actors[cart.pusher];
    const ActorState& c = actors.back();
    ASSERT_EQ(c.cls, "cart");
    if (p.velocity.norm() < 0.1) continue;
    // Away from the instants the pusher's velocity jumps, the cart moves with them.
    bool near_change = false;
    for (const Piece& piece : pusher.path.pieces())
      near_change = near_change || std::abs(t - piece.t0) < 0.01 || std::abs(t - piece.t1) < 0.01;
    if (!near_change) {
      EXPECT_LT((c.velocity - p.velocity).norm(), 1e-6) << "t=" << t;
    }
    ++moving;
    // Axis-parallel legs: the cart's long side points along the motion, 0.05 m ahead.
    const Eigen::Vector3d dir = p.velocity.normalized();
    EXPECT_NEAR((c.box.center - p.box.center).dot(dir), pusher.radius + 0.05 + 0.45, 1e-9);
    EXPECT_NEAR(std::abs(c.box.size.dot(dir)), 0.9, 1e-9);
  }
  EXPECT_GT(moving, 20);
}
// A cart is swung round its pusher at a turn, never flipped: its box moves continuously
// (the earlier cart jumped 1.1 m between two scans when its pusher set off sideways).
TEST(SimWorld, CartSwingsRoundItsPusherWithoutJumps) {
  int carts = 0;
  for (const std::string& name : presetNames()) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const World w = makeWorld(name, seed);
      if (w.carts.empty()) continue;
      ++carts;
      const double dt = 0.01;
      Box3 last = w.actorsAt(0.0).back().box;
      double turned = 0.0;  // largest change of the box's long side, to see turns happen
      for (double t = dt; t <= w.duration; t += dt) {
        const Box3 box = w.actorsAt(t).back().box;
        // 1.5 m/s walking plus the swing: 1.6 rad/s at under 1.2 m is under 3.5 m/s.
        ASSERT_LT((box.center - last.center).norm(), 3.5 * dt) << name << seed << " t=" << t;
        turned = std::max(turned, (box.size - last.size).cwiseAbs().maxCoeff());
        last = box;
      }
      EXPECT_LT(turned, 0.05) << name << seed;  // sizes change smoothly too
    }
  }
  EXPECT_GT(carts, 2);
}

// The groups preset: most people walk in pairs or triples abreast, on one path, their bodies
// the group's gap apart across the heading at every instant (turns included), at one speed.
TEST(SimWorld, GroupsWalkAbreastAtTheirGap) {
  int grouped = 0, people = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const World w = makeWorld("groups", seed);
    people += static_cast<int>(w.people.size());
    EXPECT_TRUE(w.carts.empty());
    for (std::size_t i = 0; i + 1 < w.people.size(); ++i) {
      const Person& a = w.people[i];
      const Person& b = w.people[i + 1];
      if (a.lateral == 0.0 || b.lateral == 0.0 || b.lateral > a.lateral) continue;
      if (a.path.pieces().size() != b.path.pieces().size()) continue;
      ++grouped;
      const double gap = a.lateral - b.lateral - a.radius - b.radius;
      EXPECT_GE(gap, 0.1 - 1e-9) << seed;
      EXPECT_LE(gap, 0.5 + 1e-9) << seed;
      for (double t = 0.0; t <= w.duration; t += 0.05) {
        const Eigen::Vector2d h = a.path.heading(t);
        const Eigen::Vector2d d = a.positionAt(t) - b.positionAt(t);
        ASSERT_NEAR(d.norm(), a.lateral - b.lateral, 1e-9) << seed << " t=" << t;
        ASSERT_NEAR(d.dot(h), 0.0, 1e-9) << seed << " t=" << t;  // side by side
        if (a.path.velocity(t).norm() > 0.0) {
          ASSERT_NEAR((a.velocityAt(t) - b.velocityAt(t)).norm(), 0.0, 1e-6) << seed;
        }
      }
    }
  }
  EXPECT_GE(people, 18);           // about ten a scene
  EXPECT_GE(grouped, people / 3);  // pairs of neighbours in a group
}
