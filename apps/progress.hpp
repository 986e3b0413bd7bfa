#pragma once
// A one-line progress bar on stderr for long runs: percent, frames per second, time left.
// Silent when stderr is not a terminal (logs and CI stay clean).
#include <unistd.h>
#include <chrono>
#include <cstdio>

namespace lvdot::cli {

class Progress {
 public:
  explicit Progress(bool wanted = true)
      : enabled_(wanted && isatty(STDERR_FILENO) == 1), start_(Clock::now()), last_(start_) {}
  ~Progress() { finish(); }

  // `fraction` of the input done (0…1) and frames produced so far; redrawn at most 5×/s.
  void update(double fraction, long frames) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double left = fraction > 1e-6 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    const int filled = static_cast<int>(fraction * kWidth + 0.5);
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\r[%s] %5.1f%%  %7.1f frames/s  %5.0f s left ", bar, 100.0 * fraction,
                 elapsed > 0 ? frames / elapsed : 0.0, left);
    drawn_ = true;
  }
  void finish() {
    if (drawn_) std::fprintf(stderr, "\n");
    drawn_ = false;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr int kWidth = 30;
  bool enabled_;
  bool drawn_ = false;
  Clock::time_point start_, last_;
};

}  // namespace lvdot::cli
