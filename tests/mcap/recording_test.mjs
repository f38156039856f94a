// A recorded run read by independent tools: `aerie sim --record` for 10
// simulated minutes, read with @mcap/core's indexed reader (CRCs validated,
// zstd through fzstd), every message checked with Ajv against its channel's
// schema and, for Foxglove's well-known types, against the official schema
// of that name from @foxglove/schemas. All pinned in tests/package.json.
//
//   node tests/mcap/recording_test.mjs AERIE_BINARY SCENARIO
//
// Exit 77 (skipped) when tests/node_modules is not installed.

import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import assert from 'node:assert/strict';

const [aerie, scenario] = process.argv.slice(2);
if (!aerie || !scenario) {
  console.error('usage: recording_test.mjs AERIE_BINARY SCENARIO');
  process.exit(2);
}
let McapIndexedReader, fzstd, Ajv2020, AjvDraft7, foxglove;
try {
  ({ McapIndexedReader } = await import('@mcap/core'));
  fzstd = await import('fzstd');
  Ajv2020 = (await import('ajv/dist/2020.js')).default;
  AjvDraft7 = (await import('ajv')).default;
  foxglove = await import('@foxglove/schemas/jsonschema.js');
} catch {
  console.log('SKIP: @mcap/core, fzstd, ajv or @foxglove/schemas is not installed (npm ci --prefix tests; scripts/test.sh does it)');
  process.exit(77);
}
const decompressHandlers = { zstd: (data, size) => fzstd.decompress(data, new Uint8Array(Number(size))) };
const work = mkdtempSync(path.join(tmpdir(), 'aerie_recording_'));

try {
  const file = path.join(work, 'run.mcap');
  execFileSync(aerie, ['sim', scenario, '--duration', '10m', '--record', file], { stdio: ['ignore', 'pipe', 'pipe'] });
  const bytes = new Uint8Array(readFileSync(file));
  const readable = { size: async () => BigInt(bytes.length), read: async (o, n) => bytes.subarray(Number(o), Number(o + n)) };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });

  // The official schemas by their names.
  const official = new Map();
  for (const s of Object.values(foxglove)) if (s && typeof s.title === 'string') official.set(s.title, s);
  const ajv = new Ajv2020({ strict: false, allErrors: false });
  const ajvOfficial = new AjvDraft7({ strict: false, allErrors: false });
  const validators = new Map();
  for (const [id, ch] of reader.channelsById) {
    const schema = reader.schemasById.get(ch.schemaId);
    assert.equal(schema.encoding, 'jsonschema', ch.topic);
    assert.equal(ch.messageEncoding, 'json', ch.topic);
    const ours = JSON.parse(new TextDecoder().decode(schema.data));
    const v = { topic: ch.topic, name: schema.name, ours: ajv.compile(ours) };
    if (schema.name.startsWith('foxglove.')) {
      assert.ok(official.has(schema.name), `${ch.topic}: ${schema.name} is not one of @foxglove/schemas' names`);
      v.official = ajvOfficial.compile(official.get(schema.name));
    } else {
      assert.ok(schema.name.startsWith('aerie.'), `${ch.topic}: schema ${schema.name}`);
    }
    validators.set(id, v);
  }
  const expected = ['/tf', '/truth/pose', '/estimate/pose', '/setpoint', '/estimate/covariance', '/battery', '/wind',
    '/motors', '/gps', '/camera/image', '/camera/detections', '/pad/estimate', '/pad/filter', '/scene',
    '/autonomy/state', '/autonomy/events'];
  assert.deepEqual([...reader.channelsById.values()].map((c) => c.topic).sort(), [...expected].sort());

  const counts = new Map();
  const truth = new Map(), tfBody = new Map();
  let jpegs = 0, states = new Set();
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const v = validators.get(m.channelId);
    counts.set(m.channelId, (counts.get(m.channelId) ?? 0n) + 1n);
    const body = JSON.parse(new TextDecoder().decode(m.data));
    assert.ok(v.ours(body), `${v.topic} at ${m.logTime}: ${JSON.stringify(v.ours.errors)}`);
    if (v.official) assert.ok(v.official(body), `${v.topic} at ${m.logTime} against ${v.name}: ${JSON.stringify(v.official.errors)}`);
    if (v.topic === '/truth/pose') truth.set(m.logTime, body.pose);
    if (v.topic === '/tf' && body.parent_frame_id === 'world' && body.child_frame_id === 'body') tfBody.set(m.logTime, body);
    if (v.topic === '/camera/image') {
      const jpeg = Buffer.from(body.data, 'base64');
      assert.equal(body.format, 'jpeg');
      assert.ok(jpeg[0] === 0xff && jpeg[1] === 0xd8, 'a JPEG starts with its SOI marker');
      ++jpegs;
    }
    if (v.topic === '/autonomy/state') states.add(body.message);
  }
  // The recorder's own statistics against what was read.
  const stats = reader.statistics;
  for (const [id, n] of counts) assert.equal(stats.channelMessageCounts.get(id), n, validators.get(id).topic);
  assert.equal([...counts.values()].reduce((a, b) => a + b, 0n), stats.messageCount);
  for (const id of reader.channelsById.keys()) assert.ok(counts.get(id) > 0n, `no message on ${validators.get(id).topic}`);

  // /tf's world -> body is /truth/pose.
  assert.ok(truth.size > 1000, `only ${truth.size} poses`);
  assert.equal(tfBody.size, truth.size);
  for (const [t, pose] of truth) {
    const tf = tfBody.get(t);
    assert.ok(tf, `no /tf at ${t}`);
    for (const k of ['x', 'y', 'z']) assert.ok(Math.abs(tf.translation[k] - pose.position[k]) <= 1e-9);
    for (const k of ['x', 'y', 'z', 'w']) assert.ok(Math.abs(tf.rotation[k] - pose.orientation[k]) <= 1e-9);
  }
  assert.ok(jpegs > 10, `only ${jpegs} camera images`);
  for (const s of ['takeoff', 'mission', 'landing', 'charging']) assert.ok(states.has(s), `master state ${s} never recorded`);
  const total = [...counts.values()].reduce((a, b) => a + b, 0n);
  console.log(`ok: ${total} messages on ${counts.size} channels, ${jpegs} images, ${bytes.length} bytes, all valid`);
} finally {
  rmSync(work, { recursive: true, force: true });
}
