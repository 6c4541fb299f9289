// SPDX-License-Identifier: Apache-2.0
// The page's language (i18n.js has its words): chosen at the start, and switched by the
// header's selector.

import { explain } from './explain.js';
import { rebuildControls, sceneNow } from './controls.js';
import { $ } from './dom.js';
import { initialLang, lang, setLang, t, translatePage } from './i18n.js';
import { state } from './state.js';
import { relabelTimeline } from './timeline.js';
import { viewLabels } from './views.js';

// The explain panel's text before a pixel is clicked.
const noPixel = () => t('Click a pixel to see its equation with the numbers.');

// Another language, chosen on the page: every text again in it, the controls rebuilt from the
// scene as edited (their sections open or closed as they were), the pixel explained again;
// the address keeps the choice (?lang=) for a reload.
async function relabel(l) {
  setLang(l);
  const address = new URL(location.href);
  address.searchParams.set('lang', lang());
  history.replaceState(null, '', address);
  translatePage();
  viewLabels();
  relabelTimeline();
  const res = await sceneNow();
  if (res.ok) state.now = await res.json();
  rebuildControls(state.now);
  if (state.pixel) await explain(state.pixel.x, state.pixel.y, true);
  else $('explain').textContent = noPixel();
  document.body.dataset.lang = lang();
}

// The language at the start (?lang=, the server's --lang, the browser's): the fixed texts in
// it, and the selector.
export function startLanguage() {
  setLang(initialLang(state.scene.language));
  translatePage();
  $('explain').textContent = noPixel();
}

// The header's selector: set to the page's language, switching it.
export function languageSelector() {
  const chooser = $('lang');
  chooser.value = lang();
  chooser.addEventListener('change', () => relabel(chooser.value));
}
