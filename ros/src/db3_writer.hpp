#pragma once
// Writes a rosbag2 sqlite3 file (.db3) as ROS 2 Humble does: tables schema, metadata,
// topics (id, name, type, serialization_format, offered_qos_profiles) and messages (id,
// topic_id, timestamp, data), in one transaction.
#include <map>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace lvdot::ros1::db3 {

struct WriterOptions {
  bool metadata = true;  // the optional schema and metadata tables
};

class Writer {
 public:
  // Throws std::runtime_error naming the file when it cannot be created.
  explicit Writer(const std::string& path, WriterOptions options = {});
  ~Writer();  // closes (errors swallowed)

  // The topic id of `topic` (ROS 2 `type` name, e.g. sensor_msgs/msg/Image), added once.
  std::int64_t topic(const std::string& topic, const std::string& type);
  void write(std::int64_t topic, std::uint64_t timestamp, const std::uint8_t* data,
             std::size_t size);
  void close();

 private:
  void exec(const char* sql);
  [[noreturn]] void fail(const std::string& what);

  std::string path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
  std::map<std::string, std::int64_t> topics_;
};

}  // namespace lvdot::ros1::db3
