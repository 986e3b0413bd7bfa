#include "bag_accounting.hpp"

#include <algorithm>
#include <ostream>
#include <sstream>

namespace lvdot::cli {

namespace {

constexpr std::size_t kOdometryKind = 0, kLidarKind = 1, kDepthKind = 2;

std::string plural(long n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

const ros1::TopicCounts* countsOf(const ros1::BagReader& reader, const std::string& topic) {
  const auto it = reader.counts().find(topic);
  return it == reader.counts().end() ? nullptr : &it->second;
}

// The streamed topics of one role: the LiDAR topic, or the depth topics of every camera.
std::vector<std::string> depthTopics(const ros1::BagReader& reader) {
  std::vector<std::string> out;
  for (const auto& [topic, c] : reader.counts())
    if (reader.roleOf(topic) == ros1::StreamRole::kDepth) out.push_back(topic);
  return out;
}

// "every one of the N messages on T was skipped: first error" when none was read.
std::optional<std::string> allSkipped(const ros1::BagReader& reader, const std::string& topic,
                                      const std::string& what) {
  const ros1::TopicCounts* c = countsOf(reader, topic);
  if (!c || c->read > 0) return std::nullopt;
  const long n = c->late + c->invalid + c->unreached;
  if (n == 0) return what + " topic " + topic + " has no message";
  std::string why = c->first_error.empty() ? "" : ": " + c->first_error;
  if (c->invalid == 0 && c->late > 0) why = ": all came later than the reorder window";
  return "no usable " + what + " message: all " + plural(n, "message") + " on " + topic +
         " were skipped" + why;
}

}  // namespace

void StreamSpans::add(const SensorMessage& message) {
  Span& s = spans_[message.index()];
  const double stamp = stampOf(message);
  s.first = s.count == 0 ? stamp : std::min(s.first, stamp);
  s.last = s.count == 0 ? stamp : std::max(s.last, stamp);
  ++s.count;
}

std::string StreamSpans::describe(std::size_t kind) const {
  const Span& s = spans_[kind];
  if (s.count == 0) return "none";
  std::ostringstream out;
  out.precision(15);
  out << "[" << s.first << ", " << s.last << "] s";
  return out.str();
}

nlohmann::json topicsJson(const ros1::BagReader& reader) {
  nlohmann::json out = nlohmann::json::array();
  for (const ros1::TopicInfo& t : reader.topics()) {
    nlohmann::json j{{"topic", t.topic}, {"type", t.type}, {"messages", t.messages}};
    if (const ros1::TopicCounts* c = countsOf(reader, t.topic)) {
      j["read"] = c->read;
      j["skipped_late"] = c->late;
      j["skipped_invalid"] = c->invalid;
      j["skipped_unused"] = c->unused;
      j["skipped_unreached"] = c->unreached;
      if (!c->first_error.empty()) j["first_error"] = c->first_error;
      if (!c->unused_reason.empty()) j["unused_reason"] = c->unused_reason;
    }
    out.push_back(j);
  }
  return out;
}

void warnSkipped(const ros1::BagReader& reader, const PipelineCounters& c, std::ostream& err) {
  const auto warn = [&](const std::string& text) { err << "lvdot run: warning: " << text << "\n"; };
  for (const auto& [topic, n] : reader.counts()) {
    if (n.late > 0)
      warn(topic + ": skipped " + plural(n.late, "message") +
           " stamped earlier than one already processed (later than the reorder window)");
    if (n.invalid > 0)
      warn(topic + ": skipped " + plural(n.invalid, "invalid message") +
           ", the first: " + n.first_error);
    if (n.unreached > 0)
      warn(topic + ": " + plural(n.unreached, "message") + " not reached (damage in the bag)");
    if (n.unused > 0)
      warn(topic + ": skipped " + plural(n.unused, "message") + ": " + n.unused_reason);
  }
  const std::string odom = reader.odometryTopic();
  const auto pipeline = [&](long count, const std::string& noun, const std::string& why) {
    if (count > 0) warn("skipped " + plural(count, noun) + " " + why);
  };
  pipeline(c.odometry_rejected, "pose",
           "on " + odom + " (not after the previous one, or not finite)");
  pipeline(c.scans_no_pose, "LiDAR scan",
           "without a body pose (none within pipeline.max_pose_gap)");
  pipeline(c.scans_out_of_order, "LiDAR scan", "stamped at or before the previous one");
  pipeline(c.depth_no_pose, "depth frame",
           "without a body pose (none within pipeline.max_pose_gap)");
  pipeline(c.depth_out_of_order, "depth frame", "stamped at or before the previous one");
  pipeline(c.boxes_no_pose, "frame",
           "of 2D boxes without a body pose (none within pipeline.max_pose_gap)");
  pipeline(c.boxes_out_of_order, "frame", "of 2D boxes stamped at or before the previous one");
  pipeline(c.color_images_undetected, "color image", "(no YOLO model: color detection is off)");
}

void warnSync(const SyncCounters& c, std::ostream& err) {
  const std::pair<const char*, const StreamCounters*> kinds[] = {{"odometry", &c.odometry},
                                                                 {"LiDAR", &c.lidar},
                                                                 {"depth", &c.depth},
                                                                 {"color", &c.color},
                                                                 {"2D boxes", &c.boxes}};
  for (const auto& [name, s] : kinds) {
    if (s->late > 0)
      err << "lvdot run: warning: skipped " << plural(s->late, std::string(name) + " message")
          << " that came after frames past their stamp had gone out\n";
    if (s->far_stamp > 0)
      err << "lvdot run: warning: skipped " << plural(s->far_stamp, std::string(name) + " message")
          << " stamped further than pipeline.max_stamp_jump from the other streams\n";
  }
}

std::optional<std::string> missingStream(const ros1::BagReader& reader, Mode mode,
                                         const PipelineCounters& c, const StreamSpans& spans) {
  const bool lidar = mode != Mode::kCamera, camera = mode != Mode::kLidar;
  if (lidar && reader.hasLidar())
    if (auto e = allSkipped(reader, reader.lidarTopic(), "LiDAR")) return e;
  if (camera)
    for (const std::string& topic : depthTopics(reader))
      if (auto e = allSkipped(reader, topic, "depth")) return e;
  if (reader.poseSource() != ros1::PoseSource::kStatic)
    if (auto e = allSkipped(reader, reader.odometryTopic(), "pose")) return e;
  // Poses there, but none near any sensor message: most likely another clock.
  const bool scans_lost = lidar && c.scans > 0 && c.scans_processed == 0 && c.scans_no_pose > 0;
  const bool depth_lost =
      mode == Mode::kCamera && c.depth_frames > 0 && c.depth_processed == 0 && c.depth_no_pose > 0;
  if (!scans_lost && !depth_lost) return std::nullopt;
  const std::string what = scans_lost ? "LiDAR scan" : "depth frame";
  const std::size_t kind = scans_lost ? kLidarKind : kDepthKind;
  return "no " + what + " has a body pose: the poses on " + reader.odometryTopic() + " span " +
         spans.describe(kOdometryKind) + ", the " + what + "s " + spans.describe(kind) +
         " (another clock?); for a sensor that does not move, run with --static";
}

}  // namespace lvdot::cli
