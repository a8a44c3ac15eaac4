// Writes a recording shaped as libsurvive_ros2 publishes it (asymingt/libsurvive_ros2,
// src/component.cpp): trackers on /tf under libsurvive_world stamped with device time,
// base stations on /tf_static, every device's IMU on /libsurvive/imu with frame_id
// SERIAL_imu, buttons on /libsurvive/joy; plus the user's static world -> libsurvive_world.
// Written by the MCAP project's own writer (@mcap/core, zstd chunks) with messages
// serialised by Foxglove's ROS 2 CDR writer (@foxglove/rosmsg2-serialization); the poses
// each tracker has in the world frame are composed here, independently of camstick:
//   node write_libsurvive.js OUT_DIR
// OUT_DIR/libsurvive.mcap and OUT_DIR/expected.json:
//   {trackers: [SERIAL1, SERIAL2], poses: [[{stamp, t: [x,y,z], q: [x,y,z,w]}...], [...]],
//    imu: [[{stamp, gyro: [...], accel: [...]}...], [...]]}  (stamps: ns as decimal strings)
"use strict";
const path = require("path");
const { McapWriter } = require("@mcap/core");
const { MessageWriter } = require("@foxglove/rosmsg2-serialization");
const { stringify } = require("@foxglove/rosmsg");
const zstd = require("@foxglove/wasm-zstd");
const { definitionsOf, toJson, BufferWritable, writeFile } = require("./common");

const trackers = ["LHR-0DFD3E1E", "LHR-8B1A2C3D"];
const deviceStart = 7500000000n; // libsurvive's stamps: seconds since the driver started
const wallStart = 1718000000000000000n; // the recorder's receive times

const stamp = (ns) => ({ sec: Number(ns / 1000000000n), nanosec: Number(ns % 1000000000n) });

// Quaternions {x, y, z, w}: the Hamilton product and the rotation of a vector.
function multiply(a, b) {
  return {
    w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
    x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
    y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
    z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
  };
}
function rotate(q, v) {
  const p = multiply(multiply(q, { w: 0, x: v.x, y: v.y, z: v.z }), { w: q.w, x: -q.x, y: -q.y, z: -q.z });
  return { x: p.x, y: p.y, z: p.z };
}
function axisAngle(axis, angle) {
  const n = Math.hypot(axis.x, axis.y, axis.z);
  const s = Math.sin(angle / 2) / n;
  return { x: axis.x * s, y: axis.y * s, z: axis.z * s, w: Math.cos(angle / 2) };
}

const worldToLibsurvive = {
  translation: { x: 0.25, y: -1.5, z: 2.125 },
  rotation: axisAngle({ x: 0.2, y: -0.4, z: 0.9 }, 2.2),
};

function trackerTransform(k, seconds) {
  return {
    translation: { x: Math.sin(seconds) + k, y: 0.3 * Math.cos(2 * seconds), z: 1.2 + 0.05 * seconds },
    rotation: axisAngle({ x: 1, y: k + 1, z: 0.5 }, 0.7 * seconds + k),
  };
}

