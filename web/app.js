// SPDX-License-Identifier: Apache-2.0
// The viewer's page (docs/serve.md), the module index.html loads: it only wires the others.
// state.js at the bottom imports nothing; request.js, dom.js, status.js, errors.js, render.js
// (the scheduler) and edits.js sit above it; then the widgets and the panel's sections,
// controls.js, explain.js, camera.js, timeline.js, views.js, language.js and downloads.js. No
// module imports one that imports it (tests/web/imports.test.mjs).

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
