// SPDX-License-Identifier: Apache-2.0
// End-to-end tests of `illum serve`: playwright-core (tests/web/package.json) drives Debian's
// chromium, never a downloaded browser. Run by ctest as web.viewer with ILLUM_CLI set.
//   ILLUM_CLI=build/dev/illum node --test tests/web/viewer.test.mjs

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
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
let url, browser, page;
const servers = [];

// `illum serve` with these arguments on a free port; resolves to its URL.
function serve(args) {
  const child = spawn(cli, ['serve', '--port', '0', ...args], { stdio: ['ignore', 'pipe', 'inherit'] });
  servers.push(child);
  return new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/[^\s]+\//);
      if (m) resolve(m[0]);
    });
    child.on('exit', (code) => reject(new Error(`illum serve exited with ${code}`)));
  });
}

before(async () => {
  url = await serve(size);
  browser = await chromium.launch({ executablePath: '/usr/bin/chromium',
                                    args: ['--headless', '--no-sandbox', '--disable-gpu'] });
  page = await browser.newPage({ viewport: { width: 1500, height: 900 }, acceptDownloads: true });
  page.on('pageerror', (e) => { throw e; });
  await page.goto(url);
  await rendered(1);
});

after(async () => {
  await browser?.close();
  for (const s of servers) s.kill('SIGTERM');
});

const count = (p = page) => p.evaluate(() => window.illum.roundTrips.length);

// Waits for the page to have shown `n` images, the last one full (not a preview). Right after
// `goto`, window.illum may not be there yet: app.js runs once i18n.js's top-level await of its
// catalogue has resolved, which can come after the page's load event on a busy machine.
async function rendered(n, p = page) {
  await p.waitForFunction((k) => {
    const t = window.illum?.roundTrips;
    return !!t && t.length >= k && t[t.length - 1].kind === 'full';
  }, n, { timeout: 30000 });
}

// The image on screen (a canvas) as RGBA bytes, with its size.
function pixels(p = page) {
  return p.evaluate(() => {
    const c = document.getElementById('image');
    return { w: c.width, h: c.height,
             data: Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data) };
  });
}

