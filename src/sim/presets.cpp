// Preset worlds: room, clutter, robot motion and walkers drawn from (scenario, seed).
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "lvdot/core/rng.hpp"
#include "lvdot/sim/planner.hpp"
#include "lvdot/sim/world.hpp"

namespace lvdot::sim {

namespace {

struct PresetSpec {
  double length, width;  // room extent along x and y
  int clutter_min, clutter_max;
  int people_min, people_max;
  double cart_probability;
  bool moving_robot;
  bool corridor;
  // Groups walking side by side: people_min / max count walking units, each of one, two
  // (pair_fraction) or three (triple_fraction) people, gap_min..gap_max between bodies.
  bool groups = false;
  double pair_fraction = 0.0, triple_fraction = 0.0;
  double gap_min = 0.0, gap_max = 0.0;
};

PresetSpec specFor(const std::string& name) {
  if (name == "office") return {10.0, 8.0, 4, 6, 3, 4, 0.5, false, false};
  if (name == "corridor") return {30.0, 3.0, 0, 2, 2, 4, 0.3, false, true};
  if (name == "crowd") return {12.0, 10.0, 1, 2, 8, 8, 0.3, false, false};
  if (name == "moving_robot") return {10.0, 8.0, 4, 6, 4, 4, 0.5, true, false};
  if (name == "groups")
    return {12.0, 10.0, 1, 2, 5, 5, 0.0, false, false, true, 0.5, 0.3, 0.1, 0.5};
  std::string list;
  for (const std::string& n : presetNames()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown scenario '" + name + "'; valid scenarios: " + list);
}

std::uint64_t nameHash(const std::string& s) {  // FNV-1a: stable across platforms
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : s) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return h;
}

void placeRobot(World& w, const PresetSpec& spec, Rng& rng) {
  RobotMotion& r = w.robot;
  for (double& p : r.phases) p = rng.uniform(0.0, 2.0 * std::numbers::pi);
  if (spec.moving_robot) {
    r.mode = RobotMotion::Mode::kLoop;
    r.home = Eigen::Vector3d(0.5 * (w.room.min.x() + w.room.max.x()),
                             0.5 * (w.room.min.y() + w.room.max.y()), rng.uniform(0.95, 1.05));
    r.loop_half = 0.5 * (w.room.max - w.room.min) - Eigen::Vector2d(1.8, 1.8);
    r.corner_radius = 1.0;
    r.speed = 0.5;
    r.loop_start = rng.uniform(0.0, loopLength(r));
    return;
  }
  // Hovering near one end of a room, looking into it; in a corridor a third of the way
  // along, so people walk past it (a 360° LiDAR at one end of 30 m sees walkers at 20 m
  // with a handful of returns, beyond any clustering's reach).
  const double length = w.room.max.x() - w.room.min.x();
  const double back_off = spec.corridor ? length / 3.0 : 1.2;
  const double half_w = 0.5 * (w.room.max.y() - w.room.min.y());
  r.mode = RobotMotion::Mode::kHover;
  // Sequenced draws, last axis first (the order the scenes were first made in).
  const double z = rng.uniform(0.95, 1.05);
  const double y = rng.uniform(-0.3, 0.3) * std::max(0.0, half_w - 1.0);
  r.home = Eigen::Vector3d(w.room.min.x() + back_off, y, z);
  r.yaw = rng.uniform(-0.15, 0.15);
}

// Random sizes, their draws sequenced (a constructor's arguments are evaluated in an order
// the compiler picks): last axis first, the order the scenes were first made in.
Eigen::Vector3d lowBoxSize(Rng& rng) {
  const double z = rng.uniform(0.4, 0.9);
  return {rng.uniform(0.4, 0.8), 0.45, z};
}

Eigen::Vector3d smallBoxSize(Rng& rng) {
  const double z = rng.uniform(0.3, 0.9);
  const double y = rng.uniform(0.3, 0.7);
  return {rng.uniform(0.3, 0.7), y, z};
}

// Clutter keeps the robot's surroundings free and leaves walkable gaps between items.
bool clutterFits(const World& w, const Footprint& f, bool against_wall) {
  if (!against_wall && wallClearance(f, w.room.min, w.room.max) < 0.7) return false;
  if (against_wall && wallClearance(f, w.room.min, w.room.max) < 0.0) return false;
  for (const Footprint& o : w.staticFootprints()) {
    if (clearance(f, o) < 1.0) return false;
  }
  if (w.robot.mode == RobotMotion::Mode::kHover) {
    return clearance(f, Footprint::disc(w.robot.home.head<2>(), 1.5)) >= 0.0;
  }
  const double length = loopLength(w.robot);
  for (double s = 0.0; s < length; s += 0.2) {
    const Eigen::Vector2d p = loopPoint(w.robot, s).head<2>();
    if (clearance(f, Footprint::disc(p, RobotMotion::kBodyRadius)) < 0.6) return false;
  }
  return true;
}

// A shelf or box standing against a random wall (corridors only get these).
StaticBox againstWall(const World& w, Rng& rng, const Eigen::Vector3d& size_along) {
  const int wall = w.room.max.x() - w.room.min.x() > 2.0 * (w.room.max.y() - w.room.min.y())
                       ? rng.uniformInt(0, 1)
                       : rng.uniformInt(0, 3);
  const bool x_wall = wall < 2;  // walls at y = min / max run along x
  const Eigen::Vector3d size =
      x_wall ? size_along : Eigen::Vector3d(size_along.y(), size_along.x(), size_along.z());
  const double y = rng.uniform(w.room.min.y() + 1.0, w.room.max.y() - 1.0);  // y first
  Eigen::Vector3d c(rng.uniform(w.room.min.x() + 1.0, w.room.max.x() - 1.0), y, 0.5 * size.z());
  const double gap = 0.02;
  if (wall == 0) c.y() = w.room.min.y() + 0.5 * size.y() + gap;
  if (wall == 1) c.y() = w.room.max.y() - 0.5 * size.y() - gap;
  if (wall == 2) c.x() = w.room.min.x() + 0.5 * size.x() + gap;
  if (wall == 3) c.x() = w.room.max.x() - 0.5 * size.x() - gap;
  return {"shelf", Box3{c, size}};
}

void placeClutter(World& w, const PresetSpec& spec, Rng& rng) {
  const int count = rng.uniformInt(spec.clutter_min, spec.clutter_max);
  int placed = 0;
  for (int attempt = 0; attempt < 400 && placed < count; ++attempt) {
    const double kind = rng.uniform();
    const double y = rng.uniform(w.room.min.y(), w.room.max.y());  // y first
    const Eigen::Vector2d p(rng.uniform(w.room.min.x(), w.room.max.x()), y);
    if (spec.corridor || kind < 0.25) {  // shelf or low box against a wall
      StaticBox b =
          againstWall(w, rng, kind < 0.5 ? Eigen::Vector3d(1.5, 0.4, 1.8) : lowBoxSize(rng));
      if (kind >= 0.5) b.kind = "box";
      if (!clutterFits(w, Footprint::of(b.box), true)) continue;
      w.boxes.push_back(b);
    } else if (kind < 0.45) {
      const Cylinder c{p, rng.uniform(0.15, 0.3), 0.0, w.room.height};
      if (!clutterFits(w, Footprint::of(c), false)) continue;
      w.cylinders.push_back({"pillar", c});
    } else {
      const bool table = kind < 0.8;
      Eigen::Vector3d size = table ? Eigen::Vector3d(1.2, 0.8, 0.75) : smallBoxSize(rng);
      if (rng.bernoulli(0.5)) std::swap(size.x(), size.y());
      const Box3 box{Eigen::Vector3d(p.x(), p.y(), 0.5 * size.z()), size};
      if (!clutterFits(w, Footprint::of(box), false)) continue;
      w.boxes.push_back({table ? "table" : "box", box});
    }
    ++placed;
  }
}

void placePeople(World& w, const PresetSpec& spec, Rng& rng, double duration) {
  const int count = rng.uniformInt(spec.people_min, spec.people_max);
  std::vector<WalkerSpec> walkers(count);
  for (WalkerSpec& s : walkers) {
    s.radius = rng.uniform(0.22, 0.28);
    s.height = rng.uniform(1.5, 1.9);
  }
  if (count > 0 && rng.bernoulli(spec.cart_probability)) walkers[0].pushes_cart = true;
  if (spec.groups) {
    for (WalkerSpec& s : walkers) {
      const double size = rng.uniform();
      const int members = size < spec.triple_fraction                        ? 3
                          : size < spec.triple_fraction + spec.pair_fraction ? 2
                                                                             : 1;
      for (int k = 1; k < members; ++k) {
        Companion c;
        c.radius = rng.uniform(0.22, 0.28);
        c.height = rng.uniform(1.5, 1.9);
        s.companions.push_back(c);
      }
      s.abreast_gap = rng.uniform(spec.gap_min, spec.gap_max);
    }
  }
  PlannerConfig config;
  config.horizon = duration + 1.0;
  config.corridor = spec.corridor;
  planWalkers(w, walkers, config, rng);
  // Stable ids: people 1..n, then carts.
  int id = 1;
  for (Person& p : w.people) p.id = id++;
  for (Cart& c : w.carts) c.id = id++;
}

}  // namespace

const std::vector<std::string>& presetNames() {
  static const std::vector<std::string> names = {"office", "corridor", "crowd", "moving_robot",
                                                 "groups"};
  return names;
}

World makeWorld(const std::string& scenario, std::uint64_t seed, double duration) {
  const PresetSpec spec = specFor(scenario);
  if (!std::isfinite(duration) || duration < 0.0) duration = 0.0;
  Rng rng(seed ^ nameHash(scenario));
  World w;
  w.scenario = scenario;
  w.seed = seed;
  w.duration = duration;
  const double length = spec.length * rng.uniform(0.95, 1.05);
  const double width = spec.width * rng.uniform(0.95, 1.05);
  w.room.min = Eigen::Vector2d(-0.5 * length, -0.5 * width);
  w.room.max = -w.room.min;
  w.room.height = rng.uniform(2.6, 3.0);
  placeRobot(w, spec, rng);
  placeClutter(w, spec, rng);
  placePeople(w, spec, rng, duration);
  return w;
}

}  // namespace lvdot::sim
