#include "lvdot/sim/world.hpp"

#include <cmath>

namespace lvdot::sim {

Box3 Room::interior() const {
  return Box3::fromMinMax(Eigen::Vector3d(min.x(), min.y(), 0.0),
                          Eigen::Vector3d(max.x(), max.y(), height));
}

// The cart's long side lies along `heading`; while the pusher turns it swings round them,
// its axis-aligned box the bounds of the turned cart, held off the pusher by `gap`.
Box3 cartBox(const Cart& cart, double pusher_radius, const Eigen::Vector2d& position,
             const Eigen::Vector2d& heading) {
  const double n = heading.norm();
  const Eigen::Vector2d u = n > 1e-9 ? Eigen::Vector2d(heading / n) : Eigen::Vector2d::UnitX();
  const double length = cart.size.x(), width = cart.size.y(), height = cart.size.z();
  const Eigen::Vector2d half(0.5 * (std::abs(u.x()) * length + std::abs(u.y()) * width),
                             0.5 * (std::abs(u.y()) * length + std::abs(u.x()) * width));
  // The smallest offset along u at which the box clears the pusher: bisection (the box's
  // distance from the pusher grows with the offset).
  const double clear = pusher_radius + cart.gap;
  const auto distance = [&](double d) {
    const Eigen::Vector2d c = d * u;
    return (c.cwiseAbs() - half).cwiseMax(0.0).norm();
  };
  double lo = 0.0, hi = clear + length + width;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (distance(mid) < clear ? lo : hi) = mid;
  }
  const Eigen::Vector2d c = position + hi * u;
  return Box3{Eigen::Vector3d(c.x(), c.y(), 0.5 * height),
              Eigen::Vector3d(2.0 * half.x(), 2.0 * half.y(), height)};
}

Eigen::Vector2d Person::positionAt(double t) const {
  if (lateral == 0.0) return path.position(t);
  const Eigen::Vector2d h = path.heading(t);
  return path.position(t) + lateral * Eigen::Vector2d(-h.y(), h.x());
}

Eigen::Vector2d Person::velocityAt(double t) const {
  if (lateral == 0.0) return path.velocity(t);
  // The path's motion and the swing round its middle while the group turns.
  constexpr double h = 1e-3;
  const Eigen::Vector2d swing =
      (positionAt(t + h) - path.position(t + h)) - (positionAt(t - h) - path.position(t - h));
  return path.velocity(t) + swing / (2.0 * h);
}

std::vector<ActorState> World::actorsAt(double t) const {
  std::vector<ActorState> actors;
  actors.reserve(people.size() + carts.size());
  for (const Person& p : people) {
    ActorState a;
    a.id = p.id;
    a.cls = "person";
    const Eigen::Vector2d xy = p.positionAt(t);
    a.cylinder = Cylinder{xy, p.radius, 0.0, p.height};
    a.box = a.cylinder.bounds();
    a.velocity.head<2>() = p.velocityAt(t);
    actors.push_back(a);
  }
  for (const Cart& c : carts) {
    if (c.pusher < 0 || c.pusher >= static_cast<int>(people.size())) continue;
    const Person& p = people[c.pusher];
    ActorState a;
    a.id = c.id;
    a.cls = "cart";
    a.is_cylinder = false;
    a.box = cartBox(c, p.radius, p.path.position(t), p.path.heading(t));
    // The box's own motion: the pusher's, and its swing while they turn.
    constexpr double h = 1e-3;
    const Box3 before = cartBox(c, p.radius, p.path.position(t - h), p.path.heading(t - h));
    const Box3 after = cartBox(c, p.radius, p.path.position(t + h), p.path.heading(t + h));
    a.velocity.head<2>() = (after.center - before.center).head<2>() / (2.0 * h);
    actors.push_back(a);
  }
  return actors;
}

Scene World::sceneOf(const std::vector<ActorState>& actors) const {
  Scene scene;
  scene.room = room.interior();
  for (const StaticBox& b : boxes) scene.boxes.push_back({b.box, kStatic});
  for (const StaticCylinder& c : cylinders) scene.cylinders.push_back({c.cylinder, kStatic});
  for (int i = 0; i < static_cast<int>(actors.size()); ++i) {
    if (actors[i].is_cylinder) {
      scene.cylinders.push_back({actors[i].cylinder, i});
    } else {
      scene.boxes.push_back({actors[i].box, i});
    }
  }
  return scene;
}

Scene World::sceneAt(double t) const {
  return sceneOf(actorsAt(t));
}

std::vector<Footprint> World::staticFootprints() const {
  std::vector<Footprint> out;
  for (const StaticBox& b : boxes) out.push_back(Footprint::of(b.box));
  for (const StaticCylinder& c : cylinders) out.push_back(Footprint::of(c.cylinder));
  return out;
}

}  // namespace lvdot::sim
