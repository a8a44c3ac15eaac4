// Writes MCAP files with the MCAP project's own writer (@mcap/core) holding messages
// serialised by Foxglove's ROS 2 CDR writer (@foxglove/rosmsg2-serialization) from
// Foxglove's message definitions, and the values written, for camstick to decode:
//   node write_fixtures.js OUT_DIR
// OUT_DIR/chunked_zstd.mcap, chunked_lz4.mcap, unchunked.mcap, no_summary.mcap and
// expected.json ({messages: [{topic, type, log_time, value}]}, in the order written).
// One PoseStamped is written big-endian with @foxglove/cdr's CdrWriter (CDR_BE).
"use strict";
const path = require("path");
const { McapWriter } = require("@mcap/core");
const { MessageWriter } = require("@foxglove/rosmsg2-serialization");
const { CdrWriter, EncapsulationKind } = require("@foxglove/cdr");
const { stringify } = require("@foxglove/rosmsg");
const zstd = require("@foxglove/wasm-zstd");
const lz4js = require("lz4js");
const { definitionsOf, toJson, BufferWritable, writeFile } = require("./common");

// A seeded generator, so the fixtures are the same on every run.
let seed = 26;
function random() {
  seed = (seed * 1103515245 + 12345) % 2147483648;
  return seed / 2147483648 - 0.5;
}
const origin = 1703549740000000000n;
const stamp = (ns) => ({ sec: Number(ns / 1000000000n), nanosec: Number(ns % 1000000000n) });
const header = (ns, frame) => ({ stamp: stamp(ns), frame_id: frame });
const unitQuaternion = () => {
  const q = [random(), random(), random(), random()];
  const n = Math.hypot(...q);
  return { x: q[0] / n, y: q[1] / n, z: q[2] / n, w: q[3] / n };
};
const vector = () => ({ x: random(), y: random(), z: random() });
const transform = (ns, parent, child) => ({
  header: header(ns, parent),
  child_frame_id: child,
  transform: { translation: vector(), rotation: unitQuaternion() },
});
// A diagonal n x n covariance (row-major).
const covariance = (n) =>
  Array.from({ length: n }, (_, i) => (i % (Math.sqrt(n) + 1) === 0 ? 1e-6 + random() * 1e-7 : 0));
const pose = () => ({ position: vector(), orientation: unitQuaternion() });

function messages() {
  const out = [];
  const add = (topic, type, ns, value) => out.push({ topic, type, log_time: ns, value });
  add("/tf_static", "tf2_msgs/msg/TFMessage", origin, {
    transforms: [transform(origin, "world", "libsurvive_world"), transform(origin, "libsurvive_world", "LHB-1")],
  });
  for (let i = 0; i < 200; ++i) {
    const ns = origin + BigInt(i) * 1000000n;
    add("/imu", "sensor_msgs/msg/Imu", ns, {
      header: header(ns, "LHR-0DFD3E1E_imu"),
      orientation: { x: 0, y: 0, z: 0, w: 1 },
      orientation_covariance: [-1, 0, 0, 0, 0, 0, 0, 0, 0],
      angular_velocity: vector(),
      angular_velocity_covariance: covariance(9),
      linear_acceleration: { x: random(), y: random(), z: 9.81 + random() },
      linear_acceleration_covariance: covariance(9),
    });
    if (i % 4 === 0) {
      add("/tf", "tf2_msgs/msg/TFMessage", ns + 1n, {
        transforms: [transform(ns, "libsurvive_world", "LHR-0DFD3E1E"), transform(ns, "libsurvive_world", "LHR-1")],
      });
    }
  }
  const ns = origin + 300000000n;
  add("/pose", "geometry_msgs/msg/PoseStamped", ns, { header: header(ns, "world"), pose: pose() });
  add("/pose_cov", "geometry_msgs/msg/PoseWithCovarianceStamped", ns + 1n, {
    header: header(ns, "world"),
    pose: { pose: pose(), covariance: covariance(36) },
  });
  add("/transform", "geometry_msgs/msg/TransformStamped", ns + 2n, transform(ns, "world", "controller_1"));
  add("/camera_info", "sensor_msgs/msg/CameraInfo", ns + 3n, {
    header: header(ns, "camera"),
    height: 1200,
    width: 1600,
    distortion_model: "equidistant",
    d: [random() * 0.1, random() * 0.01, random() * 0.001, random() * 0.0001],
    k: [800.5, 0, 799.25, 0, 801.125, 600.5, 0, 0, 1],
    r: [1, 0, 0, 0, 1, 0, 0, 0, 1],
    p: [800.5, 0, 799.25, 0, 0, 801.125, 600.5, 0, 0, 0, 1, 0],
    binning_x: 1,
    binning_y: 2,
    roi: { x_offset: 10, y_offset: 20, height: 30, width: 40, do_rectify: true },
  });
  add("/image", "sensor_msgs/msg/Image", ns + 4n, {
    header: header(ns, "camera"),
    height: 2,
    width: 3,
    encoding: "rgb8",
    is_bigendian: 0,
    step: 9,
    data: Uint8Array.from({ length: 18 }, (_, i) => (i * 37) % 256),
  });
  add("/image/compressed", "sensor_msgs/msg/CompressedImage", ns + 5n, {
    header: header(ns, "camera"),
    format: "jpeg",
    data: Uint8Array.from([0xff, 0xd8, 0xff, 0xe0, 0, 16, 0xff, 0xd9]),
  });
  add("/diagnostics", "diagnostic_msgs/msg/DiagnosticArray", ns + 6n, {
    header: header(ns, ""),
    status: [
      {
        level: 1,
        name: "camstick: tracking",
        message: "controller 2 lost",
        hardware_id: "LHR-1",
        values: [{ key: "gap_s", value: "0.5" }],
      },
      { level: 0, name: "camstick: camera", message: "", hardware_id: "", values: [] },
    ],
  });
  add("/pose_be", "geometry_msgs/msg/PoseStamped", ns + 7n, { header: header(ns, "w"), pose: pose() });
  return out;
}

