#pragma once
// How far one input stream has come: its newest stamp and its period, from which the
// Synchronizer tells whether a frame can still get a message of that stream.
#include <array>
#include <cstddef>
#include <limits>

namespace lvdot {

class StreamWatermark {
 public:
  // Takes the stamp of the stream's next message; false (and no change) when it is not
  // after the newest one or not finite.
  bool advance(double stamp);
  bool started() const { return count_ > 0; }
  double newest() const { return newest_; }
  // The shortest of the recent intervals (0 until there is one): dropped frames lengthen
  // intervals, so the shortest is the period, and jitter only makes it shorter.
  double period() const;

  // No message stamped before `t` is still to come: the newest stamp has reached t, or the
  // next, a period after the newest, is due after t (with a tenth of a period for jitter).
  bool covers(double t) const;
  // The stream's message nearest `t` is in: one stamped at or after t, or one so shortly
  // before t that the next, a period later, will be farther from t.
  bool nearestKnown(double t) const;

 private:
  static constexpr std::size_t kIntervals = 16;
  double newest_ = -std::numeric_limits<double>::infinity();
  std::array<double, kIntervals> intervals_{};
  std::size_t count_ = 0;  // stamps taken
};

}  // namespace lvdot
