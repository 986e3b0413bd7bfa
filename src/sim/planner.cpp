#include "lvdot/sim/planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace lvdot::sim {

std::vector<double> abreastOffsets(const WalkerSpec& spec) {
  std::vector<double> radii{spec.radius};
  for (const Companion& c : spec.companions) radii.push_back(c.radius);
  double width = spec.abreast_gap * static_cast<double>(radii.size() - 1);
  for (const double r : radii) width += 2.0 * r;
  std::vector<double> out;
  double from_left = 0.0;
  for (const double r : radii) {
    out.push_back(0.5 * width - (from_left + r));
    from_left += 2.0 * r + spec.abreast_gap;
  }
  return out;
}

namespace {

// Half the width of what walks: the walker, or its group abreast.
double halfWidth(const WalkerSpec& s) {
  if (s.companions.empty()) return s.radius;
  return abreastOffsets(s).front() + s.radius;
}

// A walker already planned (or being planned): its body and, maybe, its cart.
struct Agent {
  WalkerSpec spec;
  Trajectory path;
};

class Planner {
 public:
  Planner(const World& world, const PlannerConfig& config, Rng& rng)
      : world_(world), cfg_(config), rng_(rng), statics_(world.staticFootprints()) {}

  std::optional<Agent> plan(const WalkerSpec& spec, double direction);
  void accept(const Agent& agent) { agents_.push_back(agent); }

