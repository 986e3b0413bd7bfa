#include "lvdot/tracking/baseline_tracker.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "lvdot/core/assignment.hpp"
#include "lvdot/core/box.hpp"

namespace lvdot {

namespace {

constexpr double kForbidden = 1e9;

bool usable(const Detection& d, double min_score) {
  return d.box.center.allFinite() && d.box.size.allFinite() && (d.box.size.array() > 0.0).all() &&
         std::isfinite(d.score) && d.score >= min_score;
}

}  // namespace

BaselineTracker::Track BaselineTracker::start(const Box3& box) {
  Track t;
  t.id = next_id_++;
  t.x << box.center, box.size, Eigen::Vector3d::Zero();
  t.P.setIdentity();
  t.P *= 10.0;                              // AB3DMOT: uncertain state
  t.P.bottomRightCorner<3, 3>() *= 1000.0;  // and very uncertain velocity
  return t;
}

// AB3DMOT steps by frames; here by seconds, its Q per 0.1 s step scaled by the step.
void BaselineTracker::predict(Track& t, double dt) {
  Eigen::Matrix<double, 9, 9> F = Eigen::Matrix<double, 9, 9>::Identity();
  F.block<3, 3>(0, 6) = Eigen::Matrix3d::Identity() * dt;
  Eigen::Matrix<double, 9, 9> Q = Eigen::Matrix<double, 9, 9>::Identity();
  Q.bottomRightCorner<3, 3>() *= 0.01;
  t.x = F * t.x;
  t.P = F * t.P * F.transpose() + Q * (dt / 0.1);
  ++t.since_update;
}

void BaselineTracker::correct(Track& t, const Box3& box) {
  Eigen::Matrix<double, 6, 9> H = Eigen::Matrix<double, 6, 9>::Zero();
  H.leftCols<6>().setIdentity();
  Eigen::Matrix<double, 6, 1> z;
  z << box.center, box.size;
  const Eigen::Matrix<double, 6, 6> S =
      H * t.P * H.transpose() + Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::Matrix<double, 9, 6> K = t.P * H.transpose() * S.inverse();
  t.x += K * (z - H * t.x);
  t.P = (Eigen::Matrix<double, 9, 9>::Identity() - K * H) * t.P;
  ++t.hits;
  t.since_update = 0;
}

Box3 BaselineTracker::boxOf(const Track& t) {
  return Box3{t.x.head<3>(), t.x.segment<3>(3).cwiseMax(0.0)};
}

ObstacleFrame BaselineTracker::update(const DetectionFrame& frame) {
  const double dt = frames_ == 0 ? 0.0 : std::clamp(frame.stamp - last_stamp_, 0.0, 1.0);
  last_stamp_ = frames_ == 0 ? frame.stamp : std::max(last_stamp_, frame.stamp);
  ++frames_;
  for (Track& t : tracks_) predict(t, dt);
  std::vector<Box3> boxes;
  for (const Detection& d : frame.detections)
    if (usable(d, config_.min_score)) boxes.push_back(d.box);

  Eigen::MatrixXd cost =
      Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(tracks_.size()),
                                static_cast<Eigen::Index>(boxes.size()), kForbidden);
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    for (std::size_t j = 0; j < boxes.size(); ++j) {
      const double overlap = iou(boxOf(tracks_[i]), boxes[j]);
      if (overlap >= config_.min_iou)
        cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = 1.0 - overlap;
    }
  std::vector<char> used(boxes.size(), 0);
  for (const auto& [i, j] : solveAssignment(cost, kForbidden)) {
    correct(tracks_[static_cast<std::size_t>(i)], boxes[static_cast<std::size_t>(j)]);
    used[static_cast<std::size_t>(j)] = 1;
  }
  for (std::size_t j = 0; j < boxes.size(); ++j)
    if (!used[j]) tracks_.push_back(start(boxes[j]));
  std::erase_if(tracks_, [&](const Track& t) { return t.since_update > config_.max_age; });

  ObstacleFrame out;
  out.stamp = frame.stamp;
  for (const Track& t : tracks_) {
    if (t.since_update > 0 || (t.hits < config_.min_hits && frames_ > config_.min_hits)) continue;
    Obstacle o;
    o.id = t.id;
    o.box = boxOf(t);
    o.velocity = t.x.tail<3>();
    o.age = t.hits;
    out.obstacles.push_back(o);
  }
  return out;
}

}  // namespace lvdot
