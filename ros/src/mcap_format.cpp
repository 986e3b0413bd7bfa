#include "mcap_format.hpp"

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <memory>

namespace lvdot::ros1::mcap {

const std::uint8_t* Fields::take(std::uint64_t k) {
  if (k > n_ - pos_)
    throw FormatError(std::string(what_) + " record of " + std::to_string(n_) +
                      " bytes ends inside a field of " + std::to_string(k) + " bytes at byte " +
                      std::to_string(pos_));
  const std::uint8_t* p = p_ + pos_;
  pos_ += static_cast<std::size_t>(k);
  return p;
}

std::string Fields::str() {
  std::uint64_t n = 0;
  const std::uint8_t* p = bytes(n);
  return {reinterpret_cast<const char*>(p), static_cast<std::size_t>(n)};
}

const std::uint8_t* Fields::bytes(std::uint64_t& n, bool wide) {
  n = wide ? u64() : u32();
  return take(n);
}

Fields Fields::sub(const char* what) {
  std::uint64_t n = 0;
  const std::uint8_t* p = bytes(n);
  return Fields(p, static_cast<std::size_t>(n), what);
}

const std::uint8_t* Fields::rest(std::size_t& n) {
  n = n_ - pos_;
  return take(n);
}

std::map<std::string, std::string> Fields::stringMap() {
  Fields m = sub(what_);
  std::map<std::string, std::string> out;
  while (!m.done()) {
    std::string key = m.str();
    out[key] = m.str();
  }
  return out;
}

Schema readSchema(Fields f) {
  Schema s;
  s.id = f.u16();
  s.name = f.str();
  s.encoding = f.str();
  s.data = f.str();
  return s;
}

Channel readChannel(Fields f) {
  Channel c;
  c.id = f.u16();
  c.schema_id = f.u16();
  c.topic = f.str();
  c.message_encoding = f.str();
  f.stringMap();  // metadata (QoS profiles): not needed
  return c;
}

ChunkHeader readChunk(Fields f) {
  ChunkHeader c;
  c.start = f.u64();
  c.end = f.u64();
  c.uncompressed_size = f.u64();
  c.crc = f.u32();
  c.compression = f.str();
  c.records = f.bytes(c.records_size, true);
  return c;
}

ChunkIndex readChunkIndex(Fields f) {
  ChunkIndex c;
  c.start = f.u64();
  c.end = f.u64();
  c.offset = f.u64();
  c.length = f.u64();
  return c;  // the message index offsets, compression and sizes are not needed
}

Statistics readStatistics(Fields f) {
  Statistics s;
  s.messages = f.u64();
  f.u16();  // schemas
  f.u32();  // channels
  f.u32();  // attachments
  f.u32();  // metadata
  f.u32();  // chunks
  s.start = f.u64();
  s.end = f.u64();
  Fields counts = f.sub("Statistics");
  while (!counts.done()) {
    const std::uint16_t channel = counts.u16();
    s.channel_messages[channel] = counts.u64();
  }
  return s;
}

MessageHeader readMessage(Fields f) {
  MessageHeader m;
  m.channel = f.u16();
  f.u32();  // sequence
  m.log_time = f.u64();
  f.u64();  // publish time
  m.data = f.rest(m.size);
  return m;
}

namespace {

// A buffer of `n` bytes, not zeroed (the decompression fills it).
std::shared_ptr<std::uint8_t[]> buffer(std::uint64_t n) {
  return std::shared_ptr<std::uint8_t[]>(new std::uint8_t[std::max<std::uint64_t>(n, 1)]);
}

void unzstd(const ChunkHeader& c, std::uint8_t* out) {
  const std::size_t n = ZSTD_decompress(out, c.uncompressed_size, c.records, c.records_size);
  if (ZSTD_isError(n))
    throw FormatError(std::string("zstd chunk does not decompress: ") + ZSTD_getErrorName(n));
  if (n != c.uncompressed_size)
    throw FormatError("zstd chunk decompresses to " + std::to_string(n) +
                      " bytes, its header says " + std::to_string(c.uncompressed_size));
}

void unlz4(const ChunkHeader& c, std::uint8_t* out) {
  LZ4F_dctx* raw = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION)))
    throw FormatError("lz4: cannot create a decompression context");
  std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> ctx(
      raw, LZ4F_freeDecompressionContext);
  const std::size_t size = c.uncompressed_size;
  std::size_t in_pos = 0, out_pos = 0;
  while (in_pos < c.records_size) {
    std::size_t in_n = c.records_size - in_pos, out_n = size - out_pos;
    const std::size_t hint =
        LZ4F_decompress(ctx.get(), out + out_pos, &out_n, c.records + in_pos, &in_n, nullptr);
    if (LZ4F_isError(hint))
      throw FormatError(std::string("lz4 chunk does not decompress: ") + LZ4F_getErrorName(hint));
    in_pos += in_n;
    out_pos += out_n;
    if (hint == 0) break;  // the frame's end
    if (in_n == 0 && out_n == 0)
      throw FormatError("lz4 chunk decompresses to more than its header's " + std::to_string(size) +
                        " bytes");
  }
  if (out_pos != size || in_pos != c.records_size)
    throw FormatError("lz4 chunk decompresses to " + std::to_string(out_pos) +
                      " bytes, its header says " + std::to_string(size));
}

}  // namespace

std::shared_ptr<std::uint8_t[]> decompress(const ChunkHeader& c) {
  constexpr std::uint64_t kMax = std::uint64_t{1} << 32;  // 4 GB: no real chunk is larger
  if (c.uncompressed_size > kMax)
    throw FormatError("chunk claims " + std::to_string(c.uncompressed_size) +
                      " bytes uncompressed");
  if (c.compression.empty() && c.records_size != c.uncompressed_size)
    throw FormatError("uncompressed chunk of " + std::to_string(c.records_size) +
                      " bytes, its header says " + std::to_string(c.uncompressed_size));
  if (!c.compression.empty() && c.compression != "zstd" && c.compression != "lz4")
    throw FormatError("chunk compressed with '" + c.compression +
                      "' (lvdot reads zstd, lz4 and uncompressed chunks)");
  std::shared_ptr<std::uint8_t[]> out = buffer(c.uncompressed_size);
  if (c.compression.empty()) {
    std::copy_n(c.records, c.records_size, out.get());
  } else if (c.compression == "zstd") {
    unzstd(c, out.get());
  } else if (c.compression == "lz4") {
    unlz4(c, out.get());
  } else {
    throw FormatError("chunk compressed with '" + c.compression +
                      "' (lvdot reads zstd, lz4 and uncompressed chunks)");
  }
  if (c.crc != 0) {
    const std::uint32_t crc = crc32(out.get(), c.uncompressed_size);
    if (crc != c.crc)
      throw FormatError("chunk CRC mismatch (its header says " + std::to_string(c.crc) +
                        ", its records give " + std::to_string(crc) + ")");
  }
  return out;
}

std::uint32_t crc32(const std::uint8_t* p, std::size_t n, std::uint32_t crc) {
  // zlib's: several times faster than a byte table, which made the CRC the cost of reading.
  constexpr std::size_t kStep = 1u << 30;  // zlib takes a uInt length
  while (n > 0) {
    const std::size_t k = std::min(n, kStep);
    crc = static_cast<std::uint32_t>(::crc32(crc, p, static_cast<uInt>(k)));
    p += k;
    n -= k;
  }
  return crc;
}

}  // namespace lvdot::ros1::mcap
