#include "obstacle_msg.hpp"

namespace lvdot::ros1 {

namespace {

geometry_msgs::Point_<msg::A> toPoint(const Eigen::Vector3d& v) {
  geometry_msgs::Point_<msg::A> p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

geometry_msgs::Vector3_<msg::A> toVector(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3_<msg::A> out;
  out.x = v.x();
  out.y = v.y();
  out.z = v.z();
  return out;
}

template <typename P>
Eigen::Vector3d toEigen(const P& p) {
  return {p.x, p.y, p.z};
}

}  // namespace

msg::Obstacle toObstacleMsg(const Obstacle& obstacle) {
  msg::Obstacle m;
  m.id = obstacle.id;
  m.center = toPoint(obstacle.box.center);
  m.size = toVector(obstacle.box.size);
  m.velocity = toVector(obstacle.velocity);
  m.dynamic = obstacle.dynamic;
  m.person = obstacle.person;
  m.age = obstacle.age;
  m.prediction.reserve(obstacle.prediction.size());
  for (const PathPoint& p : obstacle.prediction) {
    msg::PathPoint q;
    q.t = p.t;
    q.center = toPoint(p.center);
    q.cov = {p.cov(0, 0), p.cov(0, 1), p.cov(1, 0), p.cov(1, 1)};
    m.prediction.push_back(q);
  }
  return m;
}

Obstacle fromObstacleMsg(const msg::Obstacle& m) {
  Obstacle o;
  o.id = m.id;
  o.box.center = toEigen(m.center);
  o.box.size = toEigen(m.size);
  o.velocity = toEigen(m.velocity);
  o.dynamic = m.dynamic;
  o.person = m.person;
  o.age = m.age;
  for (const auto& q : m.prediction) {
    PathPoint p;
    p.t = q.t;
    p.center = toEigen(q.center);
    p.cov << q.cov[0], q.cov[1], q.cov[2], q.cov[3];
    o.prediction.push_back(p);
  }
  return o;
}

msg::ObstacleArray toObstacleArray(const ObstacleFrame& frame) {
  msg::ObstacleArray array;
  array.header.stamp = toRosTime(frame.stamp, "obstacle frame stamp");
  array.header.frame_id = toRos(frame.frame_id);
  array.obstacles.reserve(frame.obstacles.size());
  for (const Obstacle& o : frame.obstacles) array.obstacles.push_back(toObstacleMsg(o));
  return array;
}

ObstacleFrame fromObstacleArray(const msg::ObstacleArray& array) {
  ObstacleFrame frame;
  frame.stamp = toSeconds(array.header.stamp);
  frame.frame_id = toStd(array.header.frame_id);
  frame.obstacles.reserve(array.obstacles.size());
  for (const msg::Obstacle& m : array.obstacles) frame.obstacles.push_back(fromObstacleMsg(m));
  return frame;
}

}  // namespace lvdot::ros1
