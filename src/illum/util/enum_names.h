// SPDX-License-Identifier: Apache-2.0
#pragma once

// One name table per enum, value ↔ name: the parsers of scene and probe files, the printers
// (explain text, JSON, exported YAML), the command line's choices and the viewer's option
// lists all read the same table. An enum opts in by specialising EnumNames beside its
// declaration:
//
//   template <> struct EnumNames<SpecularModel> {
//       static constexpr std::array<EnumName<SpecularModel>, 2> kTable = {{
//           {SpecularModel::phong, "phong"}, {SpecularModel::blinn, "blinn"}}};
//   };

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace illum {

template <typename E>
struct EnumName {
    E value;
    std::string_view name;
};

/// Specialised per enum with a `static constexpr std::array<EnumName<E>, N> kTable`, in the
/// order the names are listed to users.
template <typename E>
struct EnumNames;

/// The name of `value` in its enum's table ("" for a value the table lacks).
template <typename E>
constexpr std::string_view nameOf(E value) {
    for (const EnumName<E>& entry : EnumNames<E>::kTable)
        if (entry.value == value) return entry.name;
    return {};
}

/// The value called `name`, if any (whole, case-sensitive names).
template <typename E>
constexpr std::optional<E> enumFromName(std::string_view name) {
    for (const EnumName<E>& entry : EnumNames<E>::kTable)
        if (entry.name == name) return entry.value;
    return std::nullopt;
}

/// Every name of the enum, in the table's order.
template <typename E>
std::vector<std::string> namesOf() {
    std::vector<std::string> names;
    names.reserve(EnumNames<E>::kTable.size());
    for (const EnumName<E>& entry : EnumNames<E>::kTable) names.emplace_back(entry.name);
    return names;
}

}  // namespace illum
