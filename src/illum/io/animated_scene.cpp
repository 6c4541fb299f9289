// SPDX-License-Identifier: Apache-2.0
// Keyframed scene files (animated_scene.h, docs/animation.md): finding the keyed values in
// the tree, checking them, interpolating them, and reading the scene at a time.

#include "illum/io/animated_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "illum/io/load_limits.h"
#include "illum/io/model_yaml.h"
#include "illum/io/scene_yaml_parts.h"
#include "illum/util/file_text.h"

namespace illum {

using namespace illum::yaml;
using namespace illum::scene_yaml;

namespace {

constexpr double kMaxDuration = 86400.0;  // a day
constexpr double kMaxFps = 1000.0;
constexpr int kMaxFrames = 1000000;

// The values that may be keyed, by path ("*": any list index or material name). Names and
// flags (the model's switches, a light's attenuation, ...) take step interpolation only.
constexpr std::array<const char*, 53> kAnimatable = {"camera.eye",
                                                     "camera.look_at",
                                                     "camera.up",
                                                     "camera.fov_y",
                                                     "camera.height",
                                                     "ambient",
                                                     "background",
                                                     "ior",
                                                     "lights.*.position",
                                                     "lights.*.direction",
                                                     "lights.*.intensity",
                                                     "lights.*.attenuation",
                                                     "lights.*.kc",
                                                     "lights.*.kl",
                                                     "lights.*.kq",
                                                     "lights.*.cutoff",
                                                     "lights.*.exponent",
                                                     "materials.*.ka",
                                                     "materials.*.kd",
                                                     "materials.*.ks",
                                                     "materials.*.n",
                                                     "materials.*.color",
                                                     "materials.*.specular_color",
                                                     "materials.*.kr",
                                                     "materials.*.kt",
                                                     "materials.*.ior",
                                                     "materials.*.transmission_color",
                                                     "materials.*.emission",
                                                     "materials.*.opacity",
                                                     "materials.*.fresnel",
                                                     "materials.*.specular_weight",
                                                     "model.specular",
                                                     "model.viewer",
                                                     "model.terms",
                                                     "model.shadows",
                                                     "model.max_depth",
                                                     "model.shading",
                                                     "depth_cue.front",
                                                     "depth_cue.back",
                                                     "depth_cue.sf",
                                                     "depth_cue.sb",
                                                     "depth_cue.color",
                                                     "depth_cue.radial",
                                                     "objects.*.center",
                                                     "objects.*.radius",
                                                     "objects.*.point",
                                                     "objects.*.normal",
                                                     "objects.*.min",
                                                     "objects.*.max",
                                                     "objects.*.size",
                                                     "objects.*.transform.*.rotate",
                                                     "objects.*.transform.*.translate",
                                                     "objects.*.transform.*.scale"};

bool matches(const std::string& pattern, const std::vector<std::string>& path) {
    std::size_t at = 0;
    for (const std::string& segment : path) {
        if (at > pattern.size()) return false;
        const std::size_t dot = std::min(pattern.find('.', at), pattern.size());
        const std::string_view want(pattern.data() + at, dot - at);
        if (want != "*" && want != segment) return false;
        at = dot + 1;
    }
    return at == pattern.size() + 1;
}

bool animatable(const std::vector<std::string>& path) {
    return std::any_of(kAnimatable.begin(), kAnimatable.end(),
                       [&](const char* p) { return matches(p, path); });
}

std::string joined(const std::vector<std::string>& path) {
    std::string out;
    for (const std::string& s : path) out += (out.empty() ? "" : ".") + s;
    return out;
}

// A mapping that looks like a keyed value: `keys` with a list, and nothing but
// `interpolation` beside it.
bool looksKeyed(const YAML::Node& node) {
    if (!node.IsMap() || !node["keys"]) return false;
    for (const auto& entry : node) {
        if (!entry.first.IsScalar()) return false;
        const std::string& k = entry.first.Scalar();
        if (k != "keys" && k != "interpolation") return false;
    }
    return true;
}

std::optional<double> numberOf(const YAML::Node& node, const Source& file) {
    if (!node.IsScalar()) return std::nullopt;
    try {
        return readNumber(node, file);
    } catch (const Error&) {
        return std::nullopt;
    }
}

struct Key {
    double time = 0.0;
    YAML::Node value;             // as written, with its position
    std::vector<double> numbers;  // numeric values: the numbers
};

struct Track {
    std::string path;
    std::vector<std::string> parts;  // the path's keys and indices
    YAML::Node holder;               // the mapping or list the keyed value stands in
    std::string key;                 // its key there, or
    std::size_t index = 0;
    bool inList = false;
    YAML::Node keyed;    // the {keys, interpolation} mapping, as it stands in the tree
    YAML::Node home;     // another node holding the keyed mapping, to put it back
    YAML::Node between;  // the value between keys: its numbers rewritten for each time
    Interpolation interpolation = Interpolation::linear;
    std::vector<Key> keys;
    bool numeric = true;
    bool list = false;  // values written as lists (vectors, colours), not scalars
    int object = -1;    // objects.N: N

