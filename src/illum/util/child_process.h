// SPDX-License-Identifier: Apache-2.0
#pragma once

// Other processes, POSIX only: the pieces the assimp sandbox (io/assimp_sandbox.cpp) and the
// ffmpeg writer (output/ffmpeg_writer.cpp) share. Owned file descriptors and pipes whose ends
// close on exec, writes and waits that go on after a signal (EINTR), a read to a pipe's end
// that stops at a deadline or when a cancel flag is raised, a program found on PATH as execvp
// finds it and started with the signal state a fresh program expects, and SIGPIPE held back
// while writing to a reader that may be gone.

#include <pthread.h>
#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

namespace illum {

/// An owned file descriptor: closed when reset or destroyed.
class FileDescriptor {
  public:
    FileDescriptor() = default;
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() { reset(); }
    FileDescriptor(FileDescriptor&& other) noexcept : fd_(other.release()) {}
    FileDescriptor& operator=(FileDescriptor&& other) noexcept;
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;

    /// The descriptor; -1: none.
    int get() const { return fd_; }
    bool valid() const { return fd_ >= 0; }
    /// Closes the descriptor held (if any) and holds `fd` instead.
    void reset(int fd = -1);
    /// The descriptor, no longer owned.
    int release();

  private:
    int fd_ = -1;
};

/// The two ends of a pipe.
struct Pipe {
    FileDescriptor read;
    FileDescriptor write;
};

/// A pipe whose ends close on exec (a program started meanwhile by another thread inherits
/// neither); nullopt, errno set, when none can be had.
std::optional<Pipe> makePipe();

/// Writes all `size` bytes, again after EINTR and short writes; false on an error (errno
/// says which: EPIPE when the reader is gone) or a write that wrote nothing.
bool writeAll(int fd, const void* data, std::size_t size);

/// The status of the child `pid` once it has ended (waitpid's, again after EINTR); nullopt when
/// it cannot be waited for (errno says why: not a child of this process, or reaped already,
/// where SIGCHLD is ignored).
std::optional<int> waitForExit(pid_t pid);

/// Why readToEnd stopped.
enum class ReadEnd {
    ended,      ///< the end of file: every writer closed its end
    cancelled,  ///< the cancel flag was raised
    deadline,   ///< the deadline passed
};

/// Every byte of `fd` appended to `out` until its end of file. Between reads it waits at most
/// a few milliseconds (kReadPollInterval), so that it stops soon after `deadline` or once
/// `*cancel` (null: never) is raised, even while no byte comes; the cancel flag is checked
/// first. Bytes read before it stops stay in `out`.
ReadEnd readToEnd(int fd, std::string& out, std::chrono::steady_clock::time_point deadline,
                  const std::atomic<bool>* cancel);

/// How long readToEnd waits for a byte before it looks at the deadline and the flag again.
constexpr std::chrono::milliseconds kReadPollInterval{2};

/// The folders of PATH in the order execvp searches them: PATH unset means the system's
/// default path (confstr's _CS_PATH), an empty entry the current folder (".").
std::vector<std::string> searchPath();

/// The path of the first regular, executable file named `name` in searchPath()'s folders.
std::optional<std::string> findProgram(const std::string& name);

/// Where a started program's standard streams go: a descriptor of this process (duplicated
/// onto the stream), or -1 for /dev/null.
struct ChildStreams {
    int in = -1;
    int out = -1;
    int err = -1;
};

/// Starts `program` (a path) with `args` (argv, args[0] the name it sees) and this process's
/// environment, its streams as `streams` says, no signal blocked and SIGPIPE at its default
/// whatever this thread has; this process's other descriptors (opened close-on-exec) are not
/// passed on. The child's id in `pid`; 0, or the error number when it cannot be started.
int startProgram(const std::string& program, const std::vector<std::string>& args,
                 const ChildStreams& streams, pid_t& pid);

/// SIGPIPE blocked in this thread for the guard's life, so that a write to a pipe whose reader
/// is gone returns EPIPE instead of killing the process; a SIGPIPE raised meanwhile is consumed
/// before the mask is restored (one already pending before is left). The process's signal
/// dispositions stay as the program set them.
class SigpipeBlocked {
  public:
    SigpipeBlocked() {
        sigemptyset(&pipe_);
        sigaddset(&pipe_, SIGPIPE);
        pthread_sigmask(SIG_BLOCK, &pipe_, &previous_);
        sigset_t pending;
        sigemptyset(&pending);
        sigpending(&pending);
        wasPending_ = sigismember(&pending, SIGPIPE) == 1;
    }
    ~SigpipeBlocked() {
        if (!wasPending_) {
            const timespec now{};
            while (sigtimedwait(&pipe_, nullptr, &now) == SIGPIPE) {
            }
        }
        pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
    }
    SigpipeBlocked(const SigpipeBlocked&) = delete;
    SigpipeBlocked& operator=(const SigpipeBlocked&) = delete;

  private:
    sigset_t pipe_{};
    sigset_t previous_{};
    bool wasPending_ = false;
};

}  // namespace illum
