// Decodes every message of a recording the way Foxglove does: the schema's IDL text parsed by
// @foxglove/omgidl-parser, each CDR payload read by @foxglove/omgidl-serialization. Checks that
// every message decodes and that its header agrees with the MCAP record (sequence = header.
// sequence_number, publish_time = header.stamp_ns). With --exchange, also the deterministic
// fields of a groove-exchange run.
//   node foxglove_decode.mjs NPM_PREFIX FILE [--exchange]
import { open } from "node:fs/promises";
import { createRequire } from "node:module";
import path from "node:path";

const [npmPrefix, file, mode] = process.argv.slice(2);
const require = createRequire(path.join(path.resolve(npmPrefix), "package.json"));
const { McapIndexedReader } = require("@mcap/core");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");

const fail = (what) => {
  console.error(`FAIL: ${what}`);
  process.exit(1);
};

const handle = await open(file, "r");
const size = (await handle.stat()).size;
const reader = await McapIndexedReader.Initialize({
  readable: {
    size: async () => BigInt(size),
    read: async (offset, length) => {
      const buffer = new Uint8Array(Number(length));
      await handle.read(buffer, 0, Number(length), Number(offset));
      return buffer;
    },
  },
});

const decoders = new Map();
for (const [id, channel] of reader.channelsById) {
  const schema = reader.schemasById.get(channel.schemaId);
  if (channel.messageEncoding !== "cdr" || schema?.encoding !== "omgidl") {
    fail(`${channel.topic}: message encoding ${channel.messageEncoding}, schema encoding ${schema?.encoding}`);
  }
  decoders.set(id, new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data))));
}

const decoded = new Map();
for await (const message of reader.readMessages()) {
  const topic = reader.channelsById.get(message.channelId).topic;
  let sample;
  try {
    sample = decoders.get(message.channelId).readMessage(message.data);
  } catch (error) {
    fail(`${topic}: a message does not decode: ${error}`);
  }
  if (BigInt(sample.header.stamp_ns) !== message.publishTime) fail(`${topic}: header.stamp_ns is not publish_time`);
  if (sample.header.sequence_number !== message.sequence) fail(`${topic}: header.sequence_number is not sequence`);
  if (mode === "--exchange") {
    const tick = Number(sample.header.tick);
    if (topic === "hal/state") {
      if (sample.has_contact_switches !== (tick % 2 === 0)) fail(`hal/state tick ${tick}: has_contact_switches`);
      for (let leg = 0; leg < 4; leg += 1) {
        if (Boolean(sample.contact_switch[leg]) !== (((tick >> leg) & 1) === 1)) fail(`hal/state tick ${tick}: contact_switch`);
      }
      if (sample.joint_torque.length !== 12) fail(`hal/state tick ${tick}: joint_torque`);
    } else if (topic === "wbc/command") {
      if (sample.has_joint_targets !== true || !(sample.kd[11] >= 1)) fail(`wbc/command tick ${tick}: targets`);
    }
  }
  decoded.set(topic, (decoded.get(topic) ?? 0) + 1);
}
await handle.close();
let total = 0;
for (const [topic, count] of [...decoded].sort()) {
  console.log(`decoded ${topic}: ${count}`);
  total += count;
}
console.log(`decoded=${total}`);
