#include "lvdot/sim/depth_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "lvdot/sim/depth_noise.hpp"

namespace lvdot::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Pixel window (inclusive) covered by a solid's bounds; empty when it is out of view.
struct Window {
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;
};

Window windowOf(const Box3& bounds, const Pose& cam_from_world, const PinholeCamera& cam) {
  const auto rect = cam.projectBox(bounds, cam_from_world);
  if (!rect) return {};
  // One pixel of slack: pixel centres sit at integer coordinates.
  return {std::max(0, static_cast<int>(std::floor(rect->x1)) - 1),
          std::max(0, static_cast<int>(std::floor(rect->y1)) - 1),
          std::min(cam.width - 1, static_cast<int>(std::ceil(rect->x2)) + 1),
          std::min(cam.height - 1, static_cast<int>(std::ceil(rect->y2)) + 1)};
}

// The rays of one image row: d(u) = a_u·R0 + (b_v·R1 + R2), optical z = 1, so the hit
// parameter t is the z-depth itself. Inverses are shared by the room and the box tests.
struct RowRays {
  std::array<std::vector<double>, 3> d, inv;
  explicit RowRays(int width) {
    for (int i = 0; i < 3; ++i) {
      d[i].resize(width);
      inv[i].resize(width);
    }
  }
  void fill(const Eigen::Matrix3d& r, const std::vector<double>& a, double b) {
    const Eigen::Vector3d base = b * r.col(1) + r.col(2);
    for (int i = 0; i < 3; ++i) {
      const double r0 = r(i, 0), c = base[i];
      for (std::size_t u = 0; u < a.size(); ++u) {
        double di = a[u] * r0 + c;
        if (std::abs(di) < 1e-12) di = std::signbit(di) ? -1e-12 : 1e-12;
        d[i][u] = di;
        inv[i][u] = 1.0 / di;
      }
    }
  }
  Eigen::Vector3d dir(int u) const { return {d[0][u], d[1][u], d[2][u]}; }
  Eigen::Vector3d invDir(int u) const { return {inv[0][u], inv[1][u], inv[2][u]}; }
};

// Exit of the room's interior for every pixel of the row (branch-free, vectorisable).
void roomRow(const Box3& room, const Eigen::Vector3d& o, const RowRays& rays, double* z) {
  const int n = static_cast<int>(rays.d[0].size());
  for (int u = 0; u < n; ++u) z[u] = kInf;
  for (int i = 0; i < 3; ++i) {
    const double lo = room.min()[i] - o[i], hi = room.max()[i] - o[i];
    const double* inv = rays.inv[i].data();
    for (int u = 0; u < n; ++u) z[u] = std::min(z[u], (inv[u] > 0 ? hi : lo) * inv[u]);
  }
}

struct Solid {
  Window window;
  const SceneBox* box = nullptr;
  const SceneCylinder* cylinder = nullptr;
};

std::vector<Solid> solidsInView(const Scene& scene, const Pose& world_from_cam,
                                const PinholeCamera& cam) {
  const Pose cam_from_world = world_from_cam.inverse();
  std::vector<Solid> out;
  for (const SceneBox& b : scene.boxes) {
    const Window w = windowOf(b.box, cam_from_world, cam);
    if (w.u1 >= w.u0 && w.v1 >= w.v0) out.push_back({w, &b, nullptr});
  }
  for (const SceneCylinder& c : scene.cylinders) {
    const Window w = windowOf(c.cylinder.bounds(), cam_from_world, cam);
    if (w.u1 >= w.u0 && w.v1 >= w.v0) out.push_back({w, nullptr, &c});
  }
  return out;
}

