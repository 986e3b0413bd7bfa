#pragma once
// BagReader's state, shared by its streaming (bag_reader.cpp) and its answers about the bag
// (bag_reader_queries.cpp).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bag_setup.hpp"
#include "lvdot_ros/bag_reader.hpp"
#include "lvdot_ros/livox.hpp"
#include "lvdot_ros/reorder_buffer.hpp"
#include "lvdot_ros/tf_poses.hpp"
#include "message_source.hpp"
#include "reused_buffers.hpp"

namespace lvdot::ros1 {

namespace detail {
// What the reader does with a topic's messages.
enum class Role {
  kLidar,
  kLivox,
  kDepth,
  kDepthCompressed,
  kColor,
  kColorCompressed,
  kOdometry,
  kPose,
  kTf
};
}  // namespace detail

struct BagReader::Impl {
  std::string path;
  BagReaderOptions options;
  std::unique_ptr<detail::MessageSource> source;
  std::vector<TopicInfo> topics;
  detail::TopicPlan plan;
  detail::BagRig rig;
  struct Stream {
    detail::Role role;
    int camera = 0;
  };
  std::map<std::string, Stream> roles;
  std::map<std::string, TopicCounts> counts;
  std::map<const detail::Connection*, LivoxDecoder> livox;  // by connection: its definition
  std::optional<TfPoses> tf;
  detail::DepthBuffers depth_buffers;
  ReorderBuffer buffer;
  double begin = 0.0, end = 0.0, now = 0.0;
  bool ended = false, finished = false;
  std::optional<std::string> error;  // damage met while streaming, thrown once drained

  Impl(const std::string& p, BagReaderOptions o)
      : path(p), options(std::move(o)), buffer(options.reorder_window) {}

  void accept(const detail::RawMessage& raw);
  SensorMessage convert(Stream stream, const detail::RawMessage& raw);
  std::vector<SensorMessage> convertTf(const detail::RawMessage& raw);
  void countUnused();
  void countUnreached();
};

}  // namespace lvdot::ros1
