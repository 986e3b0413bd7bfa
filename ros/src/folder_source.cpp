#include "folder_source.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "cdr_msgs.hpp"
#include "lvdot_ros/bag_writer.hpp"

namespace lvdot::ros1::detail {

namespace {

// Seconds (as secondsOf gives them) back to the nanosecond they came from.
std::uint64_t ns(double seconds) {
  return toRosTime(seconds).toNSec();
}

}  // namespace

FolderSource::FolderSource(const std::string& path) : MessageSource(path) {
  const std::filesystem::path yaml = std::filesystem::path(path) / "metadata.yaml";
  const std::string where = "rosbag2 folder '" + path + "': ";
  if (!std::filesystem::is_regular_file(yaml))
    throw BagError(where + "no metadata.yaml (a rosbag2 folder has one)");
  std::vector<std::string> names;
  try {
    const YAML::Node info = YAML::LoadFile(yaml.string())["rosbag2_bagfile_information"];
    if (!info) throw BagError(where + "metadata.yaml has no rosbag2_bagfile_information");
    const std::string compression = info["compression_format"].as<std::string>("");
    if (!compression.empty())
      throw BagError(where + "its files are compressed with '" + compression +
                     "' (lvdot reads uncompressed files; MCAP's own chunk compression is fine)");
    for (const YAML::Node& f : info["relative_file_paths"]) names.push_back(f.as<std::string>());
  } catch (const YAML::Exception& e) {
    throw BagError(where + "metadata.yaml: " + e.what());
  }
  if (names.empty()) throw BagError(where + "metadata.yaml lists no file (relative_file_paths)");
  for (const std::string& listed : names) {
    // Early rosbag2 versions listed the files with the folder's name in front.
    std::string name = listed;
    if (!std::filesystem::exists(std::filesystem::path(path) / name))
      name = std::filesystem::path(listed).filename().string();
    const std::string file = (std::filesystem::path(path) / name).string();
    const std::string ext = std::filesystem::path(name).extension().string();
    if (ext != ".db3" && ext != ".mcap")
      throw BagError(where + "file '" + name + "' is neither .db3 nor .mcap");
    if (!std::filesystem::is_regular_file(file))
      throw BagError(where + "metadata.yaml lists '" + listed + "', which is not there");
    files_.push_back(openMessageSource(file));
  }
  std::map<std::string, std::size_t> index;
  bool any = false;
  for (const auto& f : files_) {
    const BagSummary& s = f->summary();
    for (const TopicInfo& t : s.topics) {
      auto [it, added] = index.emplace(t.topic, summary_.topics.size());
      if (added) {
        summary_.topics.push_back({t.topic, t.type, 0});
        summary_.md5[t.topic] = s.md5.at(t.topic);
      }
      summary_.topics[it->second].messages += t.messages;
    }
    if (!s.topics.empty()) {
      summary_.begin = any ? std::min(summary_.begin, s.begin) : s.begin;
      summary_.end = any ? std::max(summary_.end, s.end) : s.end;
      any = true;
    }
    indexed_ = indexed_ && f->indexed();
    if (damage_.empty() && !f->damage().empty()) damage_ = f->path() + ": " + f->damage();
  }
}

FolderSource::~FolderSource() = default;

std::string FolderSource::where(const RawMessage& raw) const {
  const auto it = file_of_.find(raw.connection);
  if (it == file_of_.end()) return "rosbag2 folder '" + path_ + "'";
  return files_[it->second]->where(raw);
}

std::vector<RawMessage> FolderSource::first(const std::string& topic, std::size_t max) {
  std::vector<RawMessage> out;
  for (std::size_t i = 0; i < files_.size() && out.size() < max; ++i)
    for (RawMessage& m : files_[i]->first(topic, max - out.size())) {
      file_of_[m.connection] = i;
      out.push_back(std::move(m));
    }
  return out;
}

void FolderSource::stream(const std::vector<std::string>& topics) {
  heads_.assign(files_.size(), std::nullopt);
  for (std::size_t i = 0; i < files_.size(); ++i) {
    files_[i]->stream(topics);
    heads_[i] = files_[i]->next();
  }
  streaming_ = true;
}

std::optional<RawMessage> FolderSource::next() {
  if (!streaming_) return std::nullopt;
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < heads_.size(); ++i) {
    if (!heads_[i]) continue;
    if (!best) {
      best = i;
      continue;
    }
    const RawMessage& a = *heads_[i];
    const RawMessage& b = *heads_[*best];
    const StreamOrder oa{ns(a.bag_time), &a.connection->topic, i};
    const StreamOrder ob{ns(b.bag_time), &b.connection->topic, *best};
    if (ob > oa) best = i;
  }
  if (!best) {
    streaming_ = false;
    return std::nullopt;
  }
  RawMessage out = std::move(*heads_[*best]);
  file_of_[out.connection] = *best;
  heads_[*best] = files_[*best]->next();  // a file's damage ends the stream here
  ++taken_;
  return out;
}

}  // namespace lvdot::ros1::detail

