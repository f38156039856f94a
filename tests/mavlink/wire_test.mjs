// MAVLink on the wire, checked against an independent implementation:
// node-mavlink and mavlink-mappings (tests/package.json), which are generated
// from the official message definitions (common.xml, minimal.xml).
//
//   node tests/mavlink/wire_test.mjs build/tests/mavlink_wire_peer
//
// For every message aerie sends or reads (docs/mavlink.md):
//   1. the codec's field lists, wire offsets, lengths and CRC_EXTRA are the
//      definitions' as mavlink-mappings has them;
//   2. our frames (v2, v1, signed v2; full and zero-tailed payloads) pass
//      node-mavlink's splitter (its checksum), decode there to the values we
//      encoded, carry a signature it verifies, and are byte for byte the
//      frames it builds from the same values;
//   3. its frames (v2, v1, signed v2, truncated, all zeros) decode here to
//      the values it encoded, and none is dropped; its signed frames pass
//      with the key and are refused with another or when unsigned.
// Exit 0: every check held; 1: a check failed (each is printed); 77: the npm
// packages are not installed (scripts/test.sh installs them).

import { spawnSync } from 'node:child_process';
import { Readable } from 'node:stream';

let nm;
try {
  nm = await import('node-mavlink');
} catch (e) {
  console.log(`SKIP: node-mavlink is not installed in tests/node_modules (npm ci --prefix tests): ${e.message}`);
  process.exit(77);
}
const {
  MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV1, MavLinkProtocolV2,
  MavLinkPacketSignature, minimal, common,
} = nm.default ?? nm;

const peerPath = process.argv[2];
if (!peerPath) {
  console.error('usage: wire_test.mjs PATH/TO/mavlink_wire_peer');
  process.exit(2);
}

const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY };
const SIGNATURE_START_MS = Date.UTC(2015, 0, 1);

let checks = 0;
const failures = [];
function check(ok, what) {
  checks++;
  if (!ok) failures.push(what);
}

// --- the C++ side -----------------------------------------------------------
function peer(requests) {
  const input = requests.map((r) => JSON.stringify(r, (k, v) =>
    typeof v === 'bigint' ? v.toString() : v)).join('\n') + '\n';
  const run = spawnSync(peerPath, [], { input, encoding: 'utf8', maxBuffer: 64 << 20 });
  if (run.status !== 0) {
    console.error(`mavlink_wire_peer exited ${run.status}: ${run.stderr}`);
    process.exit(1);
  }
  const answers = run.stdout.trim().split('\n').map((l) => JSON.parse(l));
  if (answers.length !== requests.length) {
    console.error(`mavlink_wire_peer answered ${answers.length} of ${requests.length} requests`);
    process.exit(1);
  }
  return answers;
}

// --- deterministic sample values --------------------------------------------
let rngState = 0x2545f491;
function rand() {  // xorshift32 in [0, 1)
  rngState ^= rngState << 13; rngState >>>= 0;
  rngState ^= rngState >>> 17;
  rngState ^= rngState << 5; rngState >>>= 0;
  return rngState / 4294967296;
}
const INT_RANGE = {
  uint8_t: [0, 255], uint8_t_mavlink_version: [0, 255], int8_t: [-128, 127],
  uint16_t: [0, 65535], int16_t: [-32768, 32767],
  uint32_t: [0, 4294967295], int32_t: [-2147483648, 2147483647],
};
function element(type) {
  if (type in INT_RANGE) {
    const [lo, hi] = INT_RANGE[type];
    return lo + Math.floor(rand() * (hi - lo + 1));
  }
  if (type === 'uint64_t') return (BigInt(Math.floor(rand() * 2 ** 32)) << 32n) | BigInt(Math.floor(rand() * 2 ** 32));
  if (type === 'int64_t') return BigInt.asIntN(64, (BigInt(Math.floor(rand() * 2 ** 32)) << 32n) | 7n);
  if (type === 'float') return Math.fround((rand() - 0.5) * 2000);
  if (type === 'double') return (rand() - 0.5) * 1e6;
  throw new Error(`no sample for type ${type}`);
}
function zeroOf(field) {
  const base = field.type.replace('[]', '');
  if (field.type === 'char[]') return '';
  const z = base.endsWith('64_t') ? 0n : 0;
  return field.type.endsWith('[]') ? new Array(field.length).fill(z) : z;
}
function sampleOf(field, textLength) {
  if (field.type === 'char[]') {
    let s = '';
    for (let i = 0; i < textLength; i++) s += String.fromCharCode(97 + Math.floor(rand() * 26));
    return s;
  }
  if (field.type.endsWith('[]')) {
    const out = [];
    for (let i = 0; i < field.length; i++) out.push(element(field.type.slice(0, -2)));
    return out;
  }
  return element(field.type);
}

