// SPDX-License-Identifier: Apache-2.0
#pragma once

// Reading YAML with positions: every value read through here can be reported as
// file:line:col, and a mapping read through MapReader rejects keys it does not know.

#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "illum/math/vec.h"
#include "illum/util/enum_names.h"
#include "illum/util/error.h"

namespace illum::yaml {

/// Where YAML text came from, for diagnostics: a file, plus the `--set key=value` overrides
/// grafted onto its tree. An override's value is parsed as a document that starts after
/// `lineCount` + k blank lines, so its marks say which override it is (see locate()).
struct Source {
    Source(std::string fileName) : file(std::move(fileName)) {}  // NOLINT: implicit on purpose
    Source(const char* fileName) : file(fileName) {}             // NOLINT: implicit on purpose

    std::string file;
    int lineCount = 0;                   ///< lines in the file; marks past it are overrides
    std::vector<std::string> overrides;  ///< "path=value", in order
    /// Marks from this line on belong to generated defaults (an OBJ's own scene), reported
    /// as `defaultsName`:line:col counted from there; −1: none.
    int defaultsLine = -1;
    std::string defaultsName;
};

/// Parses a whole YAML file; syntax errors become Error with the position.
YAML::Node loadFile(const std::string& path);
/// Parses YAML text; `name` stands for the file in diagnostics.
YAML::Node loadString(const std::string& text, const std::string& name);

/// Parses the value of override `index` of `source` so that its marks point back at it.
YAML::Node loadOverride(const std::string& value, const Source& source, int index);

/// A value's position in `file` (yaml-cpp marks are 0-based; ours are 1-based); a value from
/// an override reports "--set path=value" with the column within the value.
SourceLocation locate(const YAML::Node& node, const Source& file);

/// An Error at `node`'s position.
[[noreturn]] void fail(const YAML::Node& node, const Source& file, const std::string& message);

/// The closest of `candidates` to `word` by edit distance, or "" if none is close.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

/// A mapping whose keys must all be in the allowed list ("did you mean" for near misses).
class MapReader {
  public:
    MapReader(const YAML::Node& node, Source file, std::string_view what,
              std::vector<std::string> allowed);

    bool has(const char* key) const;
    /// The value under `key`; an undefined node when absent.
    YAML::Node get(const char* key) const;
    /// The value under `key`, or an Error at the mapping when absent.
    YAML::Node require(const char* key) const;
    /// The position of `key` itself (the key's mark), or of the mapping when absent.
    SourceLocation keyLocation(const char* key) const;

    const YAML::Node& node() const { return node_; }
    const Source& file() const { return file_; }

  private:
    YAML::Node node_;
    Source file_;
    std::string what_;
};

double readNumber(const YAML::Node& node, const Source& file);
int readInt(const YAML::Node& node, const Source& file);
bool readBool(const YAML::Node& node, const Source& file);
std::string readString(const YAML::Node& node, const Source& file);
/// [x, y, z], finite.
Vec3 readVec3(const YAML::Node& node, const Source& file);
/// A scalar (the same in every channel) or [r, g, b], finite.
Rgb readRgb(const YAML::Node& node, const Source& file);
/// One of `choices`, with "did you mean" on a near miss.
std::string readChoice(const YAML::Node& node, const Source& file,
                       const std::vector<std::string>& choices);
/// One of the names of E's table (util/enum_names.h), as readChoice reads them (the
/// message lists them in the table's order).
template <typename E>
E readEnum(const YAML::Node& node, const Source& file) {
    return *enumFromName<E>(readChoice(node, file, namesOf<E>()));
}

/// `names` as a message lists them: "a, b, c", or with `last` before the last one
/// ("a, b or c" for " or ").
std::string nameList(const std::vector<std::string>& names, std::string_view last = ", ");

}  // namespace illum::yaml
