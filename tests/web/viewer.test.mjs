// SPDX-License-Identifier: Apache-2.0
// End-to-end tests of `illum serve`: playwright-core (tests/web/package.json) drives Debian's
// chromium, never a downloaded browser. Run by ctest as web.viewer with ILLUM_CLI set.
//   ILLUM_CLI=build/dev/illum node --test tests/web/viewer.test.mjs

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
let chromium;
try {
  ({ chromium } = require('playwright-core'));
} catch {
  throw new Error('playwright-core is missing: run `npm ci --prefix tests/web` (scripts/setup.sh test does)');
}

const cli = process.env.ILLUM_CLI || 'build/dev/illum';
const size = ['--set', 'output.width=480', '--set', 'output.height=270'];
const work = mkdtempSync(join(tmpdir(), 'illum-web-'));
let server, url, browser, page;

before(async () => {
  server = spawn(cli, ['serve', '--port', '0', ...size], { stdio: ['ignore', 'pipe', 'inherit'] });
  url = await new Promise((resolve, reject) => {
    let out = '';
    server.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/[^\s]+\//);
      if (m) resolve(m[0]);
    });
    server.on('exit', (code) => reject(new Error(`illum serve exited with ${code}`)));
  });
  browser = await chromium.launch({ executablePath: '/usr/bin/chromium',
                                    args: ['--headless', '--no-sandbox', '--disable-gpu'] });
  page = await browser.newPage({ viewport: { width: 1500, height: 900 }, acceptDownloads: true });
  page.on('pageerror', (e) => { throw e; });
  await page.goto(url);
  await rendered(1);
});

after(async () => {
  await browser?.close();
  server?.kill('SIGTERM');
});

const count = () => page.evaluate(() => window.illum.roundTrips.length);

// Waits for the page to have shown `n` images, the last one full (not a preview).
async function rendered(n) {
  await page.waitForFunction((k) => {
    const t = window.illum.roundTrips;
    return t.length >= k && t[t.length - 1].kind === 'full';
  }, n, { timeout: 30000 });
}

// The image on screen (a canvas) as RGBA bytes, with its size.
function pixels() {
  return page.evaluate(() => {
    const c = document.getElementById('image');
    return { w: c.width, h: c.height,
             data: Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data) };
  });
}

// Opens the sections around a control (materials start folded).
async function reveal(path) {
  await page.evaluate((p) => {
    for (let d = document.querySelector(`[data-path="${p}"]`)?.closest('details'); d;
         d = d.parentElement.closest('details')) d.open = true;
  }, path);
}

async function slide(path, value) {
  await reveal(path);
  const range = page.locator(`[data-path="${path}"] input[type=range]`).first();
  const before = await count();
  await range.fill(String(value));
  await range.dispatchEvent('change');
  await rendered(before + 1);
}

async function clickPixel(x, y) {
  const box = await page.locator('#image').boundingBox();
  await page.mouse.click(box.x + ((x + 0.5) / 480) * box.width, box.y + ((y + 0.5) / 270) * box.height);
  await page.waitForFunction((p) => document.body.dataset.explained === p, `${x},${y}`);
  return page.locator('#explain').textContent();
}

test('the page shows the sphere grid', async () => {
  const { w, h, data } = await pixels();
  assert.equal(w, 480);
  assert.equal(h, 270);
  let lit = 0;
  for (let i = 0; i < data.length; i += 4) if (data[i] > 20) ++lit;
  assert.ok(lit > 0.15 * w * h, `only ${lit} lit pixels`);
  assert.equal(await page.locator('[data-material]').count(), 15);
});

test('the n slider of one material changes that sphere and nothing else', async () => {
  const a = await pixels();
  // The slider is logarithmic over 1..1000: 600/1000 is n ≈ 63.
  await slide('materials.n27-ks050.n', 600);
  const b = await pixels();
  let x0 = Infinity, y0 = Infinity, x1 = -1, y1 = -1, changed = 0;
  for (let y = 0; y < a.h; ++y)
    for (let x = 0; x < a.w; ++x) {
      const i = 4 * (y * a.w + x);
      if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2]) {
        ++changed;
        x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
      }
    }
  assert.ok(changed > 10, 'the highlight did not change');
  // One cell of the 5 × 3 grid at most, and the sphere there has that material.
  assert.ok(x1 - x0 < a.w / 5 && y1 - y0 < a.h / 3, `changed box ${x0},${y0}–${x1},${y1}`);
  const text = await clickPixel(Math.round((x0 + x1) / 2), Math.round((y0 + y1) / 2));
  assert.match(text, /material 'n27-ks050'/);
});

