// SPDX-License-Identifier: Apache-2.0
// The camera under the mouse: drag to orbit about look_at, shift- or right-drag to pan, the
// wheel to zoom (the view's height for an orthographic camera); a click without a drag
// explains the pixel. Each move edits camera.eye and camera.look_at (a preview while moving,
// the full image when it stops), from the camera at the current time (an animated camera's
// keys give way to the constant the move sets).

import { $ } from './dom.js';
import { setEdit } from './edits.js';
import { explain } from './explain.js';
import { schedule } from './render.js';
import { current, fullSize, state } from './state.js';

const sub = (a, b) => a.map((x, i) => x - b[i]);
const add = (a, b) => a.map((x, i) => x + b[i]);
const scale = (a, s) => a.map((x) => x * s);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => scale(a, 1 / Math.hypot(...a));
const round6 = (a) => a.map((x) => Number(x.toFixed(6)));

function rotate(v, axis, angle) {  // Rodrigues
  const k = norm(axis);
  const c = Math.cos(angle), s = Math.sin(angle);
  return add(add(scale(v, c), scale(cross(k, v), s)), scale(k, dot(k, v) * (1 - c)));
}

function camera() {
  const cam = state.now.camera;
  return { eye: current('camera.eye', cam.eye), at: current('camera.look_at', cam.look_at),
           up: cam.up };
}

function setCamera(eye, at, kind) {
  state.edits.delete('camera.eye');
  state.edits.delete('camera.look_at');
  state.edits.set('camera.eye', round6(eye));
  state.edits.set('camera.look_at', round6(at));
  schedule(kind);
}

function orbit(dx, dy) {
  const { eye, at, up } = camera();
  let offset = sub(eye, at);
  offset = rotate(offset, up, -dx * 0.008);
  const right = cross(offset, up);
  const next = rotate(offset, right, dy * 0.008);
  // Not over the pole: the camera's up would be parallel to its view.
  if (Math.abs(dot(norm(next), norm(up))) < 0.995) offset = next;
  setCamera(add(at, offset), at, 'preview');
}

function pan(dx, dy) {
  const { eye, at, up } = camera();
  const forward = sub(at, eye);
  const distance = Math.hypot(...forward);
  const right = norm(cross(forward, up));
  const upv = norm(cross(right, forward));
  const fov = current('camera.fov_y', state.now.camera.fov_y) * Math.PI / 180;
  const perPixel = (2 * distance * Math.tan(fov / 2)) / $('image').clientHeight;
  const move = add(scale(right, -dx * perPixel), scale(upv, dy * perPixel));
  setCamera(add(eye, move), add(at, move), 'preview');
}

function zoom(factor, kind) {
  const { eye, at } = camera();
  if (state.now.camera.type === 'orthographic') {
    setEdit('camera.height', Number((current('camera.height', state.now.camera.height) * factor)
      .toFixed(6)), kind);
    return;
  }
  setCamera(add(at, scale(sub(eye, at), factor)), at, kind);
}

// Back to the scene's camera (the header's button): its edits gone.
export function resetCamera() {
  state.edits.delete('camera.eye');
  state.edits.delete('camera.look_at');
  state.edits.delete('camera.height');
  schedule('full');
}

export function pointerControls() {
  const img = $('image');  // the canvas
  let drag = null;
  img.addEventListener('contextmenu', (e) => e.preventDefault());
  img.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY, x0: e.clientX, y0: e.clientY, moved: false,
             pan: e.shiftKey || e.button === 2 };
    img.setPointerCapture(e.pointerId);
  });
  img.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    if (!drag.moved && Math.hypot(e.clientX - drag.x0, e.clientY - drag.y0) < 4) return;
    drag.moved = true;
    drag.x = e.clientX; drag.y = e.clientY;
    if (drag.pan) pan(dx, dy); else orbit(dx, dy);
  });
  img.addEventListener('pointerup', (e) => {
    if (!drag) return;
    const wasDrag = drag.moved;
    drag = null;
    if (wasDrag) { schedule('full'); return; }
    const rect = img.getBoundingClientRect();
    const full = fullSize();
    const x = Math.floor(((e.clientX - rect.left) / rect.width) * full.width);
    const y = Math.floor(((e.clientY - rect.top) / rect.height) * full.height);
    if (x >= 0 && y >= 0 && x < full.width && y < full.height) explain(x, y, true);
  });
  let wheelTimer = 0;
  img.addEventListener('wheel', (e) => {
    e.preventDefault();
    zoom(Math.exp(e.deltaY * 0.001), 'preview');
    clearTimeout(wheelTimer);
    wheelTimer = setTimeout(() => schedule('full'), 200);
  }, { passive: false });
}
