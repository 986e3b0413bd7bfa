#include "bag_records.hpp"

#include <bzlib.h>
#include <roslz4/lz4s.h>

namespace lvdot::ros1::detail {

namespace {

// Decompresses a whole chunk; false for corrupt data or a size that does not match.
bool decompress(const std::string& kind, std::vector<std::uint8_t>& in, std::uint32_t size,
                std::uint8_t* out) {
  unsigned int got = size;
  auto* src = reinterpret_cast<char*>(in.data());
  auto* dst = reinterpret_cast<char*>(out);
  const auto n = static_cast<unsigned int>(in.size());
  if (kind == "lz4")
    return roslz4_buffToBuffDecompress(src, n, dst, &got) == ROSLZ4_OK && got == size;
  if (kind == "bz2")
    return BZ2_bzBuffToBuffDecompress(dst, &got, src, n, 0, 0) == BZ_OK && got == size;
  return false;
}

}  // namespace

bool RecordScanner::fail(const std::string& what) {
  in_chunk_ = false;
  return file_.fail(what);
}

bool RecordScanner::readTopRecord() {
  Record record;
  if (file_.atEnd() || !file_.readHeader(record)) return false;  // a clean end, or damage
  const char op = opOf(record.header);
  if (op == kOpChunk) return loadChunk(record);
  if (op != kOpConnection) return file_.skip(record.data_len);  // bag header, indexes
  if (record.data_len > kMaxHeader)
    return fail("corrupt connection record at byte " + std::to_string(record.start));
  std::vector<std::uint8_t> data;
  if (!file_.read(record.data_len, data)) return false;
  addConnection(record.header, data.data(), data.size());
  return true;
}

bool RecordScanner::loadChunk(const Record& record) {
  const auto it = record.header.find("compression");
  const std::string kind = it == record.header.end() ? "" : it->second;
  bool ok = true;
  const auto size = static_cast<std::uint32_t>(field(record.header, "size", 4, ok));
  const std::string at = " at byte " + std::to_string(record.start);
  if (!ok || size > kMaxChunk) return fail("corrupt chunk header" + at);
  chunk_start_ = file_.pos();
  chunk_record_ = record.start;
  const std::uint64_t available =
      std::min<std::uint64_t>(record.data_len, file_.size() - chunk_start_);
  chunk_cut_ = available < record.data_len;
  if (available > kMaxChunk) return fail("corrupt chunk length" + at);
  // Every byte is read or decompressed into it, so a reused buffer leaks nothing.
  if (kind == "none") {
    chunk_size_ = available;
    chunk_ = buffers_.take(chunk_size_);
    if (!file_.read(available, chunk_.get())) return false;
  } else if (kind == "lz4" || kind == "bz2") {
    // A compressed chunk cannot be read in part.
    if (chunk_cut_) return fail("truncated in the " + kind + " chunk" + at);
    std::vector<std::uint8_t> packed;
    if (!file_.read(available, packed)) return false;
    chunk_size_ = size;
    chunk_ = buffers_.take(chunk_size_);
    if (!decompress(kind, packed, size, chunk_.get()))
      return fail("corrupt " + kind + " chunk" + at);
  } else {
    return fail("chunk compression '" + kind + "' is not supported" + at);
  }
  chunk_pos_ = 0;
  in_chunk_ = true;
  return true;
}

void RecordScanner::addConnection(const Fields& header, const std::uint8_t* data,
                                  std::size_t size) {
  Fields fields;
  bool ok = parseFields(data, size, fields);
  const auto id = static_cast<std::uint32_t>(field(header, "conn", 4, ok));
  if (!ok || !header.count("topic")) return;  // unusable: its messages will be skipped
  connections_[id] = Connection{header.at("topic"), fields["type"], fields["md5sum"],
                                fields["message_definition"]};
}

bool RecordScanner::nextInChunk(ScannedMessage& out, const Want& want) {
  while (chunk_pos_ < chunk_size_) {
    const std::uint8_t* p = chunk_.get() + chunk_pos_;
    const std::size_t left = chunk_size_ - chunk_pos_;
    const std::string at = " at byte " + std::to_string(chunk_start_ + chunk_pos_);
    const auto cut = [&](const std::string& what) {
      return fail((chunk_cut_ ? "truncated in the message record" : "corrupt " + what) + at);
    };
    if (left < 4) return cut("chunk end");
    const std::uint32_t header_len = u32(p);
    if (header_len > left - 4 || left - 4 - header_len < 4) return cut("record header");
    Fields header;
    if (!parseFields(p + 4, header_len, header)) return fail("corrupt record header" + at);
    const std::uint32_t data_len = u32(p + 4 + header_len);
    const std::size_t start = 8 + std::size_t{header_len};
    if (data_len > left - start) return cut("record data");
    const std::uint8_t* data = p + start;
    chunk_pos_ += start + data_len;
    const char op = opOf(header);
    if (op == kOpConnection) addConnection(header, data, data_len);
    if (op != kOpMessage) continue;
    bool ok = true;
    const auto id = static_cast<std::uint32_t>(field(header, "conn", 4, ok));
    const std::uint64_t time = field(header, "time", 8, ok);
    const auto it = connections_.find(id);
    if (!ok || it == connections_.end()) continue;  // a message nothing can decode
    out.connection = &it->second;
    out.time = seconds(time);
    out.time_ns = nanoseconds(time);
    const bool wanted = want(it->second);
    out.chunk = wanted ? chunk_ : nullptr;
    out.bytes = wanted ? data : nullptr;
    out.size = wanted ? data_len : 0;
    return true;
  }
  in_chunk_ = false;
  if (chunk_cut_) return fail("truncated at byte " + std::to_string(file_.size()) + " in a chunk");
  return false;
}

void RecordScanner::addConnections(const std::map<std::uint32_t, Connection>& connections) {
  for (const auto& [id, c] : connections) connections_.emplace(id, c);
}

bool RecordScanner::openChunk(std::uint64_t pos) {
  in_chunk_ = false;
  Record record;
  if (!file_.seek(pos) || !file_.readHeader(record)) return false;
  if (opOf(record.header) != kOpChunk)
    return fail("the index points to byte " + std::to_string(pos) + ", which is no chunk");
  return loadChunk(record);
}

bool RecordScanner::nextInOpenChunk(ScannedMessage& out, const Want& want) {
  return in_chunk_ && nextInChunk(out, want);
}

bool RecordScanner::next(ScannedMessage& out, const Want& want) {
  while (file_.error().empty()) {
    if (in_chunk_ && nextInChunk(out, want)) return true;
    if (!file_.error().empty() || !readTopRecord()) return false;
  }
  return false;
}

}  // namespace lvdot::ros1::detail
