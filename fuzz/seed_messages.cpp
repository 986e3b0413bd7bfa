// fuzz_seed_messages BAG OUT: the seeds of the message targets, cut from a recorded (or
// simulated) bag of any format: the first messages of each topic, with the wire-format
// byte in front (fuzz_message.hpp), in OUT/<target>/; CDR messages also bare in OUT/cdr/.
// Each PointCloud2 scan is also written as a Livox CustomMsg (OUT/livox/: ROS1, ROS1 with
// its definition in front, CDR), as the Livox drivers record the same points.
// An MCAP file is also rewritten as MCAP with plain chunks and no CRCs, with and without a
// summary section (OUT/mcap/): a mutated byte of a compressed or checksummed chunk only
// reaches the decompressor or the CRC check, these reach the record parser.
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

#include "cdr_msgs.hpp"
#include "lvdot_ros/pointcloud.hpp"
#include "mcap_writer.hpp"
#include "message_source.hpp"

namespace {

void writePlainMcap(lvdot::ros1::detail::MessageSource& source, const std::string& path,
                    bool summary) {
  using namespace lvdot::ros1;
  mcap::WriterOptions options;
  options.compression = mcap::Compression::kNone;
  options.crc = false;
  options.summary = summary;
  mcap::Writer writer(path, options);
  std::vector<std::string> topics;
  for (const auto& topic : source.summary().topics) topics.push_back(topic.topic);
  source.stream(topics);
  while (const auto raw = source.next()) {
    const detail::Connection& c = *raw->connection;
    const std::uint16_t channel =
        writer.channel(c.topic, cdr::ros2Type(c.type), cdr::ros2Definition(c.type));
    writer.write(channel, static_cast<std::uint64_t>(raw->bag_time * 1e9), raw->bytes, raw->size);
  }
  writer.close();
}

// The scan's points as livox_ros_driver2 records them, 1 µs apart.
lvdot::ros1::livox::CustomMsg2 customMsgOf(const lvdot::ros1::msg::PointCloud2& cloud) {
  using namespace lvdot::ros1;
  livox::CustomMsg2 m;
  m.header = cloud.header;
  m.timebase = cloud.header.stamp.toNSec();
  for (const lvdot::Point& p : toLidarScan(cloud, "/seed").points) {
    livox::CustomPoint q;
    q.offset_time = static_cast<std::uint32_t>(1000 * m.points.size());
    q.x = p.x();
    q.y = p.y();
    q.z = p.z();
    q.line = static_cast<std::uint8_t>(m.points.size() % 4);
    m.points.push_back(q);
  }
  m.point_num = static_cast<std::uint32_t>(m.points.size());
  return m;
}

// The livox target's seeds (fuzz_livox.cpp's input layout) of one scan.
void writeLivoxSeeds(const lvdot::ros1::msg::PointCloud2& cloud, const std::filesystem::path& out,
                     const std::string& name) {
  using namespace lvdot::ros1;
  const livox::CustomMsg2 m = customMsgOf(cloud);
  std::vector<std::uint8_t> ros1(ros::serialization::serializationLength(m));
  ros::serialization::OStream stream(ros1.data(), static_cast<std::uint32_t>(ros1.size()));
  ros::serialization::serialize(stream, m);
  const std::string definition = livox::customMsgDefinition("livox_ros_driver2");
  std::filesystem::create_directories(out / "livox");
  const auto write = [&](const std::string& suffix, const std::string& prefix,
                         const std::vector<std::uint8_t>& bytes) {
    std::ofstream file(out / "livox" / (name + suffix), std::ios::binary);
    file.write(prefix.data(), static_cast<std::streamsize>(prefix.size()));
    file.write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  };
  write("_ros1", std::string(2, '\0'), ros1);
  write("_definition", std::string("\0\1", 2) + definition + '\0', ros1);
  write("_cdr", std::string(1, '\1'), cdr::write(m));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lvdot::ros1::detail;
  if (argc != 3) {
    std::cerr << "usage: fuzz_seed_messages BAG OUT\n";
    return 2;
  }
  const std::map<std::string, std::string> target_of = {
      {"sensor_msgs/PointCloud2", "pointcloud2"},
      {"sensor_msgs/Image", "image"},
      {"sensor_msgs/CompressedImage", "compressed_image"},
      {"sensor_msgs/CameraInfo", "camera_info"},
      {"nav_msgs/Odometry", "odometry"},
      {"geometry_msgs/PoseStamped", "odometry"},
      {"tf2_msgs/TFMessage", "tf"}};
  const std::filesystem::path out = argv[2];
  const std::string stem = std::filesystem::path(argv[1]).filename().string();
  try {
    const auto source = openMessageSource(argv[1]);
    int written = 0;
    for (const auto& topic : source->summary().topics) {
      const auto target = target_of.find(topic.type);
      if (target == target_of.end()) continue;
      std::string name = topic.topic;
      for (char& c : name)
        if (c == '/') c = '_';
      int index = 0;
      for (const RawMessage& raw : source->first(topic.topic, 2)) {
        const bool cdr = raw.encoding == Encoding::kCdr;
        const auto write = [&](const std::string& dir, bool prefixed) {
          std::filesystem::create_directories(out / dir);
          std::ofstream file(out / dir / (stem + name + "_" + std::to_string(index)),
                             std::ios::binary);
          if (prefixed) file.put(cdr ? 1 : 0);
          file.write(reinterpret_cast<const char*>(raw.bytes),
                     static_cast<std::streamsize>(raw.size));
          ++written;
        };
        write(target->second, true);
        if (cdr) write("cdr", false);
        if (target->second == "pointcloud2") {
          writeLivoxSeeds(decode<lvdot::ros1::msg::PointCloud2>(raw), out,
                          stem + name + "_" + std::to_string(index));
          written += 3;
        }
        ++index;
      }
    }
    const std::string ext = std::filesystem::path(argv[1]).extension().string();
    if (ext == ".mcap") {
      const std::string plain = std::filesystem::path(argv[1]).stem().string() + "-plain";
      std::filesystem::create_directories(out / "mcap");
      writePlainMcap(*source, (out / "mcap" / (plain + ".mcap")).string(), true);
      writePlainMcap(*source, (out / "mcap" / (plain + "-unindexed.mcap")).string(), false);
      written += 2;
    }
    std::cerr << "fuzz_seed_messages: " << written << " seeds from " << argv[1] << "\n";
  } catch (const std::exception& e) {
    std::cerr << "fuzz_seed_messages: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
