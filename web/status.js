// SPDX-License-Identifier: Apache-2.0
// What the page reports: the status line of the header (the last image's size, samples and
// times, or an error), and the scene's warnings.

import { $ } from './dom.js';

// The status line has a fixed width (style.css): a longer text ends in an ellipsis, and the
// whole of it is the line's tooltip.
export function setStatus(text) {
  const status = $('status');
  status.textContent = text;
  status.title = text;
}

// The scene's warnings, under the image.
export function showWarnings(warnings) {
  if (!warnings.length) return;
  $('warnings').hidden = false;
  $('warnings').textContent = warnings.join('\n');
}
