// Decodes an MCAP file with the reference TypeScript libraries (@mcap/core indexed and stream
// readers, @mcap/support zstd, @foxglove/rosmsg + rosmsg-serialization for ros1) and prints
// JSON on stdout. float64 values are printed as the hex of their IEEE bits so that the C++
// test can compare them exactly; 64-bit integers as decimal strings.
// Usage: node read_mcap.js FILE
"use strict";
const fs = require("fs/promises");
const fsSync = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { loadDecompressHandlers } = require("@mcap/support");
const { FileHandleReadable } = require("@mcap/nodejs");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg-serialization");

const f64 = new Float64Array(1);
const u64 = new BigUint64Array(f64.buffer);
function bitsOf(x) {
  f64[0] = x;
  return "0x" + u64[0].toString(16).padStart(16, "0");
}

function encodeValue(type, isArray, v) {
  if (isArray) return Array.from(v, (e) => encodeValue(type, false, e));
  if (type === "float64") return bitsOf(v);
  if (typeof v === "bigint") return v.toString();
  return v;
}

function hex(bytes) {
  return Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength).toString("hex");
}

async function main() {
  const path = process.argv[2];
  const decompressHandlers = await loadDecompressHandlers();
  const out = {};

  // Indexed read through the summary, validating chunk CRCs.
  const handle = await fs.open(path, "r");
  const reader = await McapIndexedReader.Initialize({
    readable: new FileHandleReadable(handle),
    decompressHandlers,
  });
  const decoders = new Map();
  out.channels = [];
  for (const [id, ch] of reader.channelsById) {
    const schema = reader.schemasById.get(ch.schemaId);
    out.channels.push({ id, topic: ch.topic, schema_name: schema ? schema.name : "",
                        message_encoding: ch.messageEncoding });
    if (schema && schema.encoding === "ros1msg" && ch.messageEncoding === "ros1") {
      const defs = parse(new TextDecoder().decode(schema.data));
      decoders.set(id, { reader: new MessageReader(defs), fields: defs[0].definitions });
    }
  }
  out.chunk_count = reader.chunkIndexes.length;
  out.statistics = reader.statistics
    ? { message_count: reader.statistics.messageCount.toString(),
        chunk_count: reader.statistics.chunkCount,
        channel_count: reader.statistics.channelCount }
    : null;
  out.messages = [];
  for await (const msg of reader.readMessages({ validateCrcs: true })) {
    const d = decoders.get(msg.channelId);
    const rec = { channel: msg.channelId, sequence: msg.sequence,
                  log_time: msg.logTime.toString(), publish_time: msg.publishTime.toString() };
    if (d) {
      const value = d.reader.readMessage(msg.data);
      rec.fields = {};
      for (const def of d.fields) {
        if (def.isConstant) continue;
        rec.fields[def.name] = encodeValue(def.type, def.isArray === true, value[def.name]);
      }
    } else {
      rec.data_hex = hex(msg.data);
    }
    out.messages.push(rec);
  }
  out.metadata = [];
  for await (const m of reader.readMetadata()) {
    out.metadata.push({ name: m.name, values: Object.fromEntries([...m.metadata.entries()]) });
  }
  out.attachments = [];
  for await (const a of reader.readAttachments({ validateCrcs: true })) {
    out.attachments.push({ name: a.name, media_type: a.mediaType, log_time: a.logTime.toString(),
                           data_hex: hex(a.data) });
  }
  await handle.close();

  // Stream read of the whole file from the start (checks record framing and chunk CRCs).
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(new Uint8Array(fsSync.readFileSync(path)));
  let streamMessages = 0, sawFooter = false, record;
  while ((record = stream.nextRecord())) {
    if (record.type === "Message") streamMessages++;
    if (record.type === "Footer") sawFooter = true;
  }
  out.stream = { messages: streamMessages, footer: sawFooter, done: stream.done() };
  process.stdout.write(JSON.stringify(out));
}

main().catch((e) => {
  process.stderr.write("reference reader error: " + (e && e.stack ? e.stack : e) + "\n");
  process.exit(1);
});
