#include "db3_source.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <memory>

#include "cdr_msgs.hpp"

namespace lvdot::ros1::detail {

namespace {

// A prepared statement, finalized on scope exit.
struct Statement {
  sqlite3_stmt* s = nullptr;
  ~Statement() { sqlite3_finalize(s); }
};

std::string text(sqlite3_stmt* s, int column) {
  const unsigned char* t = sqlite3_column_text(s, column);
  return t ? reinterpret_cast<const char*>(t) : "";
}

}  // namespace

Db3Source::Db3Source(const std::string& path) : MessageSource(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw BagError("db3 '" + path + "': cannot open it: " + why);
  }
  try {
    readTopics();
    readCounts();
    if (sqlite3_prepare_v2(db_, "SELECT data FROM messages WHERE id = ?", -1, &blob_, nullptr) !=
        SQLITE_OK)
      fail("cannot read table messages");
  } catch (...) {
    sqlite3_finalize(blob_);
    sqlite3_close(db_);
    throw;
  }
}

Db3Source::~Db3Source() {
  sqlite3_finalize(blob_);
  sqlite3_close(db_);
}

void Db3Source::fail(const std::string& what) const {
  throw BagError("db3 '" + path_ + "': " + what + " (sqlite: " + sqlite3_errmsg(db_) + ")");
}

std::string Db3Source::where(const RawMessage& raw) const {
  return "db3 '" + path_ + "': table messages, row id " + std::to_string(raw.position);
}

void Db3Source::readTopics() {
  for (const char* table : {"topics", "messages"}) {
    Statement s;
    sqlite3_prepare_v2(db_, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?", -1,
                       &s.s, nullptr);
    if (!s.s) fail("not a rosbag2 sqlite3 file");
    sqlite3_bind_text(s.s, 1, table, -1, SQLITE_STATIC);
    if (sqlite3_step(s.s) != SQLITE_ROW)
      throw BagError("db3 '" + path_ + "': no table '" + std::string(table) +
                     "' (a rosbag2 sqlite3 file has tables topics and messages)");
  }
  Statement s;
  if (sqlite3_prepare_v2(db_, "SELECT id, name, type, serialization_format FROM topics ORDER BY id",
                         -1, &s.s, nullptr) != SQLITE_OK)
    fail("cannot read table topics");
  int rc = 0;
  while ((rc = sqlite3_step(s.s)) == SQLITE_ROW) {
    const std::int64_t id = sqlite3_column_int64(s.s, 0);
    Connection c;
    c.topic = text(s.s, 1);
    c.type = cdr::ros1Type(text(s.s, 2));
    c.md5 = std::string(1, '*');
    c.encoding = Encoding::kCdr;
    const std::string format = text(s.s, 3);
    if (format != "cdr")
      throw BagError("db3 '" + path_ + "': table topics, row id " + std::to_string(id) + " (" +
                     c.topic + ") has serialization format '" + format + "' (lvdot reads cdr)");
    topics_[id] = c;
  }
  if (rc != SQLITE_DONE) fail("cannot read table topics");
}

void Db3Source::readCounts() {
  Statement s;
  if (sqlite3_prepare_v2(db_,
                         "SELECT topic_id, COUNT(*), MIN(timestamp), MAX(timestamp) FROM messages "
                         "GROUP BY topic_id ORDER BY topic_id",
                         -1, &s.s, nullptr) != SQLITE_OK)
    fail("cannot read table messages");
  std::map<std::int64_t, std::uint64_t> counts;
  bool any = false;
  int rc = 0;
  while ((rc = sqlite3_step(s.s)) == SQLITE_ROW) {
    const std::int64_t id = sqlite3_column_int64(s.s, 0);
    if (!topics_.count(id))
      throw BagError("db3 '" + path_ + "': table messages has " +
                     std::to_string(sqlite3_column_int64(s.s, 1)) + " rows on topic id " +
                     std::to_string(id) + ", which table topics lacks");
    counts[id] = static_cast<std::uint64_t>(sqlite3_column_int64(s.s, 1));
    const auto lo =
        static_cast<std::uint64_t>(std::max<sqlite3_int64>(0, sqlite3_column_int64(s.s, 2)));
    const auto hi =
        static_cast<std::uint64_t>(std::max<sqlite3_int64>(0, sqlite3_column_int64(s.s, 3)));
    summary_.begin = any ? std::min(summary_.begin, secondsOf(lo)) : secondsOf(lo);
    summary_.end = any ? std::max(summary_.end, secondsOf(hi)) : secondsOf(hi);
    any = true;
  }
  if (rc != SQLITE_DONE) fail("cannot read table messages");
  std::map<std::string, std::size_t> index;
  for (const auto& [id, c] : topics_) {
    auto [it, added] = index.emplace(c.topic, summary_.topics.size());
    if (added) {
      summary_.topics.push_back({c.topic, c.type, 0});
      summary_.md5[c.topic] = c.md5;
    }
    summary_.topics[it->second].messages += counts[id];
  }
}