    // yaml-cpp's assignment makes the slot's node share `value`'s data (neither node is
    // copied), so that the value keeps its position for errors.
    void set(const YAML::Node& value) const {
        YAML::Node slot = inList ? holder[index] : holder[key];
        slot = value;
    }
};

// Puts every keyed mapping back in its place when it goes out of scope (after a read that
// put values there), so that the tree is the file's again, also after an error.
struct KeysPutBack {
    const std::vector<Track>& tracks;
    ~KeysPutBack() {
        for (const Track& t : tracks) t.set(t.home);
    }
};

Track readTrack(const YAML::Node& keyed, const std::vector<std::string>& path, const Source& file,
                const std::optional<AnimationSettings>& animation) {
    Track track;
    track.path = joined(path);
    track.parts = path;
    track.keyed = keyed;
    if (!animation)
        fail(keyed, file,
             fmt::format("'{}' has keys, but the scene has no 'animation: {{duration: SECONDS, "
                         "fps: N}}'",
                         track.path));
    const MapReader map(keyed, file, "keyed value", {"keys", "interpolation"});
    if (map.has("interpolation"))
        track.interpolation = readEnum<Interpolation>(map.get("interpolation"), file);
    const YAML::Node keys = map.get("keys");
    require(keys.IsSequence() && keys.size() > 0, keys, file,
            "keys must be a list of [time, value], e.g. [[0, 1.0], [2, 5.0]]");
    std::optional<std::size_t> width;
    for (const YAML::Node& entry : keys) {
        require(entry.IsSequence() && entry.size() == 2, entry, file,
                "each key is [time, value], e.g. [0.5, [1, 2, 3]]");
        Key k;
        k.time = readNumber(entry[0], file);
        k.value = entry[1];
        require(k.time >= 0.0 && k.time <= animation->duration, entry[0], file,
                fmt::format("the key's time {} s is outside the animation, [0, {}] s", k.time,
                            animation->duration));
        if (!track.keys.empty())
            require(k.time > track.keys.back().time, entry[0], file,
                    fmt::format("keys must be in increasing time: {} s after {} s", k.time,
                                track.keys.back().time));
        const YAML::Node& v = k.value;
        bool numeric = false;
        bool list = false;
        if (const auto x = numberOf(v, file)) {
            numeric = true;
            k.numbers = {*x};
        } else if (v.IsSequence() && v.size() > 0) {
            numeric = list = true;
            for (const YAML::Node& item : v) {
                const auto c = numberOf(item, file);
                if (!c) {
                    numeric = false;
                    break;
                }
                k.numbers.push_back(*c);
            }
        }
        if (!numeric) {
            // A name, a flag or a list of names (model.terms): held until the next key.
            require(v.IsScalar() || v.IsSequence(), v, file,
                    "a key's value is a number, a list of numbers, or (stepwise) a name");
            require(track.interpolation == Interpolation::step, v, file,
                    fmt::format("{} is not a number: names and flags change only stepwise "
                                "(interpolation: step)",
                                v.IsScalar() ? "'" + v.Scalar() + "'" : "the list"));
        }
        if (track.keys.empty()) {
            track.numeric = numeric;
            track.list = list;
            if (numeric) width = k.numbers.size();
        } else {
            const bool sameShape = numeric == track.numeric && list == track.list &&
                                   (!numeric || k.numbers.size() == *width);
            require(
                sameShape, v, file,
                numeric && track.numeric
                    ? fmt::format("every key of '{}' has the same shape: {} here, {} in "
                                  "the first key",
                                  track.path,
                                  list ? fmt::format("{} numbers", k.numbers.size()) : "a number",
                                  track.list ? fmt::format("{} numbers", *width) : "a number")
                    : fmt::format("every key of '{}' is a number, or every key a name",
                                  track.path));
        }
        track.keys.push_back(std::move(k));
    }
    if (path.size() >= 2 && path[0] == "objects") track.object = std::stoi(path[1]);
    if (track.numeric) {
        // Parsed once at the keyed value's position, so that an error in between keys
        // points there.
        const YAML::Mark mark = keyed.Mark();
        const std::string text =
            track.list ? fmt::format("[{}]", fmt::join(track.keys.front().numbers, ", "))
                       : fmt::format("{}", track.keys.front().numbers.front());
        track.between =
            YAML::Load(std::string(static_cast<std::size_t>(std::max(mark.line, 0)), '\n') +
                       std::string(static_cast<std::size_t>(std::max(mark.column, 0)), ' ') + text);
    }
    return track;
}

// Every keyed value under `node`, whose path is `path`.
void findTracks(const YAML::Node& node, std::vector<std::string>& path, const Source& file,
                const std::optional<AnimationSettings>& animation, std::vector<Track>& tracks) {
    // The walk sees aliases expanded (bounded when parsed, yaml_reader.cpp): Ctrl-C and
    // SIGTERM stop it all the same.
    checkCancelled(loadLimits(), file.file);
    const auto visit = [&](const YAML::Node& holder, const YAML::Node& child, bool inList,
                           const std::string& key, std::size_t index) {
        path.push_back(inList ? std::to_string(index) : key);
        if (looksKeyed(child) && (animatable(path) || child["keys"].IsSequence())) {
            if (!animatable(path))
                fail(child, file,
                     fmt::format("'{}' cannot be animated: keys are for the camera, lights, "
                                 "materials, model, depth_cue and the objects' placement "
                                 "(docs/animation.md)",
                                 joined(path)));
            Track track = readTrack(child, path, file, animation);
            // A node of its own whose data is the keyed mapping's: assigning to `home` would
            // only rebind it, so the node is kept through a second handle.
            YAML::Node own(YAML::NodeType::Null);
            track.home = own;
            own = child;
            track.holder = holder;
            track.inList = inList;
            track.key = key;
            track.index = index;
            tracks.push_back(std::move(track));
        } else if (child.IsMap() || child.IsSequence()) {
            findTracks(child, path, file, animation, tracks);
        }
        path.pop_back();
    };
    if (node.IsMap()) {
        for (const auto& entry : node) {
            if (!entry.first.IsScalar()) continue;  // the reader reports it
            if (path.empty() && entry.first.Scalar() == "animation") continue;
            visit(node, entry.second, false, entry.first.Scalar(), 0);
        }
    } else if (node.IsSequence()) {
        for (std::size_t i = 0; i < node.size(); ++i) visit(node, node[i], true, "", i);
    }
}

AnimationSettings readAnimation(const YAML::Node& node, const Source& file) {
    const MapReader map(node, file, "animation", {"duration", "fps", "loop"});
    AnimationSettings a;
    a.duration = readNumber(map.require("duration"), file);
    require(a.duration > 0.0 && a.duration <= kMaxDuration, map.get("duration"), file,
            fmt::format("duration must be in (0, {}] seconds (got {})", kMaxDuration, a.duration));
    if (map.has("fps")) {
        a.fps = readNumber(map.get("fps"), file);
        require(a.fps > 0.0 && a.fps <= kMaxFps, map.get("fps"), file,
                fmt::format("fps must be in (0, {}] (got {})", kMaxFps, a.fps));
    }
    if (map.has("loop")) a.loop = readBool(map.get("loop"), file);
    const double frames = a.duration * a.fps;
    require(frames <= kMaxFrames, node, file,
            fmt::format("duration × fps makes {} frames; at most {}", std::floor(frames) + 1,
                        kMaxFrames));
    return a;
}

// Monotone cubic Hermite tangents (Fritsch–Butland): zero at an extremum and at both ends,
// the weighted harmonic mean of the neighbouring slopes elsewhere.
double tangent(const std::vector<double>& times, const std::vector<double>& y, std::size_t i) {
    if (i == 0 || i + 1 == times.size()) return 0.0;
    const double h0 = times[i] - times[i - 1];
    const double h1 = times[i + 1] - times[i];
    const double d0 = (y[i] - y[i - 1]) / h0;
    const double d1 = (y[i + 1] - y[i]) / h1;
    if (d0 * d1 <= 0.0) return 0.0;
    const double w1 = 2.0 * h1 + h0;
    const double w2 = h1 + 2.0 * h0;
    return (w1 + w2) / (w1 / d0 + w2 / d1);
}

}  // namespace

int AnimationSettings::frameCount() const {
    if (duration <= 0.0) return 1;
    // Frames at k / fps within [0, duration] (within [0, duration) for a loop); a product a
    // rounding error short of a whole number counts as that number.
    const double frames = duration * fps;
    const double whole = std::round(frames);
    const bool exact = std::abs(frames - whole) <= 1e-9 * std::max(1.0, frames);
    if (loop) return std::max(1, static_cast<int>(exact ? whole : std::ceil(frames)));
    return static_cast<int>(exact ? whole : std::floor(frames)) + 1;
}

std::vector<double> interpolate(Interpolation interpolation, const std::vector<double>& times,
                                const std::vector<std::vector<double>>& values, double t) {
    const std::size_t n = times.size();
    if (n == 1 || t <= times.front()) return values.front();
    if (t >= times.back()) return values.back();
    // The segment [times[i], times[i + 1]) holding t.
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) -
        1;
    if (interpolation == Interpolation::step) return values[i];
    const double h = times[i + 1] - times[i];
    const double s = (t - times[i]) / h;
    std::vector<double> out(values[i].size());
    for (std::size_t c = 0; c < out.size(); ++c) {
        const double a = values[i][c];
        const double b = values[i + 1][c];
        if (interpolation == Interpolation::linear) {
            out[c] = a + (b - a) * s;
            continue;
        }
        std::vector<double> y(n);
        for (std::size_t k = 0; k < n; ++k) y[k] = values[k][c];
        const double m0 = tangent(times, y, i);
        const double m1 = tangent(times, y, i + 1);
        const double s2 = s * s;
        const double s3 = s2 * s;
        out[c] = (2 * s3 - 3 * s2 + 1) * a + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * b +
                 (s3 - s2) * h * m1;
    }
    return out;
}

