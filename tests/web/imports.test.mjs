// SPDX-License-Identifier: Apache-2.0
// The page's modules (web/*.js) import one another without a circle: state.js at the bottom
// imports nothing, and no module reaches itself through its imports. Every module is reached
// from the one index.html loads, and built into the binary (src/CMakeLists.txt's
// ILLUM_WEB_FILES). Reads the files only: no browser, no server. Run by ctest as web.imports.
//   node --test tests/web/imports.test.mjs

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../../', import.meta.url));
const web = `${root}web/`;
const modules = readdirSync(web).filter((f) => f.endsWith('.js')).sort();

// The modules a module's static imports, re-exports and dynamic imports name: `import … from
// './x.js'`, `import './x.js'`, `export … from './x.js'`, `import('./x.js')`.
const specifier = String.raw`\s*(['"])([^'"]+)\1`;
const forms = [
  new RegExp(String.raw`^\s*import\s+[\w$*{},\s]*?\s*from` + specifier, 'gm'),
  new RegExp(String.raw`^\s*import` + specifier, 'gm'),
  new RegExp(String.raw`^\s*export\s+(?:\*(?:\s+as\s+[\w$]+)?|\{[^}]*\})\s*from` + specifier, 'gm'),
  new RegExp(String.raw`\bimport\s*\(` + specifier, 'g'),
];

function importsOf(name) {
  const text = readFileSync(web + name, 'utf8');
  const found = [];
  for (const form of forms)
    for (const m of text.matchAll(form)) found.push({ at: m.index, to: m[2] });
  // Every line that starts an import is one of the forms above: none is left unread.
  for (const m of text.matchAll(/^\s*import\b(?!\s*\()/gm))
    assert.ok(found.some((f) => f.at === m.index),
              `${name}: an import the test cannot read: ${text.slice(m.index).split('\n')[0]}`);
  return found.map((f) => {
    assert.match(f.to, /^\.\/[\w-]+\.js$/, `${name} imports ${f.to}: only ./<module>.js of web/`);
    const to = f.to.slice(2);
    assert.ok(modules.includes(to), `${name} imports ${to}, which is not in web/`);
    return to;
  });
}

// module -> the modules it imports.
const readGraph = () => new Map(modules.map((m) => [m, [...new Set(importsOf(m))]]));

// A circle of imports, as the list of modules along it (its first again at its end), or null.
function circle(graph) {
  const state = new Map();  // module -> 'open' while on the path, 'done' once left
  const path = [];
  const visit = (m) => {
    state.set(m, 'open');
    path.push(m);
    for (const next of graph.get(m)) {
      if (state.get(next) === 'open') return [...path.slice(path.indexOf(next)), next];
      if (!state.has(next)) {
        const found = visit(next);
        if (found) return found;
      }
    }
    path.pop();
    state.set(m, 'done');
    return null;
  };
  for (const m of graph.keys())
    if (!state.has(m)) {
      const found = visit(m);
      if (found) return found;
    }
  return null;
}

test('the circle finder finds a circle', () => {
  assert.equal(circle(new Map([['a', ['b']], ['b', ['c']], ['c', []]])), null);
  assert.deepEqual(circle(new Map([['a', ['b']], ['b', ['c']], ['c', ['b']]])), ['b', 'c', 'b']);
  assert.deepEqual(circle(new Map([['a', ['a']]])), ['a', 'a']);
});

test('no module of web/ imports itself through others', () => {
  const found = circle(readGraph());
  assert.equal(found, null, `an import circle: ${found?.join(' -> ')}`);
});

test('state.js imports nothing', () => {
  assert.deepEqual(readGraph().get('state.js'), []);
});

test('every module is reached from the one index.html loads, and built into the binary', () => {
  const html = readFileSync(`${web}index.html`, 'utf8');
  const entries = [...html.matchAll(/<script type="module" src="([^"]+)"/g)].map((m) => m[1]);
  assert.deepEqual(entries, ['app.js']);
  const graph = readGraph();
  const reached = new Set();
  const reach = (m) => { if (!reached.has(m)) { reached.add(m); graph.get(m).forEach(reach); } };
  reach('app.js');
  assert.deepEqual([...reached].sort(), modules);
  const cmake = readFileSync(`${root}src/CMakeLists.txt`, 'utf8');
  const list = cmake.match(/set\(ILLUM_WEB_FILES([^)]*)\)/)[1];
  for (const m of modules)
    assert.ok(list.includes(`/web/${m}`), `web/${m} is not in src/CMakeLists.txt's ILLUM_WEB_FILES`);
});
