#pragma once
// Where a run's results go besides tracks.jsonl (a video, a results bag): a sink sees
// every input message and every output frame, and never feeds anything back, so the
// tracks are the same with or without it.
#include <cstddef>
#include <memory>

#include "lvdot/core/messages.hpp"
#include "lvdot/core/types.hpp"

namespace lvdot {

class ResultSink {
 public:
  virtual ~ResultSink() = default;
  // Whether message() wants this message at all (on a thread of its own, the others are not
  // copied there). Must be safe to call from another thread.
  virtual bool takes(const SensorMessage& message) const = 0;
  // Each input message it takes in the order read, with the fraction of the input read so far.
  virtual void message(const SensorMessage& message, double progress) = 0;
  // Each output frame, with the world cloud of the fusion tick it came from (may be null).
  virtual void frame(const ObstacleFrame& frame, std::shared_ptr<const Cloud> cloud) = 0;
  // End of the input: writes what still waits and closes. Throws std::runtime_error (naming
  // the file) when something could not be written.
  virtual void finish() = 0;
};

// `sink` on a thread of its own: calls are queued (at most `capacity` waiting; a full queue
// makes the caller wait) and run in order there. An exception there is thrown again by the
// next call or by finish().
std::unique_ptr<ResultSink> onOwnThread(std::unique_ptr<ResultSink> sink,
                                        std::size_t capacity = 64);

}  // namespace lvdot
