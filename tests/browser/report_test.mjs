// aerie report's page in a real browser: Debian's chromium, headless,
// driven by playwright-core (docs/campaigns.md, "The report").
//
//   node tests/browser/report_test.mjs AERIE_BINARY SOURCE_DIR OUT_DIR
//
// It flies a small campaign (two winds, two seeds, one landing each) and one
// run of two flights, writes the report of each, and opens them from
// file://. Each must render with no console error or uncaught exception and
// no network request at all; every chart must hold data and have drawn
// pixels; the touchdown chart must show one point per landing of the
// flights.csv beside it. Screenshots go to OUT_DIR. Exit 77 (skipped) when
// chromium or playwright-core is not installed.

import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import assert from 'node:assert/strict';
import { browserTestSetup } from './browser_test_setup.mjs';

const { aerie, sourceDir, outDir, chromium, chromiumPath } = await browserTestSetup('report_test.mjs');
const work = mkdtempSync(path.join(tmpdir(), 'aerie_report_'));
const run = (args) => execFileSync(aerie, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

// The rows of a CSV text (RFC 4180: quoted fields may hold commas and quotes).
function csv(text) {
  const rows = [];
  let row = [], field = '', quoted = false;
  for (let i = 0; i < text.length; ++i) {
    const ch = text[i];
    if (quoted) {
      if (ch === '"' && text[i + 1] === '"') { field += '"'; ++i; } else if (ch === '"') quoted = false; else field += ch;
    } else if (ch === '"') quoted = true;
    else if (ch === ',') { row.push(field); field = ''; } else if (ch === '\n') { row.push(field); rows.push(row); row = []; field = ''; } else field += ch;
  }
  return rows;
}
function landings(dir) {
  const [header, ...rows] = csv(readFileSync(path.join(dir, 'flights.csv'), 'utf8'));
  const outcome = header.indexOf('outcome');
  return rows.filter((r) => r[outcome] === 'pad' || r[outcome] === 'off_pad').length;
}

async function check(browser, dir, name) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  const errors = [], requests = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page: ${e.message}`));
  page.on('request', (r) => { if (!r.url().startsWith('file:')) requests.push(r.url()); });
  const url = 'file://' + path.join(dir, 'report.html');
  await page.goto(url);
  await page.waitForFunction(() => window.aerieReport !== undefined, null, { timeout: 30000 });
  const charts = await page.evaluate(() => {
    const out = [];
    for (const canvas of document.querySelectorAll('canvas')) {
      const chart = Chart.getChart(canvas);
      const points = chart ? chart.data.datasets.reduce((n, d) => n + d.data.filter((v) => v !== null).length, 0) : 0;
      const ctx = canvas.getContext('2d');
      const pixels = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
      let drawn = 0;
      for (let i = 3; i < pixels.length; i += 4) if (pixels[i] !== 0) ++drawn;
      out.push({ id: canvas.id, chart: !!chart, points, drawn });
    }
    const td = Chart.getChart(document.getElementById('touchdowns-canvas'));
    const shown = td.data.datasets.filter((d) => d.aerieTouchdowns).reduce((n, d) => n + d.data.length, 0);
    return { charts: out, shown, counted: window.aerieReport.touchdownPoints };
  });
  await page.screenshot({ path: path.join(outDir, `report-${name}.png`), fullPage: true });
  assert.deepEqual(errors, [], `${name}: errors in the page`);
  assert.deepEqual(requests, [], `${name}: the page asked the network`);
  assert.ok(charts.charts.length >= 8, `${name}: ${charts.charts.length} charts, expected 8 or more`);
  for (const c of charts.charts) {
    assert.ok(c.chart, `${name}: ${c.id} has no chart`);
    assert.ok(c.points > 0, `${name}: ${c.id} shows no data`);
    assert.ok(c.drawn > 1000, `${name}: ${c.id} has ${c.drawn} drawn pixels`);
  }
  const expected = landings(dir);
  assert.ok(expected > 0, `${name}: no landing in flights.csv`);
  assert.equal(charts.shown, expected, `${name}: touchdown points against the landings of flights.csv`);
  assert.equal(charts.counted, expected);
  await page.close();
  console.log(`${name}: ${charts.charts.length} charts drawn, ${expected} touchdowns, no error, no request`);
}

let browser;
try {
  const campaign = path.join(work, 'small.yaml');
  writeFileSync(campaign, `name: small\nscenario: ${path.join(sourceDir, 'config/scenarios/landings-30kmh.yaml')}\n` +
                          'seeds: 1:2\nflights: 1\nduration: 2h\nsweep: {wind.mean_kmh: [0, 20]}\n');
  const campaignDir = path.join(work, 'campaign'), runDir = path.join(work, 'run');
  run(['campaign', campaign, '--out', campaignDir]);
  run(['sim', path.join(sourceDir, 'config/scenarios/landings-30kmh.yaml'), '--flights', '2', '--out', runDir]);
  run(['report', campaignDir]);
  run(['report', runDir]);
  browser = await chromium.launch({ executablePath: chromiumPath, args: ['--no-sandbox'] });
  await check(browser, campaignDir, 'campaign');
  await check(browser, runDir, 'run');
} catch (e) {
  console.error(e.stderr ? `${e.message}\n${e.stderr}` : e);
  process.exitCode = 1;
} finally {
  if (browser) await browser.close();
  rmSync(work, { recursive: true, force: true });
}
