// SPDX-License-Identifier: Apache-2.0
#include "illum/mpi/request_loop.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <utility>

#include "illum/app/render_parts.h"

namespace illum::mpi {

bool Poller::next(MPI_Status& status, bool busy) {
    int flag = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
        idle_ = 50;
        return true;
    }
    if (busy) {
        idle_ = 50;
        std::this_thread::sleep_for(std::chrono::microseconds(20));
        return false;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(idle_));
    idle_ = std::min(idle_ * 2, 1000);
    return false;
}

RequestLoop::RequestLoop(RequestHandlers handlers, int ranks, Stats* stats)
    : handlers_(std::move(handlers)), ranks_(ranks), stats_(stats), thread_([this] { run(); }) {}

RequestLoop::~RequestLoop() {
    stop_ = true;
    finish();
}

void RequestLoop::finish() {
    if (thread_.joinable()) thread_.join();
}

void RequestLoop::run() {
    int toldDone = 0;  // ranks told that no work is left
    Poller poll;
    while ((toldDone < ranks_ - 1 || handlers_.pending()) && !stop_.load()) {
        const bool busy = handlers_.progress && handlers_.progress();
        MPI_Status status;
        if (!poll.next(status, busy)) {
            if (app::cancelRender.load()) return;
            continue;
        }
        const auto start = std::chrono::steady_clock::now();
        if (status.MPI_TAG == kRequest) {
            takeRequest(status);
            const std::optional<Grant> grant = handlers_.grant();
            if (!grant) ++toldDone;
            sendGrant(grant.value_or(Grant{}), status.MPI_SOURCE, kGrant);
            if (stats_) ++stats_->requests;
        } else {
            handlers_.receive(status);
        }
        if (stats_) {
            stats_->schedule += secondsSince(start);
            ++stats_->messages;
        }
    }
}

std::optional<Grant> nextUnit(std::atomic<int>& next, int total) {
    const int index = next.fetch_add(1);
    if (index >= total) return std::nullopt;
    return Grant{index, 0, 0};
}

void workUntilDone(int rank, const std::function<void(const Grant& grant)>& unit) {
    const bool testExit = exitsForTest(rank);
    while (const std::optional<Grant> grant = askForWork(rank)) {
        if (testExit) std::_Exit(3);
        unit(*grant);
    }
}

}  // namespace illum::mpi
