#include "result_bag.hpp"

#include "lvdot_ros/bag_writer.hpp"
#include "lvdot_ros/image.hpp"
#include "markers.hpp"
#include "obstacle_msg.hpp"
#include "result_cdr.hpp"

namespace lvdot::ros1 {

namespace {

// The body pose on /tf (world → body), so RViz can place the body, sensor and result frames.
msg::TFMessage bodyTransform(const OdometryMsg& odom, const FrameIds& frames) {
  msg::TransformStamped t;
  t.header.stamp = toRosTime(odom.stamp, "odometry stamp");
  t.header.frame_id = toRos(frames.world);
  t.child_frame_id = toRos(frames.body);
  const Eigen::Vector3d p = odom.pose.translation();
  const Eigen::Quaterniond q(odom.pose.linear());
  t.transform.translation.x = p.x();
  t.transform.translation.y = p.y();
  t.transform.translation.z = p.z();
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  msg::TFMessage out;
  out.transforms.push_back(t);
  return out;
}

class ResultBag : public RecordBackend {
 public:
  ResultBag(const std::string& path, const SensorRig& rig, const TopicsConfig& topics,
            const FrameIds& frames)
      : path_(path),
        // Camera topics only name tf frames here: the recorder writes no camera streams.
        // lz4 chunks: zstd, even at level 1, took a sixth of the run's CPU to compress.
        writer_(path, rig, topics, frames, cameraTopics(rig), {},
                FileOptions{ChunkCompression::kLz4, 1}),
        frames_(frames) {
    for (std::size_t i = 0; i < rig.cameras.size(); ++i)
      camera_frames_.push_back(frames.camera(i, rig.cameras[i].name));
  }

  void input(const SensorMessage& message) override {
    writer_.write(message);
    if (const auto* odom = std::get_if<OdometryMsg>(&message)) try {
        writer_.write(kTfTopic, odom->stamp, serialized(bodyTransform(*odom, frames_)));
      } catch (const ConversionError& e) {
        throw BagError("bag '" + path_ + "': " + e.what());
      }
  }

  void obstacles(const ObstacleFrame& frame) override {
    try {
      writer_.write(kObstaclesTopic, frame.stamp, serialized(toObstacleArray(frame)));
      writer_.write(kMarkersTopic, frame.stamp, serialized(markers_.update(frame)));
    } catch (const ConversionError& e) {
      throw BagError("bag '" + path_ + "': " + e.what());
    }
  }

  void image(const ColorImage& picture, bool depth) override {
    const auto i = static_cast<std::size_t>(picture.camera);
    const std::string frame = i < camera_frames_.size()
                                  ? (depth ? camera_frames_[i].depth : camera_frames_[i].color)
                                  : frames_.body;
    try {
      writer_.write(kImageTopic, picture.stamp, serialized(toColorMessage(picture, frame)));
    } catch (const ConversionError& e) {
      throw BagError("bag '" + path_ + "': " + e.what());
    }
  }

  void close() override {
    try {
      writer_.close();
    } catch (const std::exception& e) {
      throw BagError("bag '" + path_ + "': cannot close it: " + e.what());
    }
  }

  std::string path() const override { return path_; }

 private:
  // Distinct placeholder topics per camera (BagWriter checks they differ).
  static std::vector<CameraTopics> cameraTopics(const SensorRig& rig) {
    std::vector<CameraTopics> topics;
    for (const CameraRig& c : rig.cameras) {
      const std::string base = "/lvdot/input/" + c.name + "/";
      topics.push_back({base + "depth", base + "depth_info", base + "color", base + "color_info"});
    }
    return topics;
  }

  // `message` as the file takes it (ROS1 or CDR), in one buffer kept from message to
  // message: ROS1's serialization reuses its bytes, and a picture is no fresh memory.
  template <typename M>
  const SerializedMessage& serialized(const M& message) {
    if (writer_.ros2())
      cdr::serializeCdr(message, message_);
    else
      serializeMessage(message, message_);
    return message_;
  }

  std::string path_;
  BagWriter writer_;
  FrameIds frames_;
  std::vector<CameraFrames> camera_frames_;
  ObstacleMarkers markers_;
  SerializedMessage message_;
};

}  // namespace

std::unique_ptr<RecordBackend> makeResultBag(const std::string& path, const SensorRig& rig,
                                             const TopicsConfig& topics, const FrameIds& frames) {
  return std::make_unique<ResultBag>(path, rig, topics, frames);
}

}  // namespace lvdot::ros1
