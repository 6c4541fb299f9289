#pragma once

// Reading YAML with positions: every value read through here can be reported as
// file:line:col, and a mapping read through MapReader rejects keys it does not know.

#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "illum/math/vec.h"
#include "illum/util/error.h"

namespace illum::yaml {

/// Parses a whole YAML file; syntax errors become Error with the position.
YAML::Node loadFile(const std::string& path);
/// Parses YAML text; `name` stands for the file in diagnostics.
YAML::Node loadString(const std::string& text, const std::string& name);

/// A value's position in `file` (yaml-cpp marks are 0-based; ours are 1-based).
SourceLocation locate(const YAML::Node& node, const std::string& file);

/// An Error at `node`'s position.
[[noreturn]] void fail(const YAML::Node& node, const std::string& file, const std::string& message);

/// The closest of `candidates` to `word` by edit distance, or "" if none is close.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

/// A mapping whose keys must all be in the allowed list ("did you mean" for near misses).
class MapReader {
  public:
    MapReader(const YAML::Node& node, std::string file, std::string_view what,
              std::vector<std::string> allowed);

    bool has(const char* key) const;
    /// The value under `key`; an undefined node when absent.
    YAML::Node get(const char* key) const;
    /// The value under `key`, or an Error at the mapping when absent.
    YAML::Node require(const char* key) const;
    /// The position of `key` itself (the key's mark), or of the mapping when absent.
    SourceLocation keyLocation(const char* key) const;

    const YAML::Node& node() const { return node_; }
    const std::string& file() const { return file_; }

  private:
    YAML::Node node_;
    std::string file_;
    std::string what_;
};

double readNumber(const YAML::Node& node, const std::string& file);
int readInt(const YAML::Node& node, const std::string& file);
bool readBool(const YAML::Node& node, const std::string& file);
std::string readString(const YAML::Node& node, const std::string& file);
/// [x, y, z], finite.
Vec3 readVec3(const YAML::Node& node, const std::string& file);
/// A scalar (the same in every channel) or [r, g, b], finite.
Rgb readRgb(const YAML::Node& node, const std::string& file);
/// One of `choices`, with "did you mean" on a near miss.
std::string readChoice(const YAML::Node& node, const std::string& file,
                       const std::vector<std::string>& choices);

}  // namespace illum::yaml
