// SPDX-License-Identifier: Apache-2.0
#include "illum/app/serve_command.h"

#include <malloc.h>
#include <pthread.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "illum/app/exit_codes.h"
#include "illum/i18n/catalog.h"
#include "illum/serve/server.h"

namespace illum::app {

CLI::App* addServeCommand(CLI::App& app, ServeFlags& f) {
    CLI::App* cmd = app.add_subcommand(
        "serve",
        "The interactive viewer: serves a page with the rendered image, a slider for every\n"
        "coefficient, click-to-explain and downloads; prints its URL. Ctrl-C stops it.\n"
        "Examples:\n"
        "  illum serve                                   # the lecture's sphere grid\n"
        "  illum serve examples/lecture/depth-cue.yaml --port 8081\n"
        "  illum serve model.obj --host 0.0.0.0          # reachable from other machines");
    cmd->add_option(
        "scene", f.scene,
        "Scene file (YAML) or a model (.obj, .gltf, .glb, .ply, .stl, .dae, .fbx, .3ds, .off); "
        "none: the lecture's sphere grid");
    cmd->add_option("--set", f.overrides,
                    "Override a scene value before serving, key.path=value (repeatable)");
    cmd->add_option("--host", f.host, "Address to listen on (default 127.0.0.1: this machine only)")
        ->capture_default_str();
    cmd->add_option("--port", f.port, "Port to listen on; 0 picks a free one")
        ->capture_default_str()
        ->check(CLI::Range(0, 65535));
    cmd->add_option("--max-size", f.maxSize, "The largest width or height the page may ask for")
        ->capture_default_str()
        ->check(CLI::Range(16, 16384));
    cmd->add_option("--lang", f.lang,
                    "The page's language, en or pt (European Portuguese), where its address "
                    "names none (?lang=); default: the browser's")
        ->check(CLI::IsMember(namesOf<i18n::Lang>()));
    return cmd;
}

int runServe(const ServeFlags& f) {
    // SIGINT and SIGTERM go to one thread that stops the server; the others never see them.
    // Blocked first, before loading starts oneTBB's threads, which inherit the mask.
    sigset_t stopSignals;
    sigemptyset(&stopSignals);
    sigaddset(&stopSignals, SIGINT);
    sigaddset(&stopSignals, SIGTERM);
    // A handler, so that a signal ignored by inheritance (a job started with `&` from a
    // script ignores SIGINT) is still delivered; blocked, it waits for sigtimedwait.
    struct sigaction action {};
    action.sa_handler = [](int) {};
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    pthread_sigmask(SIG_BLOCK, &stopSignals, nullptr);

    for (const std::string& o : f.overrides) {
        const std::size_t eq = o.find('=');
        if (eq == std::string::npos || eq == 0) {
            fmt::print(stderr,
                       "illum serve: error: --set {}: expected key.path=value, e.g. "
                       "materials.shiny.n=200\n",
                       o);
            return kExitUsage;
        }
    }
    std::optional<SceneDocument> doc;
    std::shared_ptr<const FileAccess> files;
    try {
        // The page's overrides may open only the files under the scene's folder and those the
        // scene (with the --set overrides) opens itself (docs/serve.md, "Exposed").
        auto [served, access] = loadServedScene(f.scene, f.overrides);
        doc = std::move(served);
        files = std::move(access);
    } catch (const Error& e) {
        fmt::print(stderr, "{}\n", e.what());
        return e.location().file.rfind("--set ", 0) == 0 ? kExitUsage : kExitBadInput;
    }
    for (const std::string& w : doc->warnings()) fmt::print(stderr, "{}\n", w);

    // Frame after frame allocates the same large buffers (image, 8-bit copy, PNG): keep freed
    // memory in the heap rather than returning it, so that no frame pays for page faults.
    mallopt(M_ARENA_MAX, 1);  // one heap for every thread: a frame reuses the last one's memory
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);

    ServeOptions options;
    options.host = f.host;
    options.port = f.port;
    options.limits.maxSide = f.maxSize;
    options.limits.files = files;
    options.language = f.lang;
    ViewerServer server(std::move(*doc), options);
    int port = 0;
    try {
        port = server.bind();
    } catch (const Error& e) {
        fmt::print(stderr, "illum serve: error: {}\n", e.message());
        return kExitOutput;
    }
    if (!isLoopback(f.host))
        fmt::print(stderr,
                   "illum serve: warning: listening on {}: anyone who can reach this machine "
                   "can use the viewer (and its CPU)\n",
                   f.host);
    const std::string shown = f.host.find(':') != std::string::npos ? "[" + f.host + "]" : f.host;
    fmt::print("illum serve: http://{}:{}/  (Ctrl-C to stop)\n", shown, port);
    std::fflush(stdout);

    // Waits for a stop signal, checking now and then whether the server ended by itself.
    std::atomic<bool> ended{false};
    std::thread waiter([&] {
        const timespec tick{0, 200'000'000};
        while (!ended) {
            if (sigtimedwait(&stopSignals, nullptr, &tick) > 0) {
                server.stop();
                return;
            }
        }
    });
    server.run();
    ended = true;
    waiter.join();
    fmt::print(stderr, "illum serve: stopped\n");
    return kExitOk;
}

}  // namespace illum::app
