#include "mcap_writer.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <stdexcept>

#include "mcap_format.hpp"

namespace lvdot::ros1::mcap {

namespace {

// Little-endian record building.
struct Out {
  std::vector<std::uint8_t> b;
  template <typename T>
  void num(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i)
      b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void str(const std::string& s) {
    num(static_cast<std::uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
  void raw(const std::uint8_t* p, std::size_t n) { b.insert(b.end(), p, p + n); }
};

std::vector<std::uint8_t> record(std::uint8_t op, const std::vector<std::uint8_t>& content) {
  Out r;
  r.num(op);
  r.num(static_cast<std::uint64_t>(content.size()));
  r.raw(content.data(), content.size());
  return r.b;
}

// `in` compressed into `out` (its capacity kept from chunk to chunk); zstd through `zstd`,
// one context for the whole file (a fresh one per chunk cost page faults every time).
void compress(Compression c, int zstd_level, ZSTD_CCtx* zstd, const std::vector<std::uint8_t>& in,
              std::vector<std::uint8_t>& out) {
  if (c == Compression::kNone) {
    out = in;
    return;
  }
  if (c == Compression::kZstd) {
    out.resize(ZSTD_compressBound(in.size()));
    const std::size_t n =
        ZSTD_compressCCtx(zstd, out.data(), out.size(), in.data(), in.size(), zstd_level);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
    out.resize(n);
    return;
  }
  out.resize(LZ4F_compressFrameBound(in.size(), nullptr));
  const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), nullptr);
  if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
  out.resize(n);
}

const char* name(Compression c) {
  return c == Compression::kZstd ? "zstd" : c == Compression::kLz4 ? "lz4" : "";
}

}  // namespace

Writer::Writer(const std::string& path, WriterOptions options) : path_(path), options_(options) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error("mcap '" + path + "': cannot create it");
  zstd_ = ZSTD_createCCtx();
  if (!zstd_) throw std::runtime_error("mcap '" + path + "': no memory for zstd");
  put(std::vector<std::uint8_t>(kMagic, kMagic + 8));
  Out header;
  header.str("ros2");
  header.str("lvdot");
  put(record(kHeader, header.b));
}

Writer::~Writer() {
  try {
    close();
  } catch (const std::exception&) {  // a destructor must not throw
  }
  ZSTD_freeCCtx(zstd_);
}

void Writer::put(const std::vector<std::uint8_t>& bytes) {
  if (!file_) throw std::runtime_error("mcap '" + path_ + "': written after close()");
  if (bytes.empty()) return;  // fwrite's buffer must not be null, and an empty vector's may be
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    throw std::runtime_error("mcap '" + path_ + "': write failed");
  offset_ += bytes.size();
}

std::uint16_t Writer::channel(const std::string& topic, const std::string& type,
                              const std::string& definition, const std::string& encoding,
                              const std::string& schema_encoding) {
  const auto known = channel_ids_.find({topic, type});
  if (known != channel_ids_.end()) return known->second;
  auto [schema, added] =
      schema_ids_.emplace(type, static_cast<std::uint16_t>(schema_ids_.size() + 1));
  if (added) {
    Out s;
    s.num(schema->second);
    s.str(type);
    s.str(schema_encoding);
    s.str(definition);
    const auto r = record(kSchema, s.b);
    schemas_.insert(schemas_.end(), r.begin(), r.end());
    schema_records_[schema->second] = {r, false};
  }
  const auto id = static_cast<std::uint16_t>(channel_ids_.size() + 1);
  channel_ids_[{topic, type}] = id;
  Out c;
  c.num(id);
  c.num(schema->second);
  c.str(topic);
  c.str(encoding);
  c.num(std::uint32_t{0});  // metadata: none
  const auto r = record(kChannel, c.b);
  channels_.insert(channels_.end(), r.begin(), r.end());
  channel_records_[id] = {r, false};
  schema_of_[id] = schema->second;
  return id;
}

void Writer::write(std::uint16_t channel, std::uint64_t log_time, const std::uint8_t* data,
                   std::size_t size) {
  if (!file_) throw std::runtime_error("mcap '" + path_ + "': written after close()");
  const auto intro = channel_records_.find(channel);
  if (intro == channel_records_.end())
    throw std::runtime_error("mcap '" + path_ + "': no channel " + std::to_string(channel));
  if (!intro->second.second) {
    // The schema and channel go into the chunk of the channel's first message, so that a
    // reader without the summary finds them before the message.
    auto& schema = schema_records_.at(schema_of_.at(channel));
    if (!schema.second) chunk_.insert(chunk_.end(), schema.first.begin(), schema.first.end());
    chunk_.insert(chunk_.end(), intro->second.first.begin(), intro->second.first.end());
    schema.second = intro->second.second = true;
  }
  if (chunk_index_.empty()) chunk_start_ = chunk_end_ = log_time;
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel].emplace_back(log_time, chunk_.size());
  Out m;  // the record's fields; its data goes straight into the chunk
  m.num(kMessage);
  m.num(static_cast<std::uint64_t>(2 + 4 + 8 + 8 + size));
  m.num(channel);
  m.num(static_cast<std::uint32_t>(counts_[channel]));
  m.num(log_time);
  m.num(log_time);
  chunk_.insert(chunk_.end(), m.b.begin(), m.b.end());
  chunk_.insert(chunk_.end(), data, data + size);
  start_ = messages_ == 0 ? log_time : std::min(start_, log_time);
  end_ = messages_ == 0 ? log_time : std::max(end_, log_time);
  ++messages_;
  ++counts_[channel];
  if (chunk_.size() >= options_.chunk_bytes) flushChunk();
}