/** PoseStamped as big-endian CDR, field by field. */
function bigEndianPoseStamped(m) {
  const w = new CdrWriter({ kind: EncapsulationKind.CDR_BE });
  w.int32(m.header.stamp.sec);
  w.uint32(m.header.stamp.nanosec);
  w.string(m.header.frame_id);
  const { position: p, orientation: q } = m.pose;
  for (const v of [p.x, p.y, p.z, q.x, q.y, q.z, q.w]) w.float64(v);
  return w.data;
}

async function writeMcap(file, options, all) {
  await zstd.isLoaded;
  const writable = new BufferWritable();
  const writer = new McapWriter({ writable, ...options });
  await writer.start({ profile: "ros2", library: "@mcap/core (camstick test fixture)" });
  const channels = new Map();
  const serializers = new Map();
  for (const m of all) {
    if (!channels.has(m.topic)) {
      const defs = definitionsOf(m.type);
      const data = Buffer.from(stringify(defs));
      const schemaId = await writer.registerSchema({ name: m.type, encoding: "ros2msg", data });
      const channel = { topic: m.topic, schemaId, messageEncoding: "cdr", metadata: new Map() };
      channels.set(m.topic, await writer.registerChannel(channel));
      serializers.set(m.type, new MessageWriter(defs));
    }
    const data = m.topic === "/pose_be" ? bigEndianPoseStamped(m.value) : serializers.get(m.type).writeMessage(m.value);
    const channelId = channels.get(m.topic);
    await writer.addMessage({ channelId, sequence: 0, logTime: m.log_time, publishTime: m.log_time, data });
  }
  await writer.end();
  writeFile(file, writable.bytes());
}

async function main() {
  const out = process.argv[2];
  const all = messages();
  const zstdChunks = (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) });
  const lz4Chunks = (data) => ({ compression: "lz4", compressedData: Uint8Array.from(lz4js.compress(data)) });
  const noSummary = {
    useStatistics: false,
    useSummaryOffsets: false,
    repeatSchemas: false,
    repeatChannels: false,
    useAttachmentIndex: false,
    useMetadataIndex: false,
    useChunkIndex: false,
    useMessageIndex: false,
  };
  const chunked = { useChunks: true, chunkSize: 4096 };
  await writeMcap(path.join(out, "chunked_zstd.mcap"), { ...chunked, compressChunk: zstdChunks }, all);
  await writeMcap(path.join(out, "chunked_lz4.mcap"), { ...chunked, compressChunk: lz4Chunks }, all);
  await writeMcap(path.join(out, "unchunked.mcap"), { useChunks: false }, all);
  await writeMcap(path.join(out, "no_summary.mcap"), { ...chunked, compressChunk: zstdChunks, ...noSummary }, all);
  writeFile(path.join(out, "expected.json"), toJson({ messages: all }));
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
