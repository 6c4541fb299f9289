// SPDX-License-Identifier: Apache-2.0
// The page's state, at the bottom of its modules: it imports nothing, and every other module
// reads and changes it. Every edit is kept as an override ("path", value) and sent whole with
// each request (docs/serve.md); window.illum is this object, for the tests and the latency
// benchmark (app.js sets it).

export const state = {
  scene: null,          // /api/scene: the scene as loaded, at time 0
  now: null,            // the scene the controls show: at `time`, with the edits (animations)
  time: 0,              // seconds into the animation
  playing: false,
  edits: new Map(),     // path -> JSON value, in the order set
  good: new Map(),      // the edits of the last image that rendered
  view: 'image',
  lastFull: null,       // {blob, width, height, view} of the last full image
  shown: null,          // {width, height, preview, srgb} of the image on screen
  pixel: null,          // the explained pixel {x, y}
  roundTrips: [],       // ms from request sent to image decoded, previews and full
};

export const overrides = () => [...state.edits.entries()];

export function current(path, fallback) {
  return state.edits.has(path) ? state.edits.get(path) : fallback;
}

// The time a request carries: only an animated scene's.
export const timeField = () => (state.scene.animation ? { time: state.time } : {});

export function fullSize() {
  const o = state.scene.output;
  return {
    width: current('output.width', o.width),
    height: current('output.height', o.height),
    samples: current('output.samples', o.samples),
  };
}
