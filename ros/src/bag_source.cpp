#include "bag_source.hpp"

#include <algorithm>

#include "bag_records.hpp"

namespace lvdot::ros1::detail {

BagSource::BagSource(const std::string& path) : MessageSource(path) {
  try {
    summary_ = readIndex(path);
    indexed_ = true;
  } catch (const BagError&) {
    indexed_ = false;
    scanSummary();  // no index (recording cut short) or a damaged one
  }
}

BagSource::~BagSource() = default;

std::string BagSource::where(const RawMessage&) const {
  return "bag '" + path_ + "'";
}

void BagSource::scanSummary() {
  summary_ = {};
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
    // The chunks' spans, as an index would give them.
    auto& chunks = summary_.chunks;
    if (chunks.empty() || chunks.back().pos != scanner.chunkRecord())
      chunks.push_back({scanner.chunkRecord(), m.time_ns, m.time_ns});
    chunks.back().start = std::min(chunks.back().start, m.time_ns);
    chunks.back().end = std::max(chunks.back().end, m.time_ns);
  }
  summary_.connections = scanner.connections();
  damage_ = scanner.damage();
}

std::size_t BagSource::count(const std::string& topic) const {
  for (const TopicInfo& t : summary_.topics)
    if (t.topic == topic) return t.messages;
  return 0;
}

const Connection& BagSource::keep(const Connection& c) {
  // The scanner's connections die with it: each message points to a copy kept here.
  return connections_.emplace(std::pair(c.topic, c.md5), c).first->second;
}

RawMessage BagSource::copyOf(const Connection& c, const ScannedMessage& m) {
  std::shared_ptr<std::uint8_t[]> copy(new std::uint8_t[m.size]);
  std::copy_n(m.bytes, m.size, copy.get());
  return {&keep(c), m.time, copy, copy.get(), m.size};
}

std::vector<RawMessage> BagSource::first(const std::string& topic, std::size_t max) {
  std::vector<RawMessage> out;
  // Known counts end the scan early: /tf_static and camera_info come near the start.
  const std::size_t want = std::min(max, count(topic));
  if (want == 0) return out;
  RecordScanner scanner(path_);
  ScannedMessage m;
  const auto wanted = [&](const Connection& c) { return c.topic == topic; };
  // Copies of their own: these messages may be spread over many chunks.
  while (out.size() < want && scanner.next(m, wanted))
    if (wanted(*m.connection)) out.push_back(copyOf(*m.connection, m));
  return out;  // damage before `want` messages: what came before it
}

bool BagSource::Later::operator()(const Pending& a, const Pending& b) const {
  if (a.time != b.time) return a.time > b.time;
  const std::string& ta = a.message.connection->topic;
  const std::string& tb = b.message.connection->topic;
  if (ta != tb) return ta > tb;
  return a.order > b.order;
}

void BagSource::stream(const std::vector<std::string>& topics) {
  streamed_ = std::set<std::string>(topics.begin(), topics.end());
  scanner_ = std::make_unique<RecordScanner>(path_);
  scanner_->addConnections(summary_.connections);
  // Chunks by first receive time, then file position: a bag written topic by topic has
  // chunks of all its topics overlapping in time, a recorded one has them in sequence.
  order_ = summary_.chunks;
  std::stable_sort(order_.begin(), order_.end(), [](const ChunkSpan& a, const ChunkSpan& b) {
    return a.start != b.start ? a.start < b.start : a.pos < b.pos;
  });
  next_chunk_ = 0;
  pending_.clear();
  pending_bytes_ = 0;
  chunks_.clear();
  stream_error_.clear();
}

void BagSource::loadChunk(const ChunkSpan& chunk) {
  if (!scanner_->openChunk(chunk.pos)) {
    stream_error_ = scanner_->damage();
    return;
  }
  chunks_.emplace_back(scanner_->chunkBuffer(), scanner_->chunkBytes());
  ScannedMessage m;
  const auto wanted = [&](const Connection& c) { return streamed_.count(c.topic) > 0; };
  while (scanner_->nextInOpenChunk(m, wanted)) {
    if (!wanted(*m.connection)) continue;
    pending_bytes_ += m.size;
    // Large messages (images, scans) stay in the chunk; small ones are copied out, so that
    // one odometry message does not hold 768 kB of chunk for the seconds its topic spans.
    RawMessage raw = m.size < kCopiedBelow
                         ? copyOf(*m.connection, m)
                         : RawMessage{&keep(*m.connection), m.time, m.chunk, m.bytes, m.size};
    pending_.push_back({m.time_ns, loaded_++, std::move(raw)});
    std::push_heap(pending_.begin(), pending_.end(), Later{});
  }
  if (!scanner_->damage().empty()) stream_error_ = scanner_->damage();
}

std::size_t BagSource::liveChunkBytes() {
  std::erase_if(chunks_, [](const auto& c) { return c.first.expired(); });
  std::size_t bytes = 0;
  for (const auto& c : chunks_) bytes += c.second;
  return bytes;
}

std::optional<RawMessage> BagSource::next() {
  if (!scanner_) return std::nullopt;
  // Decode every chunk that may hold a message earlier than the earliest one waiting.
  while (stream_error_.empty() && next_chunk_ < order_.size() &&
         (pending_.empty() || order_[next_chunk_].start <= pending_.front().time))
    loadChunk(order_[next_chunk_++]);
  if (pending_.empty()) {
    scanner_.reset();
    // An unindexed bag's damage was found by the first scan, past its last whole chunk.
    if (stream_error_.empty()) stream_error_ = damage_;
    if (!stream_error_.empty()) throw BagError("bag '" + path_ + "': " + stream_error_);
    return std::nullopt;
  }
  std::pop_heap(pending_.begin(), pending_.end(), Later{});
  RawMessage out = std::move(pending_.back().message);
  pending_.pop_back();
  pending_bytes_ -= out.size;
  return out;
}

}  // namespace lvdot::ros1::detail
