#include "lvdot/tracking/range_image.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lvdot {

void RangeImage::assign(const Cloud& points, const Eigen::Vector3d& origin, double bin_deg) {
  origin_ = origin.cast<float>();
  if (bins_.binDegrees() != bin_deg || bins_.cols() == 0) bins_ = AngularBins(bin_deg);
  ranges_.assign(static_cast<std::size_t>(bins_.cols()) * bins_.rows(),
                 std::numeric_limits<float>::infinity());
  for (const Point& p : points) {
    float r = 0.0f;
    const int b = bin(p - origin_, &r);
    if (b >= 0 && r < ranges_[b]) ranges_[b] = r;
  }
}

int RangeImage::bin(const Eigen::Vector3f& d, float* range) const {
  *range = d.norm();
  if (!(*range > 1e-3f) || !std::isfinite(*range)) return -1;
  return bins_.of(d, *range);
}

RangeImage::Seen RangeImage::seen(const Point& p, double tolerance) const {
  if (ranges_.empty()) return Seen::kUnknown;
  float r = 0.0f;
  const int b = bin(p - origin_, &r);
  if (b < 0 || !std::isfinite(ranges_[b])) return Seen::kUnknown;
  return ranges_[b] < r - static_cast<float>(tolerance) ? Seen::kOccluded : Seen::kVisible;
}

}  // namespace lvdot
