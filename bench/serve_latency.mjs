// SPDX-License-Identifier: Apache-2.0
// The viewer's round trip for a slider move (issues #7, #17): `illum serve` on the sphere grid
// at 960×540, 1 sample; the page's own clock from the request sent to the image decoded, over
// MOVES slider moves of one material's n, each waiting for its image: the previews a drag
// shows (a quarter of the pixels, 480×270). The first 10 moves, the start of the page's first
// drag (the server's first frames of that size, chromium's first decodes and draws; a later
// drag starts as fast as the rest goes), are timed and reported apart, not among the MOVES. Prints the median, the 90th percentile and,
// measured in the same run, the server's time for those requests (scene, render and
// encoding, from its response headers): the round trip as a ratio of it. Then the full image
// (960×540) when the slider is let go, over 20 moves.
//   node bench/serve_latency.mjs build/release/illum [MOVES] [--fill]
// playwright-core comes from tests/web (npm ci --prefix tests/web); the browser is Debian's.
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';

const require = createRequire(new URL('../tests/web/package.json', import.meta.url));
const { chromium } = require('playwright-core');
const cli = process.argv[2] || 'build/release/illum';
const moves = Number(process.argv.slice(3).find((a) => /^\d+$/.test(a)) || 100);
const warmup = 10;

const server = spawn(cli, ['serve', '--port', '0', '--set', 'output.width=960',
                           '--set', 'output.height=540', '--set', 'output.samples=1'],
                     { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve) => {
  let out = '';
  server.stdout.on('data', (d) => {
    out += d;
    const m = out.match(/http:\/\/[^\s]+\//);
    if (m) resolve(m[0]);
  });
});
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium',
                                        args: ['--headless', '--no-sandbox', '--disable-gpu'] });
const page = await browser.newPage({ viewport: { width: 1600, height: 900 } });
await page.goto(url);
// (window.illum comes once i18n.js's top-level await has resolved, maybe after `load`.)
await page.waitForFunction(() => window.illum?.roundTrips.length >= 1);
await page.evaluate(() => { for (const d of document.querySelectorAll('details')) d.open = true; });
const range = page.locator('[data-path="materials.n27-ks050.n"] input[type=range]');
// Each move waits for its frame through the page's own event: no polling that would take CPU
// from the page and the server. `input` events as a drag of the slider sends them (the
// default), or Playwright's fill() on the slider (--fill: its actionability checks run in the
// page too, and cost the server CPU).
const fill = process.argv.includes('--fill');
for (let i = 0; i < warmup + moves; ++i) {
  const frame = page.evaluate(() => new Promise((resolve) =>
    document.addEventListener('illum:frame', resolve, { once: true })));
  const value = String(300 + (i % 2 ? 1 : -1) * (50 + (i % 50)));
  if (fill) {
    await range.fill(value);
  } else {
    await page.evaluate((v) => {
      const r = document.querySelector('[data-path="materials.n27-ks050.n"] input[type=range]');
      r.value = v;
      r.dispatchEvent(new Event('input', { bubbles: true }));
    }, value);
  }
  await frame;
}
// Let go: the full image the `change` event asks for.
const fulls = 20;
for (let i = 0; i < fulls; ++i) {
  const frame = page.evaluate(() => new Promise((resolve) => {
    const seen = (e) => {
      if (e.detail !== 'full') return;
      document.removeEventListener('illum:frame', seen);
      resolve();
    };
    document.addEventListener('illum:frame', seen);
  }));
  await page.evaluate((v) => {
    const r = document.querySelector('[data-path="materials.n27-ks050.n"] input[type=range]');
    r.value = v;
    r.dispatchEvent(new Event('change', { bubbles: true }));
  }, String(400 + (i % 2 ? 1 : -1) * (20 + i)));
  await frame;
}
const all = await page.evaluate(() => window.illum.roundTrips.slice(1));
const previews = all.filter((t) => t.kind === 'preview');
const start = previews.slice(0, warmup).map((t) => t.ms);
const frames = previews.slice(warmup);
const full = all.slice(-fulls).filter((t) => t.kind === 'full').map((t) => t.ms);
const trips = frames.map((t) => t.ms);
const serverMs = frames.map((t) => t.server);
const headersMs = frames.map((t) => t.response);
await browser.close();
server.kill('SIGTERM');

const sorted = (a) => [...a].sort((x, y) => x - y);
const quantile = (a, q) => sorted(a)[Math.min(a.length - 1, Math.floor(q * a.length))];
const median = quantile(trips, 0.5);
const serverMedian = quantile(serverMs, 0.5);
const size = `${frames[0].width}x${frames[0].height}`;
console.log(`slider round trip at 960x540 (previews ${size}), 1 spp, ${trips.length} moves${fill ? ' (fill)' : ''}: median ${median.toFixed(1)} ms, ` +
            `p90 ${quantile(trips, 0.9).toFixed(1)} ms (${(1000 / median).toFixed(0)} updates/s); ` +
            `server (scene + render + pixels) median ${serverMedian.toFixed(1)} ms: the round trip is ` +
            `${(median / serverMedian).toFixed(2)}x the server's time (p90 ` +
            `${quantile(serverMs, 0.9).toFixed(1)} ms); the response's headers ` +
            `arrive after ${quantile(headersMs, 0.5).toFixed(1)} ms (median)`);
const every = previews.map((t) => t.ms);
console.log(`the drag's first ${start.length} moves (not among them): median ` +
            `${quantile(start, 0.5).toFixed(1)} ms, slowest ${Math.max(...start).toFixed(1)} ms; ` +
            `all ${every.length} moves: median ${quantile(every, 0.5).toFixed(1)} ms, p90 ` +
            `${quantile(every, 0.9).toFixed(1)} ms`);
console.log(`let go -> full image 960x540, ${full.length} moves: median ${quantile(full, 0.5).toFixed(1)} ms, ` +
            `p90 ${quantile(full, 0.9).toFixed(1)} ms`);