function messages() {
  const out = [];
  const add = (topic, type, logTime, value) => out.push({ topic, type, logTime, value });
  const expected = { trackers, poses: [[], []], imu: [[], []] };
  const tf = (ns, parent, child, transform) => ({ header: { stamp: stamp(ns), frame_id: parent }, child_frame_id: child, transform });
  add("/tf_static", "tf2_msgs/msg/TFMessage", wallStart, {
    transforms: [
      tf(deviceStart, "libsurvive_world", "LHB-1", { translation: { x: 2, y: 0, z: 2.4 }, rotation: axisAngle({ x: 0, y: 0, z: 1 }, 1) }),
      tf(deviceStart, "libsurvive_world", "LHB-2", { translation: { x: -2, y: 0, z: 2.4 }, rotation: axisAngle({ x: 0, y: 0, z: 1 }, -1) }),
    ],
  });
  // The user's static_transform_publisher stamps with the wall clock; static stamps are not used.
  add("/tf_static", "tf2_msgs/msg/TFMessage", wallStart + 3n, {
    transforms: [tf(wallStart, "world", "libsurvive_world", worldToLibsurvive)],
  });
  for (let i = 0; i < 2000; ++i) {
    const ns = deviceStart + BigInt(i) * 1000000n;
    const logTime = wallStart + BigInt(i) * 1000000n + 400000n;
    for (let k = 0; k < 2; ++k) {
      const imuNs = ns + BigInt(k) * 250000n;
      const gyro = { x: 0.01 * i, y: -0.2 * k, z: Math.sin(i / 100) };
      const accel = { x: 0.3 * Math.cos(i / 50), y: 0.1 * k, z: 9.80665 };
      add("/libsurvive/imu", "sensor_msgs/msg/Imu", logTime + BigInt(k), {
        header: { stamp: stamp(imuNs), frame_id: `${trackers[k]}_imu` },
        orientation: { x: 0, y: 0, z: 0, w: 1 },
        orientation_covariance: [0, 0, 0, 0, 0, 0, 0, 0, 0],
        angular_velocity: gyro,
        angular_velocity_covariance: [0, 0, 0, 0, 0, 0, 0, 0, 0],
        linear_acceleration: accel,
        linear_acceleration_covariance: [0, 0, 0, 0, 0, 0, 0, 0, 0],
      });
      expected.imu[k].push({ stamp: imuNs, gyro: [gyro.x, gyro.y, gyro.z], accel: [accel.x, accel.y, accel.z] });
      if (i % 4 !== 2 * k) continue;
      const transform = trackerTransform(k, Number(ns - deviceStart) * 1e-9);
      add("/tf", "tf2_msgs/msg/TFMessage", logTime + 2n, { transforms: [tf(ns, "libsurvive_world", trackers[k], transform)] });
      const q = multiply(worldToLibsurvive.rotation, transform.rotation);
      const r = rotate(worldToLibsurvive.rotation, transform.translation);
      const t = worldToLibsurvive.translation;
      expected.poses[k].push({ stamp: ns, t: [t.x + r.x, t.y + r.y, t.z + r.z], q: [q.x, q.y, q.z, q.w] });
    }
    if (i % 500 === 0) {
      add("/libsurvive/joy", "sensor_msgs/msg/Joy", logTime + 5n, {
        header: { stamp: stamp(ns), frame_id: trackers[0] },
        axes: [0.5, -0.25],
        buttons: [1, 0, 0],
      });
    }
  }
  return { all: out, expected };
}

async function main() {
  const out = process.argv[2];
  await zstd.isLoaded;
  const { all, expected } = messages();
  const writable = new BufferWritable();
  const writer = new McapWriter({
    writable,
    useChunks: true,
    chunkSize: 32768,
    compressChunk: (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) }),
  });
  await writer.start({ profile: "ros2", library: "@mcap/core (camstick test: libsurvive_ros2 shaped)" });
  const channels = new Map();
  const serializers = new Map();
  for (const m of all) {
    if (!channels.has(m.topic)) {
      const defs = definitionsOf(m.type);
      const schemaId = await writer.registerSchema({ name: m.type, encoding: "ros2msg", data: Buffer.from(stringify(defs)) });
      channels.set(m.topic, await writer.registerChannel({ topic: m.topic, schemaId, messageEncoding: "cdr", metadata: new Map() }));
      serializers.set(m.type, new MessageWriter(defs));
    }
    const data = serializers.get(m.type).writeMessage(m.value);
    await writer.addMessage({ channelId: channels.get(m.topic), sequence: 0, logTime: m.logTime, publishTime: m.logTime, data });
  }
  await writer.end();
  writeFile(path.join(out, "libsurvive.mcap"), writable.bytes());
  writeFile(path.join(out, "expected.json"), toJson(expected));
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
