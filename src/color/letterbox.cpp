#include "lvdot/color/letterbox.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace lvdot {

cv::Point2d Letterbox::toInput(const cv::Point2d& p) const {
  return {p.x * scale_x + pad_x, p.y * scale_y + pad_y};
}

cv::Point2d Letterbox::toImage(const cv::Point2d& q) const {
  return {(q.x - pad_x) / scale_x, (q.y - pad_y) / scale_y};
}

Letterbox letterboxFor(const cv::Size& image_size, int size) {
  Letterbox box;
  box.size = size;
  if (size <= 0 || image_size.width <= 0 || image_size.height <= 0) return box;
  const double s = std::min(static_cast<double>(size) / image_size.width,
                            static_cast<double>(size) / image_size.height);
  box.width = std::clamp(static_cast<int>(std::lround(image_size.width * s)), 1, size);
  box.height = std::clamp(static_cast<int>(std::lround(image_size.height * s)), 1, size);
  box.scale_x = static_cast<double>(box.width) / image_size.width;
  box.scale_y = static_cast<double>(box.height) / image_size.height;
  box.pad_x = (size - box.width) / 2;
  box.pad_y = (size - box.height) / 2;
  return box;
}

cv::Mat letterboxImage(const cv::Mat& image, const Letterbox& box, int grey) {
  cv::Mat canvas;
  letterboxInto(image, box, canvas, grey);
  return canvas;
}

void letterboxInto(const cv::Mat& image, const Letterbox& box, cv::Mat& canvas, int grey) {
  canvas.create(box.size, box.size, image.type());  // a no-op when it already is that
  canvas.setTo(cv::Scalar::all(grey));
  if (image.empty() || box.width <= 0 || box.height <= 0) return;
  cv::Mat inner = canvas(cv::Rect(box.pad_x, box.pad_y, box.width, box.height));
  cv::resize(image, inner, inner.size(), 0, 0, cv::INTER_LINEAR);  // writes into canvas
}

void rgbBlobInto(const cv::Mat& bgr, cv::Mat& blob) {
  CV_Assert(bgr.type() == CV_8UC3);
  const int rows = bgr.rows, cols = bgr.cols;
  const int shape[] = {1, 3, rows, cols};
  blob.create(4, shape, CV_32F);
  // blobFromImage converts to float, then multiplies by the scale as a float: the same here.
  const auto scale = static_cast<float>(1.0 / 255.0);
  float* r = blob.ptr<float>(0, 0);
  float* g = blob.ptr<float>(0, 1);
  float* b = blob.ptr<float>(0, 2);
  for (int y = 0; y < rows; ++y) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y);
    for (int x = 0; x < cols; ++x, p += 3) {
      *b++ = static_cast<float>(p[0]) * scale;
      *g++ = static_cast<float>(p[1]) * scale;
      *r++ = static_cast<float>(p[2]) * scale;
    }
  }
}

}  // namespace lvdot
