// SPDX-License-Identifier: Apache-2.0
// The viewer's page in European Portuguese: from ?lang=, from the server's --lang, from the
// browser's language, and from the page's own selector; every fixed text and control label
// through the catalogue (po/pt.po), and the explanation of a clicked pixel the same as
// `illum explain --lang pt`. Run by ctest as web.i18n with ILLUM_CLI set.
//   ILLUM_CLI=build/release/illum node --test tests/web/i18n.test.mjs

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
let chromium;
try {
  ({ chromium } = require('playwright-core'));
} catch {
  throw new Error('playwright-core is missing: run `npm ci --prefix tests/web` (scripts/setup.sh test does)');
}

const cli = process.env.ILLUM_CLI || 'build/release/illum';
const size = ['--set', 'output.width=480', '--set', 'output.height=270'];
let browser;
const servers = [];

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
  browser = await chromium.launch({ executablePath: '/usr/bin/chromium',
                                    args: ['--headless', '--no-sandbox', '--disable-gpu'] });
});

after(async () => {
  await browser?.close();
  for (const s of servers) s.kill('SIGTERM');
});

// A page of a server of its own (a server's render channel follows one page's requests) with
// `flags`, at `query`, in a browser whose language is `locale`, once it has shown its image.
async function open(flags = [], query = '', locale = 'en-US') {
  const address = (await serve([...size, ...flags])) + query;
  const context = await browser.newContext({ locale, viewport: { width: 1500, height: 900 } });
  const page = await context.newPage();
  page.on('pageerror', (e) => { throw e; });
  await page.goto(address);
  await page.waitForFunction(() => {
    const t = window.illum?.roundTrips;
    return t && t.length >= 1 && t[t.length - 1].kind === 'full';
  }, null, { timeout: 30000 });
  return page;
}

const language = (page) => page.evaluate(() => document.body.dataset.lang);
const summaries = (page) =>
  page.locator('#controls details > summary').evaluateAll((s) => s.map((e) => e.textContent));

async function clickPixel(page, x, y) {
  const box = await page.locator('#image').boundingBox();
  await page.evaluate(() => { delete document.body.dataset.explained; });
  await page.mouse.click(box.x + ((x + 0.5) / 480) * box.width, box.y + ((y + 0.5) / 270) * box.height);
  await page.waitForFunction((p) => document.body.dataset.explained === p, `${x},${y}`);
  return (await page.locator('#explain').textContent()).trim();
}

const explain = (lang, x, y) =>
  execFileSync(cli, ['explain', '--pixel', `${x},${y}`, ...size, '--lang', lang],
               { encoding: 'utf8' }).trim();

test('?lang=pt: the fixed texts, the controls and a clicked pixel in Portuguese', async () => {
  const page = await open([], '?lang=pt');
  assert.equal(await language(page), 'pt');
  assert.equal(await page.evaluate(() => document.documentElement.lang), 'pt-PT');
  assert.equal(await page.locator('#reset-camera').textContent(), 'Repor a vista');
  assert.equal(await page.locator('#reset-camera').getAttribute('title'), 'Voltar à câmara da cena');
  assert.equal(await page.locator('#download-png').textContent(), 'Descarregar PNG');
  assert.match(await page.locator('.hint').textContent(), /^Arrastar: orbitar/);
  assert.equal(await page.title(), 'illum — visualizador de modelos de iluminação locais');
  assert.equal(await page.locator('#explain').textContent(),
               'Clique num píxel para ver a sua equação com os números.');
  assert.equal(await page.locator('#lang').inputValue(), 'pt');
  const titles = await summaries(page);
  for (const t of ['Imagem', 'Modelo', 'Luzes (1)', 'Materiais (15)', 'Atenuação atmosférica', 'Câmara'])
    assert.ok(titles.includes(t), `${t} not in ${titles}`);
  // Labels: words translated, the lecture's notation kept.
  const labels = await page.locator('#controls .row > label').evaluateAll((l) => l.map((e) => e.textContent));
  for (const l of ['largura', 'amostras', 'especular', 'observador', 'sombras', 'intensidade', 'Ia', 'ks', 'n', 'Od'])
    assert.ok(labels.includes(l), `${l} not in the labels`);
  for (const l of ['width', 'samples', 'viewer', 'shadows', 'intensity'])
    assert.ok(!labels.includes(l), `${l} left in English`);
  // The views' names are words too; their values stay the AOVs' names.
  assert.equal(await page.locator('#view option[value="image"]').textContent(), 'imagem');
  assert.equal(await page.locator('#view option[value="specular"]').textContent(), 'especular');
  assert.match(await page.locator('#status').textContent(), /amostras por píxel: cálculo \d/);
  const text = await clickPixel(page, 301, 230);
  assert.equal(text, explain('pt', 301, 230));
  assert.match(text, /^píxel \(301, 230\) de 480x270/);
  assert.match(await page.locator('#pixel').textContent(), /^\(301, 230\) de 480×270$/);
  await page.context().close();
});

