#include "lvdot/core/depth_pixels.hpp"

namespace lvdot {

void depthMetres(DepthView depth, cv::Mat& out) {
  if (depth.image.type() != CV_16UC1) {
    out = depth.image;
    return;
  }
  // Only into memory nobody else holds (never in place, never into a shared image).
  if (!out.u || CV_XADD(&out.u->refcount, 0) != 1) out.release();
  out.create(depth.image.rows, depth.image.cols, CV_32FC1);
  const float scale = depth.metres_per_unit;
  for (int v = 0; v < depth.image.rows; ++v) {
    const auto* in = depth.image.ptr<std::uint16_t>(v);
    float* row = out.ptr<float>(v);
    for (int u = 0; u < depth.image.cols; ++u) row[u] = metres(in[u], scale);
  }
}

cv::Mat depthMetres(DepthView depth) {
  cv::Mat out;
  depthMetres(depth, out);
  return out;
}

}  // namespace lvdot
