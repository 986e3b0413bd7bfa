#pragma once
// The sensor's frame period as the tracker sees it: the median of its last few positive
// steps between stamps. Windows in seconds become frame counts through it (a vote needs
// the fraction of the frames a window holds at this rate), and durations are compared
// with just under half of it as a tolerance (stampSlack), so that stamps landing on a
// window's edge (0.1 * 5 in floating point, a few ms of jitter) fall on the same side at
// every rate. A median, not the last step: one gap in the stream (a dropped frame, a bag
// paused) does not change it.
#include <algorithm>
#include <array>
#include <cstddef>

namespace lvdot {

// Tolerance of a comparison of durations with a window: 0.45 of a frame. Under half, so that
// a window holding a half-integer number of frames (0.5 s at 15 Hz: 7.5) is not decided by
// rounding errors: the frame 7 back (0.467 s) is inside, the 8th (0.533 s) is not.
inline double stampSlack(double period) {
  return 0.45 * std::max(period, 0.0);
}

class FramePeriod {
 public:
  // One step of the tracker's clock; steps <= 0 (repeated or older stamps) say nothing.
  void add(double step);
  // Seconds per frame; 0 before the first positive step.
  double seconds() const { return seconds_; }
  void clear() { *this = FramePeriod{}; }

 private:
  static constexpr std::size_t kSteps = 9;  // odd: the median is one of them
  std::array<double, kSteps> steps_{};
  std::size_t count_ = 0, next_ = 0;
  double seconds_ = 0.0;
};

}  // namespace lvdot
