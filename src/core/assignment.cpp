#include "lvdot/core/assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lvdot {

namespace {

// Shortest augmenting path Hungarian algorithm for an n x m matrix with n <= m
// (potentials u, v; p[j] = row assigned to column j, 1-based with column 0 as sentinel).
std::vector<int> hungarian(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(a.cols());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<char> used(m + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(n, -1);
  for (int j = 1; j <= m; ++j)
    if (p[j] != 0) row_to_col[p[j] - 1] = j - 1;
  return row_to_col;
}

}  // namespace

std::vector<std::pair<int, int>> solveAssignment(const Eigen::MatrixXd& cost, double forbidden) {
  std::vector<std::pair<int, int>> pairs;
  if (cost.rows() == 0 || cost.cols() == 0) return pairs;
  const bool transpose = cost.rows() > cost.cols();
  Eigen::MatrixXd a = transpose ? Eigen::MatrixXd(cost.transpose()) : cost;
  // Forbidden pairs get a cost larger than any sum of allowed ones, so the optimum never
  // trades an allowed pair for a forbidden one; they are dropped afterwards.
  double max_allowed = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double c = a.data()[i];
    if (std::isfinite(c) && c < forbidden) max_allowed = std::max(max_allowed, std::abs(c));
  }
  const double big = (max_allowed + 1.0) * static_cast<double>(a.rows() + 1) * 2.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    double& c = a.data()[i];
    if (!std::isfinite(c) || c >= forbidden) c = big;
  }
  const std::vector<int> match = hungarian(a);
  for (int r = 0; r < static_cast<int>(match.size()); ++r) {
    const int c = match[r];
    if (c < 0 || a(r, c) >= big) continue;
    pairs.emplace_back(transpose ? c : r, transpose ? r : c);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

std::vector<std::pair<int, int>> solveAssignmentOptional(const Eigen::MatrixXd& cost,
                                                         double forbidden, double unpaired) {
  std::vector<std::pair<int, int>> pairs;
  if (cost.rows() == 0 || cost.cols() == 0) return pairs;
  // A pair's gain over leaving both out is cost - unpaired < 0; a pair with no gain (or a
  // forbidden one) costs 0, the same as leaving it out. A full assignment of these costs
  // is then an optimal optional one once its zero-cost pairs are dropped.
  const bool transpose = cost.rows() > cost.cols();
  Eigen::MatrixXd a = transpose ? Eigen::MatrixXd(cost.transpose()) : cost;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    double& c = a.data()[i];
    c = std::isfinite(c) && c < forbidden ? std::min(c - unpaired, 0.0) : 0.0;
  }
  const std::vector<int> match = hungarian(a);
  for (int r = 0; r < static_cast<int>(match.size()); ++r) {
    const int c = match[r];
    if (c < 0 || !(a(r, c) < 0.0)) continue;
    pairs.emplace_back(transpose ? c : r, transpose ? r : c);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace lvdot
