#include "lvdot/color/letterbox.hpp"

#include <algorithm>
#include <cmath>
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
  cv::Mat canvas(box.size, box.size, image.type(), cv::Scalar::all(grey));
  if (image.empty() || box.width <= 0 || box.height <= 0) return canvas;
  cv::Mat inner = canvas(cv::Rect(box.pad_x, box.pad_y, box.width, box.height));
  cv::resize(image, inner, inner.size(), 0, 0, cv::INTER_LINEAR);
  return canvas;
}

}  // namespace lvdot