test('the selector switches the page between the languages, edits and open sections kept', async () => {
  const page = await open();
  assert.equal(await language(page), 'en');  // the browser's, en-US
  assert.equal(await page.locator('#reset-camera').textContent(), 'Reset view');
  // An edit not rendered yet (the explanations are of the last image rendered, without it).
  await page.evaluate(() => { window.illum.edits.set('materials.n27-ks050.ks', 0.9); });
  const english = await clickPixel(page, 301, 230);
  assert.equal(english, explain('en', 301, 230));
  const openBefore = await page.locator('#controls details').evaluateAll((d) => d.map((e) => e.open));
  await page.selectOption('#lang', 'pt');
  await page.waitForFunction(() => document.body.dataset.lang === 'pt' &&
                                   document.getElementById('explain').textContent.startsWith('píxel'));
  assert.equal(await page.locator('#explain').textContent(), explain('pt', 301, 230) + '\n');
  assert.equal(await page.locator('#download-yaml').textContent(), 'Descarregar a cena (YAML)');
  assert.ok((await summaries(page)).includes('Modelo'));
  assert.deepEqual(await page.locator('#controls details').evaluateAll((d) => d.map((e) => e.open)),
                   openBefore);
  assert.equal(new URL(page.url()).searchParams.get('lang'), 'pt');
  // The control shows the edited value, as it did before.
  const ks = await page.evaluate(() => window.illum.now.materials.find((m) => m.name === 'n27-ks050').ks);
  assert.deepEqual(ks, [0.9, 0.9, 0.9]);
  await page.selectOption('#lang', 'en');
  await page.waitForFunction(() => document.body.dataset.lang === 'en' &&
                                   document.getElementById('explain').textContent.startsWith('pixel'));
  assert.equal(await page.locator('#reset-camera').textContent(), 'Reset view');
  assert.ok((await summaries(page)).includes('Model'));
  await page.context().close();
});

test("the browser's language, then the server's --lang, then ?lang=", async () => {
  const byBrowser = await open([], '', 'pt-PT');
  assert.equal(await language(byBrowser), 'pt');
  assert.equal(await byBrowser.locator('[data-i18n="View"]').textContent(), 'Vista');
  await byBrowser.context().close();
  const byServer = await open(['--lang', 'pt'], '', 'en-GB');
  assert.equal(await language(byServer), 'pt');
  assert.equal(await byServer.evaluate(() => window.illum.scene.language), 'pt');
  await byServer.context().close();
  const byAddress = await open(['--lang', 'pt'], '?lang=en', 'pt-PT');
  assert.equal(await language(byAddress), 'en');
  assert.equal(await byAddress.locator('[data-i18n="View"]').textContent(), 'View');
  await byAddress.context().close();
});
