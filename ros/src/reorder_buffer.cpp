#include "lvdot_ros/reorder_buffer.hpp"

#include <algorithm>
#include <utility>

namespace lvdot::ros1 {

bool ReorderBuffer::push(SensorMessage message, double bag_time, std::string topic) {
  const double stamp = stampOf(message);
  if (released_ && stamp < *released_) return false;
  heap_.push_back(Entry{stamp, bag_time, seq_++, {std::move(message), std::move(topic)}});
  std::push_heap(heap_.begin(), heap_.end(), Later{});
  return true;
}

std::optional<BagMessage> ReorderBuffer::pop(double now, bool all) {
  if (heap_.empty()) return std::nullopt;
  if (!all && now - heap_.front().bag_time < window_) return std::nullopt;
  std::pop_heap(heap_.begin(), heap_.end(), Later{});
  Entry top = std::move(heap_.back());
  heap_.pop_back();
  released_ = top.stamp;
  return std::move(top.message);
}

}  // namespace lvdot::ros1
