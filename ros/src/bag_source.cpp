#include "bag_source.hpp"

#include "bag_records.hpp"

namespace lvdot::ros1::detail {

BagSource::BagSource(const std::string& path) : path_(path) {
  try {
    summary_ = readIndex(path);
    indexed_ = true;
  } catch (const BagError&) {
    scanSummary();  // no index (recording cut short) or a damaged one
  }
}

BagSource::~BagSource() = default;

void BagSource::scanSummary() {
  RecordScanner scanner(path_);  // BagError when it is not a bag at all
  ScannedMessage m;
  std::map<std::string, std::size_t> index;  // topic → position in summary_.topics
  bool any = false;
  while (scanner.next(m, [](const Connection&) { return false; })) {
    const Connection& c = *m.connection;
    auto [it, added] = index.emplace(c.topic, summary_.topics.size());
    if (added) {
      summary_.topics.push_back({c.topic, c.type, 0});
      summary_.md5[c.topic] = c.md5;
    }
    ++summary_.topics[it->second].messages;
    summary_.begin = any ? std::min(summary_.begin, m.time) : m.time;
    summary_.end = any ? std::max(summary_.end, m.time) : m.time;
    any = true;
  }
  damage_ = scanner.damage();
}

std::size_t BagSource::count(const std::string& topic) const {
  for (const TopicInfo& t : summary_.topics)
    if (t.topic == topic) return t.messages;
  return 0;
}

RawMessage BagSource::keep(const Connection& c, double time, std::vector<std::uint8_t> data) {
  // The scanner's connections die with it: each message points to a copy kept here.
  auto it = connections_.emplace(std::pair(c.topic, c.md5), c).first;
  return RawMessage{&it->second, time, std::move(data)};
}

std::vector<RawMessage> BagSource::first(const std::string& topic, std::size_t max) {
  std::vector<RawMessage> out;
  // Known counts end the scan early: /tf_static and camera_info come near the start.
  const std::size_t want = std::min(max, count(topic));
  if (want == 0) return out;
  RecordScanner scanner(path_);
  ScannedMessage m;
  const auto wanted = [&](const Connection& c) { return c.topic == topic; };
  while (out.size() < want && scanner.next(m, wanted))
    if (wanted(*m.connection)) out.push_back(keep(*m.connection, m.time, std::move(m.data)));
  return out;  // damage before `want` messages: what came before it
}

void BagSource::stream(const std::vector<std::string>& topics) {
  streamed_ = std::set<std::string>(topics.begin(), topics.end());
  scanner_ = std::make_unique<RecordScanner>(path_);
}

std::optional<RawMessage> BagSource::next() {
  if (!scanner_) return std::nullopt;
  ScannedMessage m;
  const auto wanted = [&](const Connection& c) { return streamed_.count(c.topic) > 0; };
  while (scanner_->next(m, wanted))
    if (wanted(*m.connection)) return keep(*m.connection, m.time, std::move(m.data));
  const std::string damage = scanner_->damage();
  scanner_.reset();
  if (!damage.empty()) throw BagError("bag '" + path_ + "': " + damage);
  return std::nullopt;
}

}  // namespace lvdot::ros1::detail
