#include "result_cdr.hpp"

#include "cdr_fields.hpp"

namespace lvdot::ros1::cdr {

namespace {

using fields::io;
using fields::pose;
using fields::sequence;
using fields::vec3;

template <typename A, typename C>
void rgba(A& a, C& c) {
  a(c.r);
  a(c.g);
  a(c.b);
  a(c.a);
}

// A field of ROS 2's Marker that ROS1's has not: written empty, read and dropped.
template <typename A, typename T>
void absent(A& a) {
  T v{};
  a(v);
}

struct Uv {  // visualization_msgs/UVCoordinate
  float u = 0, v = 0;
};

template <typename A>
void io(A& a, msg::Marker& m) {
  io(a, m.header);
  a(m.ns);
  a(m.id);
  a(m.type);
  a(m.action);
  pose(a, m.pose);
  vec3(a, m.scale);
  rgba(a, m.color);
  io(a, m.lifetime);
  a(m.frame_locked);
  sequence(a, m.points, 24, [&](auto& p) { vec3(a, p); });
  sequence(a, m.colors, 16, [&](auto& c) { rgba(a, c); });
  absent<A, RosString>(a);  // texture_resource
  msg::CompressedImage texture;
  io(a, texture.header);
  a(texture.format);
  a(texture.data);
  RosVector<Uv> uv;
  sequence(a, uv, 8, [&](Uv& c) {
    a(c.u);
    a(c.v);
  });
  a(m.text);
  a(m.mesh_resource);
  absent<A, RosString>(a);                // mesh_file.filename
  absent<A, RosVector<std::uint8_t>>(a);  // mesh_file.data
  a(m.mesh_use_embedded_materials);
}

template <typename A>
void io(A& a, msg::MarkerArray& m) {
  // A Marker is at least its header, ids, pose, scale, colour and empty sequences.
  sequence(a, m.markers, 150, [&](msg::Marker& marker) { io(a, marker); });
}

template <typename A>
void io(A& a, msg::ObstacleArray& m) {
  io(a, m.header);
  sequence(a, m.obstacles, 86, [&](msg::Obstacle& o) {
    a(o.id);
    vec3(a, o.center);
    vec3(a, o.size);
    vec3(a, o.velocity);
    a(o.dynamic);
    a(o.person);
    a(o.age);
    sequence(a, o.prediction, 64, [&](msg::PathPoint& p) {
      a(p.t);
      vec3(a, p.center);
      io(a, p.cov);
    });
  });
}

template <typename M>
void readAll(const std::uint8_t* data, std::size_t size, M& m) {
  Reader in(data, size);
  io(in, m);
}

template <typename M>
std::vector<std::uint8_t> writeAll(const M& m, bool big_endian) {
  Writer out(big_endian);
  io(out, const_cast<M&>(m));  // the Writer only reads the fields
  return out.take();
}

}  // namespace

void read(const std::uint8_t* d, std::size_t n, msg::MarkerArray& m) {
  readAll(d, n, m);
}
void read(const std::uint8_t* d, std::size_t n, msg::ObstacleArray& m) {
  readAll(d, n, m);
}

std::vector<std::uint8_t> write(const msg::MarkerArray& m, bool big) {
  return writeAll(m, big);
}
std::vector<std::uint8_t> write(const msg::ObstacleArray& m, bool big) {
  return writeAll(m, big);
}

}  // namespace lvdot::ros1::cdr
