// SPDX-License-Identifier: Apache-2.0
// The viewer's page: controls generated from /api/scene, every edit kept as an override
// ("path", value) and sent whole with each request (docs/serve.md). During a drag the page
// asks for a preview (a quarter of the pixels, half each side, at most 960×540, 1 sample);
// when the control is let go, the full image.
// The newest request wins: a preview in flight is let finish and the latest state sent after
// it (never a queue), anything else in flight is aborted (the server cancels it too). An
// animated scene is shown at the timeline's time (timeline.js): every request carries it.

import { pointerControls } from './camera.js';
import { initialLang, lang, setLang, t, translatePage } from './i18n.js';
import { markKeyed, relabelTimeline, timeline } from './timeline.js';
import { checkbox, choice, coefficient, colour, maxOf, row, section, slider } from './widgets.js';
import { $ } from './dom.js';
import { setEdit } from './edits.js';
import { getJson, post } from './request.js';
import { schedule } from './render.js';
import { current, fullSize, overrides, state, timeField } from './state.js';
import { setStatus } from './status.js';

window.illum = state;   // for tests and the latency benchmark

// ---- controls (the widgets are in widgets.js) ------------------------------------------

// The controls again from the scene at the current time with the edits (an animated scene's
// keyed values move): after a scrub or a pause. The open sections stay open.
export async function refreshControls() {
  if (!state.scene.animation) return;
  const time = state.time;
  const res = await post('api/scene', { overrides: overrides(), time });
  if (!res.ok || time !== state.time || state.playing) return;  // a newer time overtook it
  state.now = await res.json();
  const title = (d) => d.querySelector(':scope > summary').textContent;
  const open = new Set([...$('controls').querySelectorAll('details')].filter((d) => d.open)
    .map(title));
  buildControls(state.now);
  for (const d of $('controls').querySelectorAll('details')) d.open = open.has(title(d));
  document.body.dataset.controlsAt = String(time);
}

