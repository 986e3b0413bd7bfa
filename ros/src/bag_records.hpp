#pragma once
// A sequential reader of ROS bag format 2.0 records that needs no index: it recovers the
// messages of a bag whose recording was cut short or whose end is damaged, and stops with
// a description of the damage at the first record it cannot read.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bag_format.hpp"
#include "bag_source.hpp"
#include "reused_buffers.hpp"

namespace lvdot::ros1::detail {

struct ScannedMessage {
  const Connection* connection = nullptr;
  double time = 0.0;
  std::uint64_t time_ns = 0;
  // Set only when the caller wants the connection: the bytes, inside the chunk's buffer.
  std::shared_ptr<const std::uint8_t[]> chunk;
  const std::uint8_t* bytes = nullptr;
  std::size_t size = 0;
};

class RecordScanner {
 public:
  using Want = std::function<bool(const Connection&)>;

  // Throws BagError naming the file when it cannot be opened or is not a v2.0 bag.
  explicit RecordScanner(const std::string& path) : file_(path) {}

  // The next message record; false at the end of the file or at damage (see damage()).
  bool next(ScannedMessage& out, const Want& want);
  // Where and why the scan stopped early ("" after a clean end).
  const std::string& damage() const { return file_.error(); }

  // Random access by the index: the connections the index declares (a chunk read out of
  // file order may use one defined in an earlier chunk), then one chunk at a time.
  void addConnections(const std::map<std::uint32_t, Connection>& connections);
  const std::map<std::uint32_t, Connection>& connections() const { return connections_; }
  // Reads the chunk record at file offset `pos`; false at damage (see damage()).
  bool openChunk(std::uint64_t pos);
  // The next message of the open chunk; false at its end or at damage.
  bool nextInOpenChunk(ScannedMessage& out, const Want& want);
  // The open chunk's uncompressed bytes (shared with the messages taken from it).
  std::shared_ptr<const std::uint8_t[]> chunkBuffer() const { return chunk_; }
  std::size_t chunkBytes() const { return chunk_size_; }
  // File offset of the chunk record the last message came from.
  std::uint64_t chunkRecord() const { return chunk_record_; }

 private:
  bool readTopRecord();
  bool loadChunk(const Record& record);
  bool nextInChunk(ScannedMessage& out, const Want& want);
  void addConnection(const Fields& header, const std::uint8_t* data, std::size_t size);
  bool fail(const std::string& what);

  RecordFile file_;
  // The current chunk's records, uncompressed: a buffer of its own for each chunk, since
  // messages handed out keep theirs; a chunk's buffer is reused once none of them is held.
  std::shared_ptr<std::uint8_t[]> chunk_;
  ChunkBuffers buffers_;  // chunk_ is taken from these
  std::size_t chunk_size_ = 0;
  std::size_t chunk_pos_ = 0;
  std::uint64_t chunk_start_ = 0;   // file offset of the chunk's data
  std::uint64_t chunk_record_ = 0;  // file offset of the chunk's record
  bool in_chunk_ = false, chunk_cut_ = false;
  std::map<std::uint32_t, Connection> connections_;
};

}  // namespace lvdot::ros1::detail
