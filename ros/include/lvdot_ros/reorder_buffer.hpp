#pragma once
// Puts messages that a bag holds in receive-time order into header-stamp order, holding
// each for a bounded window of bag time.
#include <cstdint>
#include <deque>
#include <optional>

#include "lvdot_ros/bag_message.hpp"

namespace lvdot::ros1 {

class ReorderBuffer {
 public:
  // `window`: seconds of bag (receive) time a message is held before it is released.
  explicit ReorderBuffer(double window = 0.5) : window_(window) {}

  // Adds a message received at `bag_time` on `topic`. Returns false, and drops it, when its
  // stamp is older than one already released: it came later than the window allows.
  bool push(SensorMessage message, double bag_time, std::string topic = {});
  // The message with the smallest stamp (ties: first pushed), with its topic, once it has
  // been held for the window at bag time `now`; with `all`, whatever is left, in stamp order.
  std::optional<BagMessage> pop(double now, bool all = false);

  std::size_t size() const { return heap_.size(); }
  bool empty() const { return heap_.empty(); }

 private:
  struct Entry {
    double stamp, bag_time;
    std::uint64_t seq;
    BagMessage message;
  };
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const {
      return a.stamp != b.stamp ? a.stamp > b.stamp : a.seq > b.seq;
    }
  };

  double window_;
  // A min-heap by (stamp, seq) under Later; a deque, as growing it moves no entry (a
  // DepthFrame's cv::Mat is not nothrow-movable, so a vector would copy them all).
  std::deque<Entry> heap_;
  std::uint64_t seq_ = 0;
  std::optional<double> released_;  // stamp of the last message out
};

}  // namespace lvdot::ros1
