// SPDX-License-Identifier: Apache-2.0
// The library's facade (include/illum/illum.h) over the scene loaders, the renderer and
// the explanations.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <mutex>

#include "illum/i18n/catalog.h"
#include "illum/illum.h"
#include "illum/io/animated_scene.h"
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
    /// The file read once, overrides applied: the scene at any time of its animation.
    std::shared_ptr<const AnimatedScene> animation;
    std::shared_ptr<const Scene> scene;  ///< at time 0

    // The last frame built at another time, whose geometry the next one shares: frame after
    // frame, only what moved is built again. Logically const (a cache of what at() gives).
    mutable std::mutex frameMutex;
    mutable std::shared_ptr<const Scene> frame;
    mutable double frameTime = 0.0;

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
        switch (kind) {
            case Kind::file:
                state->animation = std::make_shared<const AnimatedScene>(
                    isModelPath(state->source)
                        ? loadAnimatedObjScene(state->source, "", state->overrides)
                        : AnimatedScene::fromFile(state->source, state->overrides));
                break;
            case Kind::text:
                state->animation = std::make_shared<const AnimatedScene>(
                    AnimatedScene::fromString(state->source, state->name, state->overrides));
                break;
            case Kind::lecture:
                state->animation = std::make_shared<const AnimatedScene>(AnimatedScene::fromString(
                    defaultSceneText(), "phong-grid.yaml", state->overrides));
                break;
        }
        // Rendered again at each edit, sharing the geometry: built for many frames.
        state->scene =
            std::make_shared<const Scene>(state->animation->at(0.0), reuse, SceneUse::manyFrames);
        return state;
    }

    // The scene at `time`: the one built at 0, the last frame again, or a new frame sharing
    // the last one's geometry (or time 0's).
    std::shared_ptr<const Scene> at(double time) const {
        if (time == 0.0) return scene;
        std::shared_ptr<const Scene> previous;
        {
            const std::lock_guard<std::mutex> lock(frameMutex);
            if (frame && frameTime == time) return frame;
            previous = frame ? frame : scene;
        }
        // Built outside the lock: threads rendering other times do not wait for each other.
        auto built = std::make_shared<const Scene>(animation->at(time), previous.get(),
                                                   SceneUse::manyFrames);
        const std::lock_guard<std::mutex> lock(frameMutex);
        frame = built;
        frameTime = time;
        return built;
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
    // The same overrides: this document, its frames built so far included.
    if (overrides == state_->overrides) return *this;
    return SceneDocument(State::make(state_->kind, state_->source, state_->name,
                                     std::move(overrides), state_->scene.get()));
}

std::string SceneDocument::yaml() const { return state_->animation->exportText(); }

bool SceneDocument::sharesGeometryWith(const SceneDocument& other) const {
    return state_->scene->sharesGeometryWith(*other.state_->scene);
}

const Scene& detail::sceneOf(const SceneDocument& document) { return *document.state_->scene; }

std::shared_ptr<const Scene> detail::sceneAt(const SceneDocument& document, double time) {
    return document.state_->at(time);
}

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

bool SceneDocument::animated() const { return state_->animation->animated(); }
double SceneDocument::duration() const { return state_->animation->animation().duration; }
double SceneDocument::fps() const { return state_->animation->animation().fps; }
bool SceneDocument::loops() const { return state_->animation->animation().loop; }
int SceneDocument::frameCount() const { return state_->animation->animation().frameCount(); }

double SceneDocument::frameTime(int frame) const {
    const AnimationSettings& a = state_->animation->animation();
    if (frame < 0 || frame >= a.frameCount())
        throw Error(fmt::format("frame {} is not in the animation: its frames are 0 to {}", frame,
                                a.frameCount() - 1));
    // Within the duration by frameCount()'s rule; the bound only guards a last rounding.
    return std::min(a.timeOf(frame), a.duration);
}

std::vector<std::string> SceneDocument::animatedPaths() const {
    return state_->animation->animatedPaths();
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
                            "reflected, transmitted, normal, depth, s0, n_dot_l or samples)",
                            name));
        options.aovs.push_back(*aov);
    }
    auto image = std::make_shared<Image>();
    std::vector<Image> aovImages;
    RenderStats stats;
    const std::shared_ptr<const Scene> scene = state_->at(settings.time.value_or(0.0));
    renderInto(*scene, *image, options, &stats, options.aovs.empty() ? nullptr : &aovImages);
    Rendering r;
    r.image = share(image);
    r.seconds = stats.seconds;
    for (std::size_t i = 0; i < aovImages.size(); ++i)
        r.aovs.emplace_back(settings.aovs[i],
                            share(std::make_shared<Image>(std::move(aovImages[i]))));
    return r;
}

std::string SceneDocument::explainText(int x, int y, std::optional<int> width,
                                       std::optional<int> height, std::optional<double> time,
                                       const std::string& language) const {
    const std::optional<i18n::Lang> lang = enumFromName<i18n::Lang>(language);
    if (!lang)
        throw Error(fmt::format("unknown language '{}' (expected {})", language,
                                fmt::join(namesOf<i18n::Lang>(), ", ")));
    const std::shared_ptr<const Scene> scene = state_->at(time.value_or(0.0));
    return explanationText(scene->description(), explainPixel(*scene, x, y, width, height), *lang);
}

std::string SceneDocument::explainJson(int x, int y, std::optional<int> width,
                                       std::optional<int> height,
                                       std::optional<double> time) const {
    const std::shared_ptr<const Scene> scene = state_->at(time.value_or(0.0));
    return dumpJson(
        explanationJson(scene->description(), explainPixel(*scene, x, y, width, height)));
}

std::string evaluateProbe(const std::string& probe, const std::string& name) {
    return dumpJson(probeJson(loadProbeString(probe, name)));
}

}  // namespace illum