// The fields both sides know (a newer definition may have more extensions).
function sharedFields(clazz, ours) {
  const known = new Set(ours.fields.map((f) => f.name));
  return clazz.FIELDS.filter((f) => known.has(f.source));
}

// Three payloads per message: every shared field non-zero (a char array at
// its full length), the wire order's second half zero (MAVLink 2 truncates
// it), and all zeros.
function samples(clazz, ours) {
  const shared = sharedFields(clazz, ours);
  const full = {}, tail = {}, zeros = {};
  shared.forEach((f, i) => {
    full[f.source] = sampleOf(f, f.length);
    tail[f.source] = i < Math.ceil(shared.length / 2) ? sampleOf(f, 5) : zeroOf(f);
    zeros[f.source] = zeroOf(f);
  });
  return { full, tail, zeros };
}

function dataOf(clazz, values) {
  const d = new clazz();
  for (const f of clazz.FIELDS) d[f.name] = f.source in values ? values[f.source] : zeroOf(f);
  return d;
}

function same(a, b) {
  if (Array.isArray(a) || Array.isArray(b)) {
    return Array.isArray(a) && Array.isArray(b) && a.length === b.length && a.every((x, i) => same(x, b[i]));
  }
  return typeof a === 'bigint' || typeof b === 'bigint' ? BigInt(a) === BigInt(b) : a === b;
}
function show(v) {
  return JSON.stringify(v, (k, x) => (typeof x === 'bigint' ? `${x}n` : x));
}

// Compares decoded fields with the values sent; v1 carries no extensions.
function compareFields(what, clazz, ours, sent, got, version) {
  for (const f of sharedFields(clazz, ours)) {
    if (version === 1 && f.extension) continue;
    check(same(got[f.source], sent[f.source]),
      `${what}: ${f.source} is ${show(got[f.source])}, sent ${show(sent[f.source])}`);
  }
}

async function theirParse(buffer) {
  const crcErrors = [];
  const splitter = new MavLinkPacketSplitter({}, { onCrcError: (b) => crcErrors.push(b) });
  const packets = [];
  const parser = Readable.from([buffer]).pipe(splitter).pipe(new MavLinkPacketParser());
  for await (const p of parser) packets.push(p);
  return { packets, crcErrors };
}

// --- 1. the definitions ------------------------------------------------------
const [described] = peer([{ op: 'describe' }]);
const ourMessages = described.messages;
check(ourMessages.length === 14, `the codec knows ${ourMessages.length} messages, docs/mavlink.md lists 14`);
for (const ours of ourMessages) {
  const clazz = REGISTRY[ours.id];
  check(!!clazz, `${ours.name}: id ${ours.id} is not in mavlink-mappings`);
  if (!clazz) continue;
  check(clazz.MSG_NAME === ours.name, `${ours.name}: mavlink-mappings names id ${ours.id} ${clazz.MSG_NAME}`);
  check(clazz.MAGIC_NUMBER === ours.crc_extra,
    `${ours.name}: CRC_EXTRA ${ours.crc_extra}, the definition's is ${clazz.MAGIC_NUMBER}`);
  const theirs = new Map(clazz.FIELDS.map((f) => [f.source, f]));
  for (const f of ours.fields) {
    const t = theirs.get(f.name);
    check(!!t, `${ours.name}.${f.name}: not a field of the definition`);
    if (!t) continue;
    const type = f.length > 0 ? `${f.type}[]` : f.type;
    const theirType = t.type === 'uint8_t_mavlink_version' ? 'uint8_t' : t.type;
    check(theirType === type, `${ours.name}.${f.name}: type ${type}, the definition's is ${t.type}`);
    check((t.length || 0) === f.length, `${ours.name}.${f.name}: length ${f.length}, the definition's is ${t.length}`);
    check(t.offset === f.offset, `${ours.name}.${f.name}: wire offset ${f.offset}, the definition's is ${t.offset}`);
    check(t.extension === f.extension, `${ours.name}.${f.name}: extension ${f.extension}, the definition's is ${t.extension}`);
  }
  // Extensions newer than ours are zero on our side and ignored when read.
  const newer = clazz.FIELDS.filter((f) => !ours.fields.some((o) => o.name === f.source));
  for (const f of newer) {
    check(f.extension, `${ours.name}.${f.source}: a non-extension field the codec does not have`);
  }
  const ourMax = ours.fields.reduce((n, f) => n + (f.length || 1) * sizeOf(f.type), 0);
  check(ourMax === ours.max_length, `${ours.name}: the fields add up to ${ourMax}, not max_length ${ours.max_length}`);
}
function sizeOf(type) {
  return { uint8_t: 1, int8_t: 1, char: 1, uint16_t: 2, int16_t: 2, uint32_t: 4, int32_t: 4, float: 4,
    uint64_t: 8, int64_t: 8, double: 8 }[type];
}