struct AnimatedScene::Impl {
    YAML::Node root;  // overrides applied; the keyed values in place between reads
    Source source;
    std::string name;
    std::optional<AnimationSettings> animation;
    AnimationSettings settings;         // `animation`, or a still scene's
    mutable std::vector<Track> tracks;  // their `between` values change under the mutex
    mutable std::mutex mutex;           // at() swaps values into the shared tree
    // The meshes and textures of the first read, and those read before the scene (a model
    // whose scene is generated), so that the file caches keep them between reads (an OBJ is
    // read once for every frame).
    mutable std::vector<std::shared_ptr<const void>> held;
    mutable bool firstRead = true;

    explicit Impl(Source s) : source(std::move(s)) {}

    // The value of `track` at `time`: a key's own node at a key's time (its position for
    // errors), else a node parsed at the keyed value's position.
    YAML::Node valueAt(Track& track, double time) const {
        const auto exact = std::find_if(track.keys.begin(), track.keys.end(),
                                        [&](const Key& k) { return k.time == time; });
        if (exact != track.keys.end()) return exact->value;
        if (!track.numeric || track.interpolation == Interpolation::step ||
            track.keys.size() == 1 || time <= track.keys.front().time ||
            time >= track.keys.back().time) {
            // Held: the last key at or before `time` (the first before it).
            std::size_t i = 0;
            while (i + 1 < track.keys.size() && track.keys[i + 1].time <= time) ++i;
            return track.keys[i].value;
        }
        std::vector<double> times;
        std::vector<std::vector<double>> values;
        for (const Key& k : track.keys) {
            times.push_back(k.time);
            values.push_back(k.numbers);
        }
        const std::vector<double> v = interpolate(track.interpolation, times, values, time);
        // Shortest round-trip text: the reader gets back exactly these doubles.
        if (track.list) {
            for (std::size_t c = 0; c < v.size(); ++c) track.between[c] = fmt::format("{}", v[c]);
        } else {
            track.between = fmt::format("{}", v.front());
        }
        return track.between;
    }

