// Writes an MCAP with @mcap/core, its messages in CDR by @foxglove/rosmsg2-serialization, one
// or more of each type lvdot reads, and the same messages as JSON (what a reader must decode).
// Usage: node write_mcap.mjs OUT.mcap OUT.json
import { McapWriter } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageWriter } from "@foxglove/rosmsg2-serialization";
import { open, writeFile } from "node:fs/promises";
import { definitions } from "./definitions.mjs";

const [out, json] = process.argv.slice(2);
const file = await open(out, "w");
let position = 0n;
const writable = {
  write: async (buffer) => {
    await file.write(buffer);
    position += BigInt(buffer.byteLength);
  },
  position: () => position,
};
const writer = new McapWriter({ writable, chunkSize: 4096 });
await writer.start({ profile: "ros2", library: "lvdot npm cross-check" });

const t0 = 1700000000;
const stamp = (k) => ({ sec: t0 + k, nanosec: 250000000 * (k % 4) + 1234 });
const header = (k, frame) => ({ stamp: stamp(k), frame_id: frame });
const bytes = (n, seed) => Array.from({ length: n }, (_, i) => (i * 31 + seed) % 256);
const floats = (values) => Array.from(new Uint8Array(new Float32Array(values).buffer));

const messages = [];
const add = (topic, type, k, message) => messages.push({ topic, type, k, message });
for (let k = 0; k < 3; k++) {
  add("/odom", "nav_msgs/msg/Odometry", k, {
    header: header(k, "odom"),
    child_frame_id: "base_link",
    pose: {
      pose: { position: { x: 1.5 + k, y: -2.25, z: 0.125 }, orientation: { x: 0, y: 0, z: 0.6, w: 0.8 } },
      covariance: Array.from({ length: 36 }, (_, i) => i * 0.5),
    },
    twist: { twist: { linear: { x: 0.5, y: 0, z: 0 }, angular: { x: 0, y: 0, z: -0.25 } }, covariance: new Array(36).fill(0) },
  });
}
add("/pose", "geometry_msgs/msg/PoseStamped", 1, {
  header: header(1, "map"),
  pose: { position: { x: 3, y: 4, z: 5 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
});
add("/livox/lidar", "sensor_msgs/msg/PointCloud2", 1, {
  header: header(1, "livox_frame"),
  height: 1, width: 3,
  fields: ["x", "y", "z"].map((name, i) => ({ name, offset: 4 * i, datatype: 7, count: 1 })),
  is_bigendian: false, point_step: 12, row_step: 36,
  data: floats([1, 2, 3, -1.5, 0.25, 8, 100, -0.5, 2.75]),
  is_dense: true,
});
add("/camera/depth/image_rect_raw", "sensor_msgs/msg/Image", 1, {
  header: header(1, "camera_depth"), height: 3, width: 4, encoding: "16UC1", is_bigendian: 0,
  step: 8, data: bytes(24, 7),
});
add("/camera/color/image_raw/compressed", "sensor_msgs/msg/CompressedImage", 2, {
  header: header(2, "camera_color"), format: "jpeg", data: bytes(37, 3),
});
add("/camera/depth/camera_info", "sensor_msgs/msg/CameraInfo", 0, {
  header: header(0, "camera_depth"), height: 480, width: 640, distortion_model: "plumb_bob",
  d: [0.125, -0.25, 0, 0, 0.0625],
  k: [600, 0, 320, 0, 601, 240, 0, 0, 1], r: [1, 0, 0, 0, 1, 0, 0, 0, 1],
  p: [600, 0, 320, 0, 0, 601, 240, 0, 0, 0, 1, 0],
  binning_x: 0, binning_y: 0, roi: { x_offset: 1, y_offset: 2, height: 3, width: 4, do_rectify: true },
});
add("/tf_static", "tf2_msgs/msg/TFMessage", 0, {
  transforms: [
    { header: header(0, "base_link"), child_frame_id: "livox_frame",
      transform: { translation: { x: 0.1, y: 0, z: 0.3 }, rotation: { x: 0, y: 0, z: 0, w: 1 } } },
    { header: header(0, "base_link"), child_frame_id: "camera_depth",
      transform: { translation: { x: 0.2, y: -0.05, z: 0.25 }, rotation: { x: -0.5, y: 0.5, z: -0.5, w: 0.5 } } },
  ],
});
add("/livox/custom", "livox_ros_driver2/msg/CustomMsg", 2, {
  header: header(2, "livox_frame"), timebase: BigInt(t0 + 2) * 1000000000n, point_num: 2, lidar_id: 1,
  rsvd: [0, 0, 0],
  points: [
    { offset_time: 0, x: 1, y: 2, z: 3, reflectivity: 10, tag: 16, line: 0 },
    { offset_time: 50000, x: -4.5, y: 0.25, z: 1.75, reflectivity: 20, tag: 0, line: 3 },
  ],
});

const channels = {};
for (const { topic, type } of messages) {
  if (channels[topic]) continue;
  const text = definitions[type];
  const schemaId = await writer.registerSchema({ name: type, encoding: "ros2msg", data: new TextEncoder().encode(text) });
  const id = await writer.registerChannel({ topic, schemaId, messageEncoding: "cdr", metadata: new Map() });
  channels[topic] = { id, writer: new MessageWriter(parse(text, { ros2: true })) };
}
let sequence = 0;
for (const { topic, k, message } of messages) {
  const c = channels[topic];
  const time = BigInt(stamp(k).sec) * 1000000000n + BigInt(stamp(k).nanosec);
  await writer.addMessage({ channelId: c.id, sequence: sequence++, logTime: time, publishTime: time, data: c.writer.writeMessage(message) });
}
await writer.end();
await file.close();
await writeFile(json, JSON.stringify(messages, (_, v) => (typeof v === "bigint" ? v.toString() : v), 1));
