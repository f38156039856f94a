// The operator's console in a real browser: Debian's chromium, headless,
// driven by playwright-core, against a real `aerie station serve` process
// fed by a real `aerie sim` vehicle (docs/station.md).
//
//   node tests/browser/console_test.mjs AERIE_BINARY SOURCE_DIR OUT_DIR
//
// It signs in with the operator's token, starts the campaign, checks that
// the page shows the vehicle's live state, its flights, its battery and its
// touchdowns, uploads a mission through the page and waits for a flight that
// flies it, ends the campaign with the page's button, and checks that the
// vehicle ends charged on the pad. Screenshots (laptop and phone) go to
// OUT_DIR; any console error or uncaught exception in the page fails the
// test. Exit 77 (skipped) when chromium or playwright-core is not installed.

import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import assert from 'node:assert/strict';
import { browserTestSetup } from './browser_test_setup.mjs';

const { aerie, sourceDir, outDir, chromium, chromiumPath } = await browserTestSetup('console_test.mjs');
const work = mkdtempSync(path.join(tmpdir(), 'aerie_console_'));
const data = path.join(work, 'station');
const children = [];

// A child process whose output is kept; `line` resolves with the first
// stdout line matching `re`.
function run(args, name) {
  const child = spawn(aerie, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  children.push(child);
  child.out = '';
  child.err = '';
  child.stdout.on('data', (d) => (child.out += d));
  child.stderr.on('data', (d) => (child.err += d));
  child.done = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  child.line = (re) =>
    new Promise((resolve, reject) => {
      const look = () => {
        const m = child.out.match(re);
        if (m) resolve(m);
      };
      child.stdout.on('data', look);
      child.on('exit', () => reject(new Error(`${name} exited before printing ${re}: ${child.err}`)));
      look();
    });
  return child;
}

const errors = [];
const t0 = Date.now();
const step = (what) => console.log(`${((Date.now() - t0) / 1000).toFixed(1)} s: ${what}`);
let browser;
try {
  const station = run(['station', 'serve', '--data', data, '--listen', '127.0.0.1:0'], 'station serve');
  const url = (await station.line(/at (http:\/\/127\.0\.0\.1:\d+)/))[1];
  const operatorToken = readFileSync(path.join(data, 'tokens', 'operator.token'), 'utf8').trim();

  browser = await chromium.launch({ executablePath: chromiumPath, args: ['--no-sandbox'] });
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`page: ${e.message}`));
  page.on('dialog', (d) => d.accept());  // the end button asks to confirm
  page.setDefaultTimeout(60000);

  // Signed in by the link's fragment; the station waits for the start.
  await page.goto(`${url}/#token=${operatorToken}`);
  await page.waitForSelector('#console:not([hidden])');
  await page.waitForFunction(() => document.getElementById('campaign').textContent === 'campaign: waiting');
  assert.equal(new URL(page.url()).hash, '', 'the token left the address bar');
  await page.click('button[data-command="start"]');
  await page.waitForFunction(() => document.getElementById('campaign').textContent === 'campaign: running');

  // The vehicle: the default scenario (the paper's one-minute outdoor
  // mission), for at most 12 h, ended by the operator long before.
  const run_dir = path.join(work, 'run');
  const sim = run(
    ['sim', '--duration', '12h', '--out', run_dir, '--station', url, '--station-token',
      path.join(data, 'tokens', 'vehicle.token')],
    'sim');

  step('vehicle started');
  // The live state, the flights, the charts and the catalogue.
  await page.waitForFunction(() => /%$/.test(document.getElementById('v-soc').textContent));
  await page.waitForFunction(() => document.querySelectorAll('#flights tbody tr').length >= 2);
  const firstMission = await page.textContent('#flights tbody tr:last-child td:last-child');
  assert.equal(firstMission, 'outdoor-minute', 'the first flights fly the mission the vehicle started with');
  await page.waitForFunction(() => {
    const img = document.querySelector('#thumbnails img');
    return img && img.complete && img.naturalWidth > 0;
  });
  await page.waitForFunction(() =>
    Chart.getChart('pad-chart').data.datasets[1].data.length >= 2 &&
    Chart.getChart('soc-chart').data.datasets[0].data.length >= 2);

  step('live state, flights, charts and thumbnails shown');
  // A mission uploaded through the page is flown after the next landing.
  await page.setInputFiles('#mission-file', path.join(sourceDir, 'config/missions/survey-2min.yaml'));
  await page.click('#mission-form button[type="submit"]');
  await page.waitForFunction(() => /is version 1/.test(document.getElementById('mission-result').textContent));
  await page.waitForFunction(() =>
    Array.from(document.querySelectorAll('#flights tbody td:last-child')).some((td) => td.textContent === 'survey-2min v1'));
  await page.waitForFunction(() => /survey-2min \(version 1\)/.test(document.getElementById('v-mission').textContent));
  step('the uploaded mission flown');
  await page.waitForFunction(() => document.querySelectorAll('#thumbnails img').length >= 4);
  await page.screenshot({ path: path.join(outDir, 'console.png'), fullPage: true });

  // The end button ends the campaign; the vehicle lands, charges and stays.
  await page.click('button[data-command="end"]');
  await page.waitForFunction(() => document.getElementById('campaign').textContent === 'campaign: ended');
  assert.ok(await page.isDisabled('button[data-command="start"]'));
  const ended = await Promise.race([
    sim.done,
    new Promise((r) => setTimeout(() => r({ code: 'timeout' }), 180000).unref()),
  ]);
  assert.equal(ended.code, 0, `sim: ${sim.err}`);
  step('the vehicle done');
  const summary = JSON.parse(readFileSync(path.join(run_dir, 'summary.json'), 'utf8'));
  assert.equal(summary.final_state, 'done');
  assert.equal(summary.on_pad, true);
  assert.ok(summary.final_soc >= 0.98, `final charge ${summary.final_soc}`);
  assert.equal(summary.data_lost, 0);
  const flights = readFileSync(path.join(run_dir, 'flights.csv'), 'utf8').trim().split('\n').slice(1);
  assert.ok(flights.some((f) => f.endsWith(',survey-2min,1')), 'flights.csv shows the uploaded mission');
  await page.waitForFunction(
    (n) => document.querySelectorAll('#flights tbody tr').length === n, flights.length);
  // The page shows where the vehicle was left.
  await page.waitForFunction(() => document.getElementById('v-state').textContent === 'done');
  await page.waitForFunction(() => parseInt(document.getElementById('v-soc').textContent, 10) >= 98);

  // Readable on a phone: one column, nothing wider than the screen.
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(300);
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 0, `the page is ${overflow} px wider than a phone's screen`);
  await page.screenshot({ path: path.join(outDir, 'console-phone.png'), fullPage: true });

  assert.deepEqual(errors, [], 'no console errors');
  console.log(`console test passed; screenshots in ${outDir}`);
} catch (e) {
  console.error(e.stack || String(e));
  if (errors.length) console.error('page errors:\n' + errors.join('\n'));
  for (const c of children) if (c.err) console.error(c.err.slice(-2000));
  process.exitCode = 1;
} finally {
  if (browser) await browser.close();
  step('browser closed');
  for (const c of children) if (c.exitCode === null && c.signalCode === null) c.kill('SIGTERM');
  await Promise.all(children.map((c) => c.done));
  step('processes stopped');
  rmSync(work, { recursive: true, force: true });
}