function buildControls(scene) {
  const root = $('controls');
  root.replaceChildren();
  const size = Math.max(scene.bounds.radius, 1e-3);
  const c = scene.bounds.center;

  const image = section(t('Image'), root, true);
  const out = scene.output;
  const sizeBox = (label, key, value) => {
    const r = row(image, label, `output.${key}`);
    const box = document.createElement('input');
    box.type = 'number';
    box.min = 1; box.max = 4096; box.value = value;
    box.className = 'wide';
    box.setAttribute('aria-label', label);
    box.addEventListener('change', () => setEdit(`output.${key}`, Number(box.value), 'full'));
    r.append(box);
  };
  sizeBox(t('width'), 'width', out.width);
  sizeBox(t('height'), 'height', out.height);
  choice(image, t('samples'), 'output.samples', String(out.samples), ['1', '4', '9', '16', '25', '64'],
         (v) => setEdit('output.samples', Number(v), 'full'));

  const model = section(t('Model'), root, true);
  // The names of every choice come from the server (the enums' tables): none is spelled here.
  const options = scene.options;
  choice(model, t('specular'), 'model.specular', scene.model.specular, options.specular);
  choice(model, t('viewer'), 'model.viewer', scene.model.viewer, options.viewer);
  choice(model, t('shading'), 'model.shading', scene.model.shading, options.shading);
  const terms = {};
  const sendTerms = () =>
    setEdit('model.terms', ['ambient', 'diffuse', 'specular'].filter((t) => terms[t].checked), 'full');
  const termLabels = { ambient: t('ambient'), diffuse: t('diffuse'), specular: t('specular') };
  for (const term of ['ambient', 'diffuse', 'specular'])
    terms[term] = checkbox(model, termLabels[term], `model.terms`, scene.model.terms.includes(term),
                           sendTerms);
  checkbox(model, t('shadows'), 'model.shadows', scene.model.shadows);
  slider(model, t('max depth'), 'model.max_depth', scene.model.max_depth,
         { min: 0, max: 16, send: (v) => Math.round(v) });
  coefficient(model, 'Ia', 'ambient', scene.ambient, { min: 0, max: 2 });

  const lights = section(t('Lights ({0})', scene.lights.length), root, true);
  scene.lights.forEach((l, i) => {
    const box = section(t('light {0}: {1}', i, l.type), lights, i === 0);
    const vectorLabel = { position: t('position'), direction: t('direction') };
    const vector = (key, v, range) => ['x', 'y', 'z'].forEach((axis, k) => {
      slider(box, `${vectorLabel[key]} ${axis}`, `${l.path}.${key}`, v[k], {
        min: range[k][0], max: range[k][1],
        send: (x) => { const p = current(`${l.path}.${key}`, v).slice(); p[k] = x; return p; },
      });
    });
    if (l.position)
      vector('position', l.position,
             [0, 1, 2].map((k) => [Math.min(c[k] - 4 * size, l.position[k]),
                                   Math.max(c[k] + 4 * size, l.position[k])]));
    if (l.direction) vector('direction', l.direction, [[-1, 1], [-1, 1], [-1, 1]]);
    const top = maxOf(l.intensity) || 1;
    let tint = l.intensity.map((x) => x / top);
    let strength = maxOf(l.intensity);
    const sendIntensity = (kind) => setEdit(`${l.path}.intensity`,
                                            tint.map((x) => Number((x * strength).toFixed(5))), kind);
    slider(box, t('intensity'), `${l.path}.intensity`, strength, {
      min: 0, max: Math.max(2, 2 * strength),
      send: (v) => { strength = v; return tint.map((x) => Number((x * v).toFixed(5))); },
    });
    colour(box, t('colour'), `${l.path}.intensity`, tint, (rgb, kind) => { tint = rgb; sendIntensity(kind); });
    if (l.position) {  // distance attenuation: for the lights that have a position
      choice(box, 'f_att', `${l.path}.attenuation`, l.attenuation, options.attenuation);
      slider(box, 'kc (c1)', `${l.path}.kc`, l.kc, { min: 0, max: 4 });
      slider(box, 'kl (c2)', `${l.path}.kl`, l.kl, { min: 0, max: 1 });
      slider(box, 'kq (c3)', `${l.path}.kq`, l.kq, { min: 0, max: 0.5 });
    }
  });

  const materials = section(t('Materials ({0})', scene.materials.length), root, true);
  scene.materials.forEach((m, i) => {
    const box = section(m.name, materials, i === 0 || scene.materials.length <= 3);
    box.dataset.material = m.name;
    if (!m.editable) {
      const r = row(box, '', null);
      r.querySelector('label').textContent = t('its name has a dot: not editable');
      return;
    }
    coefficient(box, 'ka', `${m.path}.ka`, m.ka);
    coefficient(box, 'kd', `${m.path}.kd`, m.kd);
    coefficient(box, 'ks', `${m.path}.ks`, m.ks);
    coefficient(box, 'n', `${m.path}.n`, m.n, { min: 1, max: 1000, log: true });
    colour(box, 'Od', `${m.path}.color`, m.color);
    colour(box, 'Os', `${m.path}.specular_color`, m.specular_color);
    coefficient(box, 'kr', `${m.path}.kr`, m.kr);
    coefficient(box, 'kt', `${m.path}.kt`, m.kt);
    slider(box, 'ior (ηr)', `${m.path}.ior`, m.ior, { min: 1, max: 2.5 });
  });

  const cue = section(t('Depth cue'), root, scene.depth_cue !== null);
  const dc = scene.depth_cue ||
             { front: 0, back: Math.max(1, 4 * size), sf: 1, sb: 0, color: [0, 0, 0], radial: false };
  const cueValues = { ...dc };
  const enabled = checkbox(cue, t('on'), 'depth_cue', scene.depth_cue !== null, () => sendCue('full'));
  const sendCue = (kind) => setEdit('depth_cue', enabled.checked
    ? { front: cueValues.front, back: cueValues.back, sf: cueValues.sf, sb: cueValues.sb,
        color: cueValues.color, radial: cueValues.radial }
    : null, kind);
  const cueSlider = (key, label, max) => {
    const r = slider(cue, label, 'depth_cue', dc[key], {
      min: 0, max,
      onValue: (v, kind) => { cueValues[key] = v; if (enabled.checked) sendCue(kind); },
    });
    r.removeAttribute('data-path');
    r.dataset.paths = `depth_cue depth_cue.${key}`;
  };
  const far = Math.max(dc.back * 2, 8 * size);
  cueSlider('front', 'front', far);
  cueSlider('back', 'back', far);
  cueSlider('sf', 'sf', 1);
  cueSlider('sb', 'sb', 1);
  colour(cue, 'Idc', 'depth_cue.color', dc.color, (rgb, kind) => {
    cueValues.color = rgb;
    if (enabled.checked) sendCue(kind);
  });

  const cam = section(t('Camera'), root, false);
  if (scene.camera.type === 'perspective')
    slider(cam, t('fov y'), 'camera.fov_y', scene.camera.fov_y, { min: 5, max: 120 });
  else slider(cam, t('height'), 'camera.height', scene.camera.height, { min: 0.1, max: 10 * size });
  markKeyed(scene.animation);
}

