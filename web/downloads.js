// SPDX-License-Identifier: Apache-2.0
// The header's downloads: the PNG of the image at full size (the view shown, at the current
// time) and the scene as YAML, both with the edits of the last image that rendered.

import { t } from './i18n.js';
import { post } from './request.js';
import { fullSize, state, timeField } from './state.js';
import { setStatus } from './status.js';

function save(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

// The answer's body saved as `name`, or its error on the status line.
async function saveAnswer(res, name) {
  if (!res.ok) { setStatus(t('error: {0}', (await res.json()).message)); return; }
  save(await res.blob(), name);
}

export async function downloadPng() {
  const body = { overrides: [...state.good.entries()], ...fullSize(), view: state.view,
                 ...timeField() };
  const view = state.view === 'image' ? '' : '.' + state.view;
  const name = `${state.scene.name || 'scene'}${view}.png`;
  await saveAnswer(await post('api/render', body), name);
}

export async function downloadYaml() {
  const name = `${state.scene.name || 'scene'}-edited.yaml`;
  await saveAnswer(await post('api/export', { overrides: [...state.good.entries()] }), name);
}
