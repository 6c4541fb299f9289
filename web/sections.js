// SPDX-License-Identifier: Apache-2.0
// The panel's sections, each from the scene as /api/scene sends it: the image, the model, the
// lights, the materials, depth cueing and the camera. Every control edits one override
// (edits.js) or a whole mapping of them; the widgets are in widgets.js.

import { setEdit } from './edits.js';
import { t } from './i18n.js';
import { current } from './state.js';
import { checkbox, choice, coefficient, colour, maxOf, row, section, slider } from './widgets.js';

// The scene's size, for the sliders' ranges: its bounding sphere's radius (not 0).
export const sizeOf = (scene) => Math.max(scene.bounds.radius, 1e-3);

export function imageSection(root, scene) {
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
}

export function modelSection(root, scene) {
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
}

// A light's controls: its position or direction, its intensity as a strength and a colour, and
// the distance attenuation of one that has a position.
function light(lights, l, i, scene) {
  const size = sizeOf(scene);
  const c = scene.bounds.center;
  const options = scene.options;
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
}

export function lightsSection(root, scene) {
  const lights = section(t('Lights ({0})', scene.lights.length), root, true);
  scene.lights.forEach((l, i) => light(lights, l, i, scene));
}

export function materialsSection(root, scene) {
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
}

export function depthCueSection(root, scene) {
  const size = sizeOf(scene);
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
}

export function cameraSection(root, scene) {
  const size = sizeOf(scene);
  const cam = section(t('Camera'), root, false);
  if (scene.camera.type === 'perspective')
    slider(cam, t('fov y'), 'camera.fov_y', scene.camera.fov_y, { min: 5, max: 120 });
  else slider(cam, t('height'), 'camera.height', scene.camera.height, { min: 0.1, max: 10 * size });
}
