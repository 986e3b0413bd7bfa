#pragma once
// Plans people's walks: waypoint to waypoint at 0.3–1.5 m/s with pauses, clear of walls,
// clutter, the robot and each other. Walkers are planned one after another; a later one
// waits (or picks another waypoint) when an earlier one is in the way, checked at fine
// time steps, so paths may pass close but never overlap.
#include <Eigen/Core>
#include <vector>

#include "lvdot/core/rng.hpp"
#include "lvdot/sim/world.hpp"

namespace lvdot::sim {

// One of the people walking side by side with a walker (WalkerSpec::companions).
struct Companion {
  double radius = 0.25;
  double height = 1.7;
};

struct WalkerSpec {
  double radius = 0.25;
  double height = 1.7;
  bool pushes_cart = false;  // walks axis-parallel legs with a cart in front
  Eigen::Vector3d cart_size = Eigen::Vector3d(0.9, 0.6, 0.9);
  // People walking abreast with this one, to its right in order, `abreast_gap` between
  // bodies: the group keeps one path (its middle) and speed, and turns only standing.
  std::vector<Companion> companions;
  double abreast_gap = 0.5;  // m
};

// The offsets (m, to the left of the heading) of the walker and then its companions.
std::vector<double> abreastOffsets(const WalkerSpec& spec);

struct PlannerConfig {
  double horizon = 21.0;  // plan until this time, seconds
  double min_speed = 0.3, max_speed = 1.5;
  double max_pause = 3.0;
  double obstacle_margin = 0.15;  // to walls and clutter, metres
  double person_margin = 0.08;    // between walkers and to the robot, metres
  double dt = 0.02;               // conflict check step; relative speed ≤ 3 m/s keeps
                                  // the gap between samples within the margin
  bool corridor = false;          // walk along x, to and fro, instead of across the room
};

// Appends the walkers that could be planned to world.people (and their carts to
// world.carts). Ids are left at 0 for the caller to number.
void planWalkers(World& world, const std::vector<WalkerSpec>& walkers, const PlannerConfig& config,
                 Rng& rng);

}  // namespace lvdot::sim
