// The independent readers: npm's @mcap/core (Foxglove's MCAP library) and
// @foxglove/omgidl-serialization (Foxglove's CDR decoder for OMG IDL schemas), on a cinefleet recording.
//   node reader.mjs RECORDING.mcap TOPIC=ECHO.jsonl ...
// Reads the file twice: as a stream, every record with the CRCs checked (chunks', the data section's,
// the summary's), and through its summary and index; decodes every message of every channel with the
// channel's own schema; then finds each sample `cinefleet echo` printed live (ECHO.jsonl, a JSON object
// a line) among the recorded messages of its DDS topic with every field equal. Prints one JSON object.
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { decompress } from "fzstd";
import idlParser from "@foxglove/omgidl-parser";
import serialization from "@foxglove/omgidl-serialization";
import { readFileSync } from "node:fs";
import { crc32 } from "@foxglove/crc";

const [file, ...echoArgs] = process.argv.slice(2);
const bytes = readFileSync(file);
const decompressHandlers = { zstd: (buf, size) => decompress(buf, new Uint8Array(Number(size))) };
const out = { stream: {}, indexed: {}, decode_errors: {}, channels: {}, echoes: {} };

// 1. The stream: every record, CRCs validated by the reader.
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
let records = 0, streamMessages = 0, footer = null, dataEnd = null;
try {
  for (let r; (r = stream.nextRecord()); ) {
    records++;
    if (r.type === "Message") streamMessages++;
    if (r.type === "Footer") footer = r;
    if (r.type === "DataEnd") dataEnd = r;
  }
  out.stream = { records, messages: streamMessages, done: stream.done(), footer: footer !== null,
                 data_section_crc: dataEnd ? dataEnd.dataSectionCrc : null, summary_crc: footer ? footer.summaryCrc : null };
  // The footer's and the data end's CRCs, recomputed here over the bytes they cover.
  if (footer) {
    const footerAt = bytes.length - 8 - (1 + 8 + 20);
    const summaryStart = Number(footer.summaryStart);
    out.stream.summary_crc_ok = crc32(bytes.subarray(summaryStart, footerAt + 1 + 8 + 16)) === footer.summaryCrc;
    const dataEndAt = summaryStart - (1 + 8 + 4);
    out.stream.data_section_crc_ok = bytes[dataEndAt] === 0x0f && crc32(bytes.subarray(0, dataEndAt)) === dataEnd.dataSectionCrc;
  }
} catch (e) {
  out.stream = { error: String(e.message ?? e) };
}

// 2. Through the summary and the index, every message decoded with its channel's schema.
const readable = { size: async () => BigInt(bytes.length), read: async (off, len) => bytes.subarray(Number(off), Number(off + len)) };
const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
const decoders = new Map();
const byTopic = new Map();  // DDS topic -> decoded messages
let indexed = 0, lastLogTime = 0n;
for await (const m of reader.readMessages()) {
  indexed++;
  if (m.logTime > lastLogTime) lastLogTime = m.logTime;
  const channel = reader.channelsById.get(m.channelId);
  const schema = reader.schemasById.get(channel.schemaId);
  const c = (out.channels[channel.topic] ??= { messages: 0, schema: schema.name, encoding: channel.messageEncoding });
  c.messages++;
  try {
    let value;
    if (schema.encoding === "omgidl") {
      if (!decoders.has(schema.id))
        decoders.set(schema.id, new serialization.MessageReader(schema.name, idlParser.parseIDL(new TextDecoder().decode(schema.data))));
      value = decoders.get(schema.id).readMessage(m.data);
    } else {
      value = JSON.parse(new TextDecoder().decode(m.data));
    }
    const topic = channel.metadata.get("dds_topic");
    if (topic) (byTopic.get(topic) ?? byTopic.set(topic, []).get(topic)).push(value);
  } catch (e) {
    out.decode_errors[channel.topic] = (out.decode_errors[channel.topic] ?? 0) + 1;
  }
}
out.indexed = { messages: indexed, chunks: reader.chunkIndexes.length, last_log_time_ns: Number(lastLogTime),
                statistics: reader.statistics ? Number(reader.statistics.messageCount) : null,
                channels: reader.channelsById.size, schemas: reader.schemasById.size };

// 3. The live samples among the recorded ones. cinefleet echo writes a Vec3 as [x, y, z] and a quaternion
// as [w, x, y, z]; everything else by the IDL's field names.
const num = (v) => (typeof v === "bigint" ? Number(v) : v);
function leaves(echo, decoded, acc) {
  if (Array.isArray(echo) && decoded && !Array.isArray(decoded) && typeof decoded === "object" && !ArrayBuffer.isView(decoded)) {
    const order = echo.length === 4 ? ["w", "x", "y", "z"] : ["x", "y", "z"];
    return leaves(echo, order.map((k) => decoded[k]), acc);
  }
  if (Array.isArray(echo)) {
    const d = decoded ? Array.from(decoded) : [];
    if (d.length !== echo.length) { acc.bad++; return acc; }
    echo.forEach((e, i) => leaves(e, d[i], acc));
    return acc;
  }
  if (echo !== null && typeof echo === "object") {
    for (const [k, v] of Object.entries(echo)) {
      if (decoded === undefined || decoded === null || !(k in decoded)) { acc.unknown.add(k); continue; }
      leaves(v, decoded[k], acc);
    }
    return acc;
  }
  acc.compared++;
  const d = num(decoded);
  if (typeof echo === "number" && typeof d === "number") {
    if (!(echo === d || Math.abs(echo - d) <= 1e-9 * Math.max(1, Math.abs(echo)))) acc.bad++;
  } else if (echo !== d) acc.bad++;
  return acc;
}
for (const arg of echoArgs) {
  const [topic, path] = arg.split("=");
  const lines = readFileSync(path, "utf8").split("\n").filter((l) => l.startsWith("{"));
  const recorded = byTopic.get(topic) ?? [];
  const e = (out.echoes[topic] = { echoed: lines.length, found: 0, fields: 0, unknown_fields: [] });
  const unknown = new Set();
  for (const line of lines) {
    const sample = JSON.parse(line);
    let best = null;
    for (const r of recorded) {
      const acc = leaves(sample, r, { compared: 0, bad: 0, unknown: new Set() });
      if (acc.bad === 0 && acc.compared > 0) { best = acc; break; }
    }
    if (best) { e.found++; e.fields += best.compared; best.unknown.forEach((k) => unknown.add(k)); }
  }
  e.unknown_fields = [...unknown];
}
console.log(JSON.stringify(out));
