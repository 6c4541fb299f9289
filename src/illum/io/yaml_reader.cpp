// SPDX-License-Identifier: Apache-2.0
#include "illum/io/yaml_reader.h"

#include "illum/util/file_text.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/eventhandler.h>

namespace illum::yaml {

namespace {

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string describe(const YAML::Node& node) {
    switch (node.Type()) {
        case YAML::NodeType::Null:
            return "nothing";
        case YAML::NodeType::Scalar:
            return fmt::format("'{}'", node.Scalar());
        case YAML::NodeType::Sequence:
            return "a list";
        case YAML::NodeType::Map:
            return "a mapping";
        default:
            return "nothing";
    }
}

SourceLocation fromMark(const YAML::Mark& mark, const Source& source) {
    if (mark.line < 0) return {source.file, 0, 0};
    if (source.defaultsLine >= 0 && mark.line >= source.defaultsLine)
        return {source.defaultsName, mark.line - source.defaultsLine + 1, mark.column + 1};
    const int override = mark.line - source.lineCount;
    if (!source.overrides.empty() && override >= 0 &&
        override < static_cast<int>(source.overrides.size()))
        return {"--set " + source.overrides[override], 1, mark.column + 1};
    return {source.file, mark.line + 1, mark.column + 1};
}

}  // namespace

namespace {

// yaml-cpp parses nested flow collections recursively; far below the stack's limit, a file
// nested deeper than any scene needs is refused with its position (0-based line and column).
constexpr int kMaxNesting = 256;

void checkNesting(const std::string& text, const Source& source) {
    int depth = 0, line = 0, column = 0;
    char quote = 0;
    bool comment = false;
    for (std::size_t i = 0; i < text.size(); ++i, ++column) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
            column = -1;
            comment = false;
            if (quote == '\'') quote = 0;  // a broken plain quote: let yaml-cpp report it
            continue;
        }
        if (comment) continue;
        if (quote) {
            if (quote == '"' && c == '\\') {
                ++i;
                ++column;
            } else if (c == quote) {
                quote = 0;
            }
            continue;
        }
        if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
            comment = true;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxNesting) {
                YAML::Mark mark;
                mark.line = line;
                mark.column = column;
                throw Error(fromMark(mark, source),
                            fmt::format("nested more than {} levels deep", kMaxNesting));
            }
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
}

// A document whose aliases repeat more nodes than this is refused as soon as it is parsed
// (a "billion laughs": ten levels of ten aliases stand for 10^9 nodes), before any walk over
// the tree, which sees every alias expanded. A scene's few aliases (a material, a colour)
// stay far below it.
constexpr std::uint64_t kMaxAliasedNodes = 100000;

// Counts, from the parser's events, the nodes that each alias stands for (an anchor's size
// includes the aliases within it) without expanding any.
class AliasCounter : public YAML::EventHandler {
  public:
    explicit AliasCounter(const Source& source) : source_(source) {}

    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t anchor) override { leaf(anchor); }
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                  const std::string&) override {
        leaf(anchor);
    }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        const auto found = sizes_.find(anchor);
        const std::uint64_t size = found == sizes_.end() ? 1 : found->second;
        aliased_ += size;
        if (aliased_ > kMaxAliasedNodes)
            throw Error(fromMark(mark, source_),
                        fmt::format("aliases expand to more than {} nodes", kMaxAliasedNodes));
        add(size);
    }
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        open_.push_back({anchor, 1});
    }
    void OnSequenceEnd() override { close(); }
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value) override {
        open_.push_back({anchor, 1});
    }
    void OnMapEnd() override { close(); }

  private:
    struct Open {
        YAML::anchor_t anchor;
        std::uint64_t size;
    };

    void add(std::uint64_t size) {
        if (!open_.empty()) open_.back().size += size;
    }
    void leaf(YAML::anchor_t anchor) {
        if (anchor != YAML::NullAnchor) sizes_[anchor] = 1;
        add(1);
    }
    void close() {
        const Open done = open_.back();
        open_.pop_back();
        if (done.anchor != YAML::NullAnchor) sizes_[done.anchor] = done.size;
        add(done.size);
    }

    const Source& source_;
    std::unordered_map<YAML::anchor_t, std::uint64_t> sizes_;
    std::vector<Open> open_;
    std::uint64_t aliased_ = 0;
};

void checkAliases(const std::string& text, const Source& source) {
    if (text.find('*') == std::string::npos) return;  // no alias: nothing to count
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    AliasCounter counter(source);
    try {
        parser.HandleNextDocument(counter);  // the first document, the one YAML::Load reads
    } catch (const YAML::Exception&) {
        // a syntax error: YAML::Load reports it with its position
    }
}

}  // namespace

YAML::Node loadString(const std::string& text, const std::string& name) {
    checkNesting(text, Source(name));
    checkAliases(text, Source(name));
    try {
        return YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw Error(fromMark(e.mark, Source(name)), e.msg);
    }
}

