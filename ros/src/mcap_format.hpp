#pragma once
// The MCAP container (mcap.dev/spec): magic, then records of an opcode (uint8), a length
// (uint64) and their fields, little endian; strings and byte arrays with a uint32 length,
// maps with a uint32 byte length. Messages lie in chunks (compressed with zstd, lz4 or
// not at all), which a summary section after the data indexes.
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace lvdot::ros1::mcap {

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F
};

// A record's fields that do not fit its length; the text says which.
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads the fields of one record's content, checking each against its end.
class Fields {
 public:
  Fields(const std::uint8_t* p, std::size_t n, const char* record) : p_(p), n_(n), what_(record) {}
  std::uint8_t u8() { return *take(1); }
  std::uint16_t u16() { return get<std::uint16_t>(); }
  std::uint32_t u32() { return get<std::uint32_t>(); }
  std::uint64_t u64() { return get<std::uint64_t>(); }
  std::string str();
  // A uint32-length byte array (or, with `wide`, uint64) where it lies.
  const std::uint8_t* bytes(std::uint64_t& n, bool wide = false);
  std::map<std::string, std::string> stringMap();
  // A map's bytes, for the caller to read as pairs.
  Fields sub(const char* what);
  const std::uint8_t* rest(std::size_t& n);  // what is left
  bool done() const { return pos_ == n_; }

 private:
  template <typename T>
  T get() {
    T v = 0;
    const std::uint8_t* b = take(sizeof(T));
    for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<T>(T{b[i]} << (8 * i));
    return v;
  }
  const std::uint8_t* take(std::uint64_t k);

  const std::uint8_t* p_;
  std::size_t n_, pos_ = 0;
  const char* what_;
};

struct Schema {
  std::uint16_t id = 0;
  std::string name, encoding;
  std::string data;
};
struct Channel {
  std::uint16_t id = 0, schema_id = 0;
  std::string topic, message_encoding;
};
struct ChunkHeader {
  std::uint64_t start = 0, end = 0, uncompressed_size = 0;
  std::uint32_t crc = 0;
  std::string compression;
  const std::uint8_t* records = nullptr;
  std::uint64_t records_size = 0;
};
struct ChunkIndex {
  std::uint64_t start = 0, end = 0, offset = 0, length = 0;
};
struct Statistics {
  std::uint64_t messages = 0, start = 0, end = 0;
  std::map<std::uint16_t, std::uint64_t> channel_messages;
};
struct MessageHeader {
  std::uint16_t channel = 0;
  std::uint64_t log_time = 0;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

Schema readSchema(Fields f);
Channel readChannel(Fields f);
ChunkHeader readChunk(Fields f);
ChunkIndex readChunkIndex(Fields f);
Statistics readStatistics(Fields f);
MessageHeader readMessage(Fields f);

// A chunk's records decompressed ("", "zstd", "lz4") and checked against its CRC (when
// not 0). Throws FormatError saying what is wrong.
// The buffer is shared: messages handed out point into it.
std::shared_ptr<std::uint8_t[]> decompress(const ChunkHeader& chunk);

// CRC-32 (ISO-HDLC, as zlib's), continued from `crc`.
std::uint32_t crc32(const std::uint8_t* p, std::size_t n, std::uint32_t crc = 0);

}  // namespace lvdot::ros1::mcap
