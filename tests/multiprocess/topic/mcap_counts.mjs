// Independent MCAP check: opens a file with Foxglove's @mcap/core (installed into the build tree by
// the test fixture) and prints what it finds, one `key=value` per line, for the tests to compare
// with `groove-topic info`.
//   node mcap_counts.mjs NPM_PREFIX FILE            indexed read (summary, chunk and message indexes)
//   node mcap_counts.mjs NPM_PREFIX FILE --stream   linear read of every record (works on a truncated file)
import { open } from "node:fs/promises";
import { createRequire } from "node:module";
import path from "node:path";

const [npmPrefix, file, mode] = process.argv.slice(2);
if (!npmPrefix || !file) {
  console.error("usage: node mcap_counts.mjs NPM_PREFIX FILE [--stream]");
  process.exit(2);
}
const require = createRequire(path.join(path.resolve(npmPrefix), "package.json"));
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");

const handle = await open(file, "r");
const size = (await handle.stat()).size;

if (mode === "--stream") {
  // Feeds the whole file; CRCs of chunks are validated. A truncated file ends without a footer.
  const reader = new McapStreamReader({ validateCrcs: true });
  const buffer = new Uint8Array(size);
  await handle.read(buffer, 0, size, 0);
  reader.append(buffer);
  const channels = new Set();
  const schemas = new Set();
  let messages = 0;
  for (let record; (record = reader.nextRecord()); ) {
    if (record.type === "Channel") channels.add(record.id);
    if (record.type === "Schema") schemas.add(record.id);
    if (record.type === "Message") messages += 1;
  }
  console.log(`channels=${channels.size}`);
  console.log(`schemas=${schemas.size}`);
  console.log(`messages=${messages}`);
  console.log(`complete=${reader.done()}`);
} else {
  const readable = {
    size: async () => BigInt(size),
    read: async (offset, length) => {
      const buffer = new Uint8Array(Number(length));
      await handle.read(buffer, 0, Number(length), Number(offset));
      return buffer;
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable });
  let messages = 0;
  const perTopic = new Map();
  let lastLogTime = -1n;
  let ordered = true;
  for await (const message of reader.readMessages({ validateCrcs: true })) {
    messages += 1;
    if (message.logTime < lastLogTime) ordered = false;
    lastLogTime = message.logTime;
    const topic = reader.channelsById.get(message.channelId).topic;
    perTopic.set(topic, (perTopic.get(topic) ?? 0) + 1);
  }
  console.log(`channels=${reader.channelsById.size}`);
  console.log(`schemas=${reader.schemasById.size}`);
  console.log(`messages=${messages}`);
  console.log(`statistics_messages=${reader.statistics?.messageCount ?? "none"}`);
  console.log(`chunks=${reader.chunkIndexes.length}`);
  console.log(`log_time_ordered=${ordered}`);
  for (const channel of [...reader.channelsById.values()].sort((a, b) => a.id - b.id)) {
    const schema = reader.schemasById.get(channel.schemaId);
    console.log(
      `topic=${channel.topic} encoding=${channel.messageEncoding} schema=${schema?.name} ` +
        `schema_encoding=${schema?.encoding} count=${perTopic.get(channel.topic) ?? 0}`,
    );
  }
}
await handle.close();
