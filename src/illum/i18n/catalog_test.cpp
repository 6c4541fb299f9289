// SPDX-License-Identifier: Apache-2.0
// The message catalogue: every message in both languages, placeholders that the translation
// keeps, lookups, and the language taken from the environment as gettext takes it.

#include "illum/i18n/catalog.h"

#include <cstdlib>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <fmt/args.h>
#include <gtest/gtest.h>

namespace illum::i18n {
namespace {

// The placeholder numbers of a message: "{0} of {2}" → {0, 2}.
std::set<int> placeholders(std::string_view text) {
    std::set<int> found;
    const std::string s(text);
    const std::regex field(R"(\{(\d+)\})");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), field); it != std::sregex_iterator();
         ++it)
        found.insert(std::stoi((*it)[1].str()));
    return found;
}

TEST(Catalogue, EveryMessageHasBothLanguages) {
    ASSERT_GT(messages().size(), 100u);
    for (const Message& m : messages()) {
        EXPECT_FALSE(m.id.empty());
        EXPECT_FALSE(m.pt.empty()) << "no Portuguese for \"" << m.id << "\" in po/pt.po";
    }
}

TEST(Catalogue, TranslationsKeepThePlaceholders) {
    for (const Message& m : messages()) {
        const std::set<int> english = placeholders(m.id);
        EXPECT_EQ(placeholders(m.pt), english) << m.id;
        // Filled with as many arguments as the English uses, neither text throws.
        const int count = english.empty() ? 0 : *english.rbegin() + 1;
        std::vector<std::string> args(static_cast<std::size_t>(count), "x");
        fmt::dynamic_format_arg_store<fmt::format_context> store;
        for (const std::string& a : args) store.push_back(a);
        if (count > 0) {
            EXPECT_NO_THROW((void)fmt::vformat(m.id, store)) << m.id;
            EXPECT_NO_THROW((void)fmt::vformat(m.pt, store)) << m.pt;
        }
    }
}

TEST(Catalogue, SortedForLookup) {
    const auto all = messages();
    for (std::size_t i = 1; i < all.size(); ++i) EXPECT_LT(all[i - 1].id, all[i].id);
}

TEST(Catalogue, LooksUpAndFillsPlaceholders) {
    // The words of po/pt.po, as the lecture writes them.
    EXPECT_EQ(text(Lang::pt, "ambient"), "ambiente");
    EXPECT_EQ(text(Lang::pt, "Diffuse reflection"), "Reflexão difusa");
    EXPECT_EQ(text(Lang::pt, "viewer"), "observador");
    EXPECT_EQ(text(Lang::pt, "Light source"), "Fonte de luz");
    EXPECT_EQ(text(Lang::en, "ambient"), "ambient");
    EXPECT_EQ(tr(Lang::pt, "point {0}", "P"), "ponto P");
    EXPECT_EQ(tr(Lang::en, "point {0}", 3), "point 3");
    EXPECT_EQ(tr(Lang::pt, "max {0} at t = {1}", "1", "0.5"), "máx. 1 em t = 0.5");
    // A text the catalogue lacks comes back as it is.
    EXPECT_EQ(text(Lang::pt, "no such message"), "no such message");
}

TEST(Catalogue, LanguageNames) {
    EXPECT_EQ(langFromName("pt"), Lang::pt);
    EXPECT_EQ(langFromName("pt_PT.UTF-8"), Lang::pt);
    EXPECT_EQ(langFromName("pt-BR"), Lang::pt);
    EXPECT_EQ(langFromName("pt_PT@euro"), Lang::pt);
    EXPECT_EQ(langFromName("en_GB.UTF-8"), Lang::en);
    EXPECT_EQ(langFromName("C"), Lang::en);
    EXPECT_EQ(langFromName("POSIX"), Lang::en);
    EXPECT_EQ(langFromName("C.UTF-8"), Lang::en);
    EXPECT_EQ(langFromName("fr_FR"), std::nullopt);
    EXPECT_EQ(langFromName(""), std::nullopt);
}

// Sets the four variables for one test and puts them back after it.
class LangEnvironment : public ::testing::Test {
  protected:
    static constexpr const char* kNames[] = {"LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG"};
    void SetUp() override {
        for (const char* name : kNames) {
            const char* v = std::getenv(name);
            saved_.push_back(v ? std::optional<std::string>(v) : std::nullopt);
            unsetenv(name);
        }
    }
    void TearDown() override {
        for (std::size_t i = 0; i < saved_.size(); ++i) {
            if (saved_[i])
                setenv(kNames[i], saved_[i]->c_str(), 1);
            else
                unsetenv(kNames[i]);
        }
    }
    std::vector<std::optional<std::string>> saved_;
};

TEST_F(LangEnvironment, EnglishWhenNothingIsSet) { EXPECT_EQ(langFromEnvironment(), Lang::en); }

TEST_F(LangEnvironment, LangAndItsOverrides) {
    setenv("LANG", "pt_PT.UTF-8", 1);
    EXPECT_EQ(langFromEnvironment(), Lang::pt);
    setenv("LC_MESSAGES", "en_US.UTF-8", 1);  // before LANG
    EXPECT_EQ(langFromEnvironment(), Lang::en);
    setenv("LC_ALL", "pt_BR.UTF-8", 1);  // before LC_MESSAGES
    EXPECT_EQ(langFromEnvironment(), Lang::pt);
    setenv("LANGUAGE", "en", 1);  // before them all
    EXPECT_EQ(langFromEnvironment(), Lang::en);
}

TEST_F(LangEnvironment, LanguageListTakesItsFirstKnownEntry) {
    setenv("LANG", "en_US.UTF-8", 1);
    setenv("LANGUAGE", "fr:pt_PT:en", 1);
    EXPECT_EQ(langFromEnvironment(), Lang::pt);
    setenv("LANGUAGE", "fr:de", 1);  // none known: the locale decides
    EXPECT_EQ(langFromEnvironment(), Lang::en);
    setenv("LANG", "pt_PT.UTF-8", 1);
    EXPECT_EQ(langFromEnvironment(), Lang::pt);
}

TEST_F(LangEnvironment, EmptyOrUnknownLocale) {
    setenv("LC_ALL", "", 1);  // empty: as if unset
    setenv("LANG", "pt_PT", 1);
    EXPECT_EQ(langFromEnvironment(), Lang::pt);
    setenv("LC_ALL", "fr_FR.UTF-8", 1);  // a language the catalogue lacks: English
    EXPECT_EQ(langFromEnvironment(), Lang::en);
}

}  // namespace
}  // namespace illum::i18n