// --- 2. our frames, read there ----------------------------------------------
const secret = MavLinkPacketSignature.key('aerie wire test');
const wrongSecret = MavLinkPacketSignature.key('not the key');
const LINK_ID = 3;
// Each signed frame 1 ms after the one before: a receiver refuses a
// timestamp that is not newer than the last of its stream.
const FIRST_SIGN_MS = Date.UTC(2026, 11, 21, 12, 0, 0);
const timestampOf = (ms) => BigInt(ms - SIGNATURE_START_MS) * 100n;  // 10 us units
const signingAt = (ms) => ({ secret: secret.toString('hex'), link_id: LINK_ID, timestamp: timestampOf(ms) });

const cases = [];  // {ours, clazz, kind, values, version, signed, seq, signMs}
let seq = 0;
let signMs = FIRST_SIGN_MS;
for (const ours of ourMessages) {
  const clazz = REGISTRY[ours.id];
  if (!clazz) continue;
  const s = samples(clazz, ours);
  for (const kind of ['full', 'tail']) {
    cases.push({ ours, clazz, kind, values: s[kind], version: 2, signed: false, seq: seq++ & 255 });
    cases.push({ ours, clazz, kind, values: s[kind], version: 2, signed: true, seq: seq++ & 255, signMs: signMs++ });
    if (ours.id <= 255) cases.push({ ours, clazz, kind, values: s[kind], version: 1, signed: false, seq: seq++ & 255 });
  }
  cases.push({ ours, clazz, kind: 'zeros', values: s.zeros, version: 2, signed: false, seq: seq++ & 255 });
}
const SYSTEM = 42, COMPONENT = 191;
const encoded = peer(cases.map((c) => ({
  op: 'encode', message: c.ours.name, fields: c.values, version: c.version, system: SYSTEM,
  component: COMPONENT, sequence: c.seq, ...(c.signed ? { signing: signingAt(c.signMs) } : {}),
})));

function theirFrame(c, system = SYSTEM, component = COMPONENT, key = secret) {
  const data = dataOf(c.clazz, c.values);
  if (c.version === 1) return new MavLinkProtocolV1(system, component).serialize(data, c.seq);
  if (!c.signed) return new MavLinkProtocolV2(system, component).serialize(data, c.seq);
  const p = new MavLinkProtocolV2(system, component, MavLinkProtocolV2.IFLAG_SIGNED);
  return p.sign(p.serialize(data, c.seq), LINK_ID, key, c.signMs);
}

for (let i = 0; i < cases.length; i++) {
  const c = cases[i];
  const what = `ours ${c.ours.name} ${c.kind} v${c.version}${c.signed ? ' signed' : ''}`;
  check(!encoded[i].error, `${what}: the codec refused it (${encoded[i].error})`);
  if (encoded[i].error) continue;
  const bytes = Buffer.from(encoded[i].frame, 'hex');
  const { packets, crcErrors } = await theirParse(bytes);
  check(crcErrors.length === 0 && packets.length === 1,
    `${what}: node-mavlink read ${packets.length} packets, ${crcErrors.length} checksum errors`);
  if (packets.length !== 1) continue;
  const p = packets[0];
  check(p.header.msgid === c.ours.id && p.header.sysid === SYSTEM && p.header.compid === COMPONENT &&
    p.header.seq === c.seq, `${what}: header ${show(p.header)}`);
  const got = p.protocol.data(p.payload, c.clazz);
  const decoded = {};
  for (const f of c.clazz.FIELDS) decoded[f.source] = got[f.name];
  compareFields(what, c.clazz, c.ours, c.values, decoded, c.version);
  if (c.signed) {
    check(!!p.signature && p.signature.matches(secret), `${what}: node-mavlink does not verify its signature`);
    check(!!p.signature && !p.signature.matches(wrongSecret), `${what}: the signature matches another key`);
    check(!!p.signature && p.signature.linkId === LINK_ID && BigInt(p.signature.timestamp) === timestampOf(c.signMs),
      `${what}: signature link ${p.signature?.linkId}, timestamp ${p.signature?.timestamp}`);
  }
  // Byte for byte: MAVLink 2 truncates the same zeros, except that an all-zero
  // payload keeps one byte here (the specification's reference
  // implementation) and none there; node-mavlink's v1 frames carry the
  // extension fields, which MAVLink 1 has not.
  const comparable = c.kind !== 'zeros' && !(c.version === 1 && c.ours.fields.some((f) => f.extension));
  if (comparable) {
    const theirs = theirFrame(c);
    check(theirs.equals(bytes), `${what}: our frame ${bytes.toString('hex')}, theirs ${theirs.toString('hex')}`);
  } else if (c.kind === 'zeros') {
    check(bytes[1] === 1, `${what}: an all-zero payload is sent as ${bytes[1]} bytes, not 1`);
  }
}

