#pragma once
// Where BagReader gets serialized messages from: a ROS1 bag (BagSource), an MCAP file
// (McapSource), a rosbag2 sqlite3 file (Db3Source) or a rosbag2 folder of either
// (FolderSource). Each gives the same summary (topics, types, counts, time span), the
// first messages of a topic, and a stream of chosen topics in receive-time order.
#include <ros/serialization.h>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cdr_msgs.hpp"
#include "lvdot_ros/bag_reader.hpp"

namespace lvdot::ros1::detail {

// How a message's bytes are serialized: ROS1's wire format, or ROS 2's CDR (XCDR1, its
// 4-byte encapsulation header first).
enum class Encoding { kRos1, kCdr };

struct Connection {
  std::string topic, type, md5;  // type as ROS1 names it ("sensor_msgs/Image"); md5 "*": none
  std::string definition;        // the message definition text the recorder stored
  Encoding encoding = Encoding::kRos1;
};

// A serialized message. Its bytes stay where the chunk was decoded (the chunk lives while
// a message from it does), so a 600 KB image is not copied on its way to a decoder.
struct RawMessage {
  const Connection* connection = nullptr;       // owned by the source
  double bag_time = 0.0;                        // receive time, seconds
  std::shared_ptr<const std::uint8_t[]> owner;  // the buffer `bytes` lies in
  const std::uint8_t* bytes = nullptr;
  std::size_t size = 0;
  Encoding encoding = Encoding::kRos1;
  std::uint64_t position = 0;  // where the message is, as the source's where() tells it
};

// A chunk record: where it is and the receive times of its messages (ns).
struct ChunkSpan {
  std::uint64_t pos = 0;
  std::uint64_t start = 0, end = 0;
};

struct BagSummary {
  std::vector<TopicInfo> topics;           // type and count of each topic's first connection
  std::map<std::string, std::string> md5;  // by topic
  double begin = 0.0, end = 0.0;           // bag time span
  std::map<std::uint32_t, Connection> connections;  // by the file's connection id
  std::vector<ChunkSpan> chunks;                    // in file order
};

// Nanoseconds as seconds, as ROS1 does it (sec + nsec·1e-9), so a time read from any of
// the formats is the same double.
inline double secondsOf(std::uint64_t ns) {
  return static_cast<double>(ns / 1000000000u) + static_cast<double>(ns % 1000000000u) * 1e-9;
}

// Streamed messages leave in this order: receive time, then topic (so the order does not
// depend on how the file interleaves topics), then the order they were decoded in.
struct StreamOrder {
  std::uint64_t time = 0;  // ns
  const std::string* topic = nullptr;
  std::uint64_t order = 0;
  bool operator>(const StreamOrder& b) const {
    if (time != b.time) return time > b.time;
    if (*topic != *b.topic) return *topic > *b.topic;
    return order > b.order;
  }
};

class MessageSource {
 public:
  virtual ~MessageSource() = default;
  const std::string& path() const { return path_; }
  const BagSummary& summary() const { return summary_; }
  // False: the file's index (summary section) was missing or unreadable and was rebuilt by
  // a scan.
  bool indexed() const { return indexed_; }
  // Damage the first scan found; with an index, damage shows only when streaming meets it.
  const std::string& damage() const { return damage_; }
  // Up to `max` messages of `topic` from the start of the file (small topics, up front).
  virtual std::vector<RawMessage> first(const std::string& topic, std::size_t max) = 0;
  // Starts streaming the given topics from the start, merged in StreamOrder.
  virtual void stream(const std::vector<std::string>& topics) = 0;
  // The next streamed message; none at the end; BagError naming the file at damage, once
  // the messages decoded before it are out.
  virtual std::optional<RawMessage> next() = 0;
  // Where `raw` lies ("file 'x': chunk at byte 4096, message at byte 120"), for errors.
  virtual std::string where(const RawMessage& raw) const = 0;

 protected:
  explicit MessageSource(std::string path) : path_(std::move(path)) {}
  // Filled by the source's constructor.
  std::string path_;
  BagSummary summary_;
  bool indexed_ = true;
  std::string damage_;
};

// The source for `path` by what it is: a folder (rosbag2: metadata.yaml and its files) or
// its metadata.yaml, a file ending in .mcap or .db3, else a ROS1 bag. Throws BagError
// naming the file.
std::unique_ptr<MessageSource> openMessageSource(const std::string& path);

// ROS deserialization of a message of type M, or CDR's. Data too short for it throws
// ConversionError naming the topic (ROS's own StreamOverrunException says only "Buffer
// Overrun"), cdr::Truncated for CDR.
template <typename M>
M decode(const RawMessage& raw) {
  M message;
  if (raw.encoding == Encoding::kCdr) {
    if constexpr (requires(const std::uint8_t* p, M& m) { cdr::read(p, std::size_t{0}, m); })
      cdr::read(raw.bytes, raw.size, message);
    else
      throw ConversionError("no CDR decoder for " + raw.connection->type);
    return message;
  }
  ros::serialization::IStream stream(const_cast<std::uint8_t*>(raw.bytes),
                                     static_cast<std::uint32_t>(raw.size));
  try {
    ros::serialization::deserialize(stream, message);
  } catch (const ros::serialization::StreamOverrunException&) {
    throw ConversionError(raw.connection->topic + ": " + raw.connection->type + " message of " +
                          std::to_string(raw.size) + " bytes ends inside a field");
  }
  return message;
}

}  // namespace lvdot::ros1::detail
