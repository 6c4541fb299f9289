// SPDX-License-Identifier: Apache-2.0
#pragma once

// The viewer's requests as JSON bodies: what each call may carry, checked against the
// viewer's limits, and the replies for what it refuses. Internal to serve.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "illum/serve/viewer_api.h"
#include "illum/util/error.h"

namespace illum::serve {

/// A request the API refuses: the HTTP status and the JSON body {error, message, path?}.
struct Failure {
    int status;
    nlohmann::json body;
};

/// Throws Failure{status} with `message`, and `path` where the request's field or override
/// is to blame.
[[noreturn]] void refuse(int status, const std::string& message, const std::string& path = {});
/// An Error from the model: 400 with its message; an override's names the override's path,
/// so that the page can show it beside the control that made it.
Failure fromError(const Error& e);
ApiReply jsonReply(int status, const nlohmann::json& body);

/// The fields a request may carry besides `overrides`; any other is refused.
struct RequestFields {
    bool image = false;  ///< width, height, samples, view, channel, seq, format (a render)
    bool pixel = false;  ///< x, y, width, height, lang (an explanation)
    bool timed = false;  ///< time
};

struct ApiRequest {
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

/// `body` as a request with `fields`, within `limits`; else Failure (400).
ApiRequest parseRequest(const std::string& body, const RequestFields& fields,
                        const ViewerLimits& limits);

}  // namespace illum::serve