namespace lvdot::ros1 {

void writeRosbag2Metadata(const std::string& folder, const std::vector<std::string>& files) {
  using namespace detail;
  YAML::Emitter out;
  std::map<std::string, std::pair<std::string, std::size_t>> topics;  // name → type, count
  std::vector<std::string> order;
  double begin = 0.0, end = 0.0;
  std::size_t total = 0;
  bool any = false;
  YAML::Node file_nodes;
  for (const std::string& name : files) {
    const auto source = openMessageSource((std::filesystem::path(folder) / name).string());
    const BagSummary& s = source->summary();
    std::size_t count = 0;
    for (const TopicInfo& t : s.topics) {
      auto [it, added] = topics.emplace(t.topic, std::pair(cdr::ros2Type(t.type), 0));
      if (added) order.push_back(t.topic);
      it->second.second += t.messages;
      count += t.messages;
    }
    YAML::Node f;
    f["path"] = name;
    f["starting_time"]["nanoseconds_since_epoch"] = ns(s.begin);
    f["duration"]["nanoseconds"] = ns(s.end) - ns(s.begin);
    f["message_count"] = count;
    file_nodes.push_back(f);
    begin = any ? std::min(begin, s.begin) : s.begin;
    end = any ? std::max(end, s.end) : s.end;
    any = true;
    total += count;
  }
  YAML::Node info;
  info["version"] = 5;
  info["storage_identifier"] =
      std::filesystem::path(files.front()).extension() == ".mcap" ? "mcap" : "sqlite3";
  info["duration"]["nanoseconds"] = ns(end) - ns(begin);
  info["starting_time"]["nanoseconds_since_epoch"] = ns(begin);
  info["message_count"] = total;
  for (const std::string& topic : order) {
    YAML::Node t;
    t["topic_metadata"]["name"] = topic;
    t["topic_metadata"]["type"] = topics[topic].first;
    t["topic_metadata"]["serialization_format"] = "cdr";
    t["topic_metadata"]["offered_qos_profiles"] = "";
    t["message_count"] = topics[topic].second;
    info["topics_with_message_count"].push_back(t);
  }
  info["compression_format"] = "";
  info["compression_mode"] = "";
  for (const std::string& name : files) info["relative_file_paths"].push_back(name);
  info["files"] = file_nodes;
  YAML::Node root;
  root["rosbag2_bagfile_information"] = info;
  out << root;
  const std::string path = (std::filesystem::path(folder) / "metadata.yaml").string();
  std::ofstream file(path);
  file << out.c_str() << "\n";
  file.close();
  if (!file) throw BagError("rosbag2 folder '" + folder + "': cannot write metadata.yaml");
}

}  // namespace lvdot::ros1
