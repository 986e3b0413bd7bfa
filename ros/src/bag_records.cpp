#include "bag_records.hpp"

#include <bzlib.h>
#include <roslz4/lz4s.h>
#include <cstring>
#include <filesystem>

namespace lvdot::ros1::detail {

namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicLen = sizeof(kMagic) - 1;
constexpr std::uint32_t kMaxHeader = 64u << 20;    // no real record header comes near this
constexpr std::uint64_t kMaxChunk = 256ull << 20;  // nor a chunk (768 KB by default)
constexpr char kOpMessage = 0x02, kOpChunk = 0x05, kOpConnection = 0x07;

// The bag format is little-endian whatever the host.
std::uint64_t littleEndian(const std::string& bytes) {
  std::uint64_t v = 0;
  for (std::size_t i = bytes.size(); i-- > 0;) v = (v << 8) | static_cast<unsigned char>(bytes[i]);
  return v;
}

std::uint32_t u32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
         std::uint32_t{p[3]} << 24;
}

// "name=value" fields, each after its 4-byte length; false when they do not fit.
bool parseFields(const std::uint8_t* p, std::size_t n, std::map<std::string, std::string>& out) {
  std::size_t i = 0;
  while (i < n) {
    if (n - i < 4) return false;
    const std::uint32_t len = u32(p + i);
    i += 4;
    if (len > n - i) return false;
    const auto* begin = reinterpret_cast<const char*>(p + i);
    const auto* eq = static_cast<const char*>(std::memchr(begin, '=', len));
    if (!eq) return false;
    out[std::string(begin, eq)] = std::string(eq + 1, begin + len);
    i += len;
  }
  return true;
}

char opOf(const std::map<std::string, std::string>& header) {
  const auto it = header.find("op");
  return it == header.end() || it->second.size() != 1 ? 0 : it->second[0];
}

std::uint64_t field(const std::map<std::string, std::string>& header, const std::string& name,
                    std::size_t bytes, bool& ok) {
  const auto it = header.find(name);
  if (it == header.end() || it->second.size() != bytes) {
    ok = false;
    return 0;
  }
  return littleEndian(it->second);
}

// Decompresses a whole chunk; false for corrupt data or a size that does not match.
bool decompress(const std::string& kind, std::vector<std::uint8_t>& in, std::uint32_t size,
                std::vector<std::uint8_t>& out) {
  out.resize(size);
  unsigned int got = size;
  auto* src = reinterpret_cast<char*>(in.data());
  auto* dst = reinterpret_cast<char*>(out.data());
  const auto n = static_cast<unsigned int>(in.size());
  if (kind == "lz4")
    return roslz4_buffToBuffDecompress(src, n, dst, &got) == ROSLZ4_OK && got == size;
  if (kind == "bz2")
    return BZ2_bzBuffToBuffDecompress(dst, &got, src, n, 0, 0) == BZ_OK && got == size;
  return false;
}

}  // namespace

RecordScanner::RecordScanner(const std::string& path) : path_(path) {
  std::error_code ec;
  size_ = std::filesystem::file_size(path, ec);
  in_.open(path, std::ios::binary);
  if (ec || !in_) throw BagError("bag '" + path + "': cannot open it");
  char magic[kMagicLen] = {};
  in_.read(magic, kMagicLen);
  if (in_.gcount() != static_cast<std::streamsize>(kMagicLen) ||
      std::memcmp(magic, kMagic, kMagicLen) != 0)
    throw BagError("bag '" + path + "': not a ROS bag of format 2.0 (no '#ROSBAG V2.0' line)");
  pos_ = kMagicLen;
}

bool RecordScanner::fail(const std::string& what) {
  if (damage_.empty()) damage_ = what + " (file of " + std::to_string(size_) + " bytes)";
  in_chunk_ = false;
  return false;
}

bool RecordScanner::readBytes(std::size_t n, std::vector<std::uint8_t>& out) {
  out.resize(n);
  in_.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(n));
  if (in_.gcount() != static_cast<std::streamsize>(n))
    return fail("read error at byte " + std::to_string(pos_));
  pos_ += n;
  return true;
}

bool RecordScanner::skip(std::uint64_t n) {
  if (n > size_ - pos_) return fail("truncated at byte " + std::to_string(size_) + " in a record");
  in_.seekg(static_cast<std::streamoff>(n), std::ios::cur);
  pos_ += n;
  return true;
}