// ---- language ------------------------------------------------------------------------------

// The views' names in the page's language (their values stay the AOVs' names).
function viewLabels() {
  const names = { image: t('image'), ambient: t('ambient'), diffuse: t('diffuse'),
                  specular: t('specular'), reflected: t('reflected'),
                  transmitted: t('transmitted'), normal: t('normal'), depth: t('depth') };
  for (const o of $('view').options) o.textContent = names[o.value] || o.value;
}

// Another language, chosen on the page: every text again in it, the controls rebuilt from the
// scene as edited (their sections open or closed as they were), the pixel explained again;
// the address keeps the choice (?lang=) for a reload.
async function relabel(l) {
  setLang(l);
  const address = new URL(location.href);
  address.searchParams.set('lang', lang());
  history.replaceState(null, '', address);
  translatePage();
  viewLabels();
  relabelTimeline();
  const res = await post('api/scene', { overrides: overrides(), ...timeField() });
  if (res.ok) state.now = await res.json();
  const open = [...$('controls').querySelectorAll('details')].map((d) => d.open);
  buildControls(state.now);
  [...$('controls').querySelectorAll('details')].forEach((d, i) => {
    if (i < open.length) d.open = open[i];
  });
  if (state.pixel) await explain(state.pixel.x, state.pixel.y, true);
  else $('explain').textContent = t('Click a pixel to see its equation with the numbers.');
  document.body.dataset.lang = lang();
}

// ---- explain and the row plot ----------------------------------------------------------------

export async function explain(x, y, fresh) {
  state.pixel = { x, y };
  const full = fullSize();
  $('pixel').textContent = t('({0}, {1}) of {2}×{3}', x, y, full.width, full.height) +
    (state.scene.animation ? t(' at {0} s', state.time.toFixed(3)) : '');
  const marker = $('marker');
  marker.hidden = false;
  marker.style.left = `${((x + 0.5) / full.width) * 100}%`;
  marker.style.top = `${((y + 0.5) / full.height) * 100}%`;
  const res = await post('api/explain', { overrides: [...state.good.entries()], x, y,
                                          width: full.width, height: full.height, lang: lang(),
                                          ...timeField() });
  const answer = await res.json();
  $('explain').textContent = res.ok ? answer.text : t('error: {0}', answer.message);
  document.body.dataset.explained = `${x},${y}`;
  if (fresh || !state.shown?.preview) plotRow(y / full.height);
}

