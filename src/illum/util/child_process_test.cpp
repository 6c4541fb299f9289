// SPDX-License-Identifier: Apache-2.0
#include "illum/util/child_process.h"

#include <fcntl.h>
#include <pthread.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "illum/testing/env_setting.h"
#include "illum/testing/scratch_folder.h"

namespace illum {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

bool isOpen(int fd) { return ::fcntl(fd, F_GETFD) != -1; }

bool closesOnExec(int fd) { return (::fcntl(fd, F_GETFD) & FD_CLOEXEC) != 0; }

// A file `name` in `folder` (a script that exits 0), with permissions `perms`.
std::string scriptIn(const testing::ScratchFolder& folder, const std::string& name,
                     fs::perms perms) {
    const std::string path = folder.file(name);
    std::ofstream(path) << "#!/bin/sh\nexit 0\n";
    fs::permissions(path, perms);
    return path;
}

TEST(ChildProcess, FileDescriptorClosesWhatItOwns) {
    auto pipe = makePipe();
    ASSERT_TRUE(pipe);
    const int readEnd = pipe->read.get();
    const int writeEnd = pipe->write.get();
    {
        FileDescriptor moved = std::move(pipe->read);
        EXPECT_FALSE(pipe->read.valid());
        EXPECT_EQ(moved.get(), readEnd);
        EXPECT_TRUE(isOpen(readEnd));
    }
    EXPECT_FALSE(isOpen(readEnd));
    const int released = pipe->write.release();
    EXPECT_EQ(released, writeEnd);
    pipe->write.reset();  // owns nothing: closes nothing
    EXPECT_TRUE(isOpen(writeEnd));
    FileDescriptor again(released);
    again.reset();
    EXPECT_FALSE(isOpen(writeEnd));
    EXPECT_EQ(again.get(), -1);
}

TEST(ChildProcess, PipeEndsCloseOnExecAndCarryEveryByte) {
    auto pipe = makePipe();
    ASSERT_TRUE(pipe);
    EXPECT_TRUE(closesOnExec(pipe->read.get()));
    EXPECT_TRUE(closesOnExec(pipe->write.get()));
    // More than a pipe holds, so that the writes wait for the reader and come out short.
    std::string sent(std::size_t{3} << 20, '\0');
    for (std::size_t i = 0; i < sent.size(); ++i) sent[i] = static_cast<char>(i * 7 % 251);
    std::thread writer([&] {
        EXPECT_TRUE(writeAll(pipe->write.get(), sent.data(), sent.size()));
        pipe->write.reset();
    });
    std::string received;
    const ReadEnd end =
        readToEnd(pipe->read.get(), received, Clock::now() + std::chrono::minutes(1), nullptr);
    writer.join();
    EXPECT_EQ(end, ReadEnd::ended);
    EXPECT_TRUE(received == sent) << received.size() << " bytes of " << sent.size();
}

std::atomic<int> interruptions{0};

extern "C" void countInterruption(int /*signal*/) { interruptions.fetch_add(1); }

TEST(ChildProcess, WaitForExitGoesOnAfterASignal) {
    // A handler without SA_RESTART: each signal ends a waitpid under way with EINTR.
    struct sigaction action {};
    action.sa_handler = countInterruption;
    sigemptyset(&action.sa_mask);
    struct sigaction previous {};
    ASSERT_EQ(::sigaction(SIGUSR1, &action, &previous), 0);
    interruptions = 0;
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::usleep(300000);
        ::_exit(7);
    }
    std::atomic<bool> done{false};
    const pthread_t waiter = ::pthread_self();
    std::thread interrupter([&] {
        while (!done) {
            ::pthread_kill(waiter, SIGUSR1);
            std::this_thread::sleep_for(milliseconds(20));
        }
    });
    const std::optional<int> status = waitForExit(pid);
    done = true;
    interrupter.join();
    ::sigaction(SIGUSR1, &previous, nullptr);
    EXPECT_GT(interruptions.load(), 1);
    ASSERT_TRUE(status);
    ASSERT_TRUE(WIFEXITED(*status)) << *status;
    EXPECT_EQ(WEXITSTATUS(*status), 7);
    // Not a child (any more): none, at once.
    EXPECT_EQ(waitForExit(pid), std::nullopt);
    EXPECT_EQ(errno, ECHILD);
}