    // Checks every key's value where it stands: each in turn put in its place, every other
    // keyed value at its value at time 0, and the part of the scene holding it (a light, a
    // material, the camera, an object, ...) read as the scene reader reads it. A file of many
    // keys so costs one read of a part per key, not one read of the whole scene per key time.
    // `base`: the scene at time 0 (its materials, for the objects' references).
    void checkKeys(const SceneDescription& base) const {
        const std::lock_guard<std::mutex> lock(mutex);
        for (Track& t : tracks) t.set(valueAt(t, 0.0));
        const KeysPutBack restore{tracks};
        for (Track& t : tracks) {
            for (const Key& k : t.keys) {
                t.set(k.value);
                checkPart(t.parts, base);
            }
            t.set(valueAt(t, 0.0));
        }
    }

    // Reads the part of the scene that `parts` (a keyed value's path) stands in.
    void checkPart(const std::vector<std::string>& parts, const SceneDescription& base) const {
        const YAML::Node section = root[parts[0]];
        if (parts[0] == "camera") {
            (void)readCamera(section, source);
        } else if (parts[0] == "lights") {
            (void)readLight(section[std::stoul(parts[1])], source);
        } else if (parts[0] == "materials") {
            std::array<std::optional<YAML::Node>, 5> maps;
            (void)readMaterial(section[parts[1]], source, &maps);
        } else if (parts[0] == "model") {
            SceneDescription scratch;
            readModel(section, scratch, source);
        } else if (parts[0] == "depth_cue") {
            (void)readDepthCue(section, source);
        } else if (parts[0] == "objects") {
            SceneDescription scratch;
            scratch.materialNames = base.materialNames;
            scratch.materials = base.materials;
            scratch.materialMaps = base.materialMaps;
            (void)readObject(section[std::stoul(parts[1])], scratch, source);
        } else {
            SceneDescription scratch;
            readTopLevelValue(parts[0], section, scratch, source);
        }
    }

