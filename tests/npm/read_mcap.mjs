// Reads an MCAP with @mcap/core — indexed (summary, chunk and message indexes) and as a
// stream (every record, CRCs checked) — and decodes every message with
// @foxglove/rosmsg2-serialization by its channel's schema. Prints per topic the message
// count, the first message decoded and the largest (most bytes; the first of those), as
// JSON; exits 1 at any error.
// Usage: node read_mcap.mjs FILE.mcap
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { decompress as zstd } from "fzstd";
import lz4 from "lz4js";
import { open, readFile } from "node:fs/promises";

const path = process.argv[2];
const decompressHandlers = {
  zstd: (data) => zstd(data),
  lz4: (data) => Uint8Array.from(lz4.decompress(data)),
};

const handle = await open(path, "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, size) => {
    const buffer = new Uint8Array(Number(size));
    await handle.read(buffer, 0, Number(size), Number(offset));
    return buffer;
  },
};
const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
const decoders = new Map();
const topics = {};
for await (const m of reader.readMessages()) {
  const channel = reader.channelsById.get(m.channelId);
  if (!decoders.has(m.channelId)) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (schema.encoding !== "ros2msg" || channel.messageEncoding !== "cdr")
      throw new Error(`${channel.topic}: ${schema.encoding}/${channel.messageEncoding}`);
    decoders.set(m.channelId, new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })));
  }
  const decoded = decoders.get(m.channelId).readMessage(m.data);
  const t = (topics[channel.topic] ??= { messages: 0, type: reader.schemasById.get(channel.schemaId).name, bytes: -1 });
  if (t.messages++ === 0) t.first = decoded;
  if (m.data.byteLength > t.bytes) [t.bytes, t.largest] = [m.data.byteLength, decoded];
}
await handle.close();

// The same file as a stream: every record parsed, chunk CRCs validated, to the footer.
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(await readFile(path));
let streamed = 0;
for (let r; (r = stream.nextRecord()); ) if (r.type === "Message") streamed++;
if (!stream.done()) throw new Error("the stream reader did not reach a valid footer");
const indexed = Object.values(topics).reduce((n, t) => n + t.messages, 0);
if (streamed !== indexed) throw new Error(`stream read ${streamed} messages, indexed ${indexed}`);
const statistics = reader.statistics ? Number(reader.statistics.messageCount) : -1;
if (statistics !== indexed) throw new Error(`statistics say ${statistics} messages, read ${indexed}`);

const summary = {};
for (const [topic, t] of Object.entries(topics))
  summary[topic] = { messages: t.messages, type: t.type, first: t.first, largest: t.largest };
// Typed arrays as lists (pixel and point data as their length only), 64-bit integers as text.
const plain = (_, v) => {
  if (typeof v === "bigint") return v.toString();
  if (ArrayBuffer.isView(v)) return v.length > 64 ? { length: v.length } : Array.from(v);
  return v;
};
console.log(JSON.stringify(summary, plain));
