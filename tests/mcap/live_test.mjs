// `aerie sim --live` with a real WebSocket client (ws from npm, pinned in
// tests/package.json): the subprotocol negotiated, the server's info and
// channels, a subscription to /truth/pose whose poses come at the paced
// rate, the run's clock in Time messages, and junk answered with a status.
//
//   node tests/mcap/live_test.mjs AERIE_BINARY SCENARIO
//
// Exit 77 (skipped) when tests/node_modules is not installed.

import { spawn } from 'node:child_process';
import assert from 'node:assert/strict';

const [aerie, scenario] = process.argv.slice(2);
if (!aerie || !scenario) {
  console.error('usage: live_test.mjs AERIE_BINARY SCENARIO');
  process.exit(2);
}
let WebSocket;
try {
  WebSocket = (await import('ws')).default;
} catch {
  console.log('SKIP: ws is not installed (npm ci --prefix tests; scripts/test.sh does it)');
  process.exit(77);
}

const REALTIME = 4;
const sim = spawn(aerie, ['sim', scenario, '--duration', '1h', '--live', '--live-port', '0', '--realtime', String(REALTIME)],
  { stdio: ['ignore', 'ignore', 'pipe'] });
const url = await new Promise((resolve, reject) => {
  let err = '';
  sim.stderr.on('data', (d) => {
    err += d;
    const m = /live: (ws:\/\/127\.0\.0\.1:\d+)/.exec(err);
    if (m) resolve(m[1]);
  });
  sim.on('exit', (code) => reject(new Error(`aerie sim exited ${code}: ${err}`)));
  setTimeout(() => reject(new Error('no live address on stderr')), 30000).unref();
});

function connect(protocols) {
  return new Promise((resolve, reject) => {
    const ws = new WebSocket(url, protocols);
    ws.binaryType = 'nodebuffer';
    const texts = [];
    ws.on('message', (data, binary) => { if (!binary) texts.push(JSON.parse(data.toString())); });
    ws.once('open', () => resolve({ ws, texts }));
    ws.once('error', reject);
    ws.once('unexpected-response', (req, res) => reject(new Error(`refused: HTTP ${res.statusCode}`)));
  });
}
const until = async (cond, ms, what) => {
  const end = Date.now() + ms;
  while (!cond()) {
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 20));
  }
};

try {
  // A client that offers neither subprotocol is refused.
  await assert.rejects(connect(['some.other.v1']), /refused/);

  // The newer name alone is accepted.
  const sdk = await connect(['foxglove.sdk.v1']);
  assert.equal(sdk.ws.protocol, 'foxglove.sdk.v1');
  sdk.ws.close();

  const { ws, texts } = await connect(['foxglove.websocket.v1']);
  assert.equal(ws.protocol, 'foxglove.websocket.v1');
  await until(() => texts.some((t) => t.op === 'advertise'), 5000, 'the advertisement');
  const info = texts.find((t) => t.op === 'serverInfo');
  assert.ok(info && info.capabilities.includes('time'));
  const channels = texts.find((t) => t.op === 'advertise').channels;
  const pose = channels.find((c) => c.topic === '/truth/pose');
  assert.equal(pose.schemaName, 'foxglove.PoseInFrame');
  assert.equal(pose.encoding, 'json');
  assert.equal(JSON.parse(pose.schema).title, 'foxglove.PoseInFrame');

  const poses = [];  // [wall ms, sim ns]
  let times = 0;
  ws.on('message', (data, binary) => {
    if (!binary) return;
    if (data[0] === 0x02) { ++times; return; }
    assert.equal(data[0], 0x01);
    assert.equal(data.readUInt32LE(1), 7, 'the subscription id');
    const body = JSON.parse(data.subarray(13).toString());
    assert.equal(body.frame_id, 'world');
    assert.equal(data.readBigUInt64LE(5), BigInt(body.timestamp.sec) * 1000000000n + BigInt(body.timestamp.nsec));
    poses.push([Date.now(), Number(data.readBigUInt64LE(5))]);
  });
  ws.send(JSON.stringify({ op: 'subscribe', subscriptions: [{ id: 7, channelId: pose.id }] }));
  ws.send('this is not JSON');
  await until(() => texts.some((t) => t.op === 'status' && t.level === 2), 5000, 'a status for junk');
  await until(() => poses.length > 0, 5000, 'the first pose');
  const start = poses.length;
  await new Promise((r) => setTimeout(r, 3000));
  const window = poses.slice(start);
  const wall_s = (window.at(-1)[0] - window[0][0]) / 1000;
  const sim_s = (window.at(-1)[1] - window[0][1]) / 1e9;
  const pace = sim_s / wall_s;
  // Every engine tick (20 Hz simulated) at REALTIME x real time.
  const rate = (window.length - 1) / wall_s;
  console.log(`paced at ${pace.toFixed(2)}x real time, ${rate.toFixed(1)} poses a second, ${times} time messages`);
  assert.ok(Math.abs(pace - REALTIME) / REALTIME < 0.15, `paced at ${pace}x, not ${REALTIME}x`);
  assert.ok(Math.abs(rate - 20 * REALTIME) / (20 * REALTIME) < 0.2, `${rate} poses a second`);
  assert.ok(times > 10, 'Time messages');

  ws.send(JSON.stringify({ op: 'unsubscribe', subscriptionIds: [7] }));
  await new Promise((r) => setTimeout(r, 300));
  const after = poses.length;
  await new Promise((r) => setTimeout(r, 500));
  assert.ok(poses.length - after <= 2, 'poses after unsubscribing');
  ws.close();
} finally {
  sim.kill('SIGTERM');
  await new Promise((r) => sim.on('exit', r));
}
console.log('ok');
