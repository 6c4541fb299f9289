// SPDX-License-Identifier: Apache-2.0
#include "illum/serve/viewer_api.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <optional>
#include <set>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "illum/i18n/catalog.h"
#include "illum/image/aov.h"
#include "illum/image/srgb.h"
#include "illum/io/scene_yaml.h"
#include "illum/io/yaml_reader.h"
#include "illum/output/image_io.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"
#include "illum/scene/scene_data.h"

namespace illum {

using nlohmann::json;

namespace {

// A request the API refuses: the HTTP status and the JSON body {error, message, path?}.
struct Failure {
    int status;
    json body;
};

[[noreturn]] void refuse(int status, const std::string& message, const std::string& path = {}) {
    json body = {{"error", message}, {"message", message}};
    if (!path.empty()) body["path"] = path;
    throw Failure{status, std::move(body)};
}

// An Error from the model: 400 with its message; an override's names the override's path,
// so that the page can show it beside the control that made it.
Failure fromError(const Error& e) {
    json body = {{"error", e.what()}, {"message", e.message()}};
    if (isOverrideError(e)) {
        const std::string& spec = e.location().file;  // "--set path=value"
        const std::size_t eq = spec.find('=');
        body["path"] = spec.substr(6, eq == std::string::npos ? std::string::npos : eq - 6);
    }
    return Failure{400, std::move(body)};
}

ApiReply jsonReply(int status, const json& body) {
    ApiReply r;
    r.status = status;
    r.body = body.dump(-1, ' ', false, json::error_handler_t::replace);
    return r;
}

json rgb(const Rgb& c) { return json::array({c.r, c.g, c.b}); }
json vec(const Vec3& v) { return json::array({v.x, v.y, v.z}); }

// The names each choice of the page offers, from the enums' tables (util/enum_names.h), in
// their order: the page spells none of them.
json options() {
    return {{"specular", namesOf<SpecularModel>()},
            {"shading", namesOf<ShadingMode>()},
            {"attenuation", namesOf<AttenuationMode>()},
            {"light_types", namesOf<LightType>()},
            {"aovs", namesOf<Aov>()},
            {"encoding", namesOf<Encoding>()},
            {"viewer", namesOf<ViewerKind>()},
            {"projection", namesOf<Projection>()}};
}

// The animation's settings and what it keys, for the page's timeline; null for a still scene.
json animationOf(const SceneDocument& doc) {
    if (!doc.animated()) return nullptr;
    return {{"duration", doc.duration()},
            {"fps", doc.fps()},
            {"loop", doc.loops()},
            {"frame_count", doc.frameCount()},
            {"paths", doc.animatedPaths()}};
}

// The scene as the page's controls need it: every value with the path `--set` reaches it by,
// as it is at `time` (`scene` is the document's scene at that time).
json describe(const SceneDocument& doc, const Scene& scene, double time) {
    const SceneDescription& d = scene.description();
    json materials = json::array();
    for (std::size_t i = 0; i < d.materials.size(); ++i) {
        const Material& m = d.materials[i];
        const std::string& name = d.materialNames[i];
        materials.push_back({{"name", name},
                             {"path", "materials." + name},
                             // A dot in the name cannot be reached by a path.
                             {"editable", name.find('.') == std::string::npos && !name.empty()},
                             {"ka", rgb(m.ambient)},
                             {"kd", rgb(m.diffuse)},
                             {"ks", rgb(m.specular)},
                             {"n", rgb(m.shininess)},
                             {"color", rgb(m.diffuseColor)},
                             {"specular_color", rgb(m.specularColor)},
                             {"kr", rgb(m.reflection)},
                             {"kt", rgb(m.transmission)},
                             {"ior", m.ior},
                             {"opacity", m.opacity}});
    }
    json lights = json::array();
    for (std::size_t i = 0; i < d.lights.size(); ++i) {
        const Light& l = d.lights[i];
        json light = {{"path", fmt::format("lights.{}", i)},
                      {"type", std::string(nameOf(l.type))},
                      {"intensity", rgb(l.intensity)},
                      {"attenuation", std::string(nameOf(l.attenuation))},
                      {"kc", l.constant},
                      {"kl", l.linear},
                      {"kq", l.quadratic}};
        if (l.type != LightType::directional) light["position"] = vec(l.position);
        if (l.type != LightType::point) light["direction"] = vec(l.direction);
        if (l.type == LightType::spot) {
            light["cutoff"] = l.cutoffDegrees;
            light["exponent"] = l.spotExponent;
        }
        lights.push_back(std::move(light));
    }
    json terms = json::array();
    if (d.model.ambient) terms.push_back("ambient");
    if (d.model.diffuse) terms.push_back("diffuse");
    if (d.model.specular) terms.push_back("specular");
    const CameraDescription& c = d.camera;
    json depthCue = nullptr;
    if (d.depthCue)
        depthCue = {{"front", d.depthCue->front},      {"back", d.depthCue->back},
                    {"sf", d.depthCue->frontScale},    {"sb", d.depthCue->backScale},
                    {"color", rgb(d.depthCue->color)}, {"radial", d.depthCue->radial}};
    // Where the objects are, for the orbit's centre and the lights' slider ranges.
    const detail::Geometry& g = *scene.data().geometry;
    Vec3 center = c.lookAt;
    double radius = 0.5 * glm::length(c.eye - c.lookAt);
    if (g.lo.x <= g.hi.x) {
        center = 0.5 * (g.lo + g.hi);
        radius = std::max(0.5 * glm::length(g.hi - g.lo), 1e-6);
    }
    json warnings = json::array();
    for (const Warning& w : d.warnings) warnings.push_back(toString(w));
    return {{"name", d.name},
            {"materials", std::move(materials)},
            {"lights", std::move(lights)},
            {"ambient", rgb(d.ambient)},
            {"background", rgb(d.background)},
            {"model",
             {{"specular", std::string(nameOf(d.model.specularModel))},
              {"viewer",
               std::string(nameOf(d.infiniteViewer ? ViewerKind::infinite : ViewerKind::local))},
              {"shading", std::string(nameOf(d.shading))},
              {"terms", std::move(terms)},
              {"shadows", d.shadows},
              {"max_depth", d.maxDepth}}},
            {"camera",
             {{"type", std::string(nameOf(c.orthographic ? Projection::orthographic
                                                         : Projection::perspective))},
              {"eye", vec(c.eye)},
              {"look_at", vec(c.lookAt)},
              {"up", vec(c.up)},
              {"fov_y", c.fovY},
              {"height", c.height}}},
            {"depth_cue", std::move(depthCue)},
            {"output",
             {{"width", d.output.width},
              {"height", d.output.height},
              {"samples", d.output.samples},
              {"encoding", std::string(nameOf(d.output.encoding))}}},
            {"bounds", {{"center", vec(center)}, {"radius", radius}}},
            {"meshes",
             std::any_of(d.objects.begin(), d.objects.end(),
                         [](const ObjectDescription& o) { return o.type == ObjectType::mesh; })},
            {"animation", animationOf(doc)},
            {"time", time},
            {"options", options()},
            {"srgb_to_linear", srgbDecodeTable()},
            {"warnings", std::move(warnings)}};
}

std::optional<int> readSize(const json& request, const char* key, int low, int high) {
    const auto it = request.find(key);
    if (it == request.end() || it->is_null()) return std::nullopt;
    if (!it->is_number_integer()) refuse(400, fmt::format("'{}' must be an integer", key), key);
    const auto v = it->get<long long>();
    if (v < low || v > high)
        refuse(400, fmt::format("'{}' must be in [{}, {}] (got {})", key, low, high, v), key);
    return static_cast<int>(v);
}

}  // namespace

struct ViewerApi::Request {
    std::vector<std::string> overrides;  ///< "path=value", value as YAML
    std::optional<int> width, height, samples;
    std::string view = "image";
    std::string channel;
    std::uint64_t seq = 0;  ///< the page's request number on its channel (0: arrival order)
    bool rgba = false;      ///< raw 8-bit RGBA rows instead of a PNG
    bool fastPng = false;   ///< the PNG compressed less (live frames)
    int x = 0, y = 0;
    std::optional<double> time;  ///< seconds into the animation (absent: 0)
    std::string lang = "en";     ///< of an explanation's text
};

ViewerApi::ViewerApi(SceneDocument scene, ViewerLimits limits, std::string language)
    : base_(std::move(scene)),
      limits_(std::move(limits)),
      language_(std::move(language)),
      last_(base_) {
    if (!language_.empty() && !enumFromName<i18n::Lang>(language_))
        throw Error(fmt::format("unknown language '{}' (expected {})", language_,
                                yaml::nameList(namesOf<i18n::Lang>(), " or ")));
    json j = describe(base_, detail::sceneOf(base_), 0.0);
    j["language"] = language_.empty() ? json(nullptr) : json(language_);
    sceneJson_ = j.dump(-1, ' ', false, json::error_handler_t::replace);
}

ViewerApi::Request ViewerApi::parse(const std::string& body, bool image, bool pixel,
                                    bool timed) const {
    json request;
    try {
        request = json::parse(body);
    } catch (const json::parse_error& e) {
        refuse(400, fmt::format("the request is not JSON: {}", e.what()));
    }
    if (!request.is_object()) refuse(400, "the request must be a JSON object");
    std::set<std::string> known = {"overrides"};
    if (image) known.insert({"width", "height", "samples", "view", "channel", "seq", "format"});
    if (pixel) known.insert({"x", "y", "width", "height", "lang"});
    if (timed) known.insert("time");
    for (const auto& [key, value] : request.items())
        if (!known.count(key)) {
            std::string list;
            for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
            refuse(400, fmt::format("unknown field '{}' (expected {})", key, list), key);
        }
    Request r;
    if (const auto it = request.find("overrides"); it != request.end()) {
        if (!it->is_array()) refuse(400, "'overrides' must be a list of [path, value] pairs");
        if (it->size() > static_cast<std::size_t>(limits_.maxOverrides))
            refuse(400, fmt::format("at most {} overrides", limits_.maxOverrides));
        for (const json& entry : *it) {
            if (!entry.is_array() || entry.size() != 2 || !entry[0].is_string())
                refuse(400, "each override must be [path, value], the path a string");
            const std::string path = entry[0].get<std::string>();
            if (path.empty() || path.find_first_of("=\n\r") != std::string::npos)
                refuse(400, fmt::format("bad override path '{}'", path), path);
            // JSON is YAML's flow syntax: the value goes to the loader as it came.
            r.overrides.push_back(path + "=" +
                                  entry[1].dump(-1, ' ', false, json::error_handler_t::replace));
        }
    }
    if (const auto it = request.find("time"); timed && it != request.end() && !it->is_null()) {
        if (!it->is_number() || !std::isfinite(it->get<double>()))
            refuse(400, "'time' must be a number of seconds", "time");
        r.time = it->get<double>();
    }
    if (image || pixel) {
        r.width = readSize(request, "width", 1, limits_.maxSide);
        r.height = readSize(request, "height", 1, limits_.maxSide);
    }
    if (image) {
        r.samples = readSize(request, "samples", 1, limits_.maxSamples);
        if (const auto it = request.find("view"); it != request.end()) {
            if (!it->is_string()) refuse(400, "'view' must be a string", "view");
            r.view = it->get<std::string>();
            if (r.view != "image" && !parseAov(r.view)) {
                std::vector<std::string> views = namesOf<Aov>();
                views.insert(views.begin(), "image");
                refuse(400,
                       fmt::format("unknown view '{}' (expected {})", r.view,
                                   yaml::nameList(views, " or ")),
                       "view");
            }
        }
        if (const auto it = request.find("channel"); it != request.end()) {
            if (!it->is_string() || it->get<std::string>().size() > 64)
                refuse(400, "'channel' must be a string of at most 64 characters", "channel");
            r.channel = it->get<std::string>();
        }
        if (const auto it = request.find("format"); it != request.end()) {
            if (!it->is_string() || (*it != "png" && *it != "png-fast" && *it != "rgba"))
                refuse(400, "'format' must be \"png\", \"png-fast\" or \"rgba\"", "format");
            r.rgba = *it == "rgba";
            r.fastPng = *it == "png-fast";
        }
        if (const auto it = request.find("seq"); it != request.end()) {
            if (!it->is_number_unsigned()) refuse(400, "'seq' must be a whole number", "seq");
            r.seq = it->get<std::uint64_t>();
        }
    }
    if (pixel) {
        if (const auto it = request.find("lang"); it != request.end()) {
            if (!it->is_string() || !enumFromName<i18n::Lang>(it->get<std::string>()))
                refuse(
                    400,
                    fmt::format("'lang' must be {}", yaml::nameList(namesOf<i18n::Lang>(), " or ")),
                    "lang");
            r.lang = it->get<std::string>();
        }
        for (const char* key : {"x", "y"}) {
            const auto it = request.find(key);
            if (it == request.end() || !it->is_number_integer())
                refuse(400, fmt::format("'{}' must be an integer pixel coordinate", key), key);
        }
        const auto x = request["x"].get<long long>();
        const auto y = request["y"].get<long long>();
        if (x < 0 || y < 0 || x > limits_.maxSide || y > limits_.maxSide)
            refuse(400, fmt::format("pixel ({}, {}) is outside the image", x, y));
        r.x = static_cast<int>(x);
        r.y = static_cast<int>(y);
    }
    return r;
}

LoadLimits ViewerApi::requestLimits() const {
    LoadLimits l = loadLimits();
    l.files = limits_.files.get();
    return l;
}

SceneDocument ViewerApi::documentFor(const Request& request) {
    const ScopedLoadLimits scope(requestLimits());
    SceneDocument previous = [&] {
        const std::lock_guard<std::mutex> lock(cacheMutex_);
        return last_;
    }();
    try {
        // The page's edits go on top of the overrides the server was started with.
        std::vector<std::string> all = base_.overrides();
        all.insert(all.end(), request.overrides.begin(), request.overrides.end());
        SceneDocument doc = previous.withOverrides(std::move(all));
        const std::lock_guard<std::mutex> lock(cacheMutex_);
        last_ = doc;
        return doc;
    } catch (const Error& e) {
        throw fromError(e);
    }
}

std::shared_ptr<const Scene> ViewerApi::frameOf(const SceneDocument& doc,
                                                const std::optional<double>& time) const {
    const ScopedLoadLimits scope(requestLimits());
    try {
        return detail::sceneAt(doc, time.value_or(0.0));
    } catch (const Error& e) {
        // An override's error names the override; any other (outside the animation, or a
        // value in between keys the model rejects) is the time's.
        Failure f = fromError(e);
        if (!f.body.contains("path")) f.body["path"] = "time";
        throw f;
    }
}

ApiReply ViewerApi::scene() const {
    ApiReply r;
    r.body = sceneJson_;
    return r;
}

ApiReply ViewerApi::sceneAt(const std::string& body) {
    try {
        const Request request = parse(body, false, false, true);
        const SceneDocument doc = documentFor(request);
        const std::shared_ptr<const Scene> scene = frameOf(doc, request.time);
        json j = describe(doc, *scene, request.time.value_or(0.0));
        j["language"] = language_.empty() ? json(nullptr) : json(language_);
        return jsonReply(200, j);
    } catch (const Failure& f) {
        return jsonReply(f.status, f.body);
    }
}

ApiReply ViewerApi::render(const std::string& body) {
    try {
        return renderRequest(parse(body, true, false, true));
    } catch (const Failure& f) {
        return jsonReply(f.status, f.body);
    }
}

ApiReply ViewerApi::renderRequest(const Request& request) {
    const auto cancel = std::make_shared<std::atomic<bool>>(false);
    if (!request.channel.empty()) {
        {
            const std::lock_guard<std::mutex> lock(channelMutex_);
            if (!channels_.count(request.channel) &&
                channels_.size() >= static_cast<std::size_t>(limits_.maxChannels))
                refuse(400, fmt::format("at most {} channels", limits_.maxChannels), "channel");
            Channel& c = channels_[request.channel];
            // Requests can arrive out of order (each on its own connection): one older than
            // the newest seen is dropped, and never cancels a newer one.
            if (request.seq != 0 && request.seq <= c.latest) {
                ++rendersCancelled_;
                return jsonReply(409, {{"error", "superseded by a newer request"},
                                       {"message", "superseded by a newer request"}});
            }
            if (c.cancel) c.cancel->store(true);
            c.cancel = cancel;
            c.latest = request.seq != 0 ? request.seq : c.latest + 1;
        }
        // Wake a superseded request waiting for the renderer, so that it leaves.
        const std::lock_guard<std::mutex> lock(slotMutex_);
        slotFree_.notify_all();
    }
    const auto superseded = [&] {
        ++rendersCancelled_;
        return jsonReply(409, {{"error", "superseded by a newer request"},
                               {"message", "superseded by a newer request"}});
    };
    using Clock = std::chrono::steady_clock;
    const auto ms = [](Clock::time_point from) {
        return std::chrono::duration<double, std::milli>(Clock::now() - from).count();
    };
    const Clock::time_point loading = Clock::now();
    const SceneDocument doc = documentFor(request);
    const std::shared_ptr<const Scene> frame = frameOf(doc, request.time);
    const Scene& scene = *frame;
    const double sceneMs = ms(loading);
    const int width = request.width.value_or(doc.width());
    const int height = request.height.value_or(doc.height());
    if (width > limits_.maxSide || height > limits_.maxSide)
        refuse(400, fmt::format("the viewer renders at most {0}×{0} (the scene asks {1}×{2}); "
                                "give width and height",
                                limits_.maxSide, width, height));
    if (request.samples.value_or(doc.samples()) > limits_.maxSamples)
        refuse(400,
               fmt::format("the viewer renders at most {} samples per pixel", limits_.maxSamples));
    {
        std::unique_lock<std::mutex> lock(slotMutex_);
        if (waiting_ >= limits_.maxWaiting) refuse(503, "busy: too many renders waiting");
        ++waiting_;
        slotFree_.wait(lock, [&] { return !rendering_ || cancel->load(); });
        --waiting_;
        if (cancel->load()) return superseded();
        rendering_ = true;
    }
    struct Release {
        ViewerApi& api;
        ~Release() {
            const std::lock_guard<std::mutex> lock(api.slotMutex_);
            api.rendering_ = false;
            api.slotFree_.notify_all();
        }
    } release{*this};

    RenderOptions options;
    options.width = width;
    options.height = height;
    options.samples = request.samples;
    options.cancel = cancel.get();
    std::optional<Aov> aov;
    if (request.view != "image") {
        aov = parseAov(request.view);
        options.aovs = {*aov};
    }
    Image& image = scratch_;  // the slot's
    struct Trim {
        Image& image;
        ~Trim() {
            if (image.pixels.size() > 3 * kKeptPixels) image = Image();
        }
    } trim{image};
    std::vector<Image> aovImages;
    RenderStats stats;
    try {
        renderInto(scene, image, options, &stats, aov ? &aovImages : nullptr);
    } catch (const Error& e) {
        if (cancel->load()) return superseded();
        throw fromError(e);
    }
    Encoding encoding = scene.description().output.encoding;
    Image& shown = aov ? aovImages.front() : image;
    if (aov) prepareAovForPng(*aov, shown, encoding);
    ApiReply r;
    r.contentType = request.rgba ? "application/octet-stream" : "image/png";
    const Clock::time_point encoding0 = Clock::now();
    if (request.rgba) {
        // The PNG's pixels, as the page's canvas takes them: no encoding here, no decoding
        // there.
        const std::vector<std::uint8_t> rgb = toRgb8(shown, encoding);
        r.body.resize(rgb.size() / 3 * 4);
        for (std::size_t p = 0, q = 0; p < rgb.size(); p += 3, q += 4) {
            r.body[q] = static_cast<char>(rgb[p]);
            r.body[q + 1] = static_cast<char>(rgb[p + 1]);
            r.body[q + 2] = static_cast<char>(rgb[p + 2]);
            r.body[q + 3] = static_cast<char>(255);
        }
    } else {
        r.body = pngBytes(shown, encoding, request.fastPng);
    }
    const double encodeMs = ms(encoding0);
    r.headers = {
        {"X-Illum-Render-Ms", fmt::format("{:.2f}", 1e3 * stats.seconds)},
        // How the pixels are encoded (an AOV's may differ from the scene's), for the page's
        // row plot, which decodes them with srgb_to_linear.
        {"X-Illum-Encoding", std::string(nameOf(encoding))},
        {"X-Illum-Scene-Ms", fmt::format("{:.2f}", sceneMs)},
        {"X-Illum-Encode-Ms", fmt::format("{:.2f}", encodeMs)},
        {"X-Illum-Width", std::to_string(width)},
        {"X-Illum-Height", std::to_string(height)},
        {"X-Illum-Geometry", scene.sharesGeometryWith(detail::sceneOf(base_)) ? "shared" : "built"},
        {"X-Illum-Time", fmt::format("{}", request.time.value_or(0.0))},
        {"Cache-Control", "no-store"}};
    return r;
}

ApiReply ViewerApi::explain(const std::string& body) {
    try {
        const Request request = parse(body, false, true, true);
        const SceneDocument doc = documentFor(request);
        (void)frameOf(doc, request.time);  // a bad time is the time's error
        try {
            const std::string text = doc.explainText(request.x, request.y, request.width,
                                                     request.height, request.time, request.lang);
            const json breakdown = json::parse(
                doc.explainJson(request.x, request.y, request.width, request.height, request.time));
            return jsonReply(200, {{"text", text}, {"breakdown", breakdown}});
        } catch (const Error& e) {
            throw fromError(e);
        }
    } catch (const Failure& f) {
        return jsonReply(f.status, f.body);
    }
}

ApiReply ViewerApi::exportScene(const std::string& body) {
    try {
        const Request request = parse(body, false, false, false);
        const SceneDocument doc = documentFor(request);  // only a valid scene is exported
        ApiReply r;
        r.contentType = "text/yaml; charset=utf-8";
        try {
            r.body =
                "# Edited in illum serve: `illum render` on this file renders what the "
                "viewer showed.\n" +
                doc.yaml();
        } catch (const Error& e) {
            throw fromError(e);
        }
        std::string name = detail::sceneOf(doc).description().name;
        // A file name for the header: letters, digits, '-', '_' and '.' only.
        for (char& ch : name)
            if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_' &&
                ch != '.')
                ch = '_';
        r.headers = {{"Content-Disposition", fmt::format("attachment; filename=\"{}-edited.yaml\"",
                                                         name.empty() ? "scene" : name)}};
        return r;
    } catch (const Failure& f) {
        return jsonReply(f.status, f.body);
    }
}

}  // namespace illum
