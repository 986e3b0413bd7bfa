#include "lvdot/sim/simulator.hpp"
#include "lvdot_ros/bag_writer.hpp"

namespace lvdot::ros1 {

SimulationBagSummary writeSimulationBag(
    const std::string& path, sim::Simulator& simulator, const TopicsConfig& topics,
    const FrameIds& frames, const std::function<void(const Detections2D&)>& on_detections,
    const std::vector<CameraTopics>& camera_topics, const ImageTransport& transport) {
  SimulationBagSummary summary;
  BagWriter writer(path, simulator.rig(), topics, frames, camera_topics, transport);
  while (const auto message = simulator.next()) {
    if (const auto* det = std::get_if<Detections2D>(&*message)) {
      // The color image's camera_info, at the image's stamp (the simulator delivers the
      // boxes 30–60 ms later). The boxes themselves are not written to the bag: they go to
      // `on_detections` (det2d.jsonl) with their image stamps and no delivery time.
      writer.writeColorInfo(det->stamp, det->camera);
      if (on_detections) on_detections(*det);
      ++summary.detections;
      continue;
    }
    writer.write(*message);
    if (std::holds_alternative<OdometryMsg>(*message)) ++summary.odometry;
    if (std::holds_alternative<LidarScan>(*message)) ++summary.scans;
    if (std::holds_alternative<DepthFrame>(*message)) ++summary.depth_frames;
  }
  try {
    writer.close();
  } catch (const std::exception& e) {
    throw BagError("bag '" + path + "': cannot close it: " + e.what());
  }
  return summary;
}

}  // namespace lvdot::ros1
