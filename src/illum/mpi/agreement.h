// SPDX-License-Identifier: Apache-2.0
#pragma once

// Agreement between the ranks on each step's outcome before the next (reading the scene,
// planning the output, opening the video): one exit code for all, the failing rank's message
// said once, by rank 0.

#include <cstdio>
#include <string>

namespace illum::mpi {

/// Every rank's outcome of a step: 0, or the exit code of the first rank that failed, whose
/// message rank 0 prints with its rank (collective).
int agree(int rank, int ranks, int exitCode, const std::string& message);

/// Standard error captured while it lives (`active`), so that what every rank would print
/// is said once: rank 0 prints, the others' words become agree()'s message.
class StderrCapture {
  public:
    explicit StderrCapture(bool active);
    StderrCapture(const StderrCapture&) = delete;
    StderrCapture& operator=(const StderrCapture&) = delete;
    ~StderrCapture();

    /// What was printed (its last newline dropped); the capture ends.
    std::string text();

  private:
    std::FILE* file_ = nullptr;
    int saved_ = -1;
};

}  // namespace illum::mpi
