#pragma once
// Azimuth and elevation bins of directions around an origin, as RangeImage keeps them:
// bin row * cols + col with col = (atan2f(y, x) + π) / step and row = (asinf(z / r) + π / 2)
// / step, each in float. `of` gives exactly `exactOf`'s bins without the two library calls
// for most directions: each bin edge is known as the float atan2f (asinf) value where the
// formula steps, and a direction is put on one side of an edge by a cross product (by z / r)
// when it lies clearly on that side, farther than the functions' rounding error; the few
// directions within 1e-5 rad of an edge take the formula itself.
#include <Eigen/Core>
#include <vector>

namespace lvdot {

class AngularBins {
 public:
  AngularBins() = default;
  explicit AngularBins(double bin_deg);  // degrees per bin (at least 0.1)
  double binDegrees() const { return bin_deg_; }
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  // The bin of direction d whose float length d.norm() is `range` (> 0, finite).
  int of(const Eigen::Vector3f& d, float range) const;
  int exactOf(const Eigen::Vector3f& d, float range) const;

 private:
  int exactCol(float azimuth) const;    // azimuth: atan2f's value
  int exactRow(float elevation) const;  // elevation: asinf's value
  int fastCol(float x, float y) const;  // -1: too near an edge to tell
  int fastRow(float sine) const;        // -1: too near an edge to tell

  double bin_deg_ = 0.0;
  float inv_bin_ = 1.0f;  // bins per radian
  int cols_ = 0, rows_ = 0;
  // Edge k (1 .. cols - 1): the smallest atan2f value in column k, as a unit vector.
  std::vector<double> col_cos_, col_sin_;
  // Edge k (1 .. rows - 1): the sine of the smallest asinf value in row k.
  std::vector<double> row_sine_;
  std::vector<int> col_guess_, row_guess_;  // a first guess by pseudo-angle / sine cell
};

}  // namespace lvdot
