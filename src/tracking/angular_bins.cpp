#include "lvdot/tracking/angular_bins.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace lvdot {

namespace {

constexpr float kPi = 3.14159265358979f;
// Directions this near an edge (radians, or sine units) take the exact formula: far above
// atan2f's and asinf's errors (about 2e-7), far below a bin (1.7e-3 at 0.1°).
constexpr double kMargin = 1e-5;

// Floats ordered as integers (negative ones mirrored), for a binary search over them.
std::int64_t ordered(float f) {
  std::int32_t i;
  std::memcpy(&i, &f, sizeof(i));
  return i < 0 ? -static_cast<std::int64_t>(i & 0x7fffffff) : i;
}
float unordered(std::int64_t o) {
  const std::int32_t i = o < 0 ? static_cast<std::int32_t>(-o) | std::int32_t{INT32_MIN}
                               : static_cast<std::int32_t>(o);
  float f;
  std::memcpy(&f, &i, sizeof(f));
  return f;
}

// The smallest float in [lo, hi] where the non-decreasing `bin` reaches k (hi if none).
template <class Bin>
float firstReaching(int k, float lo, float hi, const Bin& bin) {
  std::int64_t a = ordered(lo), b = ordered(hi);
  while (a < b) {
    const std::int64_t m = a + (b - a) / 2;
    if (bin(unordered(m)) >= k)
      b = m;
    else
      a = m + 1;
  }
  return unordered(a);
}

// A pseudo-angle in [0, 4) that grows with the angle from +x (0 on +x, 1 on +y, 2 on -x, 3
// on -y): one division, no library call. Its slope against the angle lies in [0.5, 1], so
// a table over it of kCells cells holds at most one bin edge per cell.
float diamond(float x, float y) {
  if (y >= 0.0f) return x >= 0.0f ? y / (x + y) : 1.0f - x / (y - x);
  return x < 0.0f ? 2.0f - y / (-x - y) : 3.0f + x / (x - y);
}
constexpr int kCells = 8192;

// From `guess`, the bin b (0 .. n - 1) past edge b and before edge b + 1, where side(k)
// (k = 1 .. n - 1) says whether the direction lies past edge k (+1), before it (-1) or too
// near to tell (0). -1 when an edge is too near, or the guess was off by more than two.
template <class Side>
int settle(int guess, int n, const Side& side) {
  const auto at = [&](int k) { return k <= 0 ? 1 : (k >= n ? -1 : side(k)); };
  int b = guess;
  for (int moves = 0; moves < 3; ++moves) {
    const int below = at(b), above = at(b + 1);
    if (below == 0 || above == 0) return -1;
    if (below > 0 && above < 0) return b;
    b += below < 0 ? -1 : 1;
  }
  return -1;
}

}  // namespace

AngularBins::AngularBins(double bin_deg) : bin_deg_(bin_deg) {
  const double step = std::max(bin_deg, 0.1) * M_PI / 180.0;
  inv_bin_ = static_cast<float>(1.0 / step);
  cols_ = static_cast<int>(std::ceil(2.0 * M_PI / step));
  rows_ = static_cast<int>(std::ceil(M_PI / step));
  const auto col = [this](float a) { return exactCol(a); };
  const auto row = [this](float e) { return exactRow(e); };
  col_cos_.assign(static_cast<std::size_t>(cols_), 0.0);
  col_sin_.assign(static_cast<std::size_t>(cols_), 0.0);
  for (int k = 1; k < cols_; ++k) {
    const double a = firstReaching(k, -kPi, kPi, col);
    col_cos_[static_cast<std::size_t>(k)] = std::cos(a);
    col_sin_[static_cast<std::size_t>(k)] = std::sin(a);
  }
  row_sine_.assign(static_cast<std::size_t>(rows_), 0.0);
  for (int k = 1; k < rows_; ++k)
    row_sine_[static_cast<std::size_t>(k)] = std::sin(firstReaching(k, -kPi / 2, kPi / 2, row));
  // First guesses: the bin at each cell's start. A cell spans under 1e-3 rad of azimuth
  // (a bin is at least 1.7e-3), so a column guess is at most one off; near the poles a
  // sine cell may span more rows than the search below moves, and the formula decides.
  col_guess_.resize(kCells);
  row_guess_.resize(kCells);
  for (int i = 0; i < kCells; ++i) {
    const double t = 4.0 * i / kCells;  // diamond value -> a direction with it
    const int q = static_cast<int>(t);
    const double f = t - q;
    const double ux[] = {1.0 - f, -f, -(1.0 - f), f}, uy[] = {f, 1.0 - f, -f, -(1.0 - f)};
    col_guess_[static_cast<std::size_t>(i)] =
        exactCol(static_cast<float>(std::atan2(uy[q], ux[q])));
    row_guess_[static_cast<std::size_t>(i)] =
        exactRow(static_cast<float>(std::asin(std::clamp(-1.0 + 2.0 * i / kCells, -1.0, 1.0))));
  }
}

