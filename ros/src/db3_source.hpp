#pragma once
// A rosbag2 sqlite3 file (.db3) as a MessageSource: table `topics` (id, name, type,
// serialization_format) and table `messages` (id, topic_id, timestamp in ns, data as a
// CDR blob). The message keys are read and sorted up front (a few bytes each), the blobs
// one by one as they are streamed.
#include <set>

#include "message_source.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace lvdot::ros1::detail {

class Db3Source : public MessageSource {
 public:
  // Throws BagError naming the file when it is not sqlite3, lacks the topics or messages
  // table, or has a topic of a serialization format other than cdr.
  explicit Db3Source(const std::string& path);
  ~Db3Source() override;

  std::vector<RawMessage> first(const std::string& topic, std::size_t max) override;
  void stream(const std::vector<std::string>& topics) override;
  std::optional<RawMessage> next() override;
  std::string where(const RawMessage& raw) const override;

 private:
  struct Key {
    StreamOrder order;  // order = the row id
    const Connection* connection = nullptr;
  };
  void readTopics();
  void readCounts();
  RawMessage fetch(const Key& key);
  const Connection& topicOf(std::int64_t row, std::int64_t topic) const;  // checked
  [[noreturn]] void fail(const std::string& what) const;

  sqlite3* db_ = nullptr;
  sqlite3_stmt* blob_ = nullptr;               // SELECT data FROM messages WHERE id = ?
  std::map<std::int64_t, Connection> topics_;  // by topic id; stable addresses
  std::vector<Key> keys_;
  std::size_t next_ = 0;
  bool streaming_ = false;
};

}  // namespace lvdot::ros1::detail
