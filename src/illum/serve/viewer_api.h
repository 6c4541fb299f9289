// SPDX-License-Identifier: Apache-2.0
#pragma once

// The browser viewer's JSON API (docs/serve.md), apart from HTTP so that it can be tested
// without sockets: every call takes a request body and returns a status, a content type and a
// body. The page keeps its edits as a list of overrides ("path", JSON value) on the scene it
// was given; each request carries the whole list, so requests are independent and the newest
// one can overtake the others.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "illum/illum.h"
#include "illum/io/load_limits.h"
#include "illum/serve/render_slot.h"

namespace illum {

namespace serve {
struct ApiRequest;
}

struct ViewerLimits {
    int maxSide = 4096;       ///< width and height, each
    int maxSamples = 64;      ///< per pixel
    int maxOverrides = 1024;  ///< entries in one request
    int maxWaiting = 32;      ///< renders queued behind the running one; more get 503
    int maxChannels = 64;     ///< distinct `channel` names remembered
    /// The files a request's overrides may make the scene open (illum serve: those under the
    /// scene's folder and the scene's own, docs/serve.md); null: any.
    std::shared_ptr<const FileAccess> files;
};

struct ApiReply {
    int status = 200;
    std::string contentType = "application/json";
    std::string body;
    std::vector<std::pair<std::string, std::string>> headers;
};

class ViewerApi {
  public:
    /// `language`: the page's language where its address names none ("en" or "pt"; "": the
    /// browser's); else Error.
    ViewerApi(SceneDocument scene, ViewerLimits limits = {}, std::string language = {});

    /// GET /api/scene: the scene as data (materials, lights, model, camera, depth cue, output,
    /// bounds, AOV names, warnings) with the override path of every value; `animation` (null,
    /// or its duration, fps, loop, frame_count and keyed paths), `time`, 0, and `language`
    /// (the server's --lang, or null).
    ApiReply scene() const;
    /// POST /api/scene {overrides, time?}: the same with those edits, at `time` seconds.
    ApiReply sceneAt(const std::string& body);
    /// POST /api/render {overrides, width?, height?, samples?, view?, channel?, seq?, format?,
    /// time?}: a PNG, or with format "rgba" its pixels as raw 8-bit RGBA rows (live frames),
    /// at `time` seconds into the animation (absent: 0).
    /// A newer request on the same channel (a higher `seq`, or a later arrival without one)
    /// cancels an older one still rendering or waiting, and an older one arriving late is
    /// dropped: both get 409.
    ApiReply render(const std::string& body);
    /// POST /api/explain {overrides, x, y, width?, height?, time?, lang?}: {text, breakdown} as
    /// `illum explain --lang LANG` and `illum explain --json` give them for that pixel at that
    /// time (lang "en", the default, or "pt").
    ApiReply explain(const std::string& body);
    /// POST /api/export {overrides}: the edited scene as YAML (`illum render` renders it to the
    /// same image).
    ApiReply exportScene(const std::string& body);

    /// Renders cancelled or dropped because a newer request overtook them.
    std::uint64_t rendersCancelled() const { return rendersCancelled_.load(); }

  private:
    SceneDocument documentFor(const serve::ApiRequest& request);
    /// `doc`'s scene at the request's time (the built one when none is given).
    std::shared_ptr<const Scene> frameOf(const SceneDocument& doc,
                                         const std::optional<double>& time) const;
    /// The load limits of a request's scene: the files it may open (ViewerLimits::files).
    LoadLimits requestLimits() const;
    ApiReply renderRequest(const serve::ApiRequest& request);
    /// The image of `frame` the request asks for, rendered (holding the slot) and encoded.
    ApiReply renderReply(const serve::ApiRequest& request, const Scene& frame, int width,
                         int height, const std::atomic<bool>& cancel, double sceneMs);
    ApiReply superseded();

    SceneDocument base_;
    ViewerLimits limits_;
    std::string language_;
    std::string sceneJson_;

    std::mutex cacheMutex_;
    SceneDocument last_;  ///< the latest document built, whose geometry the next one may share

    serve::RenderChannels channels_;
    serve::RenderSlot slot_;
    std::atomic<std::uint64_t> rendersCancelled_{0};
};

}  // namespace illum