// Stereo matching fails along depth jumps: the far side of an edge often has no value,
// and now and then one that lies between the two sides (a flying pixel).
void edgeArtifacts(std::vector<double>& z, int width, int height, const DepthOptions& o, Rng& rng) {
  // The nearer neighbour's depth across a jump, on the far side's pixel; 0: no edge.
  std::vector<double> near_side(z.size(), 0.0);
  const auto mark = [&](int a, int b) {
    const double za = z[a], zb = z[b];
    if (!std::isfinite(za) || !std::isfinite(zb)) return;
    if (std::abs(za - zb) > o.edge_jump * (1.0 + std::min(za, zb))) {
      double& n = near_side[za > zb ? a : b];
      n = n > 0.0 ? std::min(n, std::min(za, zb)) : std::min(za, zb);
    }
  };
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const int k = v * width + u;
      if (u + 1 < width) mark(k, k + 1);
      if (v + 1 < height) mark(k, k + width);
    }
  }
  const bool holes = o.edge_hole_prob > 0.0, flying = o.flying_pixel_prob > 0.0;
  if (!holes && !flying) return;
  for (std::size_t k = 0; k < z.size(); ++k) {
    if (!(near_side[k] > 0.0)) continue;
    if (holes && rng.bernoulli(o.edge_hole_prob)) {
      z[k] = kInf;
    } else if (flying && rng.bernoulli(o.flying_pixel_prob)) {
      z[k] = near_side[k] + rng.uniform(0.1, 0.9) * (z[k] - near_side[k]);
    }
  }
}

}  // namespace

DepthResult renderDepth(const Scene& scene, int num_actors, const Pose& world_from_cam,
                        const PinholeCamera& cam, const DepthOptions& o, Rng& rng) {
  DepthResult result;
  result.pixels_per_actor.assign(std::max(0, num_actors), 0);
  if (!cam.valid()) return result;
  const int w = cam.width, h = cam.height;
  const Eigen::Vector3d origin = world_from_cam.translation();
  const Eigen::Matrix3d rot = world_from_cam.rotation();
  std::vector<double> a(w);
  for (int u = 0; u < w; ++u) a[u] = (u - cam.cx) / cam.fx;
  std::vector<double> z(static_cast<std::size_t>(w) * h, kInf);
  std::vector<std::int16_t> ids(z.size(), kStatic);
  const std::vector<Solid> solids = solidsInView(scene, world_from_cam, cam);
  const bool inside = scene.room.contains(origin);
  RowRays rays(w);
  for (int v = 0; v < h; ++v) {
    rays.fill(rot, a, (v - cam.cy) / cam.fy);
    double* zrow = z.data() + static_cast<std::size_t>(v) * w;
    std::int16_t* idrow = ids.data() + static_cast<std::size_t>(v) * w;
    if (inside) roomRow(scene.room, origin, rays, zrow);
    for (const Solid& s : solids) {
      if (v < s.window.v0 || v > s.window.v1) continue;
      const int owner = s.box ? s.box->owner : s.cylinder->owner;
      for (int u = s.window.u0; u <= s.window.u1; ++u) {
        const double t = s.box ? intersectBox(s.box->box, origin, rays.invDir(u))
                               : intersectCylinder(s.cylinder->cylinder, origin, rays.dir(u));
        if (t < zrow[u]) {
          zrow[u] = t;
          idrow[u] = static_cast<std::int16_t>(owner);
        }
      }
    }
  }
  edgeArtifacts(z, w, h, o, rng);
  result.frame.depth = cv::Mat(h, w, CV_32FC1);
  const DepthNoise noise(o.hole_rate);
  for (int v = 0; v < h; ++v) {
    float* row = result.frame.depth.ptr<float>(v);
    for (int u = 0; u < w; ++u) {
      const int k = v * w + u;
      // One draw per pixel whatever the scene, so the noise stream never shifts.
      const DepthNoise::Sample s = noise.draw(rng);
      const double zk = std::isfinite(z[k]) ? z[k] : 0.0;
      const double zn = zk + o.noise_coeff * zk * zk * s.normal;
      const bool valid = !s.hole && std::isfinite(z[k]) && z[k] <= o.max_range &&
                         zn >= o.min_range && zn <= o.max_range;
      // Millimetre steps, as in a D435i's 16UC1 image, decoded as decodeDepth does: a bag
      // written from the simulation then holds exactly the frames the demo sees.
      row[u] =
          valid ? static_cast<float>(std::round(zn * 1000.0)) * static_cast<float>(0.001) : 0.0f;
      if (valid && ids[k] >= 0 && ids[k] < num_actors) ++result.pixels_per_actor[ids[k]];
    }
  }
  return result;
}

}  // namespace lvdot::sim
