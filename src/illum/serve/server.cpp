// SPDX-License-Identifier: Apache-2.0
#include "illum/serve/server.h"

#include <fmt/format.h>
#include <httplib.h>
#include <sys/socket.h>

#include <exception>
#include <filesystem>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "illum/serve/web_assets.h"

namespace illum {

std::pair<SceneDocument, std::shared_ptr<const FileAccess>> loadServedScene(
    const std::string& path, const std::vector<std::string>& overrides) {
    std::optional<SceneDocument> doc;
    const std::string folder =
        path.empty() ? std::string() : std::filesystem::absolute(path).parent_path().string();
    auto files = std::make_shared<const FileAccess>(FileAccess::underAndOpenedBy(folder, [&] {
        doc = path.empty() ? SceneDocument::lecture() : SceneDocument::open(path);
        for (const std::string& o : overrides) {
            const std::size_t eq = o.find('=');
            doc->set(o.substr(0, eq), eq == std::string::npos ? std::string() : o.substr(eq + 1));
        }
    }));
    return {std::move(*doc), std::move(files)};
}

bool isLoopback(const std::string& host) {
    return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

struct ViewerServer::Impl {
    Impl(SceneDocument scene, ServeOptions o)
        : options(std::move(o)), api(std::move(scene), options.limits, options.language) {}
    ServeOptions options;
    ViewerApi api;
    httplib::Server http;
    socket_t socket = INVALID_SOCKET;  ///< the listening socket, once bound

    // Debian's cpp-httplib listens with a backlog of 5, its compile-time default: a burst of
    // connections (a class opening the page at once) overflows it and some are reset. Listening
    // again on the bound socket raises it.
    void widenBacklog() const {
        if (socket != INVALID_SOCKET) ::listen(socket, SOMAXCONN);
    }
};

namespace {

void send(httplib::Response& res, const ApiReply& reply) {
    res.status = reply.status;
    for (const auto& [name, value] : reply.headers) res.set_header(name, value);
    res.set_content(reply.body, reply.contentType);
}

void sendError(httplib::Response& res, int status, const std::string& message) {
    res.status = status;
    res.set_content(nlohmann::json{{"error", message}, {"message", message}}.dump(),
                    "application/json");
}

}  // namespace

ViewerServer::ViewerServer(SceneDocument scene, ServeOptions options)
    : impl_(std::make_unique<Impl>(std::move(scene), std::move(options))) {
    httplib::Server& http = impl_->http;
    ViewerApi& api = impl_->api;
    const int threads = impl_->options.threads;
    http.new_task_queue = [threads] {
        return new httplib::ThreadPool(static_cast<std::size_t>(threads));
    };
    http.set_payload_max_length(impl_->options.maxBody);
    // Headers and body go out in separate writes: without TCP_NODELAY, Nagle holds the body
    // until the browser's delayed ACK of the headers (tens of milliseconds per frame).
    http.set_tcp_nodelay(true);
    // A page sends frame after frame on one connection: keep it (httplib closes it after 5).
    http.set_keep_alive_max_count(100000);
    // SO_REUSEADDR (a restart binds at once) but not httplib's default SO_REUSEPORT, with which
    // a second `illum serve` on the same port would bind too and split the requests.
    http.set_socket_options([impl = impl_.get()](socket_t sock) {
        int yes = 1;
        setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
        impl->socket = sock;  // the last one tried is the one bound
    });
    http.set_default_headers({{"X-Content-Type-Options", "nosniff"},
                              {"Content-Security-Policy",
                               "default-src 'self'; img-src 'self' blob: data:; "
                               "style-src 'self'; script-src 'self'"},
                              {"Referrer-Policy", "no-referrer"}});
    // Static files only from the embedded set: the request's path is a key, never a path.
    http.Get(R"(/([A-Za-z0-9_.-]*))", [](const httplib::Request& req, httplib::Response& res) {
        const std::string name = req.matches[1].str().empty() ? "index.html" : req.matches[1].str();
        const web::Asset* asset = web::find(name);
        if (!asset) return sendError(res, 404, fmt::format("no such page: /{}", name));
        res.set_header("Cache-Control", "no-cache");
        res.set_content(std::string(reinterpret_cast<const char*>(asset->data), asset->size),
                        asset->type);
    });
    http.Get("/api/scene",
             [&api](const httplib::Request&, httplib::Response& res) { send(res, api.scene()); });
    http.Post("/api/scene", [&api](const httplib::Request& req, httplib::Response& res) {
        send(res, api.sceneAt(req.body));
    });
    http.Post("/api/render", [&api](const httplib::Request& req, httplib::Response& res) {
        send(res, api.render(req.body));
    });
    http.Post("/api/explain", [&api](const httplib::Request& req, httplib::Response& res) {
        send(res, api.explain(req.body));
    });
    http.Post("/api/export", [&api](const httplib::Request& req, httplib::Response& res) {
        send(res, api.exportScene(req.body));
    });
    http.set_exception_handler(
        [](const httplib::Request&, httplib::Response& res, const std::exception_ptr& ep) {
            std::string what = "internal error";
            try {
                if (ep) std::rethrow_exception(ep);
            } catch (const std::exception& e) {
                what = e.what();
            } catch (...) {
            }
            sendError(res, 500, what);
        });
    // httplib's own refusals (413 for a body over the limit, 404, 405) with a JSON message.
    http.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
        if (!res.body.empty()) return;
        std::string message = fmt::format("{} {}: HTTP {}", req.method, req.path, res.status);
        if (res.status == 413) message = "the request body is too large";
        if (res.status == 404) message = fmt::format("no such page: {}", req.path);
        sendError(res, res.status, message);
    });
}

ViewerServer::~ViewerServer() = default;

int ViewerServer::bind() {
    const ServeOptions& o = impl_->options;
    if (o.port == 0) {
        const int port = impl_->http.bind_to_any_port(o.host);
        if (port <= 0) throw Error(fmt::format("cannot listen on {} (any port)", o.host));
        impl_->widenBacklog();
        return port;
    }
    if (!impl_->http.bind_to_port(o.host, o.port))
        throw Error(
            fmt::format("cannot listen on {}:{} (in use, or not an address of this "
                        "machine; --port 0 picks a free port)",
                        o.host, o.port));
    impl_->widenBacklog();
    return o.port;
}

void ViewerServer::run() { impl_->http.listen_after_bind(); }
void ViewerServer::stop() { impl_->http.stop(); }
ViewerApi& ViewerServer::api() { return impl_->api; }

}  // namespace illum
