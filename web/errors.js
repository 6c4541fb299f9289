// SPDX-License-Identifier: Apache-2.0
// A value the model rejects: its message beside its control (a row with its data-path, or one
// of its data-paths), else at the top of the panel; the edit goes back to its last good value.

import { $ } from './dom.js';
import { t } from './i18n.js';
import { state } from './state.js';
import { setStatus } from './status.js';

// The answer of a render that failed, for the edits `sent` with it: the edit goes back to its
// last good value, so the other controls keep working and the last good image stays.
export function rejected(error, sent) {
  const path = error.path;
  setStatus(t('error: {0}', error.message));
  if (!path) return;
  if (state.edits.has(path) && new Map(sent).get(path) === state.edits.get(path)) {
    if (state.good.has(path)) state.edits.set(path, state.good.get(path));
    else state.edits.delete(path);
  }
  showError(path, error.message);
}

export function showError(path, message) {
  const row = document.querySelector(`[data-path="${CSS.escape(path)}"]`) ||
              document.querySelector(`[data-paths~="${CSS.escape(path)}"]`);
  const target = row || $('controls');
  let box = target.querySelector(':scope > .error');
  if (!box) { box = document.createElement('div'); box.className = 'error'; target.append(box); }
  box.textContent = message;
  box.dataset.errorFor = path;
  target.classList.add('invalid');
}

export function clearError(path) {
  for (const box of document.querySelectorAll('.error')) {
    if (box.dataset.errorFor === path || box.parentElement.dataset.path === path) {
      box.parentElement.classList.remove('invalid');
      box.remove();
    }
  }
}
