#pragma once
// What an earlier scan saw in each direction: the nearest return per angular bin around
// its sensor origin. It tells "this space was empty before" (a point that moved in) from
// "this space was hidden before" (a static surface that a passer-by uncovered), which a
// nearest-neighbour test alone cannot: uncovered walls look displaced.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "lvdot/core/cloud.hpp"
#include "lvdot/tracking/angular_bins.hpp"

namespace lvdot {

class RangeImage {
 public:
  RangeImage() = default;
  // `bin_deg` degrees per bin in azimuth and elevation; `points` in the world frame.
  void assign(const Cloud& points, const Eigen::Vector3d& origin, double bin_deg);

  enum class Seen {
    kUnknown,   // no return in that direction
    kOccluded,  // the earlier return was nearer: the place was hidden
    kVisible,   // the earlier ray reached the place (it was empty, or the same surface)
  };
  // How the earlier scan saw world point `p`; `tolerance` metres of range slack.
  Seen seen(const Point& p, double tolerance) const;
  bool empty() const { return ranges_.empty(); }

 private:
  int bin(const Eigen::Vector3f& d, float* range) const;
  Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();
  AngularBins bins_;           // rebuilt only when the bin size changes
  std::vector<float> ranges_;  // nearest return per bin, +inf when none
};

}  // namespace lvdot
