#pragma once
// The value ranges the configuration keys are checked against (config_fields.hpp).
#include <limits>

namespace lvdot::config_detail {

struct Range {
  double lo = std::numeric_limits<double>::lowest();
  double hi = std::numeric_limits<double>::max();
};
inline constexpr Range kAny{};
inline constexpr Range kPositive{1e-9, std::numeric_limits<double>::max()};
inline constexpr Range kNonNegative{0.0, std::numeric_limits<double>::max()};
inline constexpr Range kUnit{0.0, 1.0};

}  // namespace lvdot::config_detail
