#pragma once
// Writes lvdot sensor messages into a ROS1 bag on the topics of FORMATS.md §1, and a whole
// simulation run that way (`lvdot sim`).
#include <functional>
#include <memory>
#include <string>

#include "lvdot/config.hpp"
#include "lvdot/core/messages.hpp"
#include "lvdot/core/rig.hpp"
#include "lvdot_ros/frames.hpp"
#include "lvdot_ros/msgs.hpp"

namespace lvdot::sim {
class Simulator;
}

namespace lvdot::ros1 {

// Each message goes out with bag time = its header stamp. Before the first one, the rig's
// extrinsics go out once on /tf_static (latched, stamped as that first message). Camera
// i's messages go to camera_topics[i] in camera i's frames (FrameIds::camera).
class BagWriter {
 public:
  // Throws BagError naming the file when it cannot be created, or when camera_topics has
  // fewer entries than the rig has cameras.
  BagWriter(const std::string& path, const SensorRig& rig, TopicsConfig topics = {},
            FrameIds frames = {},
            std::vector<CameraTopics> camera_topics = RigConfig{}.cameraTopics());
  ~BagWriter();  // closes the bag (errors then are swallowed: call close() to see them)

  // Odometry, a LiDAR scan, a depth frame (16UC1 mm, followed by its camera_info) or a
  // color image (bgr8, followed by its camera_info); returns false for Detections2D,
  // which have no place in the bag. Throws BagError for a message that cannot be written
  // (a stamp ≤ 0, a wrong image type …).
  bool write(const SensorMessage& message);
  // A color camera_info alone: the simulator has color frames but no color images.
  void writeColorInfo(double stamp, int camera = 0);
  // Writes the index and closes the file; later writes throw.
  void close();

  long messages() const { return messages_; }  // written so far, tf_static included

 private:
  void start(double stamp);
  std::size_t cameraIndex(int camera) const;  // checked
  template <typename M>
  void put(const std::string& topic, const M& message);

  struct Bag;
  std::unique_ptr<Bag> bag_;
  std::string path_;
  SensorRig rig_;
  TopicsConfig topics_;
  FrameIds frames_;
  std::vector<CameraTopics> camera_topics_;
  bool started_ = false;
  long messages_ = 0;
};

struct SimulationBagSummary {
  long odometry = 0, scans = 0, depth_frames = 0, detections = 0;
};

// Runs `simulator` to its end into a bag at `path` (rig from simulator.rig()). Detections2D
// go to `on_detections` (e.g. a det2d.jsonl writer), with a color camera_info in the bag
// at each one's stamp. Throws BagError.
SimulationBagSummary writeSimulationBag(
    const std::string& path, sim::Simulator& simulator, const TopicsConfig& topics = {},
    const FrameIds& frames = {}, const std::function<void(const Detections2D&)>& on_detections = {},
    const std::vector<CameraTopics>& camera_topics = RigConfig{}.cameraTopics());

}  // namespace lvdot::ros1
