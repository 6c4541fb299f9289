// SPDX-License-Identifier: Apache-2.0
// An edit of the scene: the override of `path` (replacing those of the paths under it), its
// error cleared, and an image of `kind` asked for (render.js).

import { clearError } from './errors.js';
import { schedule } from './render.js';
import { state } from './state.js';

export function setEdit(path, value, kind = 'full') {
  for (const key of [...state.edits.keys()])
    if (key === path || key.startsWith(path + '.')) state.edits.delete(key);
  state.edits.set(path, value);
  clearError(path);
  schedule(kind);
}
