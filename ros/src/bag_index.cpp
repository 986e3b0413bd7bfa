// The bag's index — the connection and chunk-info records at the end, as `rosbag info`
// reads them: topics, counts and time span without reading a message. Parsed here with
// every length checked, not with rosbag::Bag, which trusts the index and can crash on a
// corrupt one (and keeps an entry per message in memory).
#include <algorithm>

#include "bag_format.hpp"
#include "bag_source.hpp"

namespace lvdot::ros1::detail {

namespace {

struct IndexCounts {
  std::map<std::uint32_t, Connection> connections;
  std::map<std::uint32_t, std::size_t> messages;  // by connection
  double begin = 0.0, end = 0.0;
  std::vector<ChunkSpan> chunks;
};

bool readConnection(RecordFile& file, IndexCounts& index) {
  Record r;
  std::vector<std::uint8_t> data;
  if (!file.readHeader(r) || opOf(r.header) != kOpConnection || r.data_len > kMaxHeader ||
      !file.read(r.data_len, data))
    return false;
  Fields fields;
  bool ok = parseFields(data.data(), data.size(), fields);
  const auto id = static_cast<std::uint32_t>(field(r.header, "conn", 4, ok));
  if (!ok || !r.header.count("topic")) return false;
  index.connections[id] = Connection{r.header.at("topic"), fields["type"], fields["md5sum"],
                                     fields["message_definition"]};
  return true;
}

bool readChunkInfo(RecordFile& file, IndexCounts& index, bool first) {
  Record r;
  std::vector<std::uint8_t> data;
  if (!file.readHeader(r) || opOf(r.header) != kOpChunkInfo) return false;
  bool ok = true;
  const std::uint64_t start_time = field(r.header, "start_time", 8, ok);
  const std::uint64_t end_time = field(r.header, "end_time", 8, ok);
  const std::uint64_t pos = field(r.header, "chunk_pos", 8, ok);
  const std::uint64_t count = field(r.header, "count", 4, ok);
  if (!ok || r.data_len != 8 * count || pos >= file.size() || !file.read(r.data_len, data))
    return false;
  const double start = seconds(start_time), end = seconds(end_time);
  index.chunks.push_back({pos, nanoseconds(start_time), nanoseconds(end_time)});
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::uint32_t id = u32(data.data() + 8 * i);
    if (!index.connections.count(id)) return false;
    index.messages[id] += u32(data.data() + 8 * i + 4);
  }
  index.begin = first ? start : std::min(index.begin, start);
  index.end = first ? end : std::max(index.end, end);
  return true;
}

}  // namespace

BagSummary readIndex(const std::string& path) {
  RecordFile file(path);
  const auto error = [&](const std::string& why) {
    return BagError("bag '" + path + "': " + why + (file.error().empty() ? "" : ": ") +
                    file.error());
  };
  Record header;
  bool ok = file.readHeader(header) && opOf(header.header) == kOpBagHeader;
  const std::uint64_t index_pos = field(header.header, "index_pos", 8, ok);
  const std::uint64_t connections = field(header.header, "conn_count", 4, ok);
  const std::uint64_t chunks = field(header.header, "chunk_count", 4, ok);
  if (!ok) throw error("no valid bag header record");
  if (index_pos == 0 || index_pos >= file.size() || !file.seek(index_pos))
    throw error("no index (a recording cut short, or a truncated copy)");
  IndexCounts index;
  for (std::uint64_t i = 0; i < connections; ++i)
    if (!readConnection(file, index)) throw error("damaged index (connection records)");
  for (std::uint64_t i = 0; i < chunks; ++i)
    if (!readChunkInfo(file, index, i == 0)) throw error("damaged index (chunk records)");
  BagSummary summary;
  for (const auto& [id, c] : index.connections) {
    // The topic by name, not the binding: clang 14 cannot capture a structured binding.
    const std::string& topic = c.topic;
    const auto it = std::find_if(summary.topics.begin(), summary.topics.end(),
                                 [&](const TopicInfo& t) { return t.topic == topic; });
    const std::size_t n = index.messages.count(id) ? index.messages.at(id) : 0;
    if (it != summary.topics.end()) {
      it->messages += n;
      continue;
    }
    summary.topics.push_back({c.topic, c.type, n});
    summary.md5[c.topic] = c.md5;
  }
  summary.begin = index.begin;
  summary.end = index.end;
  summary.connections = std::move(index.connections);
  summary.chunks = std::move(index.chunks);
  return summary;
}

}  // namespace lvdot::ros1::detail