// Opens the sections around a control (materials start folded).
async function reveal(path, p = page) {
  await p.evaluate((p) => {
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

test('a drag shows quarter-resolution previews, overtaken ones dropped, then the full image', async () => {
  const path = 'materials.n27-ks050.n';
  await reveal(path);
  const before = await count();
  // Twenty moves of a drag at once, then the slider let go.
  await page.evaluate((p) => {
    const r = document.querySelector(`[data-path="${p}"] input[type=range]`);
    for (let i = 0; i < 20; ++i) {
      r.value = String(500 + 10 * i);
      r.dispatchEvent(new Event('input', { bubbles: true }));
    }
  }, path);
  await page.waitForFunction((n) => window.illum.roundTrips.length > n, before);
  await page.evaluate((p) => {
    document.querySelector(`[data-path="${p}"] input[type=range]`)
      .dispatchEvent(new Event('change', { bubbles: true }));
  }, path);
  await rendered(before + 1);
  const trips = (await page.evaluate(() => window.illum.roundTrips)).slice(before);
  const previews = trips.filter((t) => t.kind === 'preview');
  // The 480×270 image's previews are 240×135; the moves in between were never sent (at most
  // the one in flight and the latest).
  assert.ok(previews.length >= 1 && previews.length <= 2, `${previews.length} previews`);
  for (const t of previews) assert.deepEqual([t.width, t.height], [240, 135]);
  assert.deepEqual([trips.at(-1).width, trips.at(-1).height], [480, 270]);
  const { w, h } = await pixels();
  assert.deepEqual([w, h], [480, 270]);
  // The full image is that of the last value.
  const value = await page.evaluate(() => window.illum.edits.get('materials.n27-ks050.n'));
  assert.ok(value > 100, `n = ${value}`);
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

// An animated scene, looping: a light crossing above a sphere, and the sphere's kd keyed too.
const MOVING_LIGHT = `animation: {duration: 4, fps: 8, loop: true}
camera: {eye: [0, 0, 8], look_at: [0, 0, 0]}
lights: [{position: {keys: [[0, [-6, 4, 2]], [4, [6, 4, 2]]], interpolation: linear}}]
materials: {m: {kd: {keys: [[0, 0.3], [4, 0.7]]}, ks: 0.5, n: 30}}
objects: [{type: sphere, center: [0, 0, 0], radius: 1.5, material: m}]
output: {width: 160, height: 90}
`;

test('an animated scene has a timeline: scrub, play and pause, explain and edits at its time', async () => {
  const file = join(work, 'moving-light.yaml');
  writeFileSync(file, MOVING_LIGHT);
  const anim = await browser.newPage({ viewport: { width: 1500, height: 900 }, acceptDownloads: true });
  anim.on('pageerror', (e) => { throw e; });
  // How many renders the page has in flight at once.
  await anim.addInitScript(() => {
    const fetch0 = window.fetch;
    window.renders = { now: 0, max: 0 };
    window.fetch = async (...args) => {
      const mine = String(args[0]).includes('api/render');
      if (mine) window.renders.max = Math.max(window.renders.max, ++window.renders.now);
      try { return await fetch0(...args); } finally { if (mine) --window.renders.now; }
    };
  });
  try {
    await anim.goto(await serve([file]));
    await rendered(1, anim);
    // The timeline: over [0, duration], at 0, the scene's frame count and rate.
    await anim.locator('#timeline').waitFor({ state: 'visible' });
    const scene = await anim.evaluate(() => window.illum.scene.animation);
    assert.deepEqual(scene, { duration: 4, fps: 8, loop: true, frame_count: 32,
                              paths: ['lights.0.position', 'materials.m.kd'] });
    assert.equal(await anim.locator('#scrub').getAttribute('max'), '4');
    assert.match(await anim.locator('#time-readout').textContent(),
                 /^0\.000 s of 4 s · frame 0 of 32 .*scene 8 fps/);
    // The keyed values' controls say so.
    assert.ok(await anim.locator('[data-path="lights.0.position"].keyed').count() > 0);

    // Scrubbing to 1.5 s (frame 12) shows that frame.
    const first = await pixels(anim);
    let before = await count(anim);
    await anim.locator('#scrub').fill('1.5');
    await anim.locator('#scrub').dispatchEvent('change');
    await rendered(before + 1, anim);
    const later = await pixels(anim);
    assert.notDeepEqual(later.data, first.data, 'the image did not change with the time');
    assert.equal(await anim.evaluate(() => window.illum.shown.time), 1.5);
    assert.match(await anim.locator('#time-readout').textContent(), /^1\.500 s of 4 s · frame 12 of 32/);
    // The controls show the values at that time: x = −6 + 12·(1.5/4) = −1.5, kd = 0.3 + 0.4·0.375.
    await anim.waitForFunction(() => document.body.dataset.controlsAt === '1.5');
    await reveal('lights.0.position', anim);
    const x = anim.locator('[data-path="lights.0.position"] input[type=number]').first();
    assert.equal(Number(await x.inputValue()), -1.5);
    const kd = anim.locator('[data-path="materials.m.kd"] input[type=number]');
    assert.equal(Number(await kd.inputValue()), 0.45);

    // A clicked pixel is explained at the current time: what /api/explain says at 1.5 s,
    // not what it says at 0 s.
    const box = await anim.locator('#image').boundingBox();
    await anim.mouse.click(box.x + box.width * 0.55, box.y + box.height * 0.4);
    await anim.waitForFunction(() => document.body.dataset.explained);
    const [px, py] = (await anim.evaluate(() => document.body.dataset.explained)).split(',').map(Number);
    const explained = await anim.locator('#explain').textContent();
    const at = (time) => anim.evaluate(async (b) => (await (await fetch('api/explain', {
      method: 'POST', body: JSON.stringify(b) })).json()).text, { overrides: [], x: px, y: py, time });
    assert.equal(explained, await at(1.5));
    assert.notEqual(explained, await at(0));

    // An edit applies at the current time: the frame at 1.5 s with the edit.
    before = await count(anim);
    await kd.fill('0.2');
    await kd.blur();
    await rendered(before + 1, anim);
    assert.equal(await anim.evaluate(() => window.illum.shown.time), 1.5);
    assert.notDeepEqual((await pixels(anim)).data, later.data);

    // Play: frames follow one another, one request at a time, and the time moves on; pause
    // stops it where it is and shows that frame in full.
    await anim.evaluate(() => { window.renders.max = 0; });
    before = await count(anim);
    await anim.click('#play');
    assert.equal(await anim.evaluate(() => window.illum.playing), true);
    assert.equal(await anim.locator('#play').getAttribute('aria-pressed'), 'true');
    await anim.waitForFunction((n) => window.illum.roundTrips.slice(n)
      .filter((t) => t.kind === 'frame').length >= 3, before, { timeout: 20000 });
    assert.equal(await anim.evaluate(() => window.renders.max), 1, 'frames queued up');
    const times = await anim.evaluate(() => window.illum.time);
    assert.notEqual(times, 1.5, 'the time did not move while playing');
    before = await count(anim);
    await anim.click('#play');
    assert.equal(await anim.evaluate(() => window.illum.playing), false);
    assert.equal(await anim.locator('#play').getAttribute('aria-pressed'), 'false');
    const stopped = await anim.evaluate(() => window.illum.time);
    await rendered(before + 1, anim);
    await anim.waitForTimeout(300);
    assert.equal(await anim.evaluate(() => window.illum.time), stopped, 'the time moved while paused');
    assert.equal(await anim.evaluate(() => window.illum.shown.time), stopped);

    // The downloaded scene keeps the keys, and the edited kd is the constant that was set.
    const [download] = await Promise.all([anim.waitForEvent('download'), anim.click('#download-yaml')]);
    const saved = join(work, 'animated.yaml');
    await download.saveAs(saved);
    const text = readFileSync(saved, 'utf8');
    assert.match(text, /keys/);
    assert.match(text, /kd: 0\.2/);
  } finally {
    await anim.close();
  }
});
