// SPDX-License-Identifier: Apache-2.0
// The viewer's controls, each a row of the panel: sliders with a number box (linear or
// logarithmic), RGB coefficients, colours, choices and switches. Each edits one override of
// the scene through edits.js's setEdit, or hands its value to an `onChange`/`onValue` callback.

import { setEdit } from './edits.js';
import { showError } from './errors.js';
import { t } from './i18n.js';
import { schedule } from './render.js';

export const fmt = (v) => (Number.isInteger(v) ? String(v)
                   : Math.abs(v) >= 100 ? v.toFixed(0)
                   : Math.abs(v) >= 10 ? v.toFixed(1) : v.toFixed(3));
export const maxOf = (rgb) => Math.max(rgb[0], rgb[1], rgb[2]);
export const uniform = (rgb) => rgb[0] === rgb[1] && rgb[1] === rgb[2];

export function section(title, parent, open = false) {
  const d = document.createElement('details');
  d.open = open;
  const s = document.createElement('summary');
  s.textContent = title;
  d.append(s);
  parent.append(d);
  return d;
}

export function row(parent, label, path) {
  const r = document.createElement('div');
  r.className = 'row';
  if (path) r.dataset.path = path;
  const l = document.createElement('label');
  l.textContent = label;
  l.title = path || label;
  r.append(l);
  parent.append(r);
  return r;
}

// A slider with a number box. `toSlider`/`fromSlider` map values onto the slider's 0..1000
// (logarithmic for n); `send` turns the number into the override's value.
// `onValue(v, kind)` instead of an edit of `path`: controls that send a whole mapping.
export function slider(parent, label, path, value,
                { min = 0, max = 1, log = false, send = (v) => v, onValue = null } = {}) {
  const apply = onValue || ((v, kind) => setEdit(path, send(v), kind));
  const r = row(parent, label, path);
  const range = document.createElement('input');
  range.type = 'range';
  range.min = 0; range.max = 1000; range.step = 1;
  const box = document.createElement('input');
  box.type = 'number';
  box.step = 'any';
  const lo = log ? Math.log10(Math.max(min, 1e-6)) : min;
  const hi = log ? Math.log10(max) : max;
  const toSlider = (v) => {
    const t = ((log ? Math.log10(Math.max(v, 1e-6)) : v) - lo) / (hi - lo);
    return Math.round(1000 * Math.min(1, Math.max(0, t)));
  };
  const fromSlider = (p) => {
    const t = lo + (p / 1000) * (hi - lo);
    return log ? 10 ** t : t;
  };
  range.value = toSlider(value);
  box.value = fmt(value);
  range.setAttribute('aria-label', label);
  box.setAttribute('aria-label', t('{0} value', label));
  range.addEventListener('input', () => {
    const v = Number(fmt(fromSlider(Number(range.value))));
    box.value = v;
    apply(v, 'preview');
  });
  range.addEventListener('change', () => schedule('full'));
  box.addEventListener('change', () => {
    const v = Number(box.value);
    if (box.value.trim() === '' || !Number.isFinite(v)) {
      showError(path, t('not a number'));
      return;
    }
    range.value = toSlider(v);
    apply(v, 'full');
  });
  r.append(range, box);
  return r;
}

// A coefficient that may be RGB: the slider moves its largest channel, the others in proportion.
export function coefficient(parent, label, path, rgb, opts = {}) {
  const base = rgb.slice();
  const top = maxOf(base);
  const send = uniform(base) || top === 0 ? (v) => v : (v) => base.map((c) => (c * v) / top);
  return slider(parent, label + (uniform(base) ? '' : ' (RGB)'), path, top, { ...opts, send });
}

export function toHex(rgb) {
  return '#' + rgb.map((c) => Math.round(255 * Math.min(1, Math.max(0, c)))
    .toString(16).padStart(2, '0')).join('');
}
export function fromHex(hex) {
  return [1, 3, 5].map((i) => Number((parseInt(hex.slice(i, i + 2), 16) / 255).toFixed(4)));
}

export function colour(parent, label, path, rgb, onChange) {
  const r = row(parent, label, path);
  const input = document.createElement('input');
  input.type = 'color';
  input.className = 'wide';
  input.value = toHex(rgb);
  input.setAttribute('aria-label', label);
  input.addEventListener('input', () => (onChange ? onChange(fromHex(input.value), 'preview')
                                                  : setEdit(path, fromHex(input.value), 'preview')));
  input.addEventListener('change', () => schedule('full'));
  r.append(input);
  return r;
}

export function choice(parent, label, path, value, options, onChange) {
  const r = row(parent, label, path);
  const select = document.createElement('select');
  for (const o of options) select.append(new Option(o, o, false, o === value));
  select.setAttribute('aria-label', label);
  select.addEventListener('change', () =>
    (onChange ? onChange(select.value) : setEdit(path, select.value, 'full')));
  r.append(select);
  return r;
}

export function checkbox(parent, label, path, value, onChange) {
  const r = row(parent, label, path);
  const input = document.createElement('input');
  input.type = 'checkbox';
  input.checked = value;
  input.setAttribute('aria-label', label);
  input.addEventListener('change', () =>
    (onChange ? onChange(input.checked) : setEdit(path, input.checked, 'full')));
  r.append(input);
  return input;
}
