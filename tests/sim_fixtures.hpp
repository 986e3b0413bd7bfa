#pragma once
// Hand-built simulator worlds shared by the simulator's tests.
#include "lvdot/sim/world.hpp"

namespace lvdot::sim::test {

// A room around a fixed robot at (0, 0, 1) facing +x; `front` is the wall ahead.
inline World bareWorld(double front) {
  World w;
  w.room.min = Eigen::Vector2d(-5, -4);
  w.room.max = Eigen::Vector2d(front, 4);
  w.room.height = 2.8;
  w.robot.home = Eigen::Vector3d(0, 0, 1.0);
  w.robot.drift = w.robot.yaw_drift = w.robot.tilt = w.robot.jitter = 0.0;
  return w;
}

// A person standing at (x, y).
inline Person standing(int id, double x, double y, double radius = 0.25, double height = 1.8) {
  Person p;
  p.id = id;
  p.radius = radius;
  p.height = height;
  p.path = Trajectory(Eigen::Vector2d(x, y), Eigen::Vector2d::UnitX());
  return p;
}

}  // namespace lvdot::sim::test
