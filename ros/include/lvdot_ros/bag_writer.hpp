#pragma once
// Writes lvdot sensor messages into a ROS1 bag on the topics of docs/formats.md §1, and a whole
// simulation run that way (`lvdot sim`).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lvdot/config.hpp"
#include "lvdot/core/messages.hpp"
#include "lvdot/core/rig.hpp"
#include "lvdot_ros/frames.hpp"
#include "lvdot_ros/msgs.hpp"

namespace lvdot::sim {
class Simulator;
}

namespace lvdot::ros1 {

// How camera images go into the bag. Raw: sensor_msgs/Image on the configured topic T.
// Otherwise as image_transport records them, sensor_msgs/CompressedImage: depth on
// T/compressedDepth (16UC1 PNG, lossless after the millimetre rounding), color on
// T/compressed (jpeg, lossy, or png). camera_info topics are the same either way.
enum class DepthTransport { kRaw, kCompressedDepth };
enum class ColorTransport { kRaw, kJpeg, kPng };
struct ImageTransport {
  DepthTransport depth = DepthTransport::kRaw;
  ColorTransport color = ColorTransport::kRaw;
};

// Choices of the file's format that change its bytes, not its messages.
enum class ChunkCompression { kZstd, kLz4, kNone };
struct FileOptions {
  // An MCAP's chunks: zstd as the mcap CLI writes them, or lz4 (`--record`: several times
  // faster to compress, into larger chunks; Foxglove reads both).
  ChunkCompression compression = ChunkCompression::kZstd;
  // zstd's level: 3 as the mcap CLI; 1 about twice as fast, into some 8 % more bytes.
  int zstd_level = 3;
};

// A message of any type, serialized, with its type's name, MD5 sum and definition. `cdr`:
// the bytes are ROS 2's CDR, for an MCAP or .db3 (datatype still the ROS1 name; the schema
// text comes from the writer's own list, md5sum and definition are unused).
struct SerializedMessage {
  std::string datatype, md5sum, definition;
  std::vector<std::uint8_t> bytes;
  bool cdr = false;
};

// Into `out`, whose bytes keep their capacity: a writer of large messages (images) reuses
// one, and its memory is not fresh (page faults) for each.
template <typename M>
void serializeMessage(const M& message, SerializedMessage& out) {
  namespace traits = ros::message_traits;
  out.datatype = traits::DataType<M>::value();
  out.md5sum = traits::MD5Sum<M>::value();
  out.definition = traits::Definition<M>::value();
  out.bytes.resize(ros::serialization::serializationLength(message));
  ros::serialization::OStream stream(out.bytes.data(),
                                     static_cast<std::uint32_t>(out.bytes.size()));
  ros::serialization::serialize(stream, message);
}

template <typename M>
SerializedMessage serializeMessage(const M& message) {
  SerializedMessage out;
  serializeMessage(message, out);
  return out;
}

// The format is the file's: a name ending in .mcap gives MCAP (ROS 2 CDR messages, zstd
// chunks, with summary), .db3 a rosbag2 sqlite3 file, anything else a ROS1 bag.
// Each message goes out with bag time = its header stamp. Before the first one, the rig's
// extrinsics go out once on /tf_static (latched, stamped as that first message). Camera
// i's messages go to camera_topics[i] in camera i's frames (FrameIds::camera).
class BagWriter {
 public:
  // Throws BagError naming the file when it cannot be created, or when camera_topics has
  // fewer entries than the rig has cameras.
  BagWriter(const std::string& path, const SensorRig& rig, TopicsConfig topics = {},
            FrameIds frames = {},
            std::vector<CameraTopics> camera_topics = RigConfig{}.cameraTopics(),
            ImageTransport transport = {}, FileOptions file = {});
  ~BagWriter();  // closes the bag (errors then are swallowed: call close() to see them)

  // Odometry, a LiDAR scan, a depth frame (16UC1 mm, followed by its camera_info) or a
  // color image (bgr8, followed by its camera_info), images as the ImageTransport says;
  // returns false for Detections2D, which have no place in the bag. Throws BagError for a message
  // that cannot be written (a stamp ≤ 0, a wrong image type …).
  bool write(const SensorMessage& message);
  // Any other message (lvdot's results: lvdot_msgs, visualization_msgs, images) at bag
  // time `stamp` on `topic`, serialized as the file wants it (see ros2()). Throws BagError,
  // also for a message in the other serialization.
  void write(const std::string& topic, double stamp, const SerializedMessage& message);
  // The file takes ROS 2 messages in CDR (an MCAP or .db3), not ROS1's serialization.
  bool ros2() const { return ros2_; }
  // A color camera_info alone: the simulator has color frames but no color images.
  void writeColorInfo(double stamp, int camera = 0);
  // Writes the index and closes the file; later writes throw.
  void close();

  long messages() const { return messages_; }  // written so far, tf_static included
  // The topics camera `camera`'s images go to (with the transport's suffix); checked.
  const std::string& depthTopic(int camera) const;
  const std::string& colorTopic(int camera) const;

 private:
  void start(double stamp);
  void writeDepth(const DepthFrame& depth);
  void writeColor(const ColorImage& color);
  std::size_t cameraIndex(int camera) const;  // checked
  template <typename M>
  void put(const std::string& topic, const M& message);

  struct Bag;
  std::unique_ptr<Bag> bag_;
  std::string path_;
  SensorRig rig_;
  TopicsConfig topics_;
  FrameIds frames_;
  std::vector<CameraTopics> camera_topics_;  // as written: image topics with their suffix
  ImageTransport transport_;
  bool started_ = false;
  bool ros2_ = false;
  long messages_ = 0;
};

struct SimulationBagSummary {
  long odometry = 0, scans = 0, depth_frames = 0, detections = 0;
};

// Runs `simulator` to its end into a bag at `path` (rig from simulator.rig()). Detections2D
// go to `on_detections` (e.g. a det2d.jsonl writer), with a color camera_info in the bag
// at each one's stamp. Images go into the bag as `transport` says. Throws BagError.
SimulationBagSummary writeSimulationBag(
    const std::string& path, sim::Simulator& simulator, const TopicsConfig& topics = {},
    const FrameIds& frames = {}, const std::function<void(const Detections2D&)>& on_detections = {},
    const std::vector<CameraTopics>& camera_topics = RigConfig{}.cameraTopics(),
    const ImageTransport& transport = {});

// Writes `folder`/metadata.yaml (rosbag2_bagfile_information) for the rosbag2 files in it
// (.db3 or .mcap, names relative to it), with their topics, counts and time spans as read
// back from them. Throws BagError.
void writeRosbag2Metadata(const std::string& folder, const std::vector<std::string>& files);

}  // namespace lvdot::ros1
