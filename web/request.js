// SPDX-License-Identifier: Apache-2.0
// The page's requests to `illum serve` (docs/serve.md, "The API"): a JSON body POSTed, the
// answer's Response as fetch gives it; and a GET of a JSON file.

export function post(path, body, signal) {
  return fetch(path, { method: 'POST', body: JSON.stringify(body), signal,
                       headers: { 'Content-Type': 'application/json' } });
}

export async function getJson(path) {
  return (await fetch(path)).json();
}