test('a clicked pixel shows the numbers illum explain prints', async () => {
  const edits = await page.evaluate(() => [...window.illum.good.entries()]);
  const text = await clickPixel(301, 230);
  const args = ['explain', '--pixel', '301,230', ...size];
  for (const [path, value] of edits) args.push('--set', `${path}=${JSON.stringify(value)}`);
  const expected = execFileSync(cli, args, { encoding: 'utf8' });
  assert.equal(text.trim(), expected.trim());
  // The row plot has the row's intensities.
  const profile = await page.evaluate(() => window.illum.rowProfile);
  assert.equal(profile.length, 480);
});

test('a bad value shows its error beside the control and the page keeps working', async () => {
  const before = await pixels();
  await reveal('materials.n3-ks010.kd');
  const box = page.locator('[data-path="materials.n3-ks010.kd"] input[type=number]');
  await box.fill('-1');
  await box.blur();  // commits the value: a change event
  const error = page.locator('[data-path="materials.n3-ks010.kd"] .error');
  await error.waitFor({ timeout: 10000 });
  assert.match(await error.textContent(), /kd must be >= 0/);
  assert.deepEqual((await pixels()).data, before.data, 'the last good image stays');
  await slide('materials.n3-ks010.ks', 800);
  assert.notDeepEqual((await pixels()).data, before.data);
  assert.equal(await page.evaluate(() => window.illum.good.has('materials.n3-ks010.kd')), false);
});

test('the views show the AOVs', async () => {
  const image = await pixels();
  const before = await count();
  await page.selectOption('#view', 'specular');
  await rendered(before + 1);
  const specular = await pixels();
  assert.notDeepEqual(specular.data, image.data);
  await page.selectOption('#view', 'image');
  await rendered(before + 2);
});

test('the downloaded scene renders to the downloaded image with illum render', async () => {
  await slide('lights.0.position', 300);  // the x slider (the first of the three)
  const [pngDownload] = await Promise.all([page.waitForEvent('download'), page.click('#download-png')]);
  const png = join(work, 'page.png');
  await pngDownload.saveAs(png);
  const [yamlDownload] = await Promise.all([page.waitForEvent('download'), page.click('#download-yaml')]);
  const yaml = join(work, 'scene.yaml');
  await yamlDownload.saveAs(yaml);
  assert.match(readFileSync(yaml, 'utf8'), /lights:/);
  const out = join(work, 'cli.png');
  execFileSync(cli, ['render', yaml, '-q', '-o', out]);
  assert.ok(readFileSync(out).equals(readFileSync(png)), 'the PNGs differ');
});

test('orbiting moves the camera and keeps the highlight edits', async () => {
  const a = await pixels();
  const box = await page.locator('#image').boundingBox();
  const before = await count();
  await page.mouse.move(box.x + 200, box.y + 100);
  await page.mouse.down();
  await page.mouse.move(box.x + 260, box.y + 120, { steps: 5 });
  await page.mouse.up();
  await rendered(before + 1);
  assert.notDeepEqual((await pixels()).data, a.data);
  const eye = await page.evaluate(() => window.illum.good.get('camera.eye'));
  assert.equal(eye.length, 3);
  assert.ok(await page.evaluate(() => window.illum.good.has('materials.n27-ks050.n')));
});

test('the choices are the lists /api/scene sends', async () => {
  const options = await page.evaluate(() => window.illum.scene.options);
  const values = (selector) =>
    page.locator(selector).evaluate((s) => [...s.options].map((o) => o.value));
  assert.deepEqual(options.shading, ['flat', 'gouraud', 'phong']);
  assert.deepEqual(await values('#view'), ['image', ...options.aovs]);
  assert.deepEqual(await values('[data-path="model.specular"] select'), options.specular);
  assert.deepEqual(await values('[data-path="model.shading"] select'), options.shading);
  assert.deepEqual(await values('[data-path="lights.0.attenuation"] select'), options.attenuation);
});

test('the row plot decodes sRGB pixels with the table /api/scene sends', async () => {
  // The grid is linear; an sRGB image, through an edit (the page sends its edits whole).
  await page.evaluate(() => window.illum.edits.set('output.encoding', 'srgb'));
  await slide('model.max_depth', 500);
  await clickPixel(301, 230);
  const profile = await page.evaluate(() => window.illum.rowProfile);
  const table = await page.evaluate(() => window.illum.scene.srgb_to_linear);
  const { w, data } = await pixels();
  assert.equal(profile.length, w);
  for (let x = 0; x < w; ++x) {
    const i = 4 * (230 * w + x);
    const expected = 0.2126 * table[data[i]] + 0.7152 * table[data[i + 1]] +
                     0.0722 * table[data[i + 2]];
    assert.ok(Math.abs(profile[x] - expected) < 1e-12, `x = ${x}: ${profile[x]} vs ${expected}`);
  }
});
