// SPDX-License-Identifier: Apache-2.0
#include "illum/serve/api_request.h"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "illum/i18n/catalog.h"
#include "illum/image/aov.h"
#include "illum/io/scene_yaml.h"
#include "illum/io/yaml_reader.h"

namespace illum::serve {

using nlohmann::json;

[[noreturn]] void refuse(int status, const std::string& message, const std::string& path) {
    json body = {{"error", message}, {"message", message}};
    if (!path.empty()) body["path"] = path;
    throw Failure{status, std::move(body)};
}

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

namespace {

// The body as a JSON object whose keys are all among `fields`'.
json requestObject(const std::string& body, const RequestFields& fields) {
    json request;
    try {
        request = json::parse(body);
    } catch (const json::parse_error& e) {
        refuse(400, fmt::format("the request is not JSON: {}", e.what()));
    }
    if (!request.is_object()) refuse(400, "the request must be a JSON object");
    std::set<std::string> known = {"overrides"};
    if (fields.image)
        known.insert({"width", "height", "samples", "view", "channel", "seq", "format"});
    if (fields.pixel) known.insert({"x", "y", "width", "height", "lang"});
    if (fields.timed) known.insert("time");
    for (const auto& [key, value] : request.items())
        if (!known.count(key)) {
            std::string list;
            for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
            refuse(400, fmt::format("unknown field '{}' (expected {})", key, list), key);
        }
    return request;
}

std::vector<std::string> readOverrides(const json& request, int maxOverrides) {
    std::vector<std::string> overrides;
    const auto it = request.find("overrides");
    if (it == request.end()) return overrides;
    if (!it->is_array()) refuse(400, "'overrides' must be a list of [path, value] pairs");
    if (it->size() > static_cast<std::size_t>(maxOverrides))
        refuse(400, fmt::format("at most {} overrides", maxOverrides));
    for (const json& entry : *it) {
        if (!entry.is_array() || entry.size() != 2 || !entry[0].is_string())
            refuse(400, "each override must be [path, value], the path a string");
        const std::string path = entry[0].get<std::string>();
        if (path.empty() || path.find_first_of("=\n\r") != std::string::npos)
            refuse(400, fmt::format("bad override path '{}'", path), path);
        // JSON is YAML's flow syntax: the value goes to the loader as it came.
        overrides.push_back(path + "=" +
                            entry[1].dump(-1, ' ', false, json::error_handler_t::replace));
    }
    return overrides;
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

// A render's fields but width and height.
void readImageFields(const json& request, const ViewerLimits& limits, ApiRequest& r) {
    r.samples = readSize(request, "samples", 1, limits.maxSamples);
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

// An explanation's fields but width and height.
void readPixelFields(const json& request, const ViewerLimits& limits, ApiRequest& r) {
    if (const auto it = request.find("lang"); it != request.end()) {
        if (!it->is_string() || !enumFromName<i18n::Lang>(it->get<std::string>()))
            refuse(400,
                   fmt::format("'lang' must be {}", yaml::nameList(namesOf<i18n::Lang>(), " or ")),
                   "lang");
        r.lang = it->get<std::string>();
    }
    for (const char* key : {"x", "y"}) {
        const auto it = request.find(key);
        if (it == request.end() || !it->is_number_integer())
            refuse(400, fmt::format("'{}' must be an integer pixel coordinate", key), key);
    }
    const auto x = request.at("x").get<long long>();
    const auto y = request.at("y").get<long long>();
    if (x < 0 || y < 0 || x > limits.maxSide || y > limits.maxSide)
        refuse(400, fmt::format("pixel ({}, {}) is outside the image", x, y));
    r.x = static_cast<int>(x);
    r.y = static_cast<int>(y);
}

}  // namespace

ApiRequest parseRequest(const std::string& body, const RequestFields& fields,
                        const ViewerLimits& limits) {
    const json request = requestObject(body, fields);
    ApiRequest r;
    r.overrides = readOverrides(request, limits.maxOverrides);
    if (const auto it = request.find("time");
        fields.timed && it != request.end() && !it->is_null()) {
        if (!it->is_number() || !std::isfinite(it->get<double>()))
            refuse(400, "'time' must be a number of seconds", "time");
        r.time = it->get<double>();
    }
    if (fields.image || fields.pixel) {
        r.width = readSize(request, "width", 1, limits.maxSide);
        r.height = readSize(request, "height", 1, limits.maxSide);
    }
    if (fields.image) readImageFields(request, limits, r);
    if (fields.pixel) readPixelFields(request, limits, r);
    return r;
}

}  // namespace illum::serve
