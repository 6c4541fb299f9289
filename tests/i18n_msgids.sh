#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Every text the code and the page look up in the message catalogue is in po/pt.po and
# translated there: xgettext collects them (i18n::text/i18n::tr in the C++ sources, t() in
# web/*.js, the data-i18n* attributes of web/index.html), msgcmp compares with the catalogue
# (a missing, untranslated or fuzzy entry fails).
#   tests/i18n_msgids.sh SOURCE_DIR
set -euo pipefail
export LC_ALL=C.UTF-8  # xgettext and msgcmp read and write UTF-8
src=${1:?usage: i18n_msgids.sh SOURCE_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$src"
find src -name '*.cpp' ! -name '*_test.cpp' | sort > "$work/cpp.list"
# (--no-wrap keeps each text on one line; xgettext's warnings on non-ASCII msgids are noise.)
xgettext --from-code=UTF-8 -L C++ -k -ktext:2 -ktr:2 --no-location --no-wrap \
    -f "$work/cpp.list" -o "$work/cpp.pot" 2>"$work/log" || { cat "$work/log" >&2; exit 1; }
xgettext --from-code=UTF-8 -L JavaScript -k -kt --no-location --no-wrap \
    web/*.js -o "$work/js.pot" 2>"$work/log" || { cat "$work/log" >&2; exit 1; }
# index.html: each data-i18n, data-i18n-title and data-i18n-aria value, as a PO entry.
{
    printf 'msgid ""\nmsgstr "Content-Type: text/plain; charset=UTF-8\\n"\n\n'
    grep -o 'data-i18n[a-z-]*="[^"]*"' web/index.html | sed 's/^[^"]*"//; s/"$//' | sort -u |
        while IFS= read -r id; do printf 'msgid "%s"\nmsgstr ""\n\n' "$id"; done
} > "$work/html.pot"
pots=()
for p in "$work"/cpp.pot "$work"/js.pot "$work"/html.pot; do [ -s "$p" ] && pots+=("$p"); done
msgcat --use-first -o "$work/all.pot" "${pots[@]}"
count=$(grep -c '^msgid ' "$work/all.pot")
[ "$count" -gt 100 ] || { echo "only $count texts found in the code: is xgettext reading it?" >&2; exit 1; }
# (The catalogue's texts for the figures to come are not used yet: msgcmp's warnings on them
# are left out.)
if ! msgcmp --no-fuzzy-matching po/pt.po "$work/all.pot" 2>"$work/log"; then
    grep -v 'this message is not used' "$work/log" >&2
    exit 1
fi
echo "i18n: the $count texts of the code and the page are in po/pt.po, translated"
