#include "db3_writer.hpp"

#include <sqlite3.h>

#include <filesystem>
#include <stdexcept>

namespace lvdot::ros1::db3 {

Writer::Writer(const std::string& path, WriterOptions options) : path_(path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);  // a new file, not rows added to an old one
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("db3 '" + path + "': cannot create it");
  }
  try {
    exec("PRAGMA journal_mode=MEMORY");
    exec("PRAGMA synchronous=OFF");
    if (options.metadata) {
      exec("CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL)");
      exec("INSERT INTO schema VALUES (3, 'humble')");
      exec(
          "CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, "
          "metadata TEXT NOT NULL)");
    }
    exec(
        "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
        "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL)");
    exec(
        "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp "
        "INTEGER NOT NULL, data BLOB NOT NULL)");
    exec("CREATE INDEX timestamp_idx ON messages (timestamp ASC)");
    exec("BEGIN TRANSACTION");
    if (sqlite3_prepare_v2(db_, "INSERT INTO messages (topic_id, timestamp, data) VALUES (?, ?, ?)",
                           -1, &insert_, nullptr) != SQLITE_OK)
      fail("cannot prepare the insert");
  } catch (...) {
    sqlite3_finalize(insert_);
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

Writer::~Writer() {
  try {
    close();
  } catch (const std::exception&) {  // a destructor must not throw
  }
}

void Writer::fail(const std::string& what) {
  throw std::runtime_error("db3 '" + path_ + "': " + what + ": " + sqlite3_errmsg(db_));
}

void Writer::exec(const char* sql) {
  if (sqlite3_exec(db_, sql, nullptr, nullptr, nullptr) != SQLITE_OK) fail(sql);
}

std::int64_t Writer::topic(const std::string& topic, const std::string& type) {
  const auto it = topics_.find(topic);
  if (it != topics_.end()) return it->second;
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db_,
                     "INSERT INTO topics (name, type, serialization_format, offered_qos_profiles) "
                     "VALUES (?, ?, 'cdr', '')",
                     -1, &s, nullptr);
  sqlite3_bind_text(s, 1, topic.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 2, type.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(s);
  sqlite3_finalize(s);
  if (rc != SQLITE_DONE) fail("cannot add topic " + topic);
  return topics_[topic] = sqlite3_last_insert_rowid(db_);
}

void Writer::write(std::int64_t topic, std::uint64_t timestamp, const std::uint8_t* data,
                   std::size_t size) {
  if (!db_) throw std::runtime_error("db3 '" + path_ + "': written after close()");
  sqlite3_reset(insert_);
  sqlite3_bind_int64(insert_, 1, topic);
  sqlite3_bind_int64(insert_, 2, static_cast<sqlite3_int64>(timestamp));
  sqlite3_bind_blob64(insert_, 3, data, size, SQLITE_STATIC);
  if (sqlite3_step(insert_) != SQLITE_DONE) fail("cannot add a message");
}

void Writer::close() {
  if (!db_) return;
  sqlite3_finalize(insert_);
  insert_ = nullptr;
  const int rc = sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr);
  const std::string why = sqlite3_errmsg(db_);
  sqlite3_close(db_);
  db_ = nullptr;
  if (rc != SQLITE_OK) throw std::runtime_error("db3 '" + path_ + "': cannot commit: " + why);
}

}  // namespace lvdot::ros1::db3
