#pragma once
// An MCAP file (ros2msg or ros1msg schemas, cdr or ros1 messages) as a MessageSource. Its
// summary section (statistics, channels, chunk indexes) gives topics, counts and time
// span; without one (a recording cut short) one scan of the chunks does. Messages are
// read chunk by chunk, the chunks in the order of their first log time, merged by log
// time as BagSource does.
#include <map>
#include <set>

#include "mcap_format.hpp"
#include "message_source.hpp"

namespace lvdot::ros1::detail {

class McapSource : public MessageSource {
 public:
  // Throws BagError naming the file (and the record and its offset) when it is not MCAP,
  // or has a channel without a schema or with a message encoding other than cdr or ros1.
  explicit McapSource(const std::string& path);
  ~McapSource() override;

  std::vector<RawMessage> first(const std::string& topic, std::size_t max) override;
  void stream(const std::vector<std::string>& topics) override;
  std::optional<RawMessage> next() override;
  std::string where(const RawMessage& raw) const override;

 private:
  struct Pending {
    StreamOrder order;
    RawMessage message;
  };
  struct Later {
    bool operator()(const Pending& a, const Pending& b) const { return a.order > b.order; }
  };
  struct Chunk {
    std::shared_ptr<const std::uint8_t[]> records;
    std::size_t size = 0;
  };
  // One record's content at `pos` (opcode and length checked against the file).
  std::unique_ptr<std::uint8_t[]> record(std::uint64_t pos, std::uint8_t& op,
                                         std::uint64_t& length);
  bool readSummary();
  void scan();
  void addSchema(const mcap::Schema& schema);
  void addChannel(const mcap::Channel& channel, std::uint64_t pos);
  Chunk loadChunk(std::uint64_t pos);
  // Calls `each` for every message of the decoded chunk (channels and schemas in it added).
  template <typename F>
  void eachMessage(const Chunk& chunk, std::uint64_t pos, F each);
  void finishSummary(const std::map<std::uint16_t, std::uint64_t>& counts);
  std::string at(std::uint64_t pos) const;  // "mcap 'path': record at byte pos"

  int fd_ = -1;
  std::uint64_t file_size_ = 0;
  std::map<std::uint16_t, mcap::Schema> schemas_;
  std::map<std::uint16_t, Connection> channels_;  // stable addresses
  std::set<std::string> streamed_;
  bool streaming_ = false;
  std::vector<ChunkSpan> order_;
  std::size_t next_chunk_ = 0;
  std::vector<Pending> pending_;
  std::uint64_t loaded_ = 0;
  std::string stream_error_;
};

}  // namespace lvdot::ros1::detail
