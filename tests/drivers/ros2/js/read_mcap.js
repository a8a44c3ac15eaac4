// Reads an MCAP file with the MCAP project's own readers (@mcap/core: the indexed reader
// through the summary and indexes, and the stream reader record by record, both
// validating CRCs; chunks decompressed by @mcap/support) and decodes every message with
// Foxglove's ROS 2 CDR reader (@foxglove/rosmsg2-serialization) from the schema text the
// file embeds (parsed by @foxglove/rosmsg), printing the values:
//   node read_mcap.js FILE.mcap OUT.json
// OUT.json: {profile, messages: [{topic, type, log_time, value}]} in log-time order.
// Exits 1 with the library's error when a reader refuses the file.
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { loadDecompressHandlers } = require("@mcap/support");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");
const { toJson, readableOf, writeFile } = require("./common");

/** rosmsg2-serialization 2.x reads builtin_interfaces/Time as {sec, nsec}: named as ROS 2 names it. */
function rosTimeNames(value) {
  if (Array.isArray(value)) return value.map(rosTimeNames);
  if (value === null || typeof value !== "object" || ArrayBuffer.isView(value)) return value;
  const keys = Object.keys(value);
  if (keys.length === 2 && "sec" in value && "nsec" in value) return { sec: value.sec, nanosec: value.nsec };
  return Object.fromEntries(keys.map((k) => [k, rosTimeNames(value[k])]));
}

async function main() {
  const [file, out] = process.argv.slice(2);
  const bytes = fs.readFileSync(file);
  const decompressHandlers = await loadDecompressHandlers();

  const indexed = await McapIndexedReader.Initialize({ readable: readableOf(bytes), decompressHandlers });
  if (indexed.chunkIndexes.length === 0) throw new Error("no chunk index in the summary");
  const readers = new Map();
  for (const [id, schema] of indexed.schemasById) {
    if (schema.encoding !== "ros2msg") throw new Error(`schema ${schema.name}: encoding ${schema.encoding}`);
    const text = new TextDecoder().decode(schema.data);
    readers.set(id, new MessageReader(parse(text, { ros2: true })));
  }
  const messages = [];
  for await (const m of indexed.readMessages({ validateCrcs: true })) {
    const channel = indexed.channelsById.get(m.channelId);
    const schema = indexed.schemasById.get(channel.schemaId);
    if (channel.messageEncoding !== "cdr") throw new Error(`channel ${channel.topic}: ${channel.messageEncoding}`);
    const value = rosTimeNames(readers.get(channel.schemaId).readMessage(m.data));
    messages.push({ topic: channel.topic, type: schema.name, log_time: m.logTime, value });
  }
  if (indexed.statistics === undefined || indexed.statistics.messageCount !== BigInt(messages.length)) {
    throw new Error("statistics do not count the messages read");
  }

  // The stream reader checks the file record by record (data and summary CRCs, chunk CRCs).
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  let streamed = 0;
  for (let record; (record = stream.nextRecord()) !== undefined; ) {
    if (record.type === "Message") ++streamed;
  }
  if (!stream.done()) throw new Error("the stream reader did not reach the end of the file");
  if (streamed !== messages.length) throw new Error(`stream reader: ${streamed} messages, indexed: ${messages.length}`);

  const channelQos = {};
  for (const [, c] of indexed.channelsById) channelQos[c.topic] = c.metadata.get("offered_qos_profiles") ?? "";
  writeFile(out, toJson({ profile: indexed.header.profile, qos: channelQos, messages }));
}

main().catch((e) => {
  console.error(String(e && e.stack ? e.stack : e));
  process.exit(1);
});
