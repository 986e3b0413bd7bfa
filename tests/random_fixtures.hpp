#pragma once
// Random points for the tests, their draws sequenced: a constructor's arguments are evaluated
// in an order the compiler picks, so three draws there give other points under clang than
// under gcc. z first, then y, then x: the order gcc drew them in, which the fixtures were
// first made with.
#include "lvdot/core/cloud.hpp"
#include "lvdot/core/rng.hpp"

namespace lvdot::test {

// Uniform in [lo, hi] for x and y, [z_lo, z_hi] for z.
inline Point randomPoint(Rng& rng, double lo, double hi, double z_lo, double z_hi) {
  const double z = rng.uniform(z_lo, z_hi);
  const double y = rng.uniform(lo, hi);
  return Point(rng.uniform(lo, hi), y, z);
}

}  // namespace lvdot::test
