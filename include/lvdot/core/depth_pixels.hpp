#pragma once
// A depth image's pixels as metres, whichever form the frame holds them in: CV_32FC1 metres
// or CV_16UC1 units of `metres_per_unit` (a 16UC1 image as a driver sent it, kept as it came
// to save the reader the float image's 2 × the bytes). A unit pixel's metres are exactly
// static_cast<float>(units) * scale, the float decoding's value, so both give the same output
// to the last bit. One row reader for every consumer's loop: visitDepthRows.
#include <cstdint>
#include <opencv2/core/mat.hpp>

#include "lvdot/core/types.hpp"

namespace lvdot {

inline float metres(float z, float /*metres_per_unit*/) {
  return z;
}
inline float metres(std::uint16_t units, float metres_per_unit) {
  return static_cast<float>(units) * metres_per_unit;
}

// A depth image and its scale (0 for CV_32FC1); from a DepthFrame, or a CV_32FC1 image alone.
struct DepthView {
  DepthView(const cv::Mat& image, float metres_per_unit = 0.0f)  // NOLINT: implicit on purpose
      : image(image), metres_per_unit(metres_per_unit) {}
  DepthView(const DepthFrame& frame)  // NOLINT: implicit on purpose
      : image(frame.depth), metres_per_unit(frame.metres_per_unit) {}
  const cv::Mat& image;
  float metres_per_unit;
};

// One row of pixels of type T (float metres or std::uint16_t units): row[u] is metres.
template <class T>
struct DepthRow {
  const T* pixels;
  float metres_per_unit;
  float operator[](int u) const { return metres(pixels[u], metres_per_unit); }
};

// The image's rows: rows[v][u] is pixel (u, v) in metres.
template <class T>
struct DepthRows {
  const cv::Mat* image;
  float metres_per_unit;
  DepthRow<T> operator[](int v) const { return {image->ptr<T>(v), metres_per_unit}; }
};

// CV_32FC1 metres or CV_16UC1 units (with a scale > 0 for it to mean anything).
inline bool isDepthImage(const cv::Mat& image) {
  return image.type() == CV_32FC1 || image.type() == CV_16UC1;
}

// Calls f(rows) with a DepthRows<std::uint16_t> for a CV_16UC1 image, a DepthRows<float>
// otherwise (check isDepthImage first); one templated loop reads either.
template <class F>
decltype(auto) visitDepthRows(DepthView depth, F&& f) {
  if (depth.image.type() == CV_16UC1)
    return f(DepthRows<std::uint16_t>{&depth.image, depth.metres_per_unit});
  return f(DepthRows<float>{&depth.image, 0.0f});
}

// The image as CV_32FC1 metres into `out`: a CV_32FC1 image is shared, not copied; a
// CV_16UC1 one is converted pixel by pixel as metres() does (`out` keeps its memory when it
// has the size and nobody else holds it). For whole-image work (pictures, resizing).
void depthMetres(DepthView depth, cv::Mat& out);
cv::Mat depthMetres(DepthView depth);

}  // namespace lvdot
