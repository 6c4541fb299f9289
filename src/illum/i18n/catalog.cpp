// SPDX-License-Identifier: Apache-2.0
#include "illum/i18n/catalog.h"

#include <algorithm>
#include <cstdlib>

namespace illum::i18n {

namespace detail {
// The generated table (build/<preset>/generated/i18n_messages.cpp, from po/pt.po).
extern const Message kMessages[];
extern const std::size_t kMessageCount;
}  // namespace detail

std::span<const Message> messages() { return {detail::kMessages, detail::kMessageCount}; }

std::string_view text(Lang lang, std::string_view msgid) {
    if (lang == Lang::en) return msgid;
    const std::span<const Message> all = messages();
    // Sorted bytewise by the generator; std::string_view compares as unsigned char too.
    const auto it =
        std::lower_bound(all.begin(), all.end(), msgid,
                         [](const Message& m, std::string_view id) { return m.id < id; });
    if (it == all.end() || it->id != msgid || it->pt.empty()) return msgid;
    return it->pt;
}

std::optional<Lang> langFromName(std::string_view name) {
    // The language is what comes before a territory, a codeset or a modifier.
    const std::string_view language = name.substr(0, name.find_first_of("_-.@"));
    if (language == "C" || language == "POSIX") return Lang::en;  // "C.UTF-8" too
    return enumFromName<Lang>(language);
}

Lang langFromEnvironment() {
    // NOLINTNEXTLINE(concurrency-mt-unsafe): read once, before any thread changes it
    if (const char* list = std::getenv("LANGUAGE"); list && *list) {
        std::string_view rest(list);
        while (!rest.empty()) {
            const std::size_t colon = rest.find(':');
            if (const auto lang = langFromName(rest.substr(0, colon))) return *lang;
            if (colon == std::string_view::npos) break;
            rest.remove_prefix(colon + 1);
        }
    }
    for (const char* variable : {"LC_ALL", "LC_MESSAGES", "LANG"}) {
        // NOLINTNEXTLINE(concurrency-mt-unsafe): as above
        const char* value = std::getenv(variable);
        if (value && *value) return langFromName(value).value_or(Lang::en);
    }
    return Lang::en;
}

}  // namespace illum::i18n
