// SPDX-License-Identifier: Apache-2.0
// The viewer's page, the module index.html loads: it only wires the others, which import one
// another bottom to top without a circle, state.js at the bottom importing nothing
// (docs/serve.md, "The page's modules"; tests/web/imports.test.mjs checks it).

import { pointerControls, resetCamera } from './camera.js';
import { buildControls, refreshControls } from './controls.js';
import { $ } from './dom.js';
import { downloadPng, downloadYaml } from './downloads.js';
import { explainEachFull } from './explain.js';
import { lang } from './i18n.js';
import { languageSelector, startLanguage } from './language.js';
import { schedule } from './render.js';
import { getJson } from './request.js';
import { state } from './state.js';
import { showWarnings } from './status.js';
import { relabelTimeline, timeline } from './timeline.js';
import { viewSelector } from './views.js';

window.illum = state;   // for tests and the latency benchmark

async function main() {
  state.scene = await getJson('api/scene');
  state.now = state.scene;
  startLanguage();
  $('scene-name').textContent = state.scene.name;
  viewSelector();
  languageSelector();
  $('reset-camera').addEventListener('click', () => { resetCamera(); refreshControls(); });
  $('download-png').addEventListener('click', downloadPng);
  $('download-yaml').addEventListener('click', downloadYaml);
  showWarnings(state.scene.warnings);
  buildControls(state.scene);
  pointerControls();
  timeline();
  relabelTimeline();
  explainEachFull();  // after the timeline's: its illum:frame listener runs first
  document.body.dataset.lang = lang();
  schedule('full');
}

main();