void Writer::flushChunk() {
  if (chunk_.empty()) return;
  std::vector<std::uint8_t>& packed = packed_;
  compress(options_.compression, options_.zstd_level, zstd_, chunk_, packed);
  Out c;  // the chunk's fields; the compressed records are written from where they are
  c.num(chunk_start_);
  c.num(chunk_end_);
  c.num(static_cast<std::uint64_t>(chunk_.size()));
  c.num(options_.crc ? crc32(chunk_.data(), chunk_.size()) : std::uint32_t{0});
  c.str(name(options_.compression));
  c.num(static_cast<std::uint64_t>(packed.size()));
  ChunkIndex index{chunk_start_, chunk_end_, offset_, 0, {}, 0, packed.size(), chunk_.size()};
  Out r;
  r.num(kChunk);
  r.num(static_cast<std::uint64_t>(c.b.size() + packed.size()));
  put(r.b);
  put(c.b);
  put(packed);
  index.length = offset_ - index.offset;
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    Out m;
    m.num(channel);
    m.num(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, at] : entries) {
      m.num(time);
      m.num(at);
    }
    index.index_offsets[channel] = offset_;
    put(record(kMessageIndex, m.b));
  }
  index.index_length = offset_ - indexes_start;
  chunks_.push_back(index);
  chunk_.clear();
  chunk_index_.clear();
}

void Writer::close() {
  if (!file_) return;
  flushChunk();
  put(record(kDataEnd, std::vector<std::uint8_t>(4, 0)));
  std::uint64_t summary_start = 0, offsets_start = 0;
  std::vector<std::uint8_t> summary;
  if (options_.summary) {
    summary_start = offset_;
    struct Group {
      std::uint8_t op;
      std::uint64_t start, length;
    };
    std::vector<Group> groups;
    const auto add = [&](std::uint8_t op, const std::vector<std::uint8_t>& records) {
      if (records.empty()) return;
      groups.push_back({op, summary_start + summary.size(), records.size()});
      summary.insert(summary.end(), records.begin(), records.end());
    };
    add(kSchema, schemas_);
    add(kChannel, channels_);
    Out stats;
    stats.num(messages_);
    stats.num(static_cast<std::uint16_t>(schema_ids_.size()));
    stats.num(static_cast<std::uint32_t>(channel_ids_.size()));
    stats.num(std::uint32_t{0});
    stats.num(std::uint32_t{0});
    stats.num(static_cast<std::uint32_t>(chunks_.size()));
    stats.num(start_);
    stats.num(end_);
    stats.num(static_cast<std::uint32_t>(counts_.size() * 10));
    for (const auto& [channel, n] : counts_) {
      stats.num(channel);
      stats.num(n);
    }
    add(kStatistics, record(kStatistics, stats.b));
    std::vector<std::uint8_t> indexes;
    for (const ChunkIndex& c : chunks_) {
      Out i;
      i.num(c.start);
      i.num(c.end);
      i.num(c.offset);
      i.num(c.length);
      i.num(static_cast<std::uint32_t>(c.index_offsets.size() * 10));
      for (const auto& [channel, at] : c.index_offsets) {
        i.num(channel);
        i.num(at);
      }
      i.num(c.index_length);
      i.str(name(options_.compression));
      i.num(c.compressed);
      i.num(c.uncompressed);
      const auto r = record(kChunkIndex, i.b);
      indexes.insert(indexes.end(), r.begin(), r.end());
    }
    add(kChunkIndex, indexes);
    offsets_start = summary_start + summary.size();
    for (const Group& g : groups) {
      Out o;
      o.num(g.op);
      o.num(g.start);
      o.num(g.length);
      const auto r = record(kSummaryOffset, o.b);
      summary.insert(summary.end(), r.begin(), r.end());
    }
  }
  Out footer;
  footer.num(kFooter);
  footer.num(std::uint64_t{20});
  footer.num(summary_start);
  footer.num(offsets_start);
  std::vector<std::uint8_t> crc_input = summary;
  crc_input.insert(crc_input.end(), footer.b.begin(), footer.b.end());
  footer.num(options_.crc && options_.summary ? crc32(crc_input.data(), crc_input.size())
                                              : std::uint32_t{0});
  put(summary);
  put(footer.b);
  put(std::vector<std::uint8_t>(kMagic, kMagic + 8));
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw std::runtime_error("mcap '" + path_ + "': cannot close it");
}

}  // namespace lvdot::ros1::mcap