    SceneDescription read(double time) const {
        const std::lock_guard<std::mutex> lock(mutex);
        for (Track& t : tracks) t.set(valueAt(t, time));
        const KeysPutBack restore{tracks};
        SceneDescription scene = readSceneTree(root, source);
        scene.name = name;
        if (firstRead) {
            firstRead = false;
            for (const ObjectDescription& o : scene.objects)
                if (o.mesh) held.push_back(o.mesh);
            for (const MaterialMaps& m : scene.materialMaps)
                for (const TextureMap* map :
                     {&m.ambient, &m.diffuse, &m.specular, &m.opacity, &m.emission})
                    if (map->texture) held.push_back(map->texture);
        }
        for (const Track& t : tracks)
            if (t.object >= 0 && static_cast<std::size_t>(t.object) < scene.objects.size())
                scene.objects[static_cast<std::size_t>(t.object)].dynamic = true;
        return scene;
    }
};

namespace {

// The tree read and checked: overrides applied, keyed values found, every key's value read
// where it stands (the scene at each key's time).
std::shared_ptr<AnimatedScene::Impl> prepared(YAML::Node root, Source source, std::string name) {
    if (root.IsNull()) fail(root, source, "the scene is empty");
    applyOverrides(root, source);
    auto impl = std::make_shared<AnimatedScene::Impl>(std::move(source));
    impl->root = root;
    impl->name = std::move(name);
    const Source& file = impl->source;
    if (root.IsMap() && root["animation"]) {
        impl->animation = readAnimation(root["animation"], file);
        impl->settings = *impl->animation;
    }
    std::vector<std::string> path;
    findTracks(root, path, file, impl->animation, impl->tracks);
    if (!impl->tracks.empty()) impl->checkKeys(impl->read(0.0));
    return impl;
}

}  // namespace

