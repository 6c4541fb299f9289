#pragma once

// The CLI's documented exit codes (docs/cli.md).

namespace illum::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;  ///< an invalid scene, probe, OBJ or MTL file
inline constexpr int kExitUsage = 2;     ///< a bad flag or flag value
inline constexpr int kExitOutput = 3;    ///< the output could not be written

}  // namespace illum::app
