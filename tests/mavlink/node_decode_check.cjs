// Independent decoder check: node-mavlink (github.com/ArduPilot/node-mavlink) reads a stream our
// encoder wrote and every HEARTBEAT and HIGHRES_IMU field is compared with what was sent.
//
// It also lets node-mavlink's own XML reader (mavlink-mappings-gen, installed with node-mavlink)
// compute CRC_EXTRA and payload length from our XML files, and compares them with our generator's.
//
//   node node_decode_check.cjs NODE_PREFIX stream.bin expected.json [dialect.xml ...]
'use strict';
const fs = require('fs');
const path = require('path');
const { Readable } = require('stream');

const [prefix, streamFile, expectedFile, ...xmlFiles] = process.argv.slice(2);
if (!expectedFile) {
  console.error('usage: node node_decode_check.cjs NODE_PREFIX stream.bin expected.json');
  process.exit(2);
}
const mavlink = require(path.join(path.resolve(prefix), 'node_modules', 'node-mavlink'));
const expected = JSON.parse(fs.readFileSync(expectedFile, 'utf8'));

const REGISTRY = { ...mavlink.minimal.REGISTRY, ...mavlink.common.REGISTRY };
// Our dialect's CRC_EXTRA values let the splitter check the CRC of DRIFTLESS_* frames too.
const magicNumbers = { ...mavlink.MSG_ID_MAGIC_NUMBER };
for (const [id, info] of Object.entries(expected.messages)) magicNumbers[id] = info.crc_extra;

const failures = [];
const fail = (message) => failures.push(message);

function sameValue(type, want, got) {
  if (type === 'float') return Math.fround(Number(want)) === got;
  if (type === 'uint64_t' || type === 'int64_t') return BigInt(want) === BigInt(got);
  return Number(want) === Number(got);
}

function checkFields(index, clazz, data, want) {
  const declared = clazz.FIELDS.map((f) => f.source);
  const listed = Object.keys(want);
  for (const name of declared) {
    if (!listed.includes(name)) fail(`frame ${index} ${clazz.MSG_NAME}: expected.json lacks field ${name}`);
  }
  for (const field of clazz.FIELDS) {
    if (!(field.source in want)) continue;
    const got = data[field.name];  // node-mavlink's camelCase name (time_usec -> timeUsec)
    if (got === undefined) {
      fail(`frame ${index} ${clazz.MSG_NAME}.${field.source}: not decoded`);
    } else if (!sameValue(field.type.replace('_mavlink_version', ''), want[field.source], got)) {
      fail(`frame ${index} ${clazz.MSG_NAME}.${field.source}: sent ${want[field.source]}, decoded ${got}`);
    }
  }
}

async function checkDefinitions() {
  const datasource = path.join(path.resolve(prefix), 'node_modules', 'mavlink-mappings-gen', 'dist', 'generator',
                               'datasource.js');
  const { XmlDataSource } = require(datasource);
  const seen = new Set();
  for (const file of xmlFiles) {
    const { messageDefs } = await new XmlDataSource().parse(fs.readFileSync(file, 'utf8'));
    for (const m of messageDefs) {
      seen.add(String(m.id));
      const ours = expected.messages[m.id];
      if (!ours) {
        fail(`${path.basename(file)}: ${m.source.name} (${m.id}) is missing from our generated dialect`);
      } else if (ours.crc_extra !== m.magic || ours.max_payload_length !== m.payloadLength) {
        fail(`${m.source.name}: ours CRC_EXTRA ${ours.crc_extra} length ${ours.max_payload_length}, ` +
             `mavlink-mappings-gen ${m.magic} length ${m.payloadLength}`);
      }
    }
  }
  for (const [id, info] of Object.entries(expected.messages)) {
    if (xmlFiles.length > 0 && !seen.has(id)) fail(`${info.name} is not in the XML files given`);
  }
  return seen.size;
}

const splitter = new mavlink.MavLinkPacketSplitter({}, { magicNumbers });
const packets = [];
Readable.from([fs.readFileSync(streamFile)])
  .pipe(splitter)
  .pipe(new mavlink.MavLinkPacketParser())
  .on('data', (packet) => packets.push(packet))
  .on('end', async () => {
    const definitionsChecked = await checkDefinitions().catch((e) => {
      fail(`reading the XML with mavlink-mappings-gen failed: ${e.message}`);
      return 0;
    });
    if (splitter.invalidPackages !== 0) fail(`${splitter.invalidPackages} frames failed node-mavlink's CRC check`);
    if (splitter.unknownPackagesCount !== 0) fail(`${splitter.unknownPackagesCount} frames had unknown ids`);
    if (packets.length !== expected.frames.length) {
      fail(`decoded ${packets.length} frames, sent ${expected.frames.length}`);
    }
    // A signed stream: node-mavlink's own signature check must pass on every frame, with link ids
    // and timestamps rising per stream as the spec asks.
    let signaturesChecked = 0;
    if (expected.signing_key) {
      const key = Buffer.from(expected.signing_key, 'hex');
      const lastTimestamp = new Map();
      packets.forEach((packet, i) => {
        if (!packet.signature) return fail(`frame ${i}: not signed`);
        if (!packet.signature.matches(key)) return fail(`frame ${i}: node-mavlink finds the signature wrong`);
        const stream = `${packet.header.sysid}/${packet.header.compid}/${packet.signature.linkId}`;
        const ts = packet.signature.timestamp;
        if (lastTimestamp.has(stream) && ts <= lastTimestamp.get(stream)) fail(`frame ${i}: timestamp ${ts} not rising`);
        lastTimestamp.set(stream, ts);
        ++signaturesChecked;
      });
    }
    let checkedFields = 0;
    const count = Math.min(packets.length, expected.frames.length);
    for (let i = 0; i < count; ++i) {
      const packet = packets[i];
      const want = expected.frames[i];
      const h = packet.header;
      if (h.magic !== 0xfd) fail(`frame ${i}: not MAVLink 2 (magic ${h.magic})`);
      for (const [key, got] of [['msgid', h.msgid], ['seq', h.seq], ['sysid', h.sysid], ['compid', h.compid]]) {
        if (got !== want[key]) fail(`frame ${i}: header ${key} sent ${want[key]}, decoded ${got}`);
      }
      if (want.fields === null) continue;
      const clazz = REGISTRY[h.msgid];
      if (!clazz) {
        fail(`frame ${i}: node-mavlink has no class for message ${h.msgid}`);
        continue;
      }
      checkFields(i, clazz, packet.protocol.data(packet.payload, clazz), want.fields);
      checkedFields += Object.keys(want.fields).length;
    }
    if (checkedFields === 0) fail('no HEARTBEAT or HIGHRES_IMU field was checked');
    if (failures.length > 0) {
      console.error(`node-mavlink disagrees with our encoder (${failures.length} problems):`);
      for (const f of failures.slice(0, 40)) console.error('  ' + f);
      process.exit(1);
    }
    console.log(`node-mavlink decoded ${packets.length} frames; ${checkedFields} HEARTBEAT/HIGHRES_IMU fields match; ` +
                `CRC_EXTRA and length of ${definitionsChecked} messages agree with mavlink-mappings-gen` +
                (expected.signing_key ? `; ${signaturesChecked} signatures verified` : ''));
  });
