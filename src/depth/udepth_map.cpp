#include "lvdot/depth/udepth_map.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "lvdot/core/depth_pixels.hpp"

namespace lvdot {

namespace {

int oddAtLeastOne(int k) {
  return std::max(1, k | 1);
}

}  // namespace

UDepthBins binsOf(const UDepthConfig& config) {
  return {config.min_depth, config.max_depth, config.depth_bins};
}

void buildUDepthMap(DepthView view, const UDepthConfig& config, cv::Mat& counts,
                    cv::Mat& smoothed) {
  const cv::Mat& depth = view.image;
  const UDepthBins bins = binsOf(config);
  const int column_bin = std::max(1, config.column_bin);
  const int row_stride = std::max(1, config.row_stride);
  const int columns = (depth.cols + column_bin - 1) / column_bin;
  counts.create(std::max(bins.bins, 1), std::max(columns, 1), CV_32FC1);
  counts.setTo(0.0f);
  if (bins.valid() && isDepthImage(depth)) {
    const float lo = static_cast<float>(bins.min_depth), hi = static_cast<float>(bins.max_depth);
    const float scale = static_cast<float>(bins.bins / (bins.max_depth - bins.min_depth));
    const int last = bins.bins - 1;
    float* cells = counts.ptr<float>(0);
    const std::size_t bin_step = counts.step1();
    visitDepthRows(view, [&](const auto& rows) {
      for (int v = 0; v < depth.rows; v += row_stride) {
        const auto row = rows[v];
        for (int u0 = 0; u0 < depth.cols; u0 += column_bin) {
          float* column = cells + u0 / column_bin;  // one division per column group
          const int u1 = std::min(u0 + column_bin, depth.cols);
          for (int u = u0; u < u1; ++u) {
            const float z = row[u];
            if (!(z >= lo && z < hi)) continue;  // also drops NaN and holes (0)
            const int b = std::min(static_cast<int>((z - lo) * scale), last);
            column[static_cast<std::size_t>(b) * bin_step] += 1.0f;
          }
        }
      }
    });
  }
  const cv::Size kernel(oddAtLeastOne(config.blur_columns), oddAtLeastOne(config.blur_bins));
  cv::GaussianBlur(counts, smoothed, kernel, std::max(config.blur_sigma_columns, 0.0),
                   std::max(config.blur_sigma_bins, 0.0), cv::BORDER_REFLECT_101);
}

std::vector<float> obstacleThresholds(const UDepthConfig& config, const PinholeCamera& camera) {
  const UDepthBins bins = binsOf(config);
  std::vector<float> out(static_cast<std::size_t>(std::max(bins.bins, 0)));
  const double per_row = static_cast<double>(std::max(1, config.column_bin)) /
                         static_cast<double>(std::max(1, config.row_stride));
  for (int b = 0; b < bins.bins; ++b) {
    const double rows =
        std::min(camera.fy * config.min_obstacle_height / bins.center(b), 0.5 * camera.height);
    // Never below one sample: an empty cell must not count as an obstacle.
    out[b] = static_cast<float>(std::max(config.threshold_factor * rows * per_row, 1.0));
  }
  return out;
}

}  // namespace lvdot