TEST(ChildProcess, ReadToEndStopsAtTheDeadlineKeepingWhatCame) {
    auto pipe = makePipe();
    ASSERT_TRUE(pipe);
    ASSERT_TRUE(writeAll(pipe->write.get(), "abc", 3));  // and the write end stays open
    std::string received;
    const auto start = Clock::now();
    const ReadEnd end = readToEnd(pipe->read.get(), received, start + milliseconds(100), nullptr);
    const auto took = Clock::now() - start;
    EXPECT_EQ(end, ReadEnd::deadline);
    EXPECT_EQ(received, "abc");
    EXPECT_GE(took, milliseconds(100));
    EXPECT_LT(took, milliseconds(5000));
}

TEST(ChildProcess, ReadToEndStopsSoonAfterTheCancelFlag) {
    auto pipe = makePipe();
    ASSERT_TRUE(pipe);
    std::atomic<bool> cancel{false};
    std::thread raiser([&] {
        std::this_thread::sleep_for(milliseconds(50));
        cancel = true;
    });
    std::string received;
    const auto start = Clock::now();
    const ReadEnd end = readToEnd(pipe->read.get(), received, start + milliseconds(3000), &cancel);
    const auto took = Clock::now() - start;
    raiser.join();
    EXPECT_EQ(end, ReadEnd::cancelled);
    EXPECT_GE(took, milliseconds(50));
    EXPECT_LT(took, milliseconds(2500));
    // Raised with the deadline past too: cancelled, the flag being checked first.
    EXPECT_EQ(readToEnd(pipe->read.get(), received, start, &cancel), ReadEnd::cancelled);
    // The end of file before either.
    pipe->write.reset();
    EXPECT_EQ(readToEnd(pipe->read.get(), received, start, &cancel), ReadEnd::ended);
}

TEST(ChildProcess, SearchPathIsExecvpsOrder) {
    {
        const testing::EnvSetting path("PATH", "/a::/b:");
        EXPECT_EQ(searchPath(), (std::vector<std::string>{"/a", ".", "/b", "."}));
    }
    {
        const testing::EnvSetting path("PATH", nullptr);  // the system's default
        const std::vector<std::string> folders = searchPath();
        EXPECT_NE(std::find(folders.begin(), folders.end(), "/bin"), folders.end())
            << folders.size();
    }
}

TEST(ChildProcess, FindProgramTakesTheFirstExecutableFile) {
    const testing::ScratchFolder first("illum-child-");
    const testing::ScratchFolder second("illum-child-");
    scriptIn(first, "plain", fs::perms::owner_read | fs::perms::owner_write);
    fs::create_directory(first.file("folder"));
    scriptIn(first, "tool", fs::perms::owner_all);
    scriptIn(second, "tool", fs::perms::owner_all);
    const std::string other = scriptIn(second, "other", fs::perms::owner_all);
    scriptIn(second, "plain", fs::perms::owner_all);
    const testing::EnvSetting path(
        "PATH", ("/nowhere:" + first.path().string() + ":" + second.path().string()).c_str());
    EXPECT_EQ(findProgram("tool"), first.file("tool"));
    EXPECT_EQ(findProgram("other"), other);
    // Not executable, or a folder: the search goes on.
    EXPECT_EQ(findProgram("plain"), second.file("plain"));
    EXPECT_EQ(findProgram("folder"), std::nullopt);
    EXPECT_EQ(findProgram("missing"), std::nullopt);
}

// A signal set of /proc/self/status ("SigBlk:", "SigIgn:") as a mask.
std::uint64_t signalMask(const std::string& status, const std::string& field) {
    std::istringstream lines(status);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind(field, 0) == 0) return std::stoull(line.substr(field.size()), nullptr, 16);
    throw std::runtime_error("no " + field + " in " + status);
}