 private:
  std::vector<Footprint> footprints(const WalkerSpec& s, const Eigen::Vector2d& p,
                                    const Eigen::Vector2d& heading) const;
  bool staticClear(const WalkerSpec& s, const Eigen::Vector2d& p, const Eigen::Vector2d& h) const;
  bool segmentClear(const WalkerSpec& s, const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  bool turnClear(const WalkerSpec& s, const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                 const Eigen::Vector2d& b) const;
  bool dynamicClear(const Agent& me, double t_from, double t_to) const;
  bool extend(Agent& me, double& direction);
  Eigen::Vector2d sampleGoal(const WalkerSpec& s, const Eigen::Vector2d& from, double& direction);
  Eigen::Vector2d samplePoint(const WalkerSpec& s);

  const World& world_;
  const PlannerConfig& cfg_;
  Rng& rng_;
  std::vector<Footprint> statics_;
  std::vector<Agent> agents_;
  double preferred_speed_ = 1.0;
};

std::vector<Footprint> Planner::footprints(const WalkerSpec& s, const Eigen::Vector2d& p,
                                           const Eigen::Vector2d& heading) const {
  std::vector<Footprint> out;
  if (s.companions.empty()) {
    out.push_back(Footprint::disc(p, s.radius));
  } else {
    const Eigen::Vector2d left(-heading.y(), heading.x());
    const std::vector<double> offsets = abreastOffsets(s);
    out.push_back(Footprint::disc(p + offsets[0] * left, s.radius));
    for (std::size_t i = 0; i < s.companions.size(); ++i)
      out.push_back(Footprint::disc(p + offsets[i + 1] * left, s.companions[i].radius));
  }
  if (s.pushes_cart) {
    Cart cart;
    cart.size = s.cart_size;
    out.push_back(Footprint::of(cartBox(cart, s.radius, p, heading)));
  }
  return out;
}

bool Planner::staticClear(const WalkerSpec& s, const Eigen::Vector2d& p,
                          const Eigen::Vector2d& h) const {
  for (const Footprint& f : footprints(s, p, h)) {
    if (wallClearance(f, world_.room.min, world_.room.max) < cfg_.obstacle_margin) return false;
    for (const Footprint& o : statics_) {
      if (clearance(f, o) < cfg_.obstacle_margin) return false;
    }
  }
  return true;
}

// The cart swung round its standing pusher (or a group turning round its middle) from
// heading a to b clears walls and clutter.
bool Planner::turnClear(const WalkerSpec& s, const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) const {
  Trajectory turn(p, a);
  turn.wait(turnSeconds(a, b), b);
  for (int i = 0; i <= 16; ++i) {
    if (!staticClear(s, p, turn.heading(turn.endTime() * i / 16.0))) return false;
  }
  return true;
}

bool Planner::segmentClear(const WalkerSpec& s, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) const {
  // Samples 5 cm apart; the margin (15 cm) covers the gaps between samples.
  const double length = (b - a).norm();
  const Eigen::Vector2d h =
      length > 1e-9 ? Eigen::Vector2d((b - a) / length) : Eigen::Vector2d::UnitX();
  const int n = std::max(1, static_cast<int>(std::ceil(length / 0.05)));
  for (int i = 0; i <= n; ++i) {
    if (!staticClear(s, a + (b - a) * (double(i) / n), h)) return false;
  }
  return true;
}

bool Planner::dynamicClear(const Agent& me, double t_from, double t_to) const {
  const int n = std::max(1, static_cast<int>(std::ceil((t_to - t_from) / cfg_.dt)));
  for (int i = 0; i <= n; ++i) {
    const double t = t_from + (t_to - t_from) * i / n;
    const auto mine = footprints(me.spec, me.path.position(t), me.path.heading(t));
    const Footprint robot =
        Footprint::disc(world_.robot.planarPosition(t), RobotMotion::kBodyRadius);
    for (const Footprint& f : mine) {
      if (clearance(f, robot) < cfg_.person_margin) return false;
    }
    for (const Agent& other : agents_) {
      const auto theirs = footprints(other.spec, other.path.position(t), other.path.heading(t));
      for (const Footprint& a : mine) {
        for (const Footprint& b : theirs) {
          if (clearance(a, b) < cfg_.person_margin) return false;
        }
      }
    }
  }
  return true;
}

Eigen::Vector2d Planner::samplePoint(const WalkerSpec& s) {
  const double inset = halfWidth(s) + cfg_.obstacle_margin;
  return {rng_.uniform(world_.room.min.x() + inset, world_.room.max.x() - inset),
          rng_.uniform(world_.room.min.y() + inset, world_.room.max.y() - inset)};
}

Eigen::Vector2d Planner::sampleGoal(const WalkerSpec& s, const Eigen::Vector2d& from,
                                    double& direction) {
  const Room& room = world_.room;
  const double inset = halfWidth(s) + cfg_.obstacle_margin + (s.pushes_cart ? 1.1 : 0.0);
  const double lo_x = room.min.x() + inset, hi_x = room.max.x() - inset;
  if (cfg_.corridor) {
    // To and fro along the corridor; turn round at its ends.
    double x = from.x() + direction * rng_.uniform(4.0, 10.0);
    if (x > hi_x || x < lo_x) {
      x = std::clamp(x, lo_x, hi_x);
      direction = -direction;
    }
    const double y = s.pushes_cart ? from.y() : samplePoint(s).y();
    return {x, y};
  }
  if (s.pushes_cart) {  // axis-parallel legs keep the cart's box axis-aligned
    const Eigen::Vector2d p = samplePoint(s);
    return rng_.bernoulli(0.5) ? Eigen::Vector2d(p.x(), from.y())
                               : Eigen::Vector2d(from.x(), p.y());
  }
  // Half the goals lie across the room's centre from the walker, so paths cross there.
  const Eigen::Vector2d centre = 0.5 * (room.min + room.max);
  if (rng_.bernoulli(0.5)) {
    const double ny = rng_.normal(0, 1.0);  // sequenced, y first: the order first used
    const Eigen::Vector2d noise(rng_.normal(0, 1.0), ny);
    const Eigen::Vector2d m = Eigen::Vector2d::Constant(halfWidth(s) + cfg_.obstacle_margin);
    return (2.0 * centre - from + noise).cwiseMax(room.min + m).cwiseMin(room.max - m);
  }
  return samplePoint(s);
}

bool Planner::extend(Agent& me, double& direction) {
  static constexpr std::array<double, 8> kWaits = {0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0};
  const double hold = 1.0;  // the walker must be able to stand at its goal a little longer
  const Eigen::Vector2d from = me.path.endPosition();
  const double t0 = me.path.endTime();
  for (int attempt = 0; attempt < 30; ++attempt) {
    double dir = direction;
    const Eigen::Vector2d goal = sampleGoal(me.spec, from, dir);
    if ((goal - from).norm() < 1.0 || !segmentClear(me.spec, from, goal)) continue;
    const double speed =
        std::clamp(preferred_speed_ * rng_.uniform(0.8, 1.2), cfg_.min_speed, cfg_.max_speed);
    const double pause = rng_.uniform(0.0, cfg_.max_pause);
    const Eigen::Vector2d dir_to_goal = (goal - from).normalized();
    const double turn = turnSeconds(me.path.endHeading(), dir_to_goal);
    // A cart is swung round, not flipped; a group turns round its middle, no one jumping.
    const bool swings = me.spec.pushes_cart || !me.spec.companions.empty();
    if (swings && !turnClear(me.spec, from, me.path.endHeading(), dir_to_goal)) continue;
    for (const double wait : kWaits) {
      if (swings && wait < turn) continue;
      Agent cand = me;
      cand.path.wait(wait, dir_to_goal);
      cand.path.moveTo(goal, speed);
      cand.path.wait(pause);
      if (dynamicClear(cand, t0, cand.path.endTime() + hold)) {
        me = cand;
        direction = dir;
        return true;
      }
    }
  }
  return false;
}

std::optional<Agent> Planner::plan(const WalkerSpec& spec, double direction) {
  preferred_speed_ = rng_.uniform(0.5, 1.3);
  for (int attempt = 0; attempt < 40; ++attempt) {
    const Eigen::Vector2d start = samplePoint(spec);
    Eigen::Vector2d heading = Eigen::Vector2d::UnitX() * direction;
    if (spec.pushes_cart && !cfg_.corridor && rng_.bernoulli(0.5)) {
      heading = Eigen::Vector2d::UnitY() * direction;
    }
    if (!staticClear(spec, start, heading)) continue;
    Agent me{spec, Trajectory(start, heading)};
    if (!dynamicClear(me, 0.0, 1.0)) continue;
    double dir = direction;
    bool ok = true;
    int waits = 0;  // in a row; a walker blocked for over 3 s is re-planned from elsewhere
    for (int step = 0; step < 400 && me.path.endTime() < cfg_.horizon && ok; ++step) {
      if (extend(me, dir)) {
        waits = 0;
        continue;
      }
      // No way forward now: stand a little longer, if that is safe, and retry.
      Agent waited = me;
      waited.path.wait(0.5);
      ok = ++waits <= 6 && dynamicClear(waited, me.path.endTime(), waited.path.endTime() + 1.0);
      if (ok) me = waited;
    }
    if (ok && me.path.endTime() >= cfg_.horizon) return me;
  }
  return std::nullopt;
}

}  // namespace

void planWalkers(World& world, const std::vector<WalkerSpec>& walkers, const PlannerConfig& config,
                 Rng& rng) {
  Planner planner(world, config, rng);
  for (std::size_t i = 0; i < walkers.size(); ++i) {
    const double direction = (i % 2 == 0) ? 1.0 : -1.0;  // both ways along a corridor
    const std::optional<Agent> agent = planner.plan(walkers[i], direction);
    if (!agent) continue;
    planner.accept(*agent);
    const WalkerSpec& spec = agent->spec;
    if (!spec.companions.empty()) {  // a group: one person per member, on the same path
      const std::vector<double> offsets = abreastOffsets(spec);
      world.people.push_back(Person{0, spec.radius, spec.height, agent->path, offsets[0]});
      for (std::size_t k = 0; k < spec.companions.size(); ++k) {
        const Companion& c = spec.companions[k];
        world.people.push_back(Person{0, c.radius, c.height, agent->path, offsets[k + 1]});
      }
      continue;
    }
    world.people.push_back(Person{0, spec.radius, spec.height, agent->path, 0.0});
    if (agent->spec.pushes_cart) {
      Cart cart;
      cart.pusher = static_cast<int>(world.people.size()) - 1;
      cart.size = agent->spec.cart_size;
      world.carts.push_back(cart);
    }
  }
}

}  // namespace lvdot::sim
