// SPDX-License-Identifier: Apache-2.0
// The timeline of an animated scene (/api/scene's `animation`): play/pause, a slider over
// [0, duration] that snaps to the frames, the time and frame shown, and the frame rate the page
// plays at. While playing, the frame due at the scene's fps is asked for whenever no render is
// in flight: when rendering is slower, the frames in between are dropped, never queued. The
// image, the explain panel and every control apply at the current time (render.js sends it).

import { refreshControls } from './controls.js';
import { $ } from './dom.js';
import { t } from './i18n.js';
import { busy, schedule } from './render.js';
import { state } from './state.js';

const play = { timer: 0, t0: 0, wall0: 0, frame: -1, shown: [] };

// Frame k's time, as the library takes it: k / fps, at most the duration.
const frameTime = (a, k) => Math.min(k / a.fps, a.duration);
// The frame at time t (a looping animation's end is its first frame again).
function frameAt(a, t) {
  const k = Math.round(t * a.fps);
  return a.loop ? k % a.frame_count : Math.min(k, a.frame_count - 1);
}

function readout() {
  const a = state.scene.animation;
  const k = frameAt(a, state.time);
  // The rate frames reached the screen over the last second of playing.
  const recent = play.shown.filter((t) => performance.now() - t < 1000);
  const rate = state.playing && recent.length > 1
    ? (recent.length - 1) / ((recent[recent.length - 1] - recent[0]) / 1000) : null;
  $('time-readout').textContent =
    t('{0} s of {1} s · frame {2} of {3} · {4} fps shown (scene {5} fps)',
      state.time.toFixed(3), a.duration, k, a.frame_count, rate === null ? '–' : rate.toFixed(1),
      a.fps);
  state.playedFps = rate;
}

function setTime(t) {
  state.time = t;
  $('scrub').value = String(t);
  readout();
}

// The frame due now; asked for when nothing is in flight, else left for a later tick.
function tick() {
  clearTimeout(play.timer);
  if (!state.playing) return;
  const a = state.scene.animation;
  let t = play.t0 + (performance.now() - play.wall0) / 1000;
  if (t > a.duration) {
    if (!a.loop) {
      setTime(a.duration);
      pause();
      return;
    }
    t %= a.duration;
  }
  const k = Math.min(Math.floor(t * a.fps + 1e-9), a.frame_count - 1);
  if (k !== play.frame && !busy()) {
    play.frame = k;
    setTime(frameTime(a, k));
    schedule('frame');
  }
  readout();
  // Again at the next frame's time (a finished frame ticks too).
  const next = (k + 1) / a.fps - t;
  play.timer = setTimeout(tick, Math.max(4, 1000 * next));
}

function start() {
  const a = state.scene.animation;
  // From the start again when at the end of an animation that does not loop.
  const from = !a.loop && state.time >= a.duration ? 0 : state.time;
  state.playing = true;
  play.t0 = from;
  play.wall0 = performance.now();
  play.frame = -1;
  play.shown = [];
  $('play').textContent = t('❚❚ Pause');
  $('play').setAttribute('aria-pressed', 'true');
  tick();
}

function pause() {
  state.playing = false;
  clearTimeout(play.timer);
  $('play').textContent = t('▶ Play');
  $('play').setAttribute('aria-pressed', 'false');
  readout();
  schedule('full');  // the full image of the frame it stopped at
  refreshControls();
}

export function timeline() {
  const a = state.scene.animation;
  if (!a) return;
  $('timeline').hidden = false;
  const scrub = $('scrub');
  scrub.min = '0';
  scrub.max = String(a.duration);
  scrub.step = 'any';
  // Snapped to the frames, whose images `illum render` writes.
  const snapped = () => frameTime(a, Math.round(Number(scrub.value) * a.fps));
  scrub.addEventListener('input', () => {
    if (state.playing) pause();
    setTime(snapped());
    schedule('preview');
  });
  scrub.addEventListener('change', () => {
    setTime(snapped());
    schedule('full');
    refreshControls();
  });
  $('play').addEventListener('click', () => (state.playing ? pause() : start()));
  document.addEventListener('illum:frame', (e) => {
    if (e.detail === 'frame' && state.playing) play.shown.push(performance.now());
    if (play.shown.length > 240) play.shown.splice(0, 120);
    tick();
  });
  setTime(0);
}

// The timeline's words again, in the page's language (language.js's selector).
export function relabelTimeline() {
  if (!state.scene.animation) return;
  $('play').textContent = state.playing ? t('❚❚ Pause') : t('▶ Play');
  readout();
}
