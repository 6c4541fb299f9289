// SPDX-License-Identifier: Apache-2.0
#pragma once

// The message catalogue: every user-facing text of `explain`, `eval`, the plots, the figures
// and the viewer's page, in English and European Portuguese. The English text is the key
// (gettext's msgid); the translations are po/pt.po, checked with `msgfmt --check` and compiled
// at build time into a table here and into messages.json for the page (cmake/po_catalog.py).
// No locale or libintl is needed at run time.
//
//   i18n::text(lang, "Ambient")                       // "Ambiente" in pt
//   i18n::tr(lang, "light {0} ({1})", 1, "point")     // placeholders {0}, {1}, … as fmt's
//
// A text absent from the catalogue comes back as it is (English); the tests fail on one
// (i18n.msgids: every msgid in the code and the page is in po/pt.po, translated).

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "illum/util/enum_names.h"

namespace illum::i18n {

enum class Lang { en, pt };

}  // namespace illum::i18n

namespace illum {
template <>
struct EnumNames<i18n::Lang> {
    static constexpr std::array<EnumName<i18n::Lang>, 2> kTable = {
        {{i18n::Lang::en, "en"}, {i18n::Lang::pt, "pt"}}};
};
}  // namespace illum

namespace illum::i18n {

/// One message: its English text (the key) and its Portuguese one ("" when untranslated).
struct Message {
    std::string_view id;
    std::string_view pt;
};

/// Every message of the catalogue, sorted by id (bytewise).
std::span<const Message> messages();

/// `msgid` in `lang`: the translation, or `msgid` itself when the catalogue lacks it.
std::string_view text(Lang lang, std::string_view msgid);

/// text(lang, msgid) with its placeholders {0}, {1}, … replaced by `args` as fmt formats them.
/// Throws fmt::format_error on a message whose placeholders the arguments do not fill
/// (msgfmt --check keeps the translations' placeholders the same as the English ones').
template <typename... Args>
std::string tr(Lang lang, std::string_view msgid, const Args&... args) {
    const std::string_view message = text(lang, msgid);
    return fmt::vformat(fmt::string_view(message.data(), message.size()),
                        fmt::make_format_args(args...));
}

/// The language a locale name or language tag names: "pt", "pt_PT.UTF-8", "pt-BR" → pt;
/// "en", "en_GB", "C", "C.UTF-8", "POSIX" → en; anything else: none.
std::optional<Lang> langFromName(std::string_view name);

/// The user's language from the environment as gettext looks for it: the first of LANGUAGE
/// (a colon-separated list, its first entry that names a language of the catalogue), LC_ALL,
/// LC_MESSAGES and LANG that is set and not empty; English when none names one.
Lang langFromEnvironment();

}  // namespace illum::i18n
