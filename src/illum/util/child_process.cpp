// SPDX-License-Identifier: Apache-2.0
#include "illum/util/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>  // environ, with _GNU_SOURCE (g++'s default)

#include <cerrno>
#include <cstdlib>
#include <utility>

namespace illum {

FileDescriptor& FileDescriptor::operator=(FileDescriptor&& other) noexcept {
    if (this != &other) reset(other.release());
    return *this;
}

void FileDescriptor::reset(int fd) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
}

int FileDescriptor::release() { return std::exchange(fd_, -1); }

std::optional<Pipe> makePipe() {
    int ends[2];
    if (::pipe2(ends, O_CLOEXEC) != 0) return std::nullopt;
    return Pipe{FileDescriptor(ends[0]), FileDescriptor(ends[1])};
}

bool writeAll(int fd, const void* data, std::size_t size) {
    const char* bytes = static_cast<const char*>(data);
    std::size_t at = 0;
    while (at < size) {
        const ssize_t n = ::write(fd, bytes + at, size - at);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        at += static_cast<std::size_t>(n);
    }
    return true;
}

std::optional<int> waitForExit(pid_t pid) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return std::nullopt;
    return status;
}

ReadEnd readToEnd(int fd, std::string& out, std::chrono::steady_clock::time_point deadline,
                  const std::atomic<bool>* cancel) {
    const int waitMs = static_cast<int>(kReadPollInterval.count());
    std::vector<char> chunk(std::size_t{1} << 16);
    for (;;) {
        pollfd in{fd, POLLIN, 0};
        if (::poll(&in, 1, waitMs) > 0) {
            const ssize_t n = ::read(fd, chunk.data(), chunk.size());
            if (n > 0) {
                out.append(chunk.data(), static_cast<std::size_t>(n));
                continue;
            }
            if (n == 0) return ReadEnd::ended;
        }
        if (cancel && cancel->load()) return ReadEnd::cancelled;
        if (std::chrono::steady_clock::now() > deadline) return ReadEnd::deadline;
    }
}

std::vector<std::string> searchPath() {
    std::string path;
    if (const char* env = std::getenv("PATH")) {
        path = env;
    } else {
        const std::size_t size = ::confstr(_CS_PATH, nullptr, 0);
        if (size > 0) {
            path.resize(size);
            ::confstr(_CS_PATH, path.data(), size);
            path.resize(size - 1);
        }
    }
    std::vector<std::string> folders;
    std::size_t start = 0;
    while (true) {
        const std::size_t colon = path.find(':', start);
        const std::string folder =
            path.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
        folders.push_back(folder.empty() ? "." : folder);
        if (colon == std::string::npos) break;
        start = colon + 1;
    }
    return folders;
}

std::optional<std::string> findProgram(const std::string& name) {
    for (const std::string& folder : searchPath()) {
        std::string candidate = folder;
        candidate += '/';
        candidate += name;
        struct stat info {};
        if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
            ::access(candidate.c_str(), X_OK) == 0)
            return candidate;
    }
    return std::nullopt;
}

namespace {

void addStream(posix_spawn_file_actions_t& actions, int fd, int stream, int nullFlags) {
    if (fd >= 0)
        posix_spawn_file_actions_adddup2(&actions, fd, stream);
    else
        posix_spawn_file_actions_addopen(&actions, stream, "/dev/null", nullFlags, 0);
}

}  // namespace

int startProgram(const std::string& program, const std::vector<std::string>& args,
                 const ChildStreams& streams, pid_t& pid) {
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    addStream(actions, streams.in, STDIN_FILENO, O_RDONLY);
    addStream(actions, streams.out, STDOUT_FILENO, O_WRONLY);
    addStream(actions, streams.err, STDERR_FILENO, O_WRONLY);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attributes, &none);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    const int spawned =
        posix_spawn(&pid, program.c_str(), &actions, &attributes, argv.data(), environ);
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    return spawned;
}

}  // namespace illum