TEST(ChildProcess, StartedProgramHasItsStreamsAndAFreshSignalState) {
    const std::optional<std::string> cat = findProgram("cat");
    ASSERT_TRUE(cat);
    auto in = makePipe();
    auto out = makePipe();
    ASSERT_TRUE(in && out);
    // This thread ignores and blocks SIGPIPE; the program must have neither.
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    struct sigaction previous {};
    ASSERT_EQ(::sigaction(SIGPIPE, &ignore, &previous), 0);
    pid_t pid = -1;
    int started = 0;
    {
        const SigpipeBlocked blocked;
        started = startProgram(*cat, {"cat", "-", "/proc/self/status"},
                               {in->read.get(), out->write.get(), -1}, pid);
    }
    ::sigaction(SIGPIPE, &previous, nullptr);
    ASSERT_EQ(started, 0);
    in->read.reset();
    out->write.reset();
    ASSERT_TRUE(writeAll(in->write.get(), "from the pipe\n", 14));
    in->write.reset();
    std::string printed;
    EXPECT_EQ(readToEnd(out->read.get(), printed, Clock::now() + std::chrono::minutes(1), nullptr),
              ReadEnd::ended);
    const int status = waitForExit(pid).value_or(-1);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
    EXPECT_EQ(printed.rfind("from the pipe\n", 0), 0u) << printed;
    const std::uint64_t pipeBit = std::uint64_t{1} << (SIGPIPE - 1);
    EXPECT_EQ(signalMask(printed, "SigBlk:"), 0u) << printed;
    EXPECT_EQ(signalMask(printed, "SigIgn:") & pipeBit, 0u) << printed;

    pid_t none = -1;
    EXPECT_EQ(startProgram("/nowhere/program", {"program"}, {}, none), ENOENT);
}

bool sigpipePending() {
    sigset_t pending;
    sigemptyset(&pending);
    ::sigpending(&pending);
    return sigismember(&pending, SIGPIPE) == 1;
}

bool sigpipeBlocked() {
    sigset_t mask;
    sigemptyset(&mask);
    ::pthread_sigmask(SIG_BLOCK, nullptr, &mask);
    return sigismember(&mask, SIGPIPE) == 1;
}

TEST(ChildProcess, SigpipeGuardTurnsTheSignalIntoEpipe) {
    // SIGPIPE at its default: without the guard, the write below would end this process.
    struct sigaction byDefault {};
    byDefault.sa_handler = SIG_DFL;
    struct sigaction previous {};
    ASSERT_EQ(::sigaction(SIGPIPE, &byDefault, &previous), 0);
    ASSERT_FALSE(sigpipeBlocked());
    auto pipe = makePipe();
    ASSERT_TRUE(pipe);
    pipe->read.reset();  // no reader
    {
        const SigpipeBlocked blocked;
        EXPECT_TRUE(sigpipeBlocked());
        EXPECT_FALSE(writeAll(pipe->write.get(), "frame", 5));
        EXPECT_EQ(errno, EPIPE);
        EXPECT_TRUE(sigpipePending());
    }
    // Consumed, and the mask as it was.
    EXPECT_FALSE(sigpipePending());
    EXPECT_FALSE(sigpipeBlocked());

    // A SIGPIPE pending before the guard is not the guard's: it stays.
    sigset_t pipeOnly;
    sigemptyset(&pipeOnly);
    sigaddset(&pipeOnly, SIGPIPE);
    sigset_t mask;
    ::pthread_sigmask(SIG_BLOCK, &pipeOnly, &mask);
    ::pthread_kill(::pthread_self(), SIGPIPE);
    {
        const SigpipeBlocked blocked;
        EXPECT_FALSE(writeAll(pipe->write.get(), "frame", 5));
    }
    EXPECT_TRUE(sigpipePending());
    EXPECT_TRUE(sigpipeBlocked());
    const timespec now{};
    EXPECT_EQ(::sigtimedwait(&pipeOnly, nullptr, &now), SIGPIPE);
    ::pthread_sigmask(SIG_SETMASK, &mask, nullptr);
    ::sigaction(SIGPIPE, &previous, nullptr);
}

}  // namespace
}  // namespace illum
