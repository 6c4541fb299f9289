// SPDX-License-Identifier: Apache-2.0
// assimp's import in a child process (assimp_parts.h, importInChild). assimp 5.2's readers
// crash on some malformed files (fuzz/findings/: OFF face lines, a Collada file, a .glb), and
// one corrupted the heap of the process it ran in without crashing (a PLY file: an ASan check
// failed later, in memory assimp had written over). Such a file must get an error, never a
// crash or a corrupted illum. So assimp runs only in a child process (fork: the file's bytes
// as they are, nothing copied), which imports, makes the ObjModel (materials, the file's own
// images decoded) and sends it back through a pipe (model_transfer.h), or its error, and
// exits. illum checks what comes back as untrusted input; a child that dies, or sends
// something else, is "assimp's reader crashed on it". The wait also stops on Ctrl-C (the
// limits' cancel flag), which assimp itself never checks, and after 5 s and 1 s a MiB of the
// file (a Collada file found by the fuzzer kept assimp's XML reader busy for minutes; far more
// than a sound file's import needs). Where no child can be had (fork or pipe failing), the
// model is read here.

#include <fcntl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <new>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "illum/io/assimp_parts.h"
#include "illum/io/load_limits.h"
#include "illum/io/model_transfer.h"
#include "illum/util/child_process.h"
#include "illum/util/huge_pages.h"

namespace illum::assimp_io {

namespace {

constexpr int kChildSent = 0;
constexpr int kChildFailed = 86;
// The child's heap, grown at once (address space: only what assimp touches is memory).
constexpr std::size_t kChildHeap = std::size_t{1} << 30;

// In the child: a sanitizer's report or a crash ends it (the parent says so), not as a
// finding of the fuzzer the parent may be (its handlers, inherited, would write the input).
// NOLINTNEXTLINE(bugprone-reserved-identifier,readability-identifier-naming): the runtime's
extern "C" __attribute__((weak)) void __sanitizer_set_death_callback(void (*callback)());

void quietChild() {
    if (&__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(nullptr);
    for (const int s : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) std::signal(s, SIG_DFL);
    // Quiet, unless ILLUM_IMPORT_CHILD_STDERR is set: what assimp (or a sanitizer's report)
    // would print here.
    if (std::getenv("ILLUM_IMPORT_CHILD_STDERR")) return;
    const int quiet = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (quiet >= 0) {
        ::dup2(quiet, 1);
        ::dup2(quiet, 2);
    }
}

// In the child: the import, its model or its error sent through `out`, and the end of the
// process.
[[noreturn]] void importAndSend(const std::function<ObjModel()>& read, const std::string& name,
                                int out) {
    quietChild();
    std::string message;
    try {
        // assimp's many small blocks from a heap on huge pages, where fresh ones pay
        // (util/huge_pages.h); elsewhere none asked for, the child's memory being fresh.
        if (freshHugePagesPay())
            growHeapOnHugePages(kChildHeap);
        else
            stopAskingForHugePages();
        message = packModel(read());
    } catch (const Error& e) {
        message = packError(e);
    } catch (const std::bad_alloc&) {
        message =
            packError(Error(SourceLocation{name, 0, 0}, "cannot import the model: out of memory"));
    } catch (...) {
        ::_exit(kChildFailed);
    }
    ::_exit(writeAll(out, message.data(), message.size()) ? kChildSent : kChildFailed);
}

}  // namespace

ObjModel importInChild(const std::function<ObjModel()>& read, const std::string& name,
                       std::uint64_t bytes) {
    std::optional<Pipe> pipe = makePipe();
    if (!pipe) return read();
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) {
        pipe.reset();
        return read();
    }
    if (pid == 0) {
        pipe->read.reset();
        importAndSend(read, name, pipe->write.get());
    }
    pipe->write.reset();
    const double seconds = 5.0 + static_cast<double>(bytes) / (1024.0 * 1024.0);
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(seconds));
    std::string received;
    const ReadEnd end = readToEnd(pipe->read.get(), received, deadline, loadLimits().cancel);
    if (end != ReadEnd::ended) {
        ::kill(pid, SIGKILL);
        waitForExit(pid);
        if (end == ReadEnd::cancelled) throw LoadInterrupted(name);
        throw Error(SourceLocation{name, 0, 0},
                    fmt::format("cannot import the model: assimp's reader took more than "
                                "{:.0f} s on it (stopped)",
                                seconds));
    }
    pipe.reset();
    // A child that cannot be waited for (reaped already, where SIGCHLD is ignored) is taken at
    // its message, which unpackModel checks.
    const int status = waitForExit(pid).value_or(0);
    // Anything but the child's own end with the whole message is a crash: a signal, or a
    // sanitizer's exit (ASan exits 1 on a report unless told to abort). The signal is left out
    // of the message: a sanitizer's build dies of SIGABRT where a release dies of SIGSEGV.
    if (!WIFEXITED(status) || WEXITSTATUS(status) != kChildSent)
        throw Error(SourceLocation{name, 0, 0},
                    "cannot import the model: assimp's reader crashed on it");
    return unpackModel(received, name);
}

}  // namespace illum::assimp_io
