#include "lvdot/lidar/preprocess.hpp"

#include <cmath>

namespace lvdot {

namespace {

bool inRange(const Point& p, float lo2, float hi2) {
  const float r2 = p.squaredNorm();
  return (r2 >= lo2) & (r2 <= hi2);
}
bool inBand(const Point& p, double ground, double roof) {
  return (p.z() > ground) & (p.z() < roof);
}
// Whether a draw u in [0, 1) keeps a point at distance d: u < exp(−d/σ²), exactly, but
// mostly without exp (a third of the filter's time). For 0 <= y <= 1, exp(−y)
// lies in [T4(y) − y⁵/120, T4(y)], T4 the Taylor polynomial of degree 4 (Lagrange's
// remainder); only draws within that band, widened by far more than the rounding of T4
// and of exp, need exp itself.
bool keepDraw(double u, const Point& p, const Eigen::Vector3f& origin, double inv_sigma_sq) {
  const double y = static_cast<double>((p - origin).norm()) * inv_sigma_sq;
  constexpr double kRounding = 1e-12;
  const double t4 = 1.0 + y * (-1.0 + y * (0.5 + y * (-1.0 / 6.0 + y * (1.0 / 24.0))));
  const double lower = t4 - y * y * y * y * y / 120.0 - kRounding, upper = t4 + kRounding;
  // Branch-free but for the rare draws the bounds cannot decide: keeping is a coin toss a
  // branch would mispredict.
  const bool bounded = (y >= 0.0) & (y <= 1.0);
  if ((!bounded) | ((u >= lower) & (u < upper))) return u < std::exp(-y);
  return u < lower;
}
}  // namespace

Cloud rangeFilter(const Cloud& in, double min_range, double max_range, std::size_t* non_finite) {
  Cloud out;
  out.reserve(in.size());
  const float lo2 = static_cast<float>(min_range * min_range);
  const float hi2 = static_cast<float>(max_range * max_range);
  std::size_t bad = 0;
  for (const Point& p : in) {
    if (!p.allFinite()) {
      ++bad;
      continue;
    }
    if (inRange(p, lo2, hi2)) out.push_back(p);
  }
  if (non_finite) *non_finite += bad;
  return out;
}

Cloud transformCloud(const Cloud& in, const Pose& pose) {
  const Eigen::Matrix3f r = pose.linear().cast<float>();
  const Eigen::Vector3f t = pose.translation().cast<float>();
  Cloud out(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) out[i] = r * in[i] + t;
  return out;
}

Cloud heightBand(const Cloud& in, double ground, double roof) {
  Cloud out;
  out.reserve(in.size());
  for (const Point& p : in)
    if (inBand(p, ground, roof)) out.push_back(p);
  return out;
}

Cloud thinByDistance(const Cloud& in, const Eigen::Vector3d& origin, double sigma, Rng& rng) {
  if (!(sigma > 0.0)) return in;
  Cloud out;
  out.reserve(in.size());
  const Eigen::Vector3f o = origin.cast<float>();
  const double inv_s2 = 1.0 / (sigma * sigma);
  for (const Point& p : in)
    if (keepDraw(rng.uniform(), p, o, inv_s2)) out.push_back(p);
  return out;
}

void preprocessScan(const Cloud& in, const Pose& pose, const ScanFilterConfig& c, Rng& rng,
                    Cloud& out, std::size_t* non_finite) {
  const float lo2 = static_cast<float>(c.min_range * c.min_range);
  const float hi2 = static_cast<float>(c.max_range * c.max_range);
  const Eigen::Matrix3f r = pose.linear().cast<float>();
  const Eigen::Vector3f t = pose.translation().cast<float>();
  const double inv_s2 = c.sigma > 0.0 ? 1.0 / (c.sigma * c.sigma) : 0.0;
  // Two passes that write every point and advance the end only over the kept ones: which
  // points pass is data, not a pattern the branch predictor could learn. The first keeps
  // the points in range and band, the second thins them, one draw each, in scan order.
  out.resize(in.size());
  std::size_t bad = 0, banded = 0;
  for (const Point& p : in) {
    const bool finite = p.allFinite();
    bad += !finite;
    const Point w = r * p + t;
    out[banded] = w;
    banded += finite & inRange(p, lo2, hi2) & inBand(w, c.ground, c.roof);
  }
  std::size_t kept = 0;
  for (std::size_t k = 0; k < banded; ++k) {
    const Point w = out[k];
    out[kept] = w;
    kept += keepDraw(rng.uniform(), w, t, inv_s2);
  }
  out.resize(kept);
  if (non_finite) *non_finite += bad;
}

}  // namespace lvdot