function plotRow(v) {
  const canvas = $('image');
  const w = canvas.width, h = canvas.height;
  const row = Math.min(h - 1, Math.floor(v * h));
  const data = canvas.getContext('2d').getImageData(0, row, w, 1).data;
  // sRGB decoded by the server's table (image/srgb.h), 8-bit code -> linear.
  const table = state.scene.srgb_to_linear;
  const decode = state.shown?.srgb ? (c) => table[c] : (c) => c / 255;
  const values = [];
  for (let i = 0; i < w; ++i)
    values.push(0.2126 * decode(data[4 * i]) + 0.7152 * decode(data[4 * i + 1]) +
                0.0722 * decode(data[4 * i + 2]));
  const plot = $('row-plot');
  const ctx = plot.getContext('2d');
  const W = plot.width, H = plot.height, pad = 24;
  ctx.fillStyle = '#111'; ctx.fillRect(0, 0, W, H);
  ctx.strokeStyle = '#444'; ctx.strokeRect(pad, 6, W - pad - 6, H - pad - 6);
  ctx.fillStyle = '#9aa0aa'; ctx.font = '11px sans-serif';
  ctx.fillText('1', 8, 12); ctx.fillText('0', 8, H - pad);
  ctx.fillText(t('luminance along row {0} (linear, clamped)', state.pixel ? state.pixel.y : ''),
               pad + 4, H - 6);
  ctx.strokeStyle = '#6cb4ff'; ctx.beginPath();
  values.forEach((val, i) => {
    const px = pad + (i / Math.max(1, w - 1)) * (W - pad - 6);
    const py = H - pad - Math.min(1, val) * (H - pad - 12);
    if (i === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
  });
  ctx.stroke();
  if (state.pixel) {
    const full = fullSize();
    const px = pad + (state.pixel.x / Math.max(1, full.width - 1)) * (W - pad - 6);
    ctx.strokeStyle = '#ff0'; ctx.beginPath(); ctx.moveTo(px, 6); ctx.lineTo(px, H - pad); ctx.stroke();
  }
  state.rowProfile = values;
}

// ---- downloads -------------------------------------------------------------------------------

function save(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

async function downloadPng() {
  const body = { overrides: [...state.good.entries()], ...fullSize(), view: state.view,
                 ...timeField() };
  const res = await post('api/render', body);
  if (!res.ok) { setStatus(t('error: {0}', (await res.json()).message)); return; }
  save(await res.blob(), `${state.scene.name || 'scene'}${state.view === 'image' ? '' : '.' + state.view}.png`);
}

async function downloadYaml() {
  const res = await post('api/export', { overrides: [...state.good.entries()] });
  if (!res.ok) { setStatus(t('error: {0}', (await res.json()).message)); return; }
  save(await res.blob(), `${state.scene.name || 'scene'}-edited.yaml`);
}

// ---- start -----------------------------------------------------------------------------------

async function main() {
  state.scene = await getJson('api/scene');
  state.now = state.scene;
  setLang(initialLang(state.scene.language));
  translatePage();
  $('explain').textContent = t('Click a pixel to see its equation with the numbers.');
  $('scene-name').textContent = state.scene.name;
  const view = $('view');
  for (const a of state.scene.options.aovs) view.append(new Option(a, a));
  viewLabels();
  const chooser = $('lang');
  chooser.value = lang();
  chooser.addEventListener('change', () => relabel(chooser.value));
  view.addEventListener('change', () => { state.view = view.value; schedule('full'); });
  $('reset-camera').addEventListener('click', () => {
    state.edits.delete('camera.eye');
    state.edits.delete('camera.look_at');
    state.edits.delete('camera.height');
    schedule('full');
    refreshControls();
  });
  $('download-png').addEventListener('click', downloadPng);
  $('download-yaml').addEventListener('click', downloadYaml);
  if (state.scene.warnings.length) {
    $('warnings').hidden = false;
    $('warnings').textContent = state.scene.warnings.join('\n');
  }
  buildControls(state.scene);
  pointerControls();
  timeline();
  relabelTimeline();
  // The explained pixel again with each full image.
  document.addEventListener('illum:frame', (e) => {
    if (e.detail !== 'preview' && e.detail !== 'frame' && state.pixel)
      explain(state.pixel.x, state.pixel.y, false);
  });
  document.body.dataset.lang = lang();
  schedule('full');
}

main();
