// SPDX-License-Identifier: Apache-2.0
#include "illum/output/figure_words.h"

#include <algorithm>
#include <atomic>

#include <fmt/format.h>

namespace illum {

namespace {

// The figures' words. "symbol.<section>.<key>": the lecture's symbol for a scene value
// (docs/scene-format.md, the "lecture" column); "value.<section>.<key>.<choice>": a choice in
// the lecture's words; the rest: captions and the exercise's drawing.
const std::vector<std::pair<std::string_view, std::string_view>> kWords = {
    {"symbol.ambient", "Ia"},
    {"symbol.ior", "ηi"},
    {"symbol.materials.ka", "Ka"},
    {"symbol.materials.kd", "Kd"},
    {"symbol.materials.ks", "Ks"},
    {"symbol.materials.n", "n"},
    {"symbol.materials.color", "Od"},
    {"symbol.materials.specular_color", "Os"},
    {"symbol.materials.ior", "ηr"},
    {"symbol.materials.specular_weight", "W(θ)"},
    {"value.materials.specular_weight.constant", "Ks"},
    {"value.materials.specular_weight.schlick", "Ks + (1 − Ks)(1 − cos θ)⁵"},
    {"symbol.lights.intensity", "Ip"},
    {"symbol.lights.attenuation", "f_att"},
    {"value.lights.attenuation.none", "1"},
    {"value.lights.attenuation.linear", "1/d"},
    {"value.lights.attenuation.quadratic", "1/d²"},
    {"value.lights.attenuation.polynomial", "min(1, 1/(Kc + Kl·d + Kq·d²))"},
    {"symbol.lights.kc", "Kc"},
    {"symbol.lights.kl", "Kl"},
    {"symbol.lights.kq", "Kq"},
    {"symbol.lights.position", "PL"},
    {"symbol.lights.type", ""},
    {"value.lights.type.point", "point light"},
    {"value.lights.type.directional", "directional light"},
    {"value.lights.type.spot", "spot light"},
    {"symbol.camera.eye", "PV"},
    {"symbol.depth_cue.color", "Idc"},
    {"symbol.depth_cue.sf", "sf"},
    {"symbol.depth_cue.sb", "sb"},
    {"symbol.model.specular", ""},
    {"value.model.specular.phong", "Phong (R·V)ⁿ"},
    {"value.model.specular.blinn", "Blinn (N·H)ⁿ"},
    {"symbol.model.viewer", ""},
    {"value.model.viewer.local", "local viewer"},
    {"value.model.viewer.infinite", "infinite viewer"},
    {"symbol.model.shading", ""},
    {"value.model.shading.flat", "flat shading"},
    {"value.model.shading.gouraud", "Gouraud shading"},
    {"value.model.shading.phong", "Phong shading"},
    {"symbol.model.shadows", "shadows"},
    // `illum eval --attenuation-plot`: its title (with Kc, Kl, Kq) and the polynomial's short
    // name in its legend.
    {"attenuation.plot.title", "f_att(d); polynomial: Kc = {}, Kl = {}, Kq = {}"},
    {"attenuation.plot.polynomial", "polynomial"},
    {"attenuation.plot.x", "d"},
    {"attenuation.plot.y", "f_att"},
    // The default caption of a grid, in the lecture's manner ("Da esquerda para a direita,
    // n = 3, 5, ... De cima para baixo ks = ...").
    {"grid.caption.columns", "Left to right, {}."},
    {"grid.caption.rows", "Top to bottom, {}."},
    // The drawn exercise.
    {"exercise.title",
     "The exercise: the light moves from PL0 to PL1, the viewer from PV0 to "
     "PV1"},
    {"exercise.surface", "surface"},
    {"exercise.pl0", "PL0"},
    {"exercise.pl1", "PL1"},
    {"exercise.pv0", "PV0"},
    {"exercise.pv1", "PV1"},
    {"exercise.normal", "N"},
    {"exercise.light", "L"},
    {"exercise.light.path", "light"},
    {"exercise.viewer.path", "viewer"},
    {"exercise.time", "t = {}"},
    {"exercise.plot.title", "I at A, P and B against t"},
    {"exercise.plot.x", "t"},
    {"exercise.plot.y", "I"},
};

bool hasWord(std::string_view id) {
    return std::any_of(kWords.begin(), kWords.end(),
                       [&](const auto& entry) { return entry.first == id; });
}

}  // namespace

const std::vector<std::pair<std::string_view, std::string_view>>& figureWordTable() {
    return kWords;
}

namespace {

std::atomic<i18n::Lang> figureLanguage{i18n::Lang::en};

}  // namespace

void setFigureLanguage(i18n::Lang lang) { figureLanguage.store(lang); }

std::string figureWord(std::string_view id) {
    const auto it = std::find_if(kWords.begin(), kWords.end(),
                                 [&](const auto& entry) { return entry.first == id; });
    if (it == kWords.end()) return std::string(id);
    // The English text is the catalogue's key (po/pt.po); symbols are their own translation.
    return std::string(i18n::text(figureLanguage.load(), it->second));
}

std::string symbolIdOf(std::string_view path) {
    std::vector<std::string_view> parts;
    for (std::size_t start = 0;;) {
        const std::size_t dot = path.find('.', start);
        parts.push_back(path.substr(start, dot == std::string_view::npos ? dot : dot - start));
        if (dot == std::string_view::npos) break;
        start = dot + 1;
    }
    // A named material or a numbered light: the entry is left out, its key kept.
    if (parts.size() >= 3 && (parts[0] == "materials" || parts[0] == "lights"))
        parts.erase(parts.begin() + 1);
    std::string id = "symbol";
    for (std::string_view p : parts) id += "." + std::string(p);
    return id;
}

std::string axisSymbol(std::string_view path) {
    const std::string id = symbolIdOf(path);
    if (hasWord(id)) return figureWord(id);
    const std::size_t dot = path.rfind('.');
    return std::string(dot == std::string_view::npos ? path : path.substr(dot + 1));
}

std::string axisValue(std::string_view path, std::string_view value) {
    const std::string valueId = "value" +
                                symbolIdOf(path).substr(std::string_view("symbol").size()) + "." +
                                std::string(value);
    return hasWord(valueId) ? figureWord(valueId) : std::string(value);
}

std::string axisLabel(std::string_view path, std::string_view value) {
    // A whole mapping ("lights.0={type: directional, ...}") is named by its type's word.
    if (!value.empty() && value.front() == '{') {
        const std::size_t at = value.find("type:");
        if (at != std::string_view::npos) {
            const std::size_t start = value.find_first_not_of(' ', at + 5);
            const std::size_t end = value.find_first_of(",} ", start);
            if (start != std::string_view::npos && end != std::string_view::npos) {
                const std::string typePath = std::string(path) + ".type";
                const std::string type(value.substr(start, end - start));
                std::string shown = axisValue(typePath, type);
                if (shown != type) return shown;
            }
        }
        return std::string(value);
    }
    const std::string symbol = axisSymbol(path);
    const std::string shown = axisValue(path, value);
    return symbol.empty() ? shown : fmt::format("{} = {}", symbol, shown);
}

}  // namespace illum
