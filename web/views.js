// SPDX-License-Identifier: Apache-2.0
// The header's views: the image or one of its AOVs (/api/scene's `options.aovs`), the full
// image of the one chosen asked for.

import { $ } from './dom.js';
import { t } from './i18n.js';
import { schedule } from './render.js';
import { state } from './state.js';

// The views' names in the page's language (their values stay the AOVs' names).
export function viewLabels() {
  const names = { image: t('image'), ambient: t('ambient'), diffuse: t('diffuse'),
                  specular: t('specular'), reflected: t('reflected'),
                  transmitted: t('transmitted'), normal: t('normal'), depth: t('depth') };
  for (const o of $('view').options) o.textContent = names[o.value] || o.value;
}

export function viewSelector() {
  const view = $('view');
  for (const a of state.scene.options.aovs) view.append(new Option(a, a));
  viewLabels();
  view.addEventListener('change', () => { state.view = view.value; schedule('full'); });
}
