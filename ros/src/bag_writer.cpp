#include "lvdot_ros/bag_writer.hpp"

#include <ros/message_traits.h>
#include <rosbag/bag.h>

#include <filesystem>
#include <map>

#include "cdr_msgs.hpp"
#include "db3_writer.hpp"
#include "lvdot_ros/camera_info.hpp"
#include "lvdot_ros/compressed_image.hpp"
#include "lvdot_ros/image.hpp"
#include "lvdot_ros/odometry.hpp"
#include "lvdot_ros/pointcloud.hpp"
#include "lvdot_ros/tf_static.hpp"
#include "mcap_writer.hpp"

// A message rosbag writes as it is: the bytes and type of a SerializedMessage.
namespace ros::message_traits {
template <>
struct MD5Sum<lvdot::ros1::SerializedMessage> {
  static const char* value(const lvdot::ros1::SerializedMessage& m) { return m.md5sum.c_str(); }
};
template <>
struct DataType<lvdot::ros1::SerializedMessage> {
  static const char* value(const lvdot::ros1::SerializedMessage& m) { return m.datatype.c_str(); }
};
template <>
struct Definition<lvdot::ros1::SerializedMessage> {
  static const char* value(const lvdot::ros1::SerializedMessage& m) { return m.definition.c_str(); }
};
}  // namespace ros::message_traits

namespace ros::serialization {
template <>
struct Serializer<lvdot::ros1::SerializedMessage> {
  template <typename Stream>
  static void write(Stream& stream, const lvdot::ros1::SerializedMessage& m) {
    if (!m.bytes.empty())
      std::memcpy(stream.advance(static_cast<std::uint32_t>(m.bytes.size())), m.bytes.data(),
                  m.bytes.size());
  }
  static std::uint32_t serializedLength(const lvdot::ros1::SerializedMessage& m) {
    return static_cast<std::uint32_t>(m.bytes.size());
  }
};
}  // namespace ros::serialization

namespace lvdot::ros1 {

// One of the three formats, by the file's extension.
struct BagWriter::Bag {
  rosbag::Bag bag;                          // .bag (or any other name): ROS1
  std::unique_ptr<mcap::Writer> mcap;       // .mcap
  std::unique_ptr<db3::Writer> db3;         // .db3
  std::map<std::string, std::int64_t> ids;  // ROS 2 channel or topic id, by topic

  bool ros1() const { return !mcap && !db3; }
  // A message in CDR at `stamp`, on `topic` as ROS 2 type `type` (a ROS1 name).
  void writeCdr(const std::string& topic, const std::string& type, const ros::Time& stamp,
                const std::vector<std::uint8_t>& bytes) {
    auto it = ids.find(topic);
    if (it == ids.end()) {
      const std::string ros2 = cdr::ros2Type(type);
      const std::int64_t id =
          mcap ? mcap->channel(topic, ros2, cdr::ros2Definition(type)) : db3->topic(topic, ros2);
      it = ids.emplace(topic, id).first;
    }
    const std::uint64_t ns = std::uint64_t{stamp.sec} * 1000000000u + stamp.nsec;
    if (mcap)
      mcap->write(static_cast<std::uint16_t>(it->second), ns, bytes.data(), bytes.size());
    else
      db3->write(it->second, ns, bytes.data(), bytes.size());
  }
};

namespace {

// A latched connection, as a recorder stores /tf_static, so `rosbag play` latches it too.
// (Built in one go: assigning a const char* to a map entry trips GCC 12's -Wrestrict
// false positive, bug 105329.)
template <typename M>
boost::shared_ptr<ros::M_string> latched() {
  return boost::make_shared<ros::M_string>(
      ros::M_string{{"type", ros::message_traits::DataType<M>::value()},
                    {"md5sum", ros::message_traits::MD5Sum<M>::value()},
                    {"message_definition", ros::message_traits::Definition<M>::value()},
                    {"callerid", "/lvdot"},
                    {"latching", "1"}});
}

// Each sensor needs a frame of its own in tf_static (a camera's depth and color may share
// one, see rigTransforms), and each camera stream a topic of its own; else a reader would
// give one camera's mount or frames to another.
void checkDistinct(const std::string& path, const FrameIds& frames,
                   const std::vector<CameraTopics>& topics, const SensorRig& rig) {
  std::map<std::string, std::string> frame_of, topic_of;  // name → whose
  const auto claim = [&](std::map<std::string, std::string>& owner, const std::string& name,
                         const std::string& who, const char* what) {
    const auto [it, added] = owner.emplace(name, who);
    if (!added && it->second != who)
      throw BagError("bag '" + path + "': " + it->second + " and " + who + " have the same " +
                     what + " '" + name + "'");
  };
  claim(frame_of, frames.body, "the body", "frame");
  claim(frame_of, frames.lidar, "the LiDAR", "frame");
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const std::string who = "camera '" + rig.cameras[i].name + "'";
    claim(frame_of, frames.cameras[i].depth, who, "frame");
    claim(frame_of, frames.cameras[i].color, who, "frame");
    const CameraTopics& t = topics[i];
    for (const auto& [topic, stream] : {std::pair(&t.depth, " depth"),
                                        {&t.depth_info, " depth info"},
                                        {&t.color, " color"},
                                        {&t.color_info, " color info"}})
      claim(topic_of, *topic, who + stream, "topic");
  }
}

// The image topics as written: compressed images go where image_transport puts them, and
// checkDistinct then sees the names a reader will.
void addSuffixes(std::vector<CameraTopics>& topics, const ImageTransport& transport) {
  for (CameraTopics& t : topics) {
    if (transport.depth != DepthTransport::kRaw) t.depth += kCompressedDepthSuffix;
    if (transport.color != ColorTransport::kRaw) t.color += kCompressedSuffix;
  }
}

}  // namespace

