#pragma once
// The simulated world: an indoor room with static clutter, people walking between
// waypoints (sometimes pushing a cart) and the robot's body motion. A World is plain data:
// presets build one from (scenario, seed), tests may assemble one by hand.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "lvdot/core/box.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot/sim/robot_motion.hpp"
#include "lvdot/sim/scene.hpp"
#include "lvdot/sim/shapes.hpp"
#include "lvdot/sim/trajectory.hpp"

namespace lvdot::sim {

// Floor at z = 0, ceiling at `height`, walls at the x/y bounds.
struct Room {
  Eigen::Vector2d min = Eigen::Vector2d(-5.0, -4.0);
  Eigen::Vector2d max = Eigen::Vector2d(5.0, 4.0);
  double height = 2.8;

  Box3 interior() const;
};

struct StaticBox {
  std::string kind;  // "table", "shelf", "box"
  Box3 box;
};

struct StaticCylinder {
  std::string kind;  // "pillar"
  Cylinder cylinder;
};

struct Person {
  int id = 0;
  double radius = 0.25;
  double height = 1.7;
  Trajectory path;
  // m to the left of the path's heading: people walking side by side share one path (the
  // group's middle), each offset across it. 0: the person walks the path itself.
  double lateral = 0.0;

  Eigen::Vector2d positionAt(double t) const;
  Eigen::Vector2d velocityAt(double t) const;
};

// A cart pushed in front of people[pusher], its long side along the pusher's heading.
struct Cart {
  int id = 0;
  int pusher = 0;
  Eigen::Vector3d size = Eigen::Vector3d(0.9, 0.6, 0.9);  // length, width, height
  double gap = 0.05;                                      // between the person and the cart
};

// One actor at one instant: its whole-object box (floor to top) and world velocity.
struct ActorState {
  int id = 0;
  std::string cls = "person";  // "person" or "cart"
  Box3 box;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  bool is_cylinder = true;  // people are cylinders, carts are their box
  Cylinder cylinder;
};

struct World {
  std::string scenario = "custom";
  std::uint64_t seed = 0;
  double duration = 20.0;
  Room room;
  std::vector<StaticBox> boxes;
  std::vector<StaticCylinder> cylinders;
  std::vector<Person> people;
  std::vector<Cart> carts;
  RobotMotion robot;

  // People first, then carts, in the order of the vectors.
  std::vector<ActorState> actorsAt(double t) const;
  // Everything solid at time t; actor owners index actorsAt(t).
  Scene sceneAt(double t) const;
  Scene sceneOf(const std::vector<ActorState>& actors) const;
  Pose robotPose(double t) const { return robot.poseAt(t); }
  std::vector<Footprint> staticFootprints() const;
};

// A cart's box for a pusher at `position` facing `heading`: the axis-aligned bounds of the
// cart turned to `heading`, just clear of the pusher (boxes stay axis-aligned).
Box3 cartBox(const Cart& cart, double pusher_radius, const Eigen::Vector2d& position,
             const Eigen::Vector2d& heading);

// "office", "corridor", "crowd", "moving_robot" (the four of the README's tables) and
// "groups" (a crowd walking in pairs and triples side by side).
const std::vector<std::string>& presetNames();
// Builds a preset world; throws std::invalid_argument listing the valid names otherwise.
World makeWorld(const std::string& scenario, std::uint64_t seed, double duration = 20.0);

}  // namespace lvdot::sim
