// SPDX-License-Identifier: Apache-2.0
// The page's words in its language: the command line's message catalogue (po/pt.po), compiled
// at build time into messages.json (cmake/po_catalog.py). The English text is the key; t()
// gives it in the page's language with its placeholders {0}, {1}, … filled. The language is
// the address's ?lang=, else the server's --lang (/api/scene's `language`), else the
// browser's first that the catalogue has, else English; the header's selector changes it.

import { getJson } from './request.js';

const catalogue = await getJson('messages.json');
export const languages = ['en', 'pt'];
let current = 'en';

export const lang = () => current;

export function setLang(l) {
  current = languages.includes(l) ? l : 'en';
  document.documentElement.lang = current === 'pt' ? 'pt-PT' : 'en';
}

export function t(msgid, ...args) {
  const text = (current !== 'en' && catalogue[current]?.[msgid]) || msgid;
  return text.replace(/\{(\d+)\}/g, (m, k) => (Number(k) < args.length ? String(args[k]) : m));
}

export function initialLang(serverLang) {
  const asked = new URLSearchParams(location.search).get('lang');
  if (languages.includes(asked)) return asked;
  if (languages.includes(serverLang)) return serverLang;
  for (const l of navigator.languages || [navigator.language]) {
    const base = String(l).toLowerCase().split(/[-_]/)[0];
    if (languages.includes(base)) return base;
  }
  return 'en';
}

// The fixed texts of index.html, each element naming its English text: data-i18n (its text),
// data-i18n-title, data-i18n-aria (its aria-label).
export function translatePage() {
  for (const el of document.querySelectorAll('[data-i18n]')) el.textContent = t(el.dataset.i18n);
  for (const el of document.querySelectorAll('[data-i18n-title]')) el.title = t(el.dataset.i18nTitle);
  for (const el of document.querySelectorAll('[data-i18n-aria]'))
    el.setAttribute('aria-label', t(el.dataset.i18nAria));
  document.title = t('illum — local illumination viewer');
}
