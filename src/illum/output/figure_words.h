// SPDX-License-Identifier: Apache-2.0
#pragma once

// Every word a figure shows (`illum grid`'s labels and captions, the drawn exercise of
// `illum eval --figure`), from one table: the lecture's symbols for scene values, the names
// of their choices, captions and the exercise's names. The table is English; a message
// catalogue (--lang) replaces it here and nowhere else.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "illum/i18n/catalog.h"

namespace illum {

/// The language the figure words are in from now on (English until set; `illum grid` and
/// `illum eval` set it from --lang).
void setFigureLanguage(i18n::Lang lang);

/// The figure word `id` ("symbol.materials.ks" → "Ks", "exercise.surface" → "surface"; in
/// Portuguese "superfície", through the catalogue, po/pt.po); an id not in the table comes
/// back as itself.
std::string figureWord(std::string_view id);

/// The table itself, (id, text) in order (tests check that every id used is in it).
const std::vector<std::pair<std::string_view, std::string_view>>& figureWordTable();

/// The id figureWord knows a scene path's symbol by: "materials.shiny.ks" → "materials.ks",
/// "lights.0.intensity" → "lights.intensity" (the named or numbered entry left out).
std::string symbolIdOf(std::string_view path);

/// The lecture's symbol for `path` ("Ks"; empty for a choice shown bare, such as
/// model.specular; the last key for a path without one).
std::string axisSymbol(std::string_view path);
/// `value` of `path` as a figure shows it: a choice in the lecture's words ("1/d²"), else as
/// written.
std::string axisValue(std::string_view path, std::string_view value);

/// The lecture's label of `path` = `value`: "Ks = 0.5", "n = 27", "f_att = 1/d²" (a choice
/// named in the lecture's words), the bare choice where the value has no symbol ("Blinn
/// (N·H)ⁿ"); a path without a symbol is labelled by its last key; a whole mapping by its
/// type's word ("lights.0" = "{type: directional, ...}" → "directional light").
std::string axisLabel(std::string_view path, std::string_view value);

}  // namespace illum