const Connection& Db3Source::topicOf(std::int64_t row, std::int64_t topic) const {
  const auto it = topics_.find(topic);
  if (it == topics_.end())
    throw BagError("db3 '" + path_ + "': table messages, row id " + std::to_string(row) +
                   ": topic id " + std::to_string(topic) + ", which table topics lacks");
  return it->second;
}

RawMessage Db3Source::fetch(const Key& key) {
  sqlite3_reset(blob_);
  sqlite3_bind_int64(blob_, 1, static_cast<sqlite3_int64>(key.order.order));
  if (sqlite3_step(blob_) != SQLITE_ROW)
    fail("table messages, row id " + std::to_string(key.order.order) + ": cannot read it");
  const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(blob_, 0));
  const auto size = static_cast<std::size_t>(sqlite3_column_bytes(blob_, 0));
  std::shared_ptr<std::uint8_t[]> copy(new std::uint8_t[std::max<std::size_t>(size, 1)]);
  if (size > 0) std::copy_n(data, size, copy.get());
  return {key.connection, secondsOf(key.order.time), copy, copy.get(), size, Encoding::kCdr,
          key.order.order};
}

std::vector<RawMessage> Db3Source::first(const std::string& topic, std::size_t max) {
  std::vector<RawMessage> out;
  Statement s;
  if (sqlite3_prepare_v2(db_,
                         "SELECT m.id, m.topic_id, m.timestamp FROM messages m JOIN topics t ON "
                         "m.topic_id = t.id WHERE t.name = ? ORDER BY m.timestamp, m.id LIMIT ?",
                         -1, &s.s, nullptr) != SQLITE_OK)
    return out;
  sqlite3_bind_text(s.s, 1, topic.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(s.s, 2, static_cast<sqlite3_int64>(max));
  std::vector<Key> keys;
  while (sqlite3_step(s.s) == SQLITE_ROW) {
    const Connection& c = topicOf(sqlite3_column_int64(s.s, 0), sqlite3_column_int64(s.s, 1));
    keys.push_back({{static_cast<std::uint64_t>(sqlite3_column_int64(s.s, 2)), &c.topic,
                     static_cast<std::uint64_t>(sqlite3_column_int64(s.s, 0))},
                    &c});
  }
  try {
    for (const Key& k : keys) out.push_back(fetch(k));
  } catch (const BagError&) {  // what came before it
  }
  return out;
}

void Db3Source::stream(const std::vector<std::string>& topics) {
  const std::set<std::string> wanted(topics.begin(), topics.end());
  keys_.clear();
  next_ = 0;
  streaming_ = true;
  Statement s;
  if (sqlite3_prepare_v2(db_, "SELECT id, topic_id, timestamp FROM messages", -1, &s.s, nullptr) !=
      SQLITE_OK)
    fail("cannot read table messages");
  int rc = 0;
  while ((rc = sqlite3_step(s.s)) == SQLITE_ROW) {
    const Connection& c = topicOf(sqlite3_column_int64(s.s, 0), sqlite3_column_int64(s.s, 1));
    if (!wanted.count(c.topic)) continue;
    keys_.push_back({{static_cast<std::uint64_t>(sqlite3_column_int64(s.s, 2)), &c.topic,
                      static_cast<std::uint64_t>(sqlite3_column_int64(s.s, 0))},
                     &c});
  }
  if (rc != SQLITE_DONE) fail("cannot read table messages");
  std::sort(keys_.begin(), keys_.end(),
            [](const Key& a, const Key& b) { return b.order > a.order; });
}

std::optional<RawMessage> Db3Source::next() {
  if (!streaming_ || next_ >= keys_.size()) {
    streaming_ = false;
    return std::nullopt;
  }
  return fetch(keys_[next_++]);
}

}  // namespace lvdot::ros1::detail