YAML::Node loadOverride(const std::string& value, const Source& source, int index) {
    const std::string text = std::string(source.lineCount + index, '\n') + value;
    checkNesting(text, source);
    checkAliases(text, source);
    try {
        return YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw Error(fromMark(e.mark, source), e.msg);
    }
}

YAML::Node loadFile(const std::string& path) {
    return loadString(readFileText(path, "file"), path);
}

SourceLocation locate(const YAML::Node& node, const Source& file) {
    return fromMark(node.Mark(), file);
}

void fail(const YAML::Node& node, const Source& file, const std::string& message) {
    throw Error(locate(node, file), message);
}

std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t bestDistance = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const std::string& c : candidates) {
        const std::size_t d = editDistance(word, c);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

MapReader::MapReader(const YAML::Node& node, Source file, std::string_view what,
                     std::vector<std::string> names)
    : node_(node), file_(std::move(file)), what_(what) {
    if (!node_.IsMap()) fail(node_, file_, fmt::format("{} must be a mapping", what_));
    for (const auto& entry : node_) {
        if (!entry.first.IsScalar()) fail(entry.first, file_, "keys must be plain names");
        const std::string key = entry.first.Scalar();
        if (std::find(names.begin(), names.end(), key) != names.end()) continue;
        const std::string suggestion = closestMatch(key, names);
        if (!suggestion.empty())
            fail(
                entry.first, file_,
                fmt::format("unknown key '{}' in {} (did you mean '{}'?)", key, what_, suggestion));
        fail(entry.first, file_,
             fmt::format("unknown key '{}' in {} (expected one of: {})", key, what_,
                         fmt::join(names, ", ")));
    }
}

bool MapReader::has(const char* key) const { return static_cast<bool>(node_[key]); }

YAML::Node MapReader::get(const char* key) const { return node_[key]; }

YAML::Node MapReader::require(const char* key) const {
    YAML::Node value = node_[key];
    if (!value) fail(node_, file_, fmt::format("{} needs '{}'", what_, key));
    return value;
}

SourceLocation MapReader::keyLocation(const char* key) const {
    for (const auto& entry : node_) {
        if (entry.first.IsScalar() && entry.first.Scalar() == key)
            return locate(entry.first, file_);
    }
    return locate(node_, file_);
}

namespace {
constexpr double kMaxMagnitude = 1e15;
}  // namespace

double readNumber(const YAML::Node& node, const Source& file) {
    if (!node.IsScalar())
        fail(node, file, fmt::format("expected a number, got {}", describe(node)));
    const std::string& text = node.Scalar();
    double value = 0.0;
    if (!YAML::convert<double>::decode(node, value))
        fail(node, file, fmt::format("expected a number, got '{}'", text));
    if (!std::isfinite(value)) fail(node, file, fmt::format("'{}' is not a finite number", text));
    // The renderer computes in float: squares and products of larger values would overflow.
    if (std::fabs(value) > kMaxMagnitude)
        fail(node, file, fmt::format("'{}' is too large (at most 1e15 in magnitude)", text));
    return value;
}

int readInt(const YAML::Node& node, const Source& file) {
    const double value = readNumber(node, file);
    if (value != std::floor(value) || std::fabs(value) > 2147483647.0)
        fail(node, file, fmt::format("expected an integer, got '{}'", node.Scalar()));
    return static_cast<int>(value);
}

bool readBool(const YAML::Node& node, const Source& file) {
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
        fail(node, file, fmt::format("expected true or false, got {}", describe(node)));
    return value;
}

std::string readString(const YAML::Node& node, const Source& file) {
    if (!node.IsScalar()) fail(node, file, fmt::format("expected a name, got {}", describe(node)));
    return node.Scalar();
}

Vec3 readVec3(const YAML::Node& node, const Source& file) {
    if (!node.IsSequence() || node.size() != 3)
        fail(node, file, fmt::format("expected [x, y, z], got {}", describe(node)));
    return {readNumber(node[0], file), readNumber(node[1], file), readNumber(node[2], file)};
}

Rgb readRgb(const YAML::Node& node, const Source& file) {
    if (node.IsScalar()) return Rgb(readNumber(node, file));
    if (!node.IsSequence() || node.size() != 3)
        fail(node, file, fmt::format("expected a number or [r, g, b], got {}", describe(node)));
    return {readNumber(node[0], file), readNumber(node[1], file), readNumber(node[2], file)};
}

std::string readChoice(const YAML::Node& node, const Source& file,
                       const std::vector<std::string>& choices) {
    std::string value = readString(node, file);
    if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
    const std::string suggestion = closestMatch(value, choices);
    if (!suggestion.empty())
        fail(node, file, fmt::format("unknown value '{}' (did you mean '{}'?)", value, suggestion));
    fail(node, file,
         fmt::format("unknown value '{}' (expected one of: {})", value, fmt::join(choices, ", ")));
}

std::string nameList(const std::vector<std::string>& names, std::string_view last) {
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) list += i + 1 == names.size() ? last : std::string_view(", ");
        list += names[i];
    }
    return list;
}

}  // namespace illum::yaml
