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
#include "message_source.hpp"

namespace lvdot::ros1::detail {

// The summary from the bag's index; throws BagError when rosbag cannot open the bag.
BagSummary readIndex(const std::string& path);

class RecordScanner;
struct ScannedMessage;

class BagSource : public MessageSource {
 public:
  // Throws BagError naming the file when it is not a bag at all.
  explicit BagSource(const std::string& path);
  ~BagSource() override;

  // Up to `max` messages of `topic` from the start of the file (small topics, up front).
  std::vector<RawMessage> first(const std::string& topic, std::size_t max) override;
  // Starts streaming the given topics from the start, merged in receive-time order
  // whatever order the chunks hold: chunks are decoded lazily, in the order of their first
  // receive time, so memory holds only the chunks that overlap in time.
  void stream(const std::vector<std::string>& topics) override;
  // The next streamed message; none at the end; BagError naming the file at damage, once
  // the messages decoded before it are out.
  std::optional<RawMessage> next() override;
  std::string where(const RawMessage& raw) const override;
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

}  // namespace lvdot::ros1::detail
