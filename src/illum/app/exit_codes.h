// SPDX-License-Identifier: Apache-2.0
#pragma once

// The CLI's documented exit codes (docs/cli.md).

namespace illum::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;       ///< an invalid scene, probe, OBJ or MTL file
inline constexpr int kExitUsage = 2;          ///< a bad flag or flag value
inline constexpr int kExitOutput = 3;         ///< the output could not be written
inline constexpr int kExitNoResources = 4;    ///< the system refused memory or a thread
inline constexpr int kExitInterrupted = 130;  ///< stopped by Ctrl-C (SIGINT): 128 + 2
inline constexpr int kExitTerminated = 143;   ///< stopped by SIGTERM: 128 + 15

}  // namespace illum::app
