#pragma once
// Where BagReader gets serialized messages from. The bag's index (read with rosbag, then
// released: it holds an entry per message) gives topics, counts and time span; without a
// usable index one scan of the records does. The messages themselves are always read by
// RecordScanner, which checks every length: rosbag trusts its index and can crash on a
// corrupt one.
#include <ros/serialization.h>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "lvdot_ros/bag_reader.hpp"

namespace lvdot::ros1::detail {

struct Connection {
  std::string topic, type, md5;
  std::string definition;  // the message definition text the recorder stored
};

// A serialized message. Its bytes stay where the chunk was decoded (the chunk lives while
// a message from it does), so a 600 KB image is not copied on its way to a decoder.
struct RawMessage {
  const Connection* connection = nullptr;       // owned by the source
  double bag_time = 0.0;                        // receive time, seconds
  std::shared_ptr<const std::uint8_t[]> owner;  // the buffer `bytes` lies in
  const std::uint8_t* bytes = nullptr;
  std::size_t size = 0;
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
  std::map<std::uint32_t, Connection> connections;  // by the bag's connection id
  std::vector<ChunkSpan> chunks;                    // in file order
};

// The summary from the bag's index; throws BagError when rosbag cannot open the bag.
BagSummary readIndex(const std::string& path);

class RecordScanner;
struct ScannedMessage;

class BagSource {
 public:
  // Throws BagError naming the file when it is not a bag at all.
  explicit BagSource(const std::string& path);
  ~BagSource();

  const std::string& path() const { return path_; }
  const BagSummary& summary() const { return summary_; }
  bool indexed() const { return indexed_; }
  // Damage found by the first scan of an unindexed bag; with an index, damage shows only
  // when streaming reaches it.
  const std::string& damage() const { return damage_; }

  // Up to `max` messages of `topic` from the start of the file (small topics, up front).
  std::vector<RawMessage> first(const std::string& topic, std::size_t max);
  // Starts streaming the given topics from the start, merged in receive-time order
  // whatever order the chunks hold: chunks are decoded lazily, in the order of their first
  // receive time, so memory holds only the chunks that overlap in time.
  void stream(const std::vector<std::string>& topics);
  // The next streamed message; none at the end; BagError naming the file at damage, once
  // the messages decoded before it are out.
  std::optional<RawMessage> next();
  // Streamed messages decoded and waiting (the memory bound, for tests).
  std::size_t pending() const { return pending_.size(); }
  std::size_t pendingBytes() const { return pending_bytes_; }
  // Bytes of the decoded chunks still alive (held by waiting or handed-out messages).
  std::size_t liveChunkBytes();

 private:
  // A decoded message waiting for the merge; ordered by receive time, then topic (so the
  // order does not depend on how the bag interleaves topics), then position in the file.
  struct Pending {
    std::uint64_t time = 0;  // ns
    std::uint64_t order = 0;
    RawMessage message;
  };
  struct Later {
    bool operator()(const Pending& a, const Pending& b) const;
  };

  void scanSummary();
  void loadChunk(const ChunkSpan& chunk);
  const Connection& keep(const Connection& connection);
  RawMessage copyOf(const Connection& connection, const ScannedMessage& m);
  static constexpr std::size_t kCopiedBelow = 64 * 1024;
  std::size_t count(const std::string& topic) const;

  std::string path_;
  BagSummary summary_;
  bool indexed_ = false;
  std::string damage_;
  std::map<std::pair<std::string, std::string>, Connection> connections_;  // stable addresses
  std::set<std::string> streamed_;
  std::unique_ptr<RecordScanner> scanner_;
  std::vector<ChunkSpan> order_;  // chunks by first receive time
  std::size_t next_chunk_ = 0;
  std::vector<Pending> pending_;  // a min-heap under Later
  std::uint64_t loaded_ = 0;      // messages decoded so far, for Pending::order
  std::size_t pending_bytes_ = 0;
  std::vector<std::pair<std::weak_ptr<const std::uint8_t[]>, std::size_t>> chunks_;  // loaded
  std::string stream_error_;
};

// ROS deserialization of a message of type M; throws on data too short for it.
template <typename M>
M decode(const RawMessage& raw) {
  M message;
  ros::serialization::IStream stream(const_cast<std::uint8_t*>(raw.bytes),
                                     static_cast<std::uint32_t>(raw.size));
  ros::serialization::deserialize(stream, message);
  return message;
}

}  // namespace lvdot::ros1::detail
