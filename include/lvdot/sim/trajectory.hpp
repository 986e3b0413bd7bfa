#pragma once
// Floor-plan trajectory of a walker: contiguous pieces, each linear in time (a walk between
// two waypoints, or standing still). Before the first piece the walker stands at the start;
// after the last one, at the end.
#include <Eigen/Core>
#include <vector>

namespace lvdot::sim {

struct Piece {
  double t0 = 0.0, t1 = 0.0;
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero(), p1 = Eigen::Vector2d::Zero();
  Eigen::Vector2d heading = Eigen::Vector2d::UnitX();  // unit facing direction
  // Facing direction at t0: a wait turns from it to `heading` (see Trajectory::heading).
  Eigen::Vector2d heading0 = Eigen::Vector2d::UnitX();
};

// rad/s a walker turns while standing: a cart cannot be swung round faster than this.
constexpr double kTurnRate = 1.6;
// Seconds a standing turn from `from` to `to` (unit vectors) takes.
double turnSeconds(const Eigen::Vector2d& from, const Eigen::Vector2d& to);

class Trajectory {
 public:
  Trajectory() = default;
  Trajectory(const Eigen::Vector2d& start, const Eigen::Vector2d& heading);

  // Stand still for `duration` seconds, turning to face `heading` at kTurnRate (faster when
  // the wait is too short for the turn): e.g. turning before a walk.
  void wait(double duration, const Eigen::Vector2d& heading);
  void wait(double duration) { wait(duration, endHeading()); }
  // Walk in a straight line to `target` at `speed` m/s.
  void moveTo(const Eigen::Vector2d& target, double speed);

  Eigen::Vector2d position(double t) const;
  Eigen::Vector2d velocity(double t) const;
  Eigen::Vector2d heading(double t) const;

  double endTime() const { return pieces_.empty() ? 0.0 : pieces_.back().t1; }
  Eigen::Vector2d endPosition() const { return pieces_.empty() ? start_ : pieces_.back().p1; }
  Eigen::Vector2d endHeading() const { return pieces_.empty() ? heading_ : pieces_.back().heading; }
  const std::vector<Piece>& pieces() const { return pieces_; }

 private:
  // The piece active at t (nullptr before the first / after the last).
  const Piece* pieceAt(double t) const;

  Eigen::Vector2d start_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d heading_ = Eigen::Vector2d::UnitX();
  std::vector<Piece> pieces_;
};

}  // namespace lvdot::sim