// --- 3. their frames, read here ---------------------------------------------
// All of them in one stream, as a serial line would carry them, with bytes
// of garbage between two of them.
const plain = cases.filter((c) => !c.signed);
const stream = Buffer.concat(plain.flatMap((c, i) => (i === 3 ? [Buffer.from([0x00, 0x55, 0xfd]), theirFrame(c)] : [theirFrame(c)])));
const signedCases = cases.filter((c) => c.signed);
const signedStream = Buffer.concat(signedCases.map((c) => theirFrame(c)));
const badlySigned = Buffer.concat(signedCases.map((c) => theirFrame(c, SYSTEM, COMPONENT, wrongSecret)));
const key = signingAt(FIRST_SIGN_MS);
const [readPlain, readSigned, readWrongKey, readUnsigned, readReplayed] = peer([
  { op: 'decode', frames: stream.toString('hex') },
  { op: 'decode', frames: signedStream.toString('hex'), signing: key },
  { op: 'decode', frames: badlySigned.toString('hex'), signing: key },
  { op: 'decode', frames: stream.toString('hex'), signing: key },
  // The signed stream twice over: the second copy is a replay.
  { op: 'decode', frames: Buffer.concat([signedStream, signedStream]).toString('hex'), signing: key },
]);

function compareRead(label, list, read) {
  check(read.frames.length === list.length,
    `${label}: read ${read.frames.length} of ${list.length} frames (${show(read.stats)})`);
  list.forEach((c, i) => {
    const f = read.frames[i];
    if (!f) return;
    const what = `theirs ${c.ours.name} ${c.kind} v${c.version}${c.signed ? ' signed' : ''}`;
    check(f.message === c.ours.name && f.version === c.version && f.system === SYSTEM &&
      f.component === COMPONENT && f.sequence === c.seq && f.signed === c.signed,
    `${what}: read as ${show({ ...f, fields: undefined })}`);
    if (c.signed) {
      check(f.link_id === LINK_ID && BigInt(f.timestamp) === timestampOf(c.signMs),
        `${what}: link ${f.link_id}, timestamp ${f.timestamp}`);
    }
    const sent = {};
    for (const k of Object.keys(c.values)) sent[k] = c.values[k];
    const got = {};
    for (const field of c.ours.fields) {
      const v = f.fields[field.name];
      if (v === undefined) continue;
      const t = c.clazz.FIELDS.find((x) => x.source === field.name);
      got[field.name] = t && t.type.replace('[]', '').endsWith('64_t')
        ? (Array.isArray(v) ? v.map(BigInt) : BigInt(v)) : v;
    }
    compareFields(what, c.clazz, c.ours, sent, got, c.version);
  });
}
compareRead('their plain frames', plain, readPlain);
// The garbage is two bytes and a false start marker, which is read as a
// frame with unknown flags (its "flags" are the real frame's length byte).
const st = readPlain.stats;
check(st.garbage_bytes === 2 && st.bad_flags + st.bad_checksum === 1 && st.truncated === 0,
  `their plain frames: stats ${show(st)} (sent: 2 bytes of garbage and a false start marker)`);
// Their all-zero payloads are 0 bytes long: read as zeros.
const zeroLengths = readPlain.frames.filter((f, i) => plain[i]?.kind === 'zeros').map((f) => f.payload_length);
check(zeroLengths.length > 0 && zeroLengths.every((n) => n === 0),
  `their all-zero payloads arrive as ${show(zeroLengths)} bytes (node-mavlink sends none)`);

compareRead('their signed frames', signedCases, readSigned);
check(readWrongKey.frames.length === 0 && readWrongKey.stats.bad_signature === signedCases.length,
  `frames signed with another key: ${readWrongKey.frames.length} accepted, stats ${show(readWrongKey.stats)}`);
check(readUnsigned.frames.length === 0 && readUnsigned.stats.unsigned_refused === plain.length,
  `unsigned frames where a key is required: ${readUnsigned.frames.length} accepted, stats ${show(readUnsigned.stats)}`);
check(readReplayed.frames.length === signedCases.length && readReplayed.stats.replayed === signedCases.length,
  `a replayed signed stream: ${readReplayed.frames.length} accepted, stats ${show(readReplayed.stats)}`);

// --- verdict ----------------------------------------------------------------
const messagesChecked = ourMessages.filter((m) => REGISTRY[m.id]).map((m) => m.name).join(', ');
console.log(`${checks} checks over ${cases.length} frames each way: ${messagesChecked}`);
if (failures.length > 0) {
  for (const f of failures.slice(0, 60)) console.log(`FAIL ${f}`);
  if (failures.length > 60) console.log(`... and ${failures.length - 60} more`);
  process.exit(1);
}
console.log('every check held');
