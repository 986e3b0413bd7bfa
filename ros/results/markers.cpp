#include "markers.hpp"

#include <array>

namespace lvdot::ros1 {

namespace {

using Point = geometry_msgs::Point_<msg::A>;
using Color = std_msgs::ColorRGBA_<msg::A>;

Point toPoint(const Eigen::Vector3d& v) {
  Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

Color rgba(float r, float g, float b, float a) {
  Color c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

msg::Marker base(const msg::Header& header, const char* ns, int id, int type) {
  msg::Marker m;
  m.header = header;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = msg::Marker::ADD;
  m.pose.orientation.w = 1.0;  // RViz rejects a zero quaternion
  return m;
}

msg::Marker deleteAll(const msg::Header& header) {
  msg::Marker m = base(header, "", 0, msg::Marker::CUBE);
  m.action = msg::Marker::DELETEALL;
  return m;
}

msg::Header headerOf(double stamp, const std::string& frame_id) {
  msg::Header h;
  h.stamp = toRosTime(stamp, "marker stamp");
  h.frame_id = toRos(frame_id);
  return h;
}

bool finiteBox(const Box3& box) {
  return box.center.allFinite() && box.size.allFinite();
}

void addObstacle(const msg::Header& header, const Obstacle& o, msg::MarkerArray& out) {
  msg::Marker box = base(header, kBoxNs, o.id, msg::Marker::CUBE);
  box.pose.position = toPoint(o.box.center);
  box.scale.x = std::max(o.box.size.x(), 0.01);  // RViz draws nothing of a zero scale
  box.scale.y = std::max(o.box.size.y(), 0.01);
  box.scale.z = std::max(o.box.size.z(), 0.01);
  box.color = o.dynamic ? rgba(1.0f, 0.1f, 0.1f, 0.5f) : rgba(0.1f, 0.3f, 1.0f, 0.4f);
  out.markers.push_back(box);

  msg::Marker text = base(header, kIdNs, o.id, msg::Marker::TEXT_VIEW_FACING);
  text.pose.position = toPoint(o.box.center + Eigen::Vector3d(0, 0, 0.5 * o.box.size.z() + 0.2));
  text.scale.z = 0.25;  // text height
  text.color = rgba(1.0f, 1.0f, 1.0f, 1.0f);
  text.text = toRos(std::to_string(o.id));
  out.markers.push_back(text);

  if (o.dynamic && !o.prediction.empty()) {
    msg::Marker path = base(header, kPredictionNs, o.id, msg::Marker::LINE_STRIP);
    path.points.push_back(toPoint(o.box.center));
    for (const PathPoint& p : o.prediction)
      if (p.center.allFinite()) path.points.push_back(toPoint(p.center));
    path.scale.x = 0.03;  // line width
    path.color = rgba(0.1f, 1.0f, 0.3f, 0.9f);
    out.markers.push_back(path);
  }
  if (!o.velocity.allFinite()) return;
  msg::Marker arrow = base(header, kVelocityNs, o.id, msg::Marker::ARROW);
  arrow.points = {toPoint(o.box.center), toPoint(o.box.center + o.velocity)};
  arrow.scale.x = 0.05;  // shaft diameter
  arrow.scale.y = 0.1;   // head diameter
  arrow.scale.z = 0.1;   // head length
  arrow.color = rgba(1.0f, 0.8f, 0.0f, 1.0f);
  out.markers.push_back(arrow);
}

// The 12 edges of a box as 24 LINE_LIST points.
RosVector<Point> wireEdges(const Box3& box) {
  const Eigen::Vector3d lo = box.min(), hi = box.max();
  const auto corner = [&](int i) {
    return Eigen::Vector3d(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                           i & 4 ? hi.z() : lo.z());
  };
  RosVector<Point> points;
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) {  // each edge once: from the corner with the bit clear
        points.push_back(toPoint(corner(i)));
        points.push_back(toPoint(corner(i | bit)));
      }
  return points;
}

}  // namespace

msg::MarkerArray ObstacleMarkers::update(const ObstacleFrame& frame) {
  const msg::Header header = headerOf(frame.stamp, frame.frame_id);
  msg::MarkerArray out;
  out.markers.push_back(deleteAll(header));
  std::map<int, std::deque<Sample>> live;
  for (const Obstacle& o : frame.obstacles) {
    if (!finiteBox(o.box)) continue;
    addObstacle(header, o, out);
    std::deque<Sample>& trail = live[o.id];
    if (auto it = trails_.find(o.id); it != trails_.end()) trail = std::move(it->second);
    trail.push_back({frame.stamp, o.box.center});
    while (!trail.empty() && trail.front().stamp < frame.stamp - trail_seconds_) trail.pop_front();
    if (trail.size() < 2) continue;
    msg::Marker line = base(header, kTrailNs, o.id, msg::Marker::LINE_STRIP);
    for (const Sample& s : trail) line.points.push_back(toPoint(s.center));
    line.scale.x = 0.04;  // line width
    line.color = o.dynamic ? rgba(1.0f, 0.5f, 0.5f, 0.9f) : rgba(0.5f, 0.6f, 1.0f, 0.9f);
    out.markers.push_back(line);
  }
  trails_ = std::move(live);
  return out;
}

std::size_t ObstacleMarkers::trailLength(int id) const {
  const auto it = trails_.find(id);
  return it == trails_.end() ? 0 : it->second.size();
}

msg::MarkerArray detectionMarkers(const std::vector<Detection>& detections, double stamp,
                                  const std::string& frame_id) {
  const msg::Header header = headerOf(stamp, frame_id);
  msg::MarkerArray out;
  out.markers.push_back(deleteAll(header));
  int id = 0;
  for (const Detection& d : detections) {
    if (!finiteBox(d.box)) continue;
    msg::Marker wire = base(header, kDetectionNs, id++, msg::Marker::LINE_LIST);
    wire.points = wireEdges(d.box);
    wire.scale.x = 0.02;
    wire.color = rgba(0.6f, 0.6f, 0.6f, 1.0f);
    out.markers.push_back(wire);
  }
  return out;
}

}  // namespace lvdot::ros1
