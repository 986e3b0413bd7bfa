#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "markers.hpp"

namespace lvdot::ros1 {
namespace {

Obstacle obstacle(int id, double x, bool dynamic) {
  Obstacle o;
  o.id = id;
  o.box.center = {x, 0.0, 0.9};
  o.box.size = {0.5, 0.4, 1.8};
  o.velocity = {1.0, 0.0, 0.0};
  o.dynamic = dynamic;
  return o;
}

ObstacleFrame frameAt(double stamp, std::vector<Obstacle> obstacles) {
  ObstacleFrame f;
  f.stamp = stamp;
  f.obstacles = std::move(obstacles);
  return f;
}

const msg::Marker* find(const msg::MarkerArray& a, const std::string& ns, int id) {
  for (const msg::Marker& m : a.markers)
    if (toStd(m.ns) == ns && m.id == id && m.action == msg::Marker::ADD) return &m;
  return nullptr;
}

TEST(NodeMarkers, DeleteAllFirstThenBoxTextArrowPerObstacle) {
  ObstacleMarkers markers;
  const msg::MarkerArray a =
      markers.update(frameAt(1700000000.0, {obstacle(3, 1.0, true), obstacle(8, 4.0, false)}));
  ASSERT_FALSE(a.markers.empty());
  EXPECT_EQ(a.markers[0].action, msg::Marker::DELETEALL);
  EXPECT_EQ(a.markers.size(), 1u + 2u * 3u);  // no trail yet: one sample each
  const msg::Marker* box = find(a, kBoxNs, 3);
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->type, msg::Marker::CUBE);
  EXPECT_EQ(box->pose.position.x, 1.0);
  EXPECT_EQ(box->scale.z, 1.8);
  EXPECT_EQ(box->pose.orientation.w, 1.0);
  EXPECT_GT(box->color.r, 0.9f);  // dynamic: red
  EXPECT_LT(box->color.b, 0.5f);
  const msg::Marker* still = find(a, kBoxNs, 8);
  ASSERT_NE(still, nullptr);
  EXPECT_GT(still->color.b, 0.9f);  // static: blue
  EXPECT_LT(still->color.r, 0.5f);
  const msg::Marker* text = find(a, kIdNs, 8);
  ASSERT_NE(text, nullptr);
  EXPECT_EQ(toStd(text->text), "8");
  const msg::Marker* arrow = find(a, kVelocityNs, 3);
  ASSERT_NE(arrow, nullptr);
  ASSERT_EQ(arrow->points.size(), 2u);
  EXPECT_EQ(arrow->points[1].x, 2.0);  // centre + 1 s of velocity
  EXPECT_EQ(toStd(a.markers[1].header.frame_id), "map");
}

TEST(NodeMarkers, PredictedPathIsALineFromTheCentreForDynamicObstaclesOnly) {
  Obstacle moving = obstacle(3, 1.0, true), still = obstacle(8, 4.0, false);
  for (Obstacle* o : {&moving, &still})
    for (int k = 1; k <= 8; ++k)
      o->prediction.push_back(PathPoint{0.25 * k, o->box.center + Eigen::Vector3d(0.25 * k, 0, 0),
                                        Eigen::Matrix2d::Zero()});
  ObstacleMarkers markers;
  const msg::MarkerArray a = markers.update(frameAt(1700000000.0, {moving, still}));
  const msg::Marker* path = find(a, kPredictionNs, 3);
  ASSERT_NE(path, nullptr);
  EXPECT_EQ(path->type, msg::Marker::LINE_STRIP);
  ASSERT_EQ(path->points.size(), 9u);  // the centre, then the eight points
  EXPECT_EQ(path->points[0].x, 1.0);
  EXPECT_EQ(path->points[8].x, 3.0);
  EXPECT_EQ(find(a, kPredictionNs, 8), nullptr);  // a static obstacle's path stands still
}

TEST(NodeMarkers, TrailKeepsTheLastTwoSecondsOfALiveTrack) {
  ObstacleMarkers markers(2.0);
  const double t0 = 1700000000.0;
  for (int i = 0; i <= 30; ++i)  // 10 Hz for 3 s, moving 0.1 m per frame
    markers.update(frameAt(t0 + 0.1 * i, {obstacle(5, 0.1 * i, true)}));
  EXPECT_EQ(markers.trailLength(5), 21u);  // stamps t0+1.0 … t0+3.0
  const msg::MarkerArray a = markers.update(frameAt(t0 + 3.1, {obstacle(5, 3.1, true)}));
  const msg::Marker* line = find(a, kTrailNs, 5);
  ASSERT_NE(line, nullptr);
  EXPECT_EQ(line->type, msg::Marker::LINE_STRIP);
  ASSERT_EQ(line->points.size(), 21u);
  EXPECT_NEAR(line->points.front().x, 1.1, 1e-9);
  EXPECT_NEAR(line->points.back().x, 3.1, 1e-9);
  // The track disappears: its trail goes with it and does not come back with the id.
  markers.update(frameAt(t0 + 3.2, {}));
  EXPECT_EQ(markers.trailLength(5), 0u);
  const msg::MarkerArray b = markers.update(frameAt(t0 + 3.3, {obstacle(5, 0.0, true)}));
  EXPECT_EQ(find(b, kTrailNs, 5), nullptr);
}

TEST(NodeMarkers, NonFiniteObstacleIsSkipped) {
  ObstacleMarkers markers;
  Obstacle bad = obstacle(1, 0.0, true);
  bad.box.center.x() = std::nan("");
  const msg::MarkerArray a = markers.update(frameAt(1700000000.0, {bad}));
  EXPECT_EQ(a.markers.size(), 1u);  // the DELETEALL only
}

TEST(NodeMarkers, DetectionWireBoxHasTwelveEdgesOnTheBoxCorners) {
  Detection d;
  d.box.center = {1.0, 2.0, 1.0};
  d.box.size = {2.0, 4.0, 2.0};  // corners x ∈ {0, 2}, y ∈ {0, 4}, z ∈ {0, 2}
  const msg::MarkerArray a = detectionMarkers({d, d}, 1700000000.5, "map");
  ASSERT_EQ(a.markers.size(), 3u);
  EXPECT_EQ(a.markers[0].action, msg::Marker::DELETEALL);
  const msg::Marker& wire = a.markers[1];
  EXPECT_EQ(wire.type, msg::Marker::LINE_LIST);
  EXPECT_EQ(toStd(wire.ns), kDetectionNs);
  EXPECT_EQ(a.markers[2].id, 1);
  ASSERT_EQ(wire.points.size(), 24u);
  std::set<std::pair<std::array<double, 3>, std::array<double, 3>>> edges;
  for (std::size_t i = 0; i < 24; i += 2) {
    const auto& p = wire.points[i];
    const auto& q = wire.points[i + 1];
    // Each edge runs along one axis by the box's size on it.
    const double dx = std::abs(q.x - p.x), dy = std::abs(q.y - p.y), dz = std::abs(q.z - p.z);
    EXPECT_TRUE((dx == 2 && dy == 0 && dz == 0) || (dx == 0 && dy == 4 && dz == 0) ||
                (dx == 0 && dy == 0 && dz == 2));
    for (const auto* c : {&p, &q}) {
      EXPECT_TRUE(c->x == 0 || c->x == 2);
      EXPECT_TRUE(c->y == 0 || c->y == 4);
      EXPECT_TRUE(c->z == 0 || c->z == 2);
    }
    edges.insert({{p.x, p.y, p.z}, {q.x, q.y, q.z}});
  }
  EXPECT_EQ(edges.size(), 12u);  // no edge twice
}

}  // namespace
}  // namespace lvdot::ros1
