// SPDX-License-Identifier: Apache-2.0
// The library's facade (include/illum/illum.h) over the scene loaders, the renderer and
// the explanations.

#include <fmt/format.h>

#include "illum/illum.h"
#include "illum/io/obj_scene.h"
#include "illum/io/probe_yaml.h"
#include "illum/io/scene_yaml.h"
#include "illum/output/breakdown_json.h"
#include "illum/output/explain_format.h"
#include "illum/render/explain.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"

namespace illum {

struct SceneDocument::State {
    enum class Kind { file, text, lecture };
    Kind kind = Kind::lecture;
    std::string source;  ///< the path (file) or the YAML (text)
    std::string name;    ///< the text's name in diagnostics
    std::vector<std::string> overrides;
    std::shared_ptr<const Scene> scene;

    // Loads and builds the scene with `overrides`, sharing `reuse`'s geometry where the
    // objects are the same.
    static std::shared_ptr<const State> make(Kind kind, std::string source, std::string name,
                                             std::vector<std::string> overrides,
                                             const Scene* reuse = nullptr) {
        auto state = std::make_shared<State>();
        state->kind = kind;
        state->source = std::move(source);
        state->name = std::move(name);
        state->overrides = std::move(overrides);
        SceneDescription d;
        switch (kind) {
            case Kind::file:
                d = isObjPath(state->source) ? loadObjScene(state->source, "", state->overrides)
                                             : loadSceneFile(state->source, state->overrides);
                break;
            case Kind::text:
                d = loadSceneString(state->source, state->name, state->overrides);
                break;
            case Kind::lecture:
                d = loadSceneString(defaultSceneText(), "phong-grid.yaml", state->overrides);
                break;
        }
        state->scene = std::make_shared<const Scene>(std::move(d), reuse);
        return state;
    }

    std::string yaml() const {
        switch (kind) {
            case Kind::file:
                return isObjPath(source) ? exportObjScene(source, "", overrides)
                                         : exportSceneFile(source, overrides);
            case Kind::text:
                return exportSceneString(source, name, overrides);
            case Kind::lecture:
                break;
        }
        return exportSceneString(defaultSceneText(), "phong-grid.yaml", overrides);
    }
};

SceneDocument::SceneDocument(std::shared_ptr<const State> state) : state_(std::move(state)) {}

SceneDocument SceneDocument::open(const std::string& path) {
    return SceneDocument(State::make(State::Kind::file, path, path, {}));
}

SceneDocument SceneDocument::parse(const std::string& yaml, const std::string& name) {
    return SceneDocument(State::make(State::Kind::text, yaml, name, {}));
}

SceneDocument SceneDocument::lecture() {
    return SceneDocument(State::make(State::Kind::lecture, "", "phong-grid.yaml", {}));
}

void SceneDocument::set(const std::string& path, const std::string& value) {
    std::vector<std::string> overrides = state_->overrides;
    overrides.push_back(path + "=" + value);
    // Built in full before it replaces the current state: a bad value leaves it as it was.
    state_ = State::make(state_->kind, state_->source, state_->name, std::move(overrides),
                         state_->scene.get());
}

SceneDocument SceneDocument::withOverrides(std::vector<std::string> overrides) const {
    return SceneDocument(State::make(state_->kind, state_->source, state_->name,
                                     std::move(overrides), state_->scene.get()));
}

std::string SceneDocument::yaml() const { return state_->yaml(); }

bool SceneDocument::sharesGeometryWith(const SceneDocument& other) const {
    return state_->scene->sharesGeometryWith(*other.state_->scene);
}

const Scene& detail::sceneOf(const SceneDocument& document) { return *document.state_->scene; }

const std::vector<std::string>& SceneDocument::overrides() const { return state_->overrides; }

int SceneDocument::width() const { return state_->scene->description().output.width; }
int SceneDocument::height() const { return state_->scene->description().output.height; }
int SceneDocument::samples() const { return state_->scene->description().output.samples; }

std::vector<std::string> SceneDocument::materialNames() const {
    return state_->scene->description().materialNames;
}

std::vector<std::string> SceneDocument::warnings() const {
    std::vector<std::string> out;
    for (const Warning& w : state_->scene->description().warnings) out.push_back(toString(w));
    return out;
}

namespace {

// Shares `image`'s pixels without copying them.
FloatImage share(const std::shared_ptr<Image>& image) {
    FloatImage f;
    f.width = image->width;
    f.height = image->height;
    f.pixels = std::shared_ptr<float[]>(image, image->pixels.data());
    return f;
}

}  // namespace

Rendering SceneDocument::render(const RenderSettings& settings) const {
    RenderOptions options;
    options.threads = settings.threads;
    options.width = settings.width;
    options.height = settings.height;
    options.samples = settings.samples;
    for (const std::string& name : settings.aovs) {
        const auto aov = parseAov(name);
        if (!aov)
            throw Error(
                fmt::format("unknown AOV '{}' (expected ambient, diffuse, specular, "
                            "reflected, transmitted, normal, depth, s0 or n_dot_l)",
                            name));
        options.aovs.push_back(*aov);
    }
    auto image = std::make_shared<Image>();
    std::vector<Image> aovImages;
    RenderStats stats;
    renderInto(*state_->scene, *image, options, &stats,
               options.aovs.empty() ? nullptr : &aovImages);
    Rendering r;
    r.image = share(image);
    r.seconds = stats.seconds;
    for (std::size_t i = 0; i < aovImages.size(); ++i)
        r.aovs.emplace_back(settings.aovs[i],
                            share(std::make_shared<Image>(std::move(aovImages[i]))));
    return r;
}

std::string SceneDocument::explainText(int x, int y, std::optional<int> width,
                                       std::optional<int> height) const {
    return explanationText(state_->scene->description(),
                           explainPixel(*state_->scene, x, y, width, height));
}

std::string SceneDocument::explainJson(int x, int y, std::optional<int> width,
                                       std::optional<int> height) const {
    return dumpJson(explanationJson(state_->scene->description(),
                                    explainPixel(*state_->scene, x, y, width, height)));
}

std::string evaluateProbe(const std::string& probe, const std::string& name) {
    return dumpJson(probeJson(loadProbeString(probe, name)));
}

}  // namespace illum
