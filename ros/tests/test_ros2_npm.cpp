// lvdot's MCAP and CDR against the official implementations from npm (tests/npm): an MCAP
// that @mcap/core writes, its CDR from @foxglove/rosmsg2-serialization, decodes here to
// the values it was given; an MCAP lvdot writes is read by @mcap/core (indexed and as a
// stream with CRCs checked) and decoded by rosmsg2-serialization without error, and so is
// the MCAP `lvdot run --record` writes, its results decoding to the tracks'. Needs
// Node.js and `npm ci` in tests/npm (scripts/install-deps): without them the tests fail.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "../../tests/cli_fixtures.hpp"
#include "bag_variants.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "mcap_format.hpp"
#include "mcap_source.hpp"
#include "ros2_fixtures.hpp"

namespace lvdot::ros1::testing {

namespace {

using nlohmann::json;

const std::string kNpm = std::string(LVDOT_SOURCE_DIR) + "/tests/npm";

// Runs a script of tests/npm with node; fails the test when node or the packages are missing.
lvdot::test::Result node(const std::string& args) {
  const std::string cmd = std::string(LVDOT_NODE_PATH) + " " + kNpm + "/" + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[4096];
  while (pipe && fgets(buf, sizeof buf, pipe.get())) out += buf;
  const int status = pclose(pipe.release());
  return {WEXITSTATUS(status), out};
}

bool ready() {
  if (std::string(LVDOT_NODE_PATH).empty()) {
    ADD_FAILURE() << "node (Node.js) not found at configure time: run scripts/install-deps";
    return false;
  }
  if (!std::filesystem::is_directory(kNpm + "/node_modules/@mcap/core")) {
    ADD_FAILURE() << kNpm << "/node_modules missing: run scripts/install-deps (npm ci there)";
    return false;
  }
  return true;
}

json toJson(const ros::Time& t) {
  return {{"sec", t.sec}, {"nanosec", t.nsec}};
}
json toJson(const msg::Header& h) {
  return {{"stamp", toJson(h.stamp)}, {"frame_id", toStd(h.frame_id)}};
}
template <typename V>
json xyz(const V& v) {
  return {{"x", v.x}, {"y", v.y}, {"z", v.z}};
}
template <typename Q>
json xyzw(const Q& q) {
  return {{"x", q.x}, {"y", q.y}, {"z", q.z}, {"w", q.w}};
}
template <typename C>
json list(const C& c) {
  json out = json::array();
  for (const auto& v : c) out.push_back(v);
  return out;
}

// A decoded message in the shape rosmsg2-serialization gives it (ROS 2 field names).
json decoded(const detail::RawMessage& raw) {
  const std::string& type = raw.connection->type;
  if (type == "nav_msgs/Odometry") {
    const auto m = detail::decode<msg::Odometry>(raw);
    return {{"header", toJson(m.header)},
            {"child_frame_id", toStd(m.child_frame_id)},
            {"pose",
             {{"pose",
               {{"position", xyz(m.pose.pose.position)},
                {"orientation", xyzw(m.pose.pose.orientation)}}},
              {"covariance", list(m.pose.covariance)}}},
            {"twist",
             {{"twist",
               {{"linear", xyz(m.twist.twist.linear)}, {"angular", xyz(m.twist.twist.angular)}}},
              {"covariance", list(m.twist.covariance)}}}};
  }
  if (type == "geometry_msgs/PoseStamped") {
    const auto m = detail::decode<msg::PoseStamped>(raw);
    return {
        {"header", toJson(m.header)},
        {"pose", {{"position", xyz(m.pose.position)}, {"orientation", xyzw(m.pose.orientation)}}}};
  }
  if (type == "sensor_msgs/PointCloud2") {
    const auto m = detail::decode<msg::PointCloud2>(raw);
    json fields = json::array();
    for (const auto& f : m.fields)
      fields.push_back({{"name", toStd(f.name)},
                        {"offset", f.offset},
                        {"datatype", f.datatype},
                        {"count", f.count}});
    return {{"header", toJson(m.header)},
            {"height", m.height},
            {"width", m.width},
            {"fields", fields},
            {"is_bigendian", m.is_bigendian != 0},
            {"point_step", m.point_step},
            {"row_step", m.row_step},
            {"data", list(m.data)},
            {"is_dense", m.is_dense != 0}};
  }
  if (type == "sensor_msgs/Image") {
    const auto m = detail::decode<msg::Image>(raw);
    // The in-place reader `lvdot run` uses agrees with the full decode.
    const ImageView view = cdr::readImage(raw.bytes, raw.size, raw.connection->topic);
    EXPECT_EQ(std::vector<std::uint8_t>(view.data, view.data + view.size),
              std::vector<std::uint8_t>(m.data.begin(), m.data.end()));
    return {{"header", toJson(m.header)},
            {"height", m.height},
            {"width", m.width},
            {"encoding", toStd(m.encoding)},
            {"is_bigendian", m.is_bigendian},
            {"step", m.step},
            {"data", list(m.data)}};
  }
  if (type == "sensor_msgs/CompressedImage") {
    const auto m = detail::decode<msg::CompressedImage>(raw);
    return {{"header", toJson(m.header)}, {"format", toStd(m.format)}, {"data", list(m.data)}};
  }
  if (type == "sensor_msgs/CameraInfo") {
    const auto m = detail::decode<msg::CameraInfo>(raw);
    return {{"header", toJson(m.header)},
            {"height", m.height},
            {"width", m.width},
            {"distortion_model", toStd(m.distortion_model)},
            {"d", list(m.D)},
            {"k", list(m.K)},
            {"r", list(m.R)},
            {"p", list(m.P)},
            {"binning_x", m.binning_x},
            {"binning_y", m.binning_y},
            {"roi",
             {{"x_offset", m.roi.x_offset},
              {"y_offset", m.roi.y_offset},
              {"height", m.roi.height},
              {"width", m.roi.width},
              {"do_rectify", m.roi.do_rectify != 0}}}};
  }
  if (type == "tf2_msgs/TFMessage") {
    const auto m = detail::decode<msg::TFMessage>(raw);
    json transforms = json::array();
    for (const auto& t : m.transforms)
      transforms.push_back({{"header", toJson(t.header)},
                            {"child_frame_id", toStd(t.child_frame_id)},
                            {"transform",
                             {{"translation", xyz(t.transform.translation)},
                              {"rotation", xyzw(t.transform.rotation)}}}});
    return {{"transforms", transforms}};
  }
  if (type == "livox_ros_driver2/CustomMsg") {
    // As `lvdot run` reads it: rewritten in ROS1's wire format, then deserialized.
    std::vector<std::uint8_t> ros1 = cdr::livoxToRos1(raw.bytes, raw.size);
    livox::CustomMsg2 m;
    ros::serialization::IStream in(ros1.data(), static_cast<std::uint32_t>(ros1.size()));
    ros::serialization::deserialize(in, m);
    json points = json::array();
    for (const livox::CustomPoint& p : m.points)
      points.push_back({{"offset_time", p.offset_time},
                        {"x", p.x},
                        {"y", p.y},
                        {"z", p.z},
                        {"reflectivity", p.reflectivity},
                        {"tag", p.tag},
                        {"line", p.line}});
    return {{"header", toJson(m.header)}, {"timebase", std::to_string(m.timebase)},
            {"point_num", m.point_num},   {"lidar_id", m.lidar_id},
            {"rsvd", list(m.rsvd)},       {"points", points}};
  }
  return {{"unknown type", type}};
}

}  // namespace

TEST(Ros2Npm, McapWrittenByMcapCoreDecodesToTheValuesItWasGiven) {
  if (!ready()) return;
  TempDir dir;
  const lvdot::test::Result w =
      node("write_mcap.mjs " + dir.file("js.mcap") + " " + dir.file("js.json"));
  ASSERT_EQ(w.code, 0) << w.output;
  std::ifstream in(dir.file("js.json"));
  const json expected = json::parse(in);
  std::map<std::string, std::vector<json>> by_topic;  // in the order written
  for (const json& m : expected) by_topic[m["topic"]].push_back(m["message"]);
  detail::McapSource source(dir.file("js.mcap"));
  EXPECT_TRUE(source.indexed());
  std::vector<std::string> topics;
  for (const TopicInfo& t : source.summary().topics) {
    topics.push_back(t.topic);
    EXPECT_EQ(t.messages, by_topic[t.topic].size()) << t.topic;
  }
  EXPECT_EQ(topics.size(), 8u);
  source.stream(topics);
  std::map<std::string, std::size_t> seen;
  std::size_t total = 0;
  while (const auto raw = source.next()) {
    const std::string& topic = raw->connection->topic;
    const std::vector<json>& want = by_topic[topic];
    ASSERT_LT(seen[topic], want.size()) << topic;
    EXPECT_EQ(decoded(*raw), want[seen[topic]++]) << topic;
    ++total;
  }
  EXPECT_EQ(total, expected.size());
}

TEST(Ros2Npm, McapWrittenByLvdotIsReadAndDecodedByMcapCore) {
  if (!ready()) return;
  TempDir dir;
  sim::SimOptions options;
  options.duration = 1.0;
  const SimulatedRun run = simulate(sim::Simulator("office", 2, sim::defaultRig(), options));
  writeBag(dir.file("scene.bag"), run, false);
  writeBag(dir.file("zstd.mcap"), run, false);  // as `lvdot sim --format mcap` writes it
  Ros2Copy lz4;
  lz4.mcap.compression = mcap::Compression::kLz4;
  copyToRos2(dir.file("scene.bag"), dir.file("lz4.mcap"), lz4);
  for (const char* name : {"zstd.mcap", "lz4.mcap"}) {
    SCOPED_TRACE(name);
    const lvdot::test::Result r = node("read_mcap.mjs " + dir.file(name));
    ASSERT_EQ(r.code, 0) << r.output;
    const json read = json::parse(r.output);
    detail::McapSource source(dir.file(name));
    ASSERT_EQ(read.size(), source.summary().topics.size()) << r.output.substr(0, 2000);
    for (const TopicInfo& t : source.summary().topics) {
      ASSERT_TRUE(read.contains(t.topic)) << t.topic;
      EXPECT_EQ(read[t.topic]["messages"], t.messages) << t.topic;
      EXPECT_EQ(read[t.topic]["type"], cdr::ros2Type(t.type)) << t.topic;
    }
    // The first odometry and /tf_static as both decode them.
    for (const char* topic : {"/odom", "/tf_static", "/camera/depth/camera_info"}) {
      const auto first = source.first(topic, 1);
      ASSERT_EQ(first.size(), 1u);
      EXPECT_EQ(decoded(first.front()), read[topic]["first"]) << topic;
    }
  }
}

// The results as Foxglove Studio reads them: every topic decoded by its schema, the
// obstacles and marker boxes of the largest frame equal to that frame's tracks.
// The compression named by each top-level chunk of an MCAP, walking its records.
static std::set<std::string> chunkCompressions(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  std::set<std::string> out;
  std::size_t pos = sizeof(mcap::kMagic);
  while (pos + 9 <= bytes.size()) {
    const std::uint8_t op = bytes[pos];
    std::uint64_t length = 0;
    for (int i = 0; i < 8; ++i) length |= std::uint64_t{bytes[pos + 1 + i]} << (8 * i);
    if (length > bytes.size() - pos - 9) break;
    if (op == mcap::kChunk)
      out.insert(mcap::readChunk({&bytes[pos + 9], length, "chunk"}).compression);
    if (op == mcap::kFooter) break;
    pos += 9 + length;
  }
  return out;
}

TEST(Ros2Npm, McapRecordedByLvdotRunIsReadAndDecodedByMcapCore) {
  if (!ready()) return;
  TempDir dir;
  const std::string d = dir.file("");
  const lvdot::test::Result sim =
      lvdot::test::run("sim --scenario office --seed 2 --duration 3 --out " + d);
  ASSERT_EQ(sim.code, 0) << sim.output;
  const lvdot::test::Result run =
      lvdot::test::run("run --bag " + d + "scene.bag --det2d " + d + "det2d.jsonl --out " + d +
                       "out --record " + d + "r.mcap");
  ASSERT_EQ(run.code, 0) << run.output;
  const lvdot::test::Result r = node("read_mcap.mjs " + d + "r.mcap");
  ASSERT_EQ(r.code, 0) << r.output;
  const json read = json::parse(r.output);
  // lz4 chunks: compressing them costs a fraction of zstd's (docs/benchmarks.md).
  EXPECT_EQ(chunkCompressions(d + "r.mcap"), std::set<std::string>{"lz4"});
  detail::McapSource source(d + "r.mcap");
  ASSERT_EQ(read.size(), 7u) << r.output.substr(0, 2000);
  for (const TopicInfo& t : source.summary().topics) {
    ASSERT_TRUE(read.contains(t.topic)) << t.topic;
    EXPECT_EQ(read[t.topic]["messages"], t.messages) << t.topic;
  }
  EXPECT_EQ(read["/lvdot/markers"]["type"], "visualization_msgs/msg/MarkerArray");
  EXPECT_EQ(read["/lvdot/obstacles"]["type"], "lvdot_msgs/msg/ObstacleArray");
  EXPECT_EQ(read["/lvdot/image"]["type"], "sensor_msgs/msg/Image");
  EXPECT_EQ(read["/tf"]["type"], "tf2_msgs/msg/TFMessage");

  std::map<double, ObstacleFrame> tracks;  // by stamp
  for (const ObstacleFrame& f : readTracks(d + "out/tracks.jsonl")) tracks[f.stamp] = f;
  const auto frameAt = [&](const json& header) -> const ObstacleFrame& {
    const ros::Time stamp(header["stamp"]["sec"].get<std::uint32_t>(),
                          header["stamp"]["nanosec"].get<std::uint32_t>());
    static const ObstacleFrame none;
    const auto it = tracks.find(toSeconds(stamp));
    EXPECT_NE(it, tracks.end()) << header.dump();
    return it == tracks.end() ? none : it->second;
  };
  const auto vec = [](const json& v) {
    return Eigen::Vector3d(v["x"].get<double>(), v["y"].get<double>(), v["z"].get<double>());
  };

  const json& obstacles = read["/lvdot/obstacles"]["largest"];
  const ObstacleFrame& frame = frameAt(obstacles["header"]);
  ASSERT_GT(frame.obstacles.size(), 1u);
  ASSERT_EQ(obstacles["obstacles"].size(), frame.obstacles.size());
  for (std::size_t i = 0; i < frame.obstacles.size(); ++i) {
    const json& o = obstacles["obstacles"][i];
    const Obstacle& want = frame.obstacles[i];
    EXPECT_EQ(o["id"], want.id);
    EXPECT_EQ(vec(o["center"]), want.box.center);
    EXPECT_EQ(vec(o["size"]), want.box.size);
    EXPECT_EQ(o["dynamic"], want.dynamic);
    EXPECT_EQ(o["person"], want.person);
    EXPECT_EQ(o["age"], want.age);
    EXPECT_EQ(o["prediction"].size(), want.prediction.size());
  }

  const json& markers = read["/lvdot/markers"]["largest"]["markers"];
  ASSERT_FALSE(markers.empty());
  EXPECT_EQ(markers[0]["action"], 3);  // DELETEALL
  const ObstacleFrame& shown = frameAt(markers[0]["header"]);
  std::vector<int> box_ids, want_ids;
  for (const json& m : markers) {
    if (m["ns"] != "boxes") continue;
    box_ids.push_back(m["id"]);
    EXPECT_EQ(m["type"], 1);  // CUBE
    EXPECT_EQ(m["action"], 0);
    EXPECT_EQ(m["header"]["frame_id"], "map");
    EXPECT_GT(m["color"]["a"].get<double>(), 0.0);
    for (const Obstacle& o : shown.obstacles)
      if (o.id == m["id"]) {
        EXPECT_EQ(vec(m["pose"]["position"]), o.box.center);
      }
  }
  for (const Obstacle& o : shown.obstacles) want_ids.push_back(o.id);
  EXPECT_EQ(box_ids, want_ids);

  // The pictures at half the camera's 640 × 480, three bytes a pixel.
  const json& image = read["/lvdot/image"]["first"];
  EXPECT_EQ(image["width"], 320);
  EXPECT_EQ(image["height"], 240);
  EXPECT_EQ(image["encoding"], "bgr8");
  EXPECT_EQ(image["step"], 960);
  EXPECT_EQ(image["data"]["length"], 320 * 240 * 3);
  EXPECT_EQ(image["header"]["frame_id"], "camera_depth_optical_frame");
}

}  // namespace lvdot::ros1::testing
