// SPDX-License-Identifier: Apache-2.0
// The panel of controls (#controls), generated from the scene /api/scene sends (its sections
// are in sections.js): built at the start, and again from the scene as edited at the current
// time after a scrub or a pause (an animated scene's keyed values move) or in another
// language, its sections open or closed as they were.

import { $ } from './dom.js';
import { t } from './i18n.js';
import { post } from './request.js';
import { cameraSection, depthCueSection, imageSection, lightsSection, materialsSection,
         modelSection } from './sections.js';
import { overrides, state, timeField } from './state.js';

export function buildControls(scene) {
  const root = $('controls');
  root.replaceChildren();
  imageSection(root, scene);
  modelSection(root, scene);
  lightsSection(root, scene);
  materialsSection(root, scene);
  depthCueSection(root, scene);
  cameraSection(root, scene);
  markKeyed(scene.animation);
}

// The controls of keyed values, marked: an edit replaces the keys with its constant.
function markKeyed(animation) {
  for (const path of animation?.paths || []) {
    const rows = document.querySelectorAll(
      `[data-path="${CSS.escape(path)}"], [data-paths~="${CSS.escape(path)}"]`);
    for (const r of rows) {
      r.classList.add('keyed');
      r.title = t('{0} is keyed: an edit here replaces its keys with the value set', path);
    }
  }
}

// The panel built again from `scene`, each section open or closed as the one in its place was:
// neither a time nor a language changes which sections there are (a language changes their
// titles).
export function rebuildControls(scene) {
  const open = [...$('controls').querySelectorAll('details')].map((d) => d.open);
  buildControls(scene);
  [...$('controls').querySelectorAll('details')].forEach((d, i) => {
    if (i < open.length) d.open = open[i];
  });
}

// The scene as edited at the current time, as /api/scene answers it: the values the controls
// show there.
export const sceneNow = () => post('api/scene', { overrides: overrides(), ...timeField() });

// An animated scene's controls again at the current time: after a scrub or a pause.
export async function refreshControls() {
  if (!state.scene.animation) return;
  const time = state.time;
  const res = await sceneNow();
  if (!res.ok || time !== state.time || state.playing) return;  // a newer time overtook it
  state.now = await res.json();
  rebuildControls(state.now);
  document.body.dataset.controlsAt = String(time);
}
