// Shared by the independent-client scripts: Foxglove's own ROS 2 message definitions
// (@foxglove/rosmsg-msgs-common, Jazzy's), values as JSON, files as bytes.
"use strict";
const fs = require("fs");
const { ros2jazzy } = require("@foxglove/rosmsg-msgs-common");

/** The definitions of `type` ("geometry_msgs/msg/Pose"): the root first, then every other one. */
function definitionsOf(type) {
  const key = type.replace("/msg/", "/");
  const root = ros2jazzy[key];
  if (root === undefined) throw new Error(`no definition of ${type} in @foxglove/rosmsg-msgs-common`);
  return [root, ...Object.values(ros2jazzy).filter((d) => d !== root)];
}

/** JSON with typed arrays as plain arrays and bigints as decimal strings. */
function toJson(value) {
  return JSON.stringify(value, (key, v) => {
    if (typeof v === "bigint") return v.toString();
    if (ArrayBuffer.isView(v)) return Array.from(v);
    return v;
  });
}

/** An IWritable over a growing buffer (for @mcap/core's McapWriter). */
class BufferWritable {
  constructor() {
    this.chunks = [];
    this.size = 0n;
  }
  async write(buffer) {
    this.chunks.push(Buffer.from(buffer));
    this.size += BigInt(buffer.byteLength);
  }
  position() {
    return this.size;
  }
  bytes() {
    return Buffer.concat(this.chunks);
  }
}

/** An IReadable over a file's bytes (for McapIndexedReader). */
function readableOf(bytes) {
  return {
    size: async () => BigInt(bytes.byteLength),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
}

function writeFile(path, bytes) {
  fs.writeFileSync(path, bytes);
}

module.exports = { definitionsOf, toJson, BufferWritable, readableOf, writeFile };