BagWriter::BagWriter(const std::string& path, const SensorRig& rig, TopicsConfig topics,
                     FrameIds frames, std::vector<CameraTopics> camera_topics,
                     ImageTransport transport, FileOptions file)
    : bag_(std::make_unique<Bag>()),
      path_(path),
      rig_(rig),
      topics_(std::move(topics)),
      frames_(std::move(frames)),
      camera_topics_(std::move(camera_topics)),
      transport_(transport) {
  if (camera_topics_.size() < rig_.cameras.size())
    throw BagError("bag '" + path + "': topics for " + std::to_string(camera_topics_.size()) +
                   " camera(s), but the rig has " + std::to_string(rig_.cameras.size()));
  addSuffixes(camera_topics_, transport_);
  std::vector<CameraFrames> camera_frames;
  for (std::size_t i = 0; i < rig_.cameras.size(); ++i)
    camera_frames.push_back(frames_.camera(i, rig_.cameras[i].name));
  frames_.cameras = std::move(camera_frames);
  checkDistinct(path, frames_, camera_topics_, rig_);
  const std::string ext = std::filesystem::path(path).extension().string();
  try {
    if (ext == ".mcap") {
      mcap::WriterOptions options;
      options.zstd_level = file.zstd_level;
      options.compression = file.compression == ChunkCompression::kLz4 ? mcap::Compression::kLz4
                            : file.compression == ChunkCompression::kNone
                                ? mcap::Compression::kNone
                                : mcap::Compression::kZstd;
      bag_->mcap = std::make_unique<mcap::Writer>(path, options);
    } else if (ext == ".db3") {
      bag_->db3 = std::make_unique<db3::Writer>(path);
    } else {
      bag_->bag.open(path, rosbag::bagmode::Write);
    }
  } catch (const std::exception& e) {
    // The MCAP and db3 writers name the file already; rosbag's message does not.
    if (ext == ".mcap" || ext == ".db3") throw BagError(e.what());
    throw BagError("bag '" + path + "': cannot create it: " + e.what());
  }
  ros2_ = !bag_->ros1();
}

BagWriter::~BagWriter() {
  try {
    close();
  } catch (const std::exception&) {  // a destructor must not throw
  }
}

void BagWriter::close() {
  if (bag_ && bag_->mcap) bag_->mcap->close();
  if (bag_ && bag_->db3) bag_->db3->close();
  if (bag_ && bag_->ros1()) bag_->bag.close();
  bag_.reset();
}

template <typename M>
void BagWriter::put(const std::string& topic, const M& message) {
  if (!bag_) throw BagError("bag '" + path_ + "': written after close()");
  try {
    if (bag_->ros1())
      bag_->bag.write(topic, message.header.stamp, message);
    else
      bag_->writeCdr(topic, ros::message_traits::DataType<M>::value(), message.header.stamp,
                     cdr::write(message));
  } catch (const std::exception& e) {
    throw BagError("bag '" + path_ + "': cannot write to " + topic + ": " + e.what());
  }
  ++messages_;
}

