// SPDX-License-Identifier: Apache-2.0
#include "illum/serve/viewer_api.h"

#include <fmt/format.h>

#include <cctype>
#include <chrono>

#include <nlohmann/json.hpp>

#include "illum/i18n/catalog.h"
#include "illum/image/aov.h"
#include "illum/io/yaml_reader.h"
#include "illum/output/image_io.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"
#include "illum/serve/api_request.h"
#include "illum/serve/scene_json.h"

namespace illum {

using nlohmann::json;
using serve::ApiRequest;
using serve::Failure;
using serve::fromError;
using serve::jsonReply;
using serve::refuse;

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point from) {
    return std::chrono::duration<double, std::milli>(Clock::now() - from).count();
}

// The PNG's pixels, as the page's canvas takes them: no encoding here, no decoding there.
std::string rgbaRows(const Image& image, Encoding encoding) {
    const std::vector<std::uint8_t> rgb = toRgb8(image, encoding);
    std::string rows(rgb.size() / 3 * 4, '\0');
    for (std::size_t p = 0, q = 0; p < rgb.size(); p += 3, q += 4) {
        rows[q] = static_cast<char>(rgb[p]);
        rows[q + 1] = static_cast<char>(rgb[p + 1]);
        rows[q + 2] = static_cast<char>(rgb[p + 2]);
        rows[q + 3] = static_cast<char>(255);
    }
    return rows;
}

}  // namespace

ViewerApi::ViewerApi(SceneDocument scene, ViewerLimits limits, std::string language)
    : base_(std::move(scene)),
      limits_(std::move(limits)),
      language_(std::move(language)),
      last_(base_),
      channels_(limits_.maxChannels),
      slot_(limits_.maxWaiting) {
    if (!language_.empty() && !enumFromName<i18n::Lang>(language_))
        throw Error(fmt::format("unknown language '{}' (expected {})", language_,
                                yaml::nameList(namesOf<i18n::Lang>(), " or ")));
    json j = serve::sceneJson(base_, detail::sceneOf(base_), 0.0);
    j["language"] = language_.empty() ? json(nullptr) : json(language_);
    sceneJson_ = j.dump(-1, ' ', false, json::error_handler_t::replace);
}

LoadLimits ViewerApi::requestLimits() const {
    LoadLimits l = loadLimits();
    l.files = limits_.files.get();
    return l;
}

SceneDocument ViewerApi::documentFor(const ApiRequest& request) {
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
        const ApiRequest request = serve::parseRequest(body, {.timed = true}, limits_);
        const SceneDocument doc = documentFor(request);
        const std::shared_ptr<const Scene> scene = frameOf(doc, request.time);
        json j = serve::sceneJson(doc, *scene, request.time.value_or(0.0));
        j["language"] = language_.empty() ? json(nullptr) : json(language_);
        return jsonReply(200, j);
    } catch (const Failure& f) {
        return jsonReply(f.status, f.body);
    }
}

ApiReply ViewerApi::render(const std::string& body) {
    try {
        return renderRequest(serve::parseRequest(body, {.image = true, .timed = true}, limits_));
    } catch (const Failure& f) {
        return jsonReply(f.status, f.body);
    }
}

ApiReply ViewerApi::superseded() {
    ++rendersCancelled_;
    return jsonReply(409, {{"error", "superseded by a newer request"},
                           {"message", "superseded by a newer request"}});
}

ApiReply ViewerApi::renderRequest(const ApiRequest& request) {
    auto cancel = std::make_shared<std::atomic<bool>>(false);
    if (!request.channel.empty()) {
        cancel = channels_.admit(request.channel, request.seq);
        if (!cancel) return superseded();
        // Wake a superseded request waiting for the renderer, so that it leaves.
        slot_.wake();
    }
    const Clock::time_point loading = Clock::now();
    const SceneDocument doc = documentFor(request);
    const std::shared_ptr<const Scene> frame = frameOf(doc, request.time);
    const double sceneMs = msSince(loading);
    const int width = request.width.value_or(doc.width());
    const int height = request.height.value_or(doc.height());
    if (width > limits_.maxSide || height > limits_.maxSide)
        refuse(400, fmt::format("the viewer renders at most {0}×{0} (the scene asks {1}×{2}); "
                                "give width and height",
                                limits_.maxSide, width, height));
    if (request.samples.value_or(doc.samples()) > limits_.maxSamples)
        refuse(400,
               fmt::format("the viewer renders at most {} samples per pixel", limits_.maxSamples));
    if (!slot_.take(*cancel)) return superseded();
    struct Give {
        serve::RenderSlot& slot;
        ~Give() { slot.give(); }
    } give{slot_};
    return renderReply(request, *frame, width, height, *cancel, sceneMs);
}

ApiReply ViewerApi::renderReply(const ApiRequest& request, const Scene& frame, int width,
                                int height, const std::atomic<bool>& cancel, double sceneMs) {
    RenderOptions options;
    options.width = width;
    options.height = height;
    options.samples = request.samples;
    options.cancel = &cancel;
    std::optional<Aov> aov;
    if (request.view != "image") {
        aov = parseAov(request.view);
        options.aovs = {*aov};
    }
    Image& image = slot_.image();
    std::vector<Image> aovImages;
    RenderStats stats;
    try {
        renderInto(frame, image, options, &stats, aov ? &aovImages : nullptr);
    } catch (const Error& e) {
        if (cancel.load()) return superseded();
        throw fromError(e);
    }
    Encoding encoding = frame.description().output.encoding;
    Image& shown = aov ? aovImages.front() : image;
    if (aov) prepareAovForPng(*aov, shown, encoding);
    ApiReply r;
    r.contentType = request.rgba ? "application/octet-stream" : "image/png";
    const Clock::time_point encoding0 = Clock::now();
    r.body = request.rgba ? rgbaRows(shown, encoding) : pngBytes(shown, encoding, request.fastPng);
    const double encodeMs = msSince(encoding0);
    r.headers = {
        {"X-Illum-Render-Ms", fmt::format("{:.2f}", 1e3 * stats.seconds)},
        // How the pixels are encoded (an AOV's may differ from the scene's), for the page's
        // row plot, which decodes them with srgb_to_linear.
        {"X-Illum-Encoding", std::string(nameOf(encoding))},
        {"X-Illum-Scene-Ms", fmt::format("{:.2f}", sceneMs)},
        {"X-Illum-Encode-Ms", fmt::format("{:.2f}", encodeMs)},
        {"X-Illum-Width", std::to_string(width)},
        {"X-Illum-Height", std::to_string(height)},
        {"X-Illum-Geometry", frame.sharesGeometryWith(detail::sceneOf(base_)) ? "shared" : "built"},
        {"X-Illum-Time", fmt::format("{}", request.time.value_or(0.0))},
        {"Cache-Control", "no-store"}};
    return r;
}

ApiReply ViewerApi::explain(const std::string& body) {
    try {
        const ApiRequest request =
            serve::parseRequest(body, {.pixel = true, .timed = true}, limits_);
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
        const ApiRequest request = serve::parseRequest(body, {}, limits_);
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
