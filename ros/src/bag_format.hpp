#pragma once
// ROS bag format 2.0, read with every length checked: records of "name=value" header
// fields and data, top-level in the file or inside chunks. Shared by the index reader
// (bag_index.cpp) and the record scanner (bag_records.hpp).
#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace lvdot::ros1::detail {

inline constexpr char kOpMessage = 0x02, kOpBagHeader = 0x03, kOpChunk = 0x05, kOpChunkInfo = 0x06,
                      kOpConnection = 0x07;
inline constexpr std::uint32_t kMaxHeader = 64u << 20;    // no real record header comes near
inline constexpr std::uint64_t kMaxChunk = 256ull << 20;  // nor a chunk (768 KB by default)

using Fields = std::map<std::string, std::string>;

struct Record {
  Fields header;
  std::uint32_t data_len = 0;
  std::uint64_t start = 0;  // file offset of the record
};

// Little-endian, whatever the host.
std::uint32_t u32(const std::uint8_t* p);
// "name=value" fields, each after its 4-byte length; false when they do not fit.
bool parseFields(const std::uint8_t* p, std::size_t n, Fields& out);
char opOf(const Fields& header);  // 0 when there is none
// A little-endian integer field of exactly `bytes` bytes; clears `ok` when it is not so.
std::uint64_t field(const Fields& header, const std::string& name, std::size_t bytes, bool& ok);
// A time field (sec, nsec) as seconds, and as nanoseconds (exact, for ordering).
double seconds(std::uint64_t time);
std::uint64_t nanoseconds(std::uint64_t time);

// Top-level records of a bag file. Every read checks the bytes are there; the first
// failure is kept in error() with its file offset, and every later read fails.
class RecordFile {
 public:
  // Throws BagError naming the file when it cannot be opened or is not a v2.0 bag.
  explicit RecordFile(const std::string& path);

  bool atEnd() const { return pos_ == size_; }
  bool readHeader(Record& record);
  bool read(std::uint64_t n, std::vector<std::uint8_t>& out);
  bool read(std::uint64_t n, std::uint8_t* out);  // `out` has room for n bytes
  bool skip(std::uint64_t n);
  bool seek(std::uint64_t pos);
  // Records the first error (with the file size) and returns false.
  bool fail(const std::string& what);

  std::uint64_t pos() const { return pos_; }
  std::uint64_t size() const { return size_; }
  const std::string& error() const { return error_; }

 private:
  std::ifstream in_;
  std::uint64_t size_ = 0, pos_ = 0;
  std::string error_;
};

}  // namespace lvdot::ros1::detail