void BagWriter::start(double stamp) {
  if (started_) return;
  const msg::TFMessage tf = rigTransforms(rig_, frames_, stamp);
  if (!bag_) throw BagError("bag '" + path_ + "': written after close()");
  try {
    if (bag_->ros1())
      bag_->bag.write("/tf_static", toRosTime(stamp), tf, latched<msg::TFMessage>());
    else
      bag_->writeCdr("/tf_static", ros::message_traits::DataType<msg::TFMessage>::value(),
                     toRosTime(stamp), cdr::write(tf));
  } catch (const std::exception& e) {
    throw BagError("bag '" + path_ + "': cannot write /tf_static: " + e.what());
  }
  started_ = true;
  ++messages_;
}

void BagWriter::write(const std::string& topic, double stamp, const SerializedMessage& message) {
  try {
    start(stamp);
    if (!bag_) throw BagError("bag '" + path_ + "': written after close()");
    if (message.cdr != ros2_)
      throw BagError("bag '" + path_ + "': " + topic + ": a " +
                     (message.cdr ? "CDR message goes only to an MCAP or .db3"
                                  : "ROS1-serialized message goes only to a ROS1 bag"));
    if (ros2_)
      bag_->writeCdr(topic, message.datatype, toRosTime(stamp, topic + " stamp"), message.bytes);
    else
      bag_->bag.write(topic, toRosTime(stamp, topic + " stamp"), message);
  } catch (const ConversionError& e) {
    throw BagError("bag '" + path_ + "': " + e.what());
  } catch (const BagError&) {
    throw;
  } catch (const std::exception& e) {
    throw BagError("bag '" + path_ + "': cannot write to " + topic + ": " + e.what());
  }
  ++messages_;
}

bool BagWriter::write(const SensorMessage& message) {
  if (std::holds_alternative<Detections2D>(message)) return false;
  try {
    start(stampOf(message));
    if (const auto* odom = std::get_if<OdometryMsg>(&message)) {
      put(topics_.odom, toOdometryMessage(*odom, frames_.world, frames_.body));
    } else if (const auto* scan = std::get_if<LidarScan>(&message)) {
      put(topics_.lidar, toPointCloud2(*scan, frames_.lidar));
    } else if (const auto* depth = std::get_if<DepthFrame>(&message)) {
      writeDepth(*depth);
    } else if (const auto* color = std::get_if<ColorImage>(&message)) {
      writeColor(*color);
    }
  } catch (const ConversionError& e) {
    throw BagError("bag '" + path_ + "': " + e.what());
  }
  return true;
}

void BagWriter::writeDepth(const DepthFrame& depth) {
  const std::size_t i = cameraIndex(depth.camera);
  const std::string& frame = frames_.cameras[i].depth;
  if (transport_.depth == DepthTransport::kRaw)
    put(camera_topics_[i].depth, toDepthImage(depth, frame));
  else
    put(camera_topics_[i].depth, toCompressedDepth(depth, frame));
  put(camera_topics_[i].depth_info, toCameraInfo(rig_.cameras[i].depth, depth.stamp, frame));
}

void BagWriter::writeColor(const ColorImage& color) {
  const std::size_t i = cameraIndex(color.camera);
  const std::string& frame = frames_.cameras[i].color;
  if (transport_.color == ColorTransport::kRaw)
    put(camera_topics_[i].color, toColorMessage(color, frame));
  else
    put(camera_topics_[i].color,
        toCompressedColor(color, frame,
                          transport_.color == ColorTransport::kJpeg ? "jpeg" : "png"));
  writeColorInfo(color.stamp, color.camera);
}

std::size_t BagWriter::cameraIndex(int camera) const {
  if (camera < 0 || static_cast<std::size_t>(camera) >= rig_.cameras.size())
    throw BagError("bag '" + path_ + "': a message of camera " + std::to_string(camera) +
                   ", but the rig has " + std::to_string(rig_.cameras.size()) + " camera(s)");
  return static_cast<std::size_t>(camera);
}

const std::string& BagWriter::depthTopic(int camera) const {
  return camera_topics_[cameraIndex(camera)].depth;
}

const std::string& BagWriter::colorTopic(int camera) const {
  return camera_topics_[cameraIndex(camera)].color;
}

void BagWriter::writeColorInfo(double stamp, int camera) {
  const std::size_t i = cameraIndex(camera);
  try {
    start(stamp);
    put(camera_topics_[i].color_info,
        toCameraInfo(rig_.cameras[i].color, stamp, frames_.cameras[i].color));
  } catch (const ConversionError& e) {
    throw BagError("bag '" + path_ + "': " + e.what());
  }
}

}  // namespace lvdot::ros1