bool RecordScanner::readRecordHeader(Record& record) {
  const std::uint64_t start = pos_;
  const std::string at = " of the record at byte " + std::to_string(start);
  std::vector<std::uint8_t> bytes;
  if (size_ - pos_ < 4) return fail("truncated in the header length" + at);
  if (!readBytes(4, bytes)) return false;
  const std::uint32_t header_len = u32(bytes.data());
  if (header_len > kMaxHeader) return fail("corrupt header length" + at);
  if (header_len + std::uint64_t{4} > size_ - pos_) return fail("truncated in the header" + at);
  if (!readBytes(header_len, bytes)) return false;
  if (!parseFields(bytes.data(), bytes.size(), record.header) || opOf(record.header) == 0)
    return fail("corrupt header" + at);
  if (!readBytes(4, bytes)) return false;
  record.data_len = u32(bytes.data());
  return true;
}

bool RecordScanner::readTopRecord() {
  Record record;
  if (pos_ == size_) return false;  // a clean end
  if (!readRecordHeader(record)) return false;
  const char op = opOf(record.header);
  if (op == kOpChunk) return loadChunk(record);
  if (op != kOpConnection) return skip(record.data_len);  // bag header, indexes, chunk infos
  if (record.data_len > kMaxHeader || record.data_len > size_ - pos_)
    return fail("truncated connection record at byte " + std::to_string(pos_));
  std::vector<std::uint8_t> data;
  if (!readBytes(record.data_len, data)) return false;
  addConnection(record.header, data.data(), data.size());
  return true;
}

bool RecordScanner::loadChunk(const Record& record) {
  const auto kind = record.header.count("compression") ? record.header.at("compression") : "";
  bool ok = true;
  const auto size = static_cast<std::uint32_t>(field(record.header, "size", 4, ok));
  if (!ok || size > kMaxChunk)
    return fail("corrupt chunk header before byte " + std::to_string(pos_));
  chunk_start_ = pos_;
  const std::uint64_t available = std::min<std::uint64_t>(record.data_len, size_ - pos_);
  chunk_cut_ = available < record.data_len;
  if (available > kMaxChunk) return fail("corrupt chunk length at byte " + std::to_string(pos_));
  if (kind == "none") {
    if (!readBytes(available, chunk_)) return false;
  } else if (kind == "lz4" || kind == "bz2") {
    // A compressed chunk cannot be read in part.
    if (chunk_cut_)
      return fail("truncated in a " + kind + " chunk at byte " + std::to_string(pos_));
    std::vector<std::uint8_t> packed;
    if (!readBytes(available, packed)) return false;
    if (!decompress(kind, packed, size, chunk_))
      return fail("corrupt " + kind + " chunk at byte " + std::to_string(chunk_start_));
  } else {
    return fail("chunk compression '" + kind + "' is not supported");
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
  connections_[id] = Connection{header.at("topic"), fields["type"], fields["md5sum"]};
}

bool RecordScanner::nextInChunk(ScannedMessage& out, const Want& want) {
  while (chunk_pos_ < chunk_.size()) {
    const std::uint8_t* p = chunk_.data() + chunk_pos_;
    const std::size_t left = chunk_.size() - chunk_pos_;
    const std::string at = " at byte " + std::to_string(chunk_start_ + chunk_pos_);
    const auto cut = [&](const std::string& what) {
      return fail((chunk_cut_ ? "truncated in a message record" : "corrupt " + what) + at);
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
    out.time = static_cast<double>(time & 0xffffffffu) + static_cast<double>(time >> 32) * 1e-9;
    out.data.clear();
    if (want(it->second)) out.data.assign(data, data + data_len);
    return true;
  }
  in_chunk_ = false;
  if (chunk_cut_) return fail("truncated at byte " + std::to_string(size_) + " inside a chunk");
  return false;
}

bool RecordScanner::next(ScannedMessage& out, const Want& want) {
  while (damage_.empty()) {
    if (in_chunk_ && nextInChunk(out, want)) return true;
    if (!damage_.empty() || !readTopRecord()) return false;
  }
  return false;
}

}  // namespace lvdot::ros1::detail
