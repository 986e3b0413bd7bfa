#pragma once
// The sinks of `lvdot run` and `lvdot demo` (--video, --record): each input message and
// output frame goes to every one, the tracks never come back from them.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "lvdot/io/result_sink.hpp"
#include "lvdot/pipeline/pipeline_state.hpp"
#include "progress.hpp"

namespace lvdot::cli {

// The terminal's progress bar as a sink, for a run that has none of its own (`lvdot demo
// --video`): the input's fraction and the frames out so far.
class ProgressSink : public ResultSink {
 public:
  bool takes(const SensorMessage&) const override { return true; }
  void message(const SensorMessage&, double progress) override { bar_.update(progress, frames_); }
  void frame(const ObstacleFrame&, std::shared_ptr<const Cloud>) override { ++frames_; }
  void finish() override { bar_.finish(); }

 private:
  Progress bar_;
  long frames_ = 0;
};

// A sink that fails (a full disk) does not stop the run: the sinks are dropped, the tracks
// go on, and finish() throws the first error.
class RunSinks {
 public:
  void add(std::unique_ptr<ResultSink> sink) { sinks_.push_back(std::move(sink)); }
  bool empty() const { return sinks_.empty(); }

  void message(const SensorMessage& message, double progress) {
    guard([&] {
      for (auto& s : sinks_)
        if (s->takes(message)) s->message(message, progress);
    });
  }
  // Frames just out of the pipeline; `last` its newest tick (whose cloud they are drawn with).
  void frames(const std::vector<ObstacleFrame>& frames, const FrameSnapshot& last) {
    if (sinks_.empty() || frames.empty()) return;
    if (!cloud_ || last.stamp != cloud_stamp_) {  // shared by the sinks, copied once a tick
      cloud_ = std::make_shared<const Cloud>(last.cloud);
      cloud_stamp_ = last.stamp;
    }
    guard([&] {
      for (const ObstacleFrame& f : frames)
        for (auto& s : sinks_) s->frame(f, cloud_);
    });
  }
  void finish() {
    guard([&] {
      for (auto& s : sinks_) s->finish();
    });
    if (!error_.empty()) throw std::runtime_error(error_);
  }

 private:
  template <typename F>
  void guard(F&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      if (error_.empty()) error_ = e.what();
      sinks_.clear();
    }
  }

  std::vector<std::unique_ptr<ResultSink>> sinks_;
  std::shared_ptr<const Cloud> cloud_;
  double cloud_stamp_ = -1.0;
  std::string error_;
};

}  // namespace lvdot::cli
