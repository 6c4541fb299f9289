// SPDX-License-Identifier: Apache-2.0
#pragma once

// `illum serve`: the viewer's page and its JSON API (viewer_api.h) over HTTP (cpp-httplib).
// The page's files are built into the binary; no path from a request touches the filesystem.

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "illum/serve/viewer_api.h"

namespace illum {

struct ServeOptions {
    std::string host = "127.0.0.1";
    int port = 8080;                 ///< 0: any free port
    std::size_t maxBody = 1u << 20;  ///< bytes in a request body; more get 413
    int threads = 8;                 ///< connections served at once
    ViewerLimits limits;
    std::string language;  ///< the page's language where its address names none; "": the browser's
};

/// The scene `illum serve` serves: the file at `path` (the lecture's grid where it is empty)
/// with `overrides` ("key.path=value", each split at its first '='), and the files the page's
/// requests may make it open (ViewerLimits::files): those under the scene's folder and those
/// loading it opened (none for the grid). Throws Error.
std::pair<SceneDocument, std::shared_ptr<const FileAccess>> loadServedScene(
    const std::string& path, const std::vector<std::string>& overrides);

/// True for 127.0.0.0/8, ::1 and "localhost".
bool isLoopback(const std::string& host);

class ViewerServer {
  public:
    ViewerServer(SceneDocument scene, ServeOptions options);
    ~ViewerServer();
    ViewerServer(const ViewerServer&) = delete;
    ViewerServer& operator=(const ViewerServer&) = delete;

    /// Binds the socket; returns the port (the one chosen where options.port is 0). Throws
    /// Error when the address cannot be bound.
    int bind();
    /// Serves until stop() (from any thread).
    void run();
    void stop();
    ViewerApi& api();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace illum
