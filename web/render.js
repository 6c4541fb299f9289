// SPDX-License-Identifier: Apache-2.0
// The render scheduler. During a drag the page asks for a preview (a quarter of the pixels,
// half each side, at most 960×540, 1 sample); when the control is let go, the full image; while
// an animation plays, its frames (timeline.js), as small as a preview. The newest request
// wins: a preview in flight is let finish and the latest state sent after it (never a queue),
// anything else in flight is aborted (the server cancels it too). Each image shown is an
// `illum:frame` event on the document, its kind the detail.

import { $ } from './dom.js';
import { rejected } from './errors.js';
import { t } from './i18n.js';
import { post } from './request.js';
import { fullSize, overrides, state, timeField } from './state.js';
import { setStatus } from './status.js';

const PREVIEW_PIXELS = 960 * 540;

const render = { inflight: null, kind: null, pending: null, seq: 0 };
export const busy = () => render.inflight !== null;

// A preview: a quarter of the full image's pixels (half its width and height), and no more
// than PREVIEW_PIXELS; `frame`: a frame of the animation playing, as small as a preview.
function requestSize(kind) {
  const full = fullSize();
  if (kind !== 'preview' && kind !== 'frame') return full;
  const k = Math.min(0.5, Math.sqrt(PREVIEW_PIXELS / (full.width * full.height)));
  return { width: Math.max(1, Math.round(full.width * k)),
           height: Math.max(1, Math.round(full.height * k)), samples: 1 };
}

export function schedule(kind) {
  if (render.inflight) {
    if (kind === 'preview' && render.kind === 'preview') { render.pending = 'preview'; return; }
    render.inflight.abort();
  }
  render.pending = null;
  start(kind);
}

// The answer's image on the canvas, its blob returned; null when the request was aborted
// meanwhile. Resizing a canvas reallocates it: only when the size changes.
async function draw(res, signal) {
  const canvas = $('image');
  const ctx = canvas.getContext('2d');
  const blob = await res.blob();
  const bitmap = await createImageBitmap(blob);
  if (signal.aborted) return null;
  if (canvas.width !== bitmap.width) canvas.width = bitmap.width;
  if (canvas.height !== bitmap.height) canvas.height = bitmap.height;
  ctx.drawImage(bitmap, 0, 0);
  bitmap.close();
  return blob;
}

async function start(kind) {
  const controller = new AbortController();
  render.inflight = controller;
  render.kind = kind;
  const size = requestSize(kind);
  const sent = overrides();
  // Live frames come as a fast PNG (zlib's fastest level: a tenth of raw RGBA's bytes, which
  // cost more to move through the browser than to decode); the full image as the PNG that
  // `illum render` writes.
  const live = kind === 'preview' || kind === 'frame';
  const format = live ? 'png-fast' : 'png';
  const body = { overrides: sent, ...size, view: state.view, channel: 'view', seq: ++render.seq,
                 format, ...timeField() };
  const t0 = performance.now();
  try {
    const res = await post('api/render', body, controller.signal);
    if (res.status === 409) return;  // overtaken by a newer request
    if (!res.ok) {
      rejected(await res.json(), sent);
      return;
    }
    const tHeaders = performance.now();
    const blob = await draw(res, controller.signal);
    if (!blob) return;
    const ms = performance.now() - t0;
    state.roundTrips.push({ kind, ms, width: size.width, height: size.height,
                            response: tHeaders - t0,
                            server: ['Scene', 'Render', 'Encode'].reduce(
                              (sum, k) => sum + Number(res.headers.get(`X-Illum-${k}-Ms`)), 0) });
    state.good = new Map(sent);
    // The server says how the pixels are encoded (an AOV's may differ from the scene's).
    state.shown = { width: size.width, height: size.height, preview: live, time: body.time ?? 0,
                    srgb: res.headers.get('X-Illum-Encoding') === 'srgb' };
    if (!live)
      state.lastFull = { blob, width: size.width, height: size.height, view: state.view };
    setStatus(
      t('{0}×{1}, {2} spp: render {3} ms, round trip {4} ms', size.width, size.height,
        size.samples, res.headers.get('X-Illum-Render-Ms'), ms.toFixed(1)) +
      (live ? ` (${kind === 'preview' ? t('preview') : t('frame')})` : ''));
    document.body.dataset.rendered = String(state.roundTrips.length);
    document.dispatchEvent(new CustomEvent('illum:frame', { detail: kind }));
  } catch (e) {
    if (e.name !== 'AbortError') setStatus(t('error: {0}', e.message));
  } finally {
    if (render.inflight === controller) {
      render.inflight = null;
      if (render.pending) { const next = render.pending; render.pending = null; start(next); }
    }
  }
}
