#include "lvdot/sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lvdot::sim {

static Eigen::Vector2d unitOr(const Eigen::Vector2d& v, const Eigen::Vector2d& fallback) {
  const double n = v.norm();
  return (n > 1e-9 && std::isfinite(n)) ? Eigen::Vector2d(v / n) : fallback;
}

static double angleOf(const Eigen::Vector2d& v) {
  return std::atan2(v.y(), v.x());
}

// The signed angle from `from` to `to` in (-pi, pi]; a half turn goes anticlockwise.
static double turnAngle(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  double a = angleOf(to) - angleOf(from);
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

double turnSeconds(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  return std::abs(turnAngle(from, to)) / kTurnRate;
}

Trajectory::Trajectory(const Eigen::Vector2d& start, const Eigen::Vector2d& heading)
    : start_(start), heading_(unitOr(heading, Eigen::Vector2d::UnitX())) {}

void Trajectory::wait(double duration, const Eigen::Vector2d& heading) {
  if (!(duration > 0.0)) return;
  const Eigen::Vector2d p = endPosition();
  const double t = endTime();
  pieces_.push_back({t, t + duration, p, p, unitOr(heading, endHeading()), endHeading()});
}

void Trajectory::moveTo(const Eigen::Vector2d& target, double speed) {
  const Eigen::Vector2d p = endPosition();
  const double length = (target - p).norm();
  if (!(speed > 0.0) || !(length > 1e-9)) return;
  const double t = endTime();
  const Eigen::Vector2d h = unitOr(target - p, endHeading());
  pieces_.push_back({t, t + length / speed, p, target, h, h});
}

const Piece* Trajectory::pieceAt(double t) const {
  if (pieces_.empty() || !(t >= pieces_.front().t0) || t > pieces_.back().t1) return nullptr;
  const auto it = std::lower_bound(pieces_.begin(), pieces_.end(), t,
                                   [](const Piece& p, double time) { return p.t1 < time; });
  return it == pieces_.end() ? &pieces_.back() : &*it;
}

Eigen::Vector2d Trajectory::position(double t) const {
  if (const Piece* p = pieceAt(t)) {
    const double span = p->t1 - p->t0;
    const double a = span > 0.0 ? std::clamp((t - p->t0) / span, 0.0, 1.0) : 1.0;
    return (1.0 - a) * p->p0 + a * p->p1;
  }
  return (pieces_.empty() || !(t > pieces_.front().t0)) ? start_ : endPosition();
}

Eigen::Vector2d Trajectory::velocity(double t) const {
  const Piece* p = pieceAt(t);
  if (!p || p->t1 <= p->t0) return Eigen::Vector2d::Zero();
  return (p->p1 - p->p0) / (p->t1 - p->t0);
}

Eigen::Vector2d Trajectory::heading(double t) const {
  if (const Piece* p = pieceAt(t)) {
    const double turn = turnAngle(p->heading0, p->heading);
    const double span = std::min(p->t1 - p->t0, std::abs(turn) / kTurnRate);
    if (!(span > 0.0) || t >= p->t0 + span) return p->heading;
    const double a = angleOf(p->heading0) + turn * std::max(t - p->t0, 0.0) / span;
    return {std::cos(a), std::sin(a)};
  }
  return (pieces_.empty() || !(t > pieces_.front().t0)) ? heading_ : endHeading();
}

}  // namespace lvdot::sim