AnimatedScene::AnimatedScene(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

AnimatedScene AnimatedScene::fromString(const std::string& text, const std::string& name,
                                        const std::vector<std::string>& overrides) {
    return AnimatedScene(
        prepared(loadString(text, name), textSource(text, name, overrides), stem(name)));
}

AnimatedScene AnimatedScene::fromFile(const std::string& path,
                                      const std::vector<std::string>& overrides) {
    return fromString(readFileText(path, "the scene file"), path, overrides);
}

AnimatedScene AnimatedScene::withDefaults(const std::string& defaults,
                                          const std::string& defaultsName,
                                          const std::string& overlayPath,
                                          const std::vector<std::string>& overrides,
                                          std::shared_ptr<const void> readBefore) {
    auto [root, source] = scene_yaml::withDefaults(defaults, defaultsName, overlayPath, overrides);
    std::shared_ptr<Impl> impl = prepared(root, std::move(source), stem(defaultsName));
    if (readBefore) impl->held.push_back(std::move(readBefore));
    return AnimatedScene(std::move(impl));
}

bool AnimatedScene::animated() const { return impl_->animation.has_value(); }

const AnimationSettings& AnimatedScene::animation() const { return impl_->settings; }

std::vector<std::string> AnimatedScene::animatedPaths() const {
    std::vector<std::string> out;
    for (const Track& t : impl_->tracks) out.push_back(t.path);
    return out;
}

SceneDescription AnimatedScene::at(double time) const {
    const double end = impl_->settings.duration;
    if (!std::isfinite(time) || time < 0.0 || time > end)
        throw Error(
            impl_->animation
                ? fmt::format("the time {} s is outside the animation, [0, {}] s", time, end)
                : fmt::format("the time {} s: the scene is not animated (only 0)", time));
    try {
        return impl_->read(time);
    } catch (const Error& e) {
        if (impl_->tracks.empty()) throw;
        throw Error(e.location(), fmt::format("{} (at t = {} s)", e.message(), time));
    }
}

std::string AnimatedScene::exportText() const {
    const std::lock_guard<std::mutex> lock(impl_->mutex);
    return exportTree(YAML::Clone(impl_->root), impl_->source);
}

}  // namespace illum
