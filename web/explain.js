// SPDX-License-Identifier: Apache-2.0
// A clicked pixel explained: /api/explain's text for the last image rendered (its edits, at
// the current time, in the page's language), a marker on the image, and the plot of the
// luminance along the pixel's row as the image on screen has it.

import { $ } from './dom.js';
import { lang, t } from './i18n.js';
import { post } from './request.js';
import { fullSize, state, timeField } from './state.js';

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

// The explained pixel again with each full image (render.js's illum:frame events).
export function explainEachFull() {
  document.addEventListener('illum:frame', (e) => {
    if (e.detail !== 'preview' && e.detail !== 'frame' && state.pixel)
      explain(state.pixel.x, state.pixel.y, false);
  });
}
