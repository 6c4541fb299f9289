// SPDX-License-Identifier: Apache-2.0
// Changes to a scene's YAML tree before it is read: `--set key.path=value` overrides grafted
// on, generated defaults merged under an overlay, and the tree written back out (export).

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "illum/io/scene_yaml.h"
#include "illum/io/scene_yaml_parts.h"

namespace illum::scene_yaml {

using namespace illum::yaml;

namespace {

// Grafts "a.b.0.c=value" onto the tree.
void applyOverride(const YAML::Node& root, const Source& source, int index) {
    const std::string& spec = source.overrides[index];
    const SourceLocation where{"--set " + spec, 0, 0};
    const std::size_t eq = spec.find('=');
    if (eq == std::string::npos || eq == 0)
        throw Error(where, "expected key.path=value, e.g. materials.shiny.n=200");
    const std::string path = spec.substr(0, eq);
    const std::string value = spec.substr(eq + 1);
    if (value.find('\n') != std::string::npos) throw Error(where, "the value must be one line");

    std::vector<std::string> keys;
    std::stringstream parts(path);
    for (std::string key; std::getline(parts, key, '.');) {
        if (key.empty()) throw Error(where, fmt::format("empty key in '{}'", path));
        keys.push_back(key);
    }
    YAML::Node node;
    node.reset(root);
    std::string walked;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const std::string& key = keys[i];
        const bool last = i + 1 == keys.size();
        if (node.IsSequence()) {
            std::size_t n = 0;
            const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), n);
            if (ec != std::errc() || end != key.data() + key.size() || n >= node.size())
                throw Error(where, fmt::format("'{}' has {} entries, numbered from 0; there is no "
                                               "'{}'",
                                               walked, node.size(), key));
            if (last) {
                node[n] = loadOverride(value, source, index);
                return;
            }
            YAML::Node next = node[n];
            node.reset(next);
        } else {
            if (!node.IsMap() && !node.IsNull())
                throw Error(where, fmt::format("'{}' is a value, not a mapping", walked));
            // A const lookup: yaml-cpp's non-const operator[] would add the key on its own.
            if (!static_cast<const YAML::Node&>(node)[key]) {
                // A new key: parsed from the override too, so that an error about the key
                // itself (unknown, say) points at the override.
                node.force_insert(
                    loadOverride(key, source, index),
                    last ? loadOverride(value, source, index) : YAML::Node(YAML::NodeType::Map));
                if (last) return;
            } else if (last) {
                node[key] = loadOverride(value, source, index);
                return;
            }
            YAML::Node next = node[key];
            node.reset(next);
        }
        walked += (walked.empty() ? "" : ".") + key;
    }
}

// Mesh files and textures as absolute paths, resolved as the loader resolves them, so that
// the exported text loads the same files from wherever it is saved.
void absolutePaths(const YAML::Node& root, const Source& file) {
    const auto absolute = [&](YAML::Node node) {
        if (node.IsScalar())
            node = std::filesystem::absolute(resolvePath(file, node.Scalar()))
                       .lexically_normal()
                       .string();
    };
    if (!root.IsMap()) return;
    const YAML::Node objects = root["objects"];
    if (objects && objects.IsSequence())
        for (const YAML::Node& o : objects)
            if (o.IsMap() && o["file"]) absolute(o["file"]);
    const YAML::Node materials = root["materials"];
    if (materials && materials.IsMap())
        for (const auto& entry : materials) {
            if (!entry.second.IsMap()) continue;
            for (const auto& key : entry.second)
                if (key.first.IsScalar() && key.first.Scalar().rfind("map_", 0) == 0)
                    absolute(key.second);
        }
}

}  // namespace

void applyOverrides(const YAML::Node& root, const Source& file) {
    for (int i = 0; i < static_cast<int>(file.overrides.size()); ++i) applyOverride(root, file, i);
}

void mergeDefaults(YAML::Node target, const YAML::Node& defaults, bool top) {
    for (const auto& entry : defaults) {
        const std::string key = entry.first.as<std::string>();
        const YAML::Node have = static_cast<const YAML::Node&>(target)[key];
        if (!have) {
            target[key] = entry.second;
        } else if (have.IsMap() && entry.second.IsMap()) {
            mergeDefaults(target[key], entry.second, false);
        } else if (top && key == "objects" && have.IsSequence() && entry.second.IsSequence()) {
            YAML::Node all(YAML::NodeType::Sequence);
            for (const YAML::Node& o : entry.second) all.push_back(o);
            for (const YAML::Node& o : have) all.push_back(o);
            target[key] = all;
        }
    }
}

namespace {

// overridePathProblem's walk.
std::string overridePathWalk(const YAML::Node& root, const std::string& path) {
    std::vector<std::string> keys;
    std::stringstream parts(path);
    for (std::string key; std::getline(parts, key, '.');) keys.push_back(key);
    if (path.empty() || path.back() == '.' ||
        std::any_of(keys.begin(), keys.end(), [](const std::string& k) { return k.empty(); }))
        return fmt::format("'{}' is not a key path (keys joined by '.', e.g. materials.shiny.n)",
                           path);
    YAML::Node node;
    node.reset(root);
    std::string walked;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        const std::string& key = keys[i];
        if (node.IsSequence()) {
            std::size_t n = 0;
            const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), n);
            if (ec != std::errc() || end != key.data() + key.size() || n >= node.size())
                return fmt::format("'{}' has {} entries, numbered from 0; there is no '{}'", walked,
                                   node.size(), key);
            YAML::Node next = node[n];
            node.reset(next);
        } else if (node.IsMap()) {
            const YAML::Node next = static_cast<const YAML::Node&>(node)[key];
            if (!next) {
                if (i == 0) return "";  // an absent section: its keys are checked when read
                std::string have;
                for (const auto& entry : node)
                    if (entry.first.IsScalar())
                        have += (have.empty() ? "" : ", ") + entry.first.Scalar();
                return fmt::format("the scene has no '{}' in '{}' (it has: {})", key, walked,
                                   have.empty() ? "nothing" : have);
            }
            node.reset(next);
        } else {
            return fmt::format("'{}' is a value, not a mapping", walked);
        }
        walked += (walked.empty() ? "" : ".") + key;
    }
    return "";
}

}  // namespace

std::string exportTree(const YAML::Node& root, const Source& file) {
    absolutePaths(root, file);
    YAML::Emitter out;
    out << root;
    return std::string(out.c_str()) + "\n";
}

}  // namespace illum::scene_yaml

namespace illum {

std::string overridePathProblem(const std::string& text, const std::string& path) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        return e.what();
    }
    return scene_yaml::overridePathWalk(root, path);
}

}  // namespace illum
