#pragma once
// Writes an MCAP file (profile ros2): messages in chunks (zstd by default), each chunk
// followed by its message indexes, then a summary section (schemas, channels, statistics,
// chunk indexes), summary offsets and the footer — what readers seek by.
#include <cstdio>
#include <map>
#include <string>
#include <vector>

struct ZSTD_CCtx_s;

namespace lvdot::ros1::mcap {

enum class Compression { kNone, kZstd, kLz4 };

struct WriterOptions {
  Compression compression = Compression::kZstd;
  int zstd_level = 3;                 // 1 compresses about twice as fast, into some 8 % more bytes
  std::size_t chunk_bytes = 1 << 20;  // uncompressed records per chunk
  bool summary = true;                // false: no summary section (as a recording cut short)
  bool crc = true;                    // CRCs of chunks and summary
};

class Writer {
 public:
  // Throws std::runtime_error naming the file when it cannot be created.
  explicit Writer(const std::string& path, WriterOptions options = {});
  ~Writer();                       // closes (errors swallowed)
  Writer(const Writer&) = delete;  // it owns the file and the zstd context
  Writer& operator=(const Writer&) = delete;

  // A channel on `topic` with a schema `type` (its ros2msg text `definition`) and message
  // encoding `encoding` ("cdr"); the same topic and type give the same channel.
  std::uint16_t channel(const std::string& topic, const std::string& type,
                        const std::string& definition, const std::string& encoding = "cdr",
                        const std::string& schema_encoding = "ros2msg");
  void write(std::uint16_t channel, std::uint64_t log_time, const std::uint8_t* data,
             std::size_t size);
  void close();  // throws std::runtime_error when the file cannot be written

 private:
  struct ChunkIndex {
    std::uint64_t start, end, offset, length;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
    std::uint64_t index_length, compressed, uncompressed;
  };
  void flushChunk();
  void put(const std::vector<std::uint8_t>& bytes);

  std::string path_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;
  std::vector<std::uint8_t> schemas_, channels_;  // their records, for the summary
  std::map<std::string, std::uint16_t> schema_ids_;
  std::map<std::pair<std::string, std::string>, std::uint16_t> channel_ids_;
  std::map<std::uint16_t, std::uint64_t> counts_;
  std::vector<std::uint8_t> chunk_;   // records of the open chunk
  std::vector<std::uint8_t> packed_;  // the last chunk compressed (its capacity reused)
  ZSTD_CCtx_s* zstd_ = nullptr;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::vector<ChunkIndex> chunks_;
  std::uint64_t messages_ = 0, start_ = 0, end_ = 0;
  // Each schema's and channel's record, and whether it is in the data section yet.
  std::map<std::uint16_t, std::pair<std::vector<std::uint8_t>, bool>> schema_records_,
      channel_records_;
  std::map<std::uint16_t, std::uint16_t> schema_of_;  // by channel
};

}  // namespace lvdot::ros1::mcap
