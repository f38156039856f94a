// Our MCAP writer read by an independent implementation: @mcap/core (the
// MCAP project's TypeScript library) with fzstd for Zstandard, both pinned
// in tests/package.json.
//
//   node tests/mcap/reader_test.mjs MCAP_SAMPLE_BINARY
//
// Recordings with zstd chunks, plain chunks and no chunks are read twice:
// as a stream (every record, with every CRC validated) and indexed (the
// summary: statistics, chunk indexes, and for chunked files the messages
// through the indexes). The
// messages must be the ones written, and the counts the statistics'.
// Exit 77 (skipped) when tests/node_modules is not installed.

import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import assert from 'node:assert/strict';

const [sample] = process.argv.slice(2);
if (!sample) {
  console.error('usage: reader_test.mjs MCAP_SAMPLE_BINARY');
  process.exit(2);
}
let McapIndexedReader, McapStreamReader, fzstd;
try {
  ({ McapIndexedReader, McapStreamReader } = await import('@mcap/core'));
  fzstd = await import('fzstd');
} catch {
  console.log('SKIP: @mcap/core or fzstd is not installed (npm ci --prefix tests; scripts/test.sh does it)');
  process.exit(77);
}
const decompressHandlers = { zstd: (data, size) => fzstd.decompress(data, new Uint8Array(Number(size))) };
const N = 3000;
const work = mkdtempSync(path.join(tmpdir(), 'aerie_mcap_'));

function expectMessage(m, seen) {
  const body = JSON.parse(new TextDecoder().decode(m.data));
  assert.equal(m.channelId, (body.i % 3) + 1);
  assert.equal(m.logTime, BigInt(body.i) * 1000000n);
  assert.equal(m.sequence, body.i);
  assert.ok(!seen.has(body.i), `message ${body.i} twice`);
  seen.add(body.i);
}

try {
  for (const mode of ['zstd', 'none', 'unchunked']) {
    const file = path.join(work, `${mode}.mcap`);
    execFileSync(sample, [file, mode, String(N)]);
    const bytes = new Uint8Array(readFileSync(file));

    // As a stream, every CRC checked.
    const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
    stream.append(bytes);
    const types = new Map();
    const seen = new Set();
    for (let r; (r = stream.nextRecord()); ) {
      types.set(r.type, (types.get(r.type) ?? 0) + 1);
      if (r.type === 'Message') expectMessage(r, seen);
    }
    assert.ok(stream.done(), `${mode}: the stream reader did not reach the end`);
    assert.equal(seen.size, N, `${mode}: messages read as a stream`);
    assert.equal(types.get('Footer'), 1);
    assert.equal(types.get('DataEnd'), 1);

    // Indexed: the summary, and the messages found through it.
    const readable = { size: async () => BigInt(bytes.length), read: async (o, n) => bytes.subarray(Number(o), Number(o + n)) };
    const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
    assert.equal(reader.statistics.messageCount, BigInt(N));
    assert.equal(reader.channelsById.size, 3);
    assert.equal(reader.schemasById.size, 2);
    assert.equal(reader.channelsById.get(1).metadata.get('origin'), 'aerie');
    if (mode !== 'unchunked') {
      // Messages are found through the chunk indexes: an unchunked file has none to find.
      const counts = new Map();
      const indexed = new Set();
      for await (const m of reader.readMessages({ validateCrcs: true })) {
        counts.set(m.channelId, (counts.get(m.channelId) ?? 0n) + 1n);
        expectMessage(m, indexed);
      }
      for (const [channel, count] of reader.statistics.channelMessageCounts) {
        assert.equal(counts.get(channel), count, `${mode}: channel ${channel} against the statistics`);
      }
      assert.ok(reader.chunkIndexes.length > 5, `${mode}: ${reader.chunkIndexes.length} chunks`);
      assert.equal(BigInt(reader.chunkIndexes.length), BigInt(reader.statistics.chunkCount));
      for (const ci of reader.chunkIndexes) assert.equal(ci.compression, mode === 'zstd' ? 'zstd' : '');
    }
    console.log(`${mode}: ${N} messages, ${reader.chunkIndexes.length} chunks, ${bytes.length} bytes, read both ways`);
  }
} catch (e) {
  console.error(e);
  process.exitCode = 1;
} finally {
  rmSync(work, { recursive: true, force: true });
}
