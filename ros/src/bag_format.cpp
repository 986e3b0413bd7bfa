#include "bag_format.hpp"

#include <cstring>
#include <filesystem>

#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1::detail {

namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicLen = sizeof(kMagic) - 1;

}  // namespace

std::uint32_t u32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
         std::uint32_t{p[3]} << 24;
}

bool parseFields(const std::uint8_t* p, std::size_t n, Fields& out) {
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

char opOf(const Fields& header) {
  const auto it = header.find("op");
  return it == header.end() || it->second.size() != 1 ? 0 : it->second[0];
}

std::uint64_t field(const Fields& header, const std::string& name, std::size_t bytes, bool& ok) {
  const auto it = header.find(name);
  if (it == header.end() || it->second.size() != bytes) {
    ok = false;
    return 0;
  }
  std::uint64_t v = 0;
  for (std::size_t i = bytes; i-- > 0;) v = (v << 8) | static_cast<unsigned char>(it->second[i]);
  return v;
}

double seconds(std::uint64_t time) {
  return static_cast<double>(time & 0xffffffffu) + static_cast<double>(time >> 32) * 1e-9;
}

std::uint64_t nanoseconds(std::uint64_t time) {
  return (time & 0xffffffffu) * 1000000000ull + (time >> 32);
}

RecordFile::RecordFile(const std::string& path) {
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

bool RecordFile::fail(const std::string& what) {
  if (error_.empty()) error_ = what + " (file of " + std::to_string(size_) + " bytes)";
  return false;
}

bool RecordFile::read(std::uint64_t n, std::vector<std::uint8_t>& out) {
  if (!error_.empty()) return false;
  if (n > size_ - pos_) return fail("truncated at byte " + std::to_string(size_) + " in a record");
  out.resize(n);
  return read(n, out.data());
}

bool RecordFile::read(std::uint64_t n, std::uint8_t* out) {
  if (!error_.empty()) return false;
  if (n > size_ - pos_) return fail("truncated at byte " + std::to_string(size_) + " in a record");
  in_.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(n));
  if (in_.gcount() != static_cast<std::streamsize>(n))
    return fail("read error at byte " + std::to_string(pos_));
  pos_ += n;
  return true;
}

bool RecordFile::skip(std::uint64_t n) {
  if (!error_.empty()) return false;
  if (n > size_ - pos_) return fail("truncated at byte " + std::to_string(size_) + " in a record");
  return seek(pos_ + n);
}

bool RecordFile::seek(std::uint64_t pos) {
  if (!error_.empty()) return false;
  if (pos > size_) return fail("offset " + std::to_string(pos) + " lies past the end");
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(pos));
  pos_ = pos;
  return true;
}

bool RecordFile::readHeader(Record& record) {
  record = Record{};
  record.start = pos_;
  const std::string at = " of the record at byte " + std::to_string(pos_);
  std::vector<std::uint8_t> bytes;
  if (!error_.empty()) return false;
  if (size_ - pos_ < 4) return fail("truncated in the header length" + at);
  if (!read(4, bytes)) return false;
  const std::uint32_t header_len = u32(bytes.data());
  if (header_len > kMaxHeader) return fail("corrupt header length" + at);
  if (header_len + std::uint64_t{4} > size_ - pos_) return fail("truncated in the header" + at);
  if (!read(header_len, bytes)) return false;
  if (!parseFields(bytes.data(), bytes.size(), record.header) || opOf(record.header) == 0)
    return fail("corrupt header" + at);
  if (!read(4, bytes)) return false;
  record.data_len = u32(bytes.data());
  return true;
}

}  // namespace lvdot::ros1::detail