int AngularBins::exactCol(float azimuth) const {
  return std::min(static_cast<int>((azimuth + kPi) * inv_bin_), cols_ - 1);  // [0, 2π]
}

int AngularBins::exactRow(float elevation) const {
  return std::min(static_cast<int>((elevation + kPi / 2) * inv_bin_), rows_ - 1);  // [0, π]
}

int AngularBins::exactOf(const Eigen::Vector3f& d, float range) const {
  const int c = exactCol(std::atan2(d.y(), d.x()));
  const int r = exactRow(std::asin(std::clamp(d.z() / range, -1.0f, 1.0f)));
  return r * cols_ + c;
}

// Column c holds the directions at or past edge c and before edge c + 1. Which side of an
// edge a direction lies on is the sign of its cross product with the edge, asked to exceed
// kMargin times the direction's length.
int AngularBins::fastCol(float x, float y) const {
  if (y == 0.0f) return -1;  // ±0 decides between -π and π
  const double dx = x, dy = y, reach = kMargin * (std::abs(dx) + std::abs(dy));  // >= |d| kMargin
  const auto side = [&](int k) {
    const double cross =
        col_cos_[static_cast<std::size_t>(k)] * dy - col_sin_[static_cast<std::size_t>(k)] * dx;
    return cross > reach ? 1 : (cross < -reach ? -1 : 0);
  };
  const float t = diamond(x, y);
  int c = col_guess_[static_cast<std::size_t>(
      std::min(static_cast<int>(t * (kCells / 4)), kCells - 1))];
  // The cross products tell sides modulo 2π: the guess must be on y's side of ±π, which a
  // pseudo-angle rounded to 2 (y tiny against x < 0) is not.
  if (x < 0.0f && (y > 0.0f) != (c >= cols_ / 2)) c = y > 0.0f ? cols_ - 1 : 0;
  return settle(c, cols_, side);
}

int AngularBins::fastRow(float sine) const {
  if (!(std::abs(sine) < 0.999f)) return -1;  // the clamp and asin's steep ends
  const double s = sine;
  const auto side = [&](int k) {
    const double edge = row_sine_[static_cast<std::size_t>(k)];
    return s > edge + kMargin ? 1 : (s < edge - kMargin ? -1 : 0);
  };
  const int guess = row_guess_[static_cast<std::size_t>(
      std::min(static_cast<int>((sine + 1.0f) * (kCells / 2)), kCells - 1))];
  return settle(guess, rows_, side);
}

int AngularBins::of(const Eigen::Vector3f& d, float range) const {
  const float sine = d.z() / range;  // as exactOf computes it
  const int c = fastCol(d.x(), d.y());
  const int r = fastRow(sine);
  if (c < 0 || r < 0) return exactOf(d, range);
  return r * cols_ + c;
}

}  // namespace lvdot
