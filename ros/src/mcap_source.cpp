#include "mcap_source.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

#include "cdr_msgs.hpp"

namespace lvdot::ros1::detail {

namespace {

constexpr std::size_t kCopiedBelow = 64 * 1024;  // as BagSource: small messages copied out
constexpr std::uint64_t kFooterRecord = 1 + 8 + 8 + 8 + 4;

const char* opName(std::uint8_t op) {
  switch (op) {
    case mcap::kSchema:
      return "Schema";
    case mcap::kChannel:
      return "Channel";
    case mcap::kMessage:
      return "Message";
    case mcap::kChunk:
      return "Chunk";
    case mcap::kChunkIndex:
      return "ChunkIndex";
    case mcap::kStatistics:
      return "Statistics";
    case mcap::kFooter:
      return "Footer";
    default:
      return "record";
  }
}

}  // namespace

McapSource::McapSource(const std::string& path) : MessageSource(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw BagError("mcap '" + path + "': cannot open it: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0) throw BagError("mcap '" + path + "': cannot stat it");
  file_size_ = static_cast<std::uint64_t>(st.st_size);
  std::uint8_t magic[8] = {};
  if (file_size_ < 8 || ::pread(fd_, magic, 8, 0) != 8 ||
      std::memcmp(magic, mcap::kMagic, 8) != 0) {
    ::close(fd_);
    throw BagError("mcap '" + path + "': not an MCAP file (no magic at its start)");
  }
  try {
    indexed_ = readSummary();
    if (!indexed_) scan();
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

McapSource::~McapSource() {
  if (fd_ >= 0) ::close(fd_);
}

std::string McapSource::at(std::uint64_t pos) const {
  return "mcap '" + path_ + "': record at byte " + std::to_string(pos);
}

std::string McapSource::where(const RawMessage& raw) const {
  return "mcap '" + path_ + "': Chunk record at byte " + std::to_string(raw.position);
}

std::unique_ptr<std::uint8_t[]> McapSource::record(std::uint64_t pos, std::uint8_t& op,
                                                   std::uint64_t& length) {
  std::uint8_t head[9] = {};
  if (pos > file_size_ || file_size_ - pos < 9 ||
      ::pread(fd_, head, 9, static_cast<off_t>(pos)) != 9)
    throw mcap::FormatError("the file (" + std::to_string(file_size_) +
                            " bytes) ends inside a record's opcode and length");
  op = head[0];
  length = 0;
  for (int i = 0; i < 8; ++i) length |= std::uint64_t{head[1 + i]} << (8 * i);
  if (length > file_size_ - pos - 9)
    throw mcap::FormatError(std::string(opName(op)) + " record of " + std::to_string(length) +
                            " bytes runs past the end of the file (" + std::to_string(file_size_) +
                            " bytes)");
  // Not zeroed: read over at once.
  std::unique_ptr<std::uint8_t[]> content(new std::uint8_t[std::max<std::uint64_t>(length, 1)]);
  std::size_t done = 0;
  while (done < length) {
    const ssize_t n =
        ::pread(fd_, content.get() + done, length - done, static_cast<off_t>(pos + 9 + done));
    if (n <= 0) throw mcap::FormatError("read error");
    done += static_cast<std::size_t>(n);
  }
  return content;
}

void McapSource::addSchema(const mcap::Schema& schema) {
  schemas_[schema.id] = schema;
}

void McapSource::addChannel(const mcap::Channel& c, std::uint64_t pos) {
  if (channels_.count(c.id)) return;
  const std::string channel = "channel " + std::to_string(c.id) + " (" + c.topic + ")";
  Encoding encoding = Encoding::kCdr;
  if (c.message_encoding == "ros1")
    encoding = Encoding::kRos1;
  else if (c.message_encoding != "cdr")
    throw BagError(at(pos) + ": " + channel + " has message encoding '" + c.message_encoding +
                   "' (lvdot reads cdr and ros1)");
  const auto schema = schemas_.find(c.schema_id);
  if (c.schema_id == 0 || schema == schemas_.end())
    throw BagError(at(pos) + ": " + channel + " has no schema (schema id " +
                   std::to_string(c.schema_id) + ")");
  Connection& out = channels_[c.id];
  out.topic = c.topic;
  out.type = cdr::ros1Type(schema->second.name);
  out.md5 = "*";
  out.definition = schema->second.data;
  out.encoding = encoding;
}

bool McapSource::readSummary() {
  if (file_size_ < 8 + kFooterRecord + 8) return false;
  const std::uint64_t footer = file_size_ - 8 - kFooterRecord;
  std::uint8_t tail[kFooterRecord + 8] = {};
  if (::pread(fd_, tail, sizeof tail, static_cast<off_t>(footer)) != sizeof tail) return false;
  if (std::memcmp(tail + kFooterRecord, mcap::kMagic, 8) != 0 || tail[0] != mcap::kFooter)
    return false;  // cut short: no footer
  mcap::Fields f(tail + 9, kFooterRecord - 9, "Footer");
  const std::uint64_t start = f.u64();
  f.u64();  // summary offsets: not needed
  const std::uint32_t crc = f.u32();
  if (start == 0 || start < 8 || start > footer) return false;
  std::vector<std::uint8_t> summary(footer - start + 1 + 8 + 8 + 8);
  if (::pread(fd_, summary.data(), summary.size(), static_cast<off_t>(start)) !=
      static_cast<ssize_t>(summary.size()))
    return false;
  // A summary that does not match its CRC is not trusted: the file is scanned instead.
  if (crc != 0 && mcap::crc32(summary.data(), summary.size()) != crc) return false;
  std::optional<mcap::Statistics> stats;
  std::vector<mcap::Channel> channels;
  std::vector<std::pair<mcap::Channel, std::uint64_t>> pending;
  try {
    std::size_t pos = 0;
    const std::size_t end = footer - start;
    while (pos < end) {
      if (end - pos < 9) return false;
      const std::uint8_t op = summary[pos];
      std::uint64_t n = 0;
      for (int i = 0; i < 8; ++i) n |= std::uint64_t{summary[pos + 1 + i]} << (8 * i);
      if (n > end - pos - 9) return false;
      const mcap::Fields content(summary.data() + pos + 9, n, opName(op));
      if (op == mcap::kSchema) addSchema(mcap::readSchema(content));
      if (op == mcap::kChannel) pending.emplace_back(mcap::readChannel(content), start + pos);
      if (op == mcap::kStatistics) stats = mcap::readStatistics(content);
      if (op == mcap::kChunkIndex) {
        const mcap::ChunkIndex c = mcap::readChunkIndex(content);
        summary_.chunks.push_back({c.offset, c.start, c.end});
      }
      pos += 9 + n;
    }
  } catch (const mcap::FormatError&) {
    schemas_.clear();
    summary_ = {};
    return false;  // a damaged summary: scan
  }
  if (!stats || (stats->messages > 0 && summary_.chunks.empty())) {
    schemas_.clear();
    summary_ = {};
    return false;
  }
  for (const auto& [channel, pos] : pending) addChannel(channel, pos);
  summary_.begin = secondsOf(stats->start);
  summary_.end = secondsOf(stats->end);
  std::sort(summary_.chunks.begin(), summary_.chunks.end(),
            [](const ChunkSpan& a, const ChunkSpan& b) { return a.pos < b.pos; });
  finishSummary(stats->channel_messages);
  return true;
}

void McapSource::finishSummary(const std::map<std::uint16_t, std::uint64_t>& counts) {
  std::map<std::string, std::size_t> index;
  for (const auto& [id, c] : channels_) {
    auto [it, added] = index.emplace(c.topic, summary_.topics.size());
    if (added) {
      summary_.topics.push_back({c.topic, c.type, 0});
      summary_.md5[c.topic] = c.md5;
    }
    const auto n = counts.find(id);
    if (n != counts.end()) summary_.topics[it->second].messages += n->second;
  }
}

McapSource::Chunk McapSource::loadChunk(std::uint64_t pos) {
  std::uint8_t op = 0;
  std::uint64_t length = 0;
  const std::unique_ptr<std::uint8_t[]> content = record(pos, op, length);
  if (op != mcap::kChunk)
    throw mcap::FormatError(std::string("expected a Chunk record, found opcode ") +
                            std::to_string(op));
  const mcap::ChunkHeader header = mcap::readChunk(mcap::Fields(content.get(), length, "Chunk"));
  return {mcap::decompress(header), static_cast<std::size_t>(header.uncompressed_size)};
}

template <typename F>
void McapSource::eachMessage(const Chunk& chunk, std::uint64_t pos, F each) {
  const std::uint8_t* p = chunk.records.get();
  std::size_t at_byte = 0;
  while (at_byte < chunk.size) {
    if (chunk.size - at_byte < 9)
      throw mcap::FormatError(
          "the chunk's records end inside a record's opcode and length, at "
          "byte " +
          std::to_string(at_byte) + " of its records");
    const std::uint8_t op = p[at_byte];
    std::uint64_t n = 0;
    for (int i = 0; i < 8; ++i) n |= std::uint64_t{p[at_byte + 1 + i]} << (8 * i);
    if (n > chunk.size - at_byte - 9)
      throw mcap::FormatError(std::string(opName(op)) + " record at byte " +
                              std::to_string(at_byte) +
                              " of the chunk's records runs past their end");
    const mcap::Fields content(p + at_byte + 9, static_cast<std::size_t>(n), opName(op));
    if (op == mcap::kSchema) addSchema(mcap::readSchema(content));
    if (op == mcap::kChannel) addChannel(mcap::readChannel(content), pos);
    if (op == mcap::kMessage) {
      const mcap::MessageHeader m = mcap::readMessage(content);
      const auto c = channels_.find(m.channel);
      if (c == channels_.end())
        throw mcap::FormatError("Message record at byte " + std::to_string(at_byte) +
                                " of the chunk's records is on channel " +
                                std::to_string(m.channel) + ", which no Channel record defines");
      each(c->second, m);
    }
    at_byte += 9 + static_cast<std::size_t>(n);
  }
}

void McapSource::scan() {
  schemas_.clear();
  channels_.clear();
  summary_ = {};
  std::map<std::uint16_t, std::uint64_t> counts;
  bool any = false;
  std::uint64_t pos = 8;
  while (pos < file_size_) {
    std::uint8_t op = 0;
    std::uint64_t length = 0;
    try {
      const std::unique_ptr<std::uint8_t[]> content = record(pos, op, length);
      const mcap::Fields fields(content.get(), length, opName(op));
      if (op == mcap::kDataEnd || op == mcap::kFooter) break;
      if (op == mcap::kSchema) addSchema(mcap::readSchema(fields));
      if (op == mcap::kChannel) addChannel(mcap::readChannel(fields), pos);
      if (op == mcap::kMessage)
        throw mcap::FormatError("a Message record outside a chunk (lvdot reads chunked MCAP)");
      if (op == mcap::kChunk) {
        const mcap::ChunkHeader header = mcap::readChunk(fields);
        const Chunk chunk{mcap::decompress(header),
                          static_cast<std::size_t>(header.uncompressed_size)};
        ChunkSpan span{pos, 0, 0};
        bool first = true;
        eachMessage(chunk, pos, [&](const Connection&, const mcap::MessageHeader& m) {
          span.start = first ? m.log_time : std::min(span.start, m.log_time);
          span.end = first ? m.log_time : std::max(span.end, m.log_time);
          first = false;
          ++counts[m.channel];
          summary_.begin =
              any ? std::min(summary_.begin, secondsOf(m.log_time)) : secondsOf(m.log_time);
          summary_.end =
              any ? std::max(summary_.end, secondsOf(m.log_time)) : secondsOf(m.log_time);
          any = true;
        });
        if (!first) summary_.chunks.push_back(span);
      }
    } catch (const mcap::FormatError& e) {
      damage_ =
          std::string(opName(op)) + " record at byte " + std::to_string(pos) + ": " + e.what();
      break;
    }
    pos += 9 + length;
  }
  finishSummary(counts);
}

std::vector<RawMessage> McapSource::first(const std::string& topic, std::size_t max) {
  std::vector<RawMessage> out;
  std::size_t want = 0;
  for (const TopicInfo& t : summary_.topics)
    if (t.topic == topic) want = std::min(max, t.messages);
  for (const ChunkSpan& span : summary_.chunks) {
    if (out.size() >= want) break;
    try {
      const Chunk chunk = loadChunk(span.pos);
      eachMessage(chunk, span.pos, [&](const Connection& c, const mcap::MessageHeader& m) {
        if (c.topic != topic || out.size() >= want) return;
        std::shared_ptr<std::uint8_t[]> copy(new std::uint8_t[m.size]);
        std::copy_n(m.data, m.size, copy.get());
        out.push_back({&c, secondsOf(m.log_time), copy, copy.get(), m.size, c.encoding, span.pos});
      });
    } catch (const std::exception&) {
      break;  // damage before `want` messages: what came before it
    }
  }
  return out;
}

void McapSource::stream(const std::vector<std::string>& topics) {
  streamed_ = std::set<std::string>(topics.begin(), topics.end());
  order_ = summary_.chunks;
  std::stable_sort(order_.begin(), order_.end(), [](const ChunkSpan& a, const ChunkSpan& b) {
    return a.start != b.start ? a.start < b.start : a.pos < b.pos;
  });
  next_chunk_ = 0;
  pending_.clear();
  stream_error_.clear();
  streaming_ = true;
}

std::optional<RawMessage> McapSource::next() {
  if (!streaming_) return std::nullopt;
  while (stream_error_.empty() && next_chunk_ < order_.size() &&
         (pending_.empty() || order_[next_chunk_].start <= pending_.front().order.time)) {
    const std::uint64_t pos = order_[next_chunk_++].pos;
    try {
      const Chunk chunk = loadChunk(pos);
      eachMessage(chunk, pos, [&](const Connection& c, const mcap::MessageHeader& m) {
        if (!streamed_.count(c.topic)) return;
        RawMessage raw{&c, secondsOf(m.log_time), chunk.records, m.data, m.size, c.encoding, pos};
        if (m.size < kCopiedBelow) {
          std::shared_ptr<std::uint8_t[]> copy(new std::uint8_t[m.size]);
          std::copy_n(m.data, m.size, copy.get());
          raw.owner = copy;
          raw.bytes = copy.get();
        }
        pending_.push_back({{m.log_time, &c.topic, loaded_++}, std::move(raw)});
        std::push_heap(pending_.begin(), pending_.end(), Later{});
      });
    } catch (const std::exception& e) {
      stream_error_ = "Chunk record at byte " + std::to_string(pos) + ": " + e.what();
    }
  }
  if (pending_.empty()) {
    streaming_ = false;
    if (stream_error_.empty() && !indexed_) stream_error_ = damage_;
    if (!stream_error_.empty()) throw BagError("mcap '" + path_ + "': " + stream_error_);
    return std::nullopt;
  }
  std::pop_heap(pending_.begin(), pending_.end(), Later{});
  RawMessage out = std::move(pending_.back().message);
  pending_.pop_back();
  return out;
}

}  // namespace lvdot::ros1::detail
