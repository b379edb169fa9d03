// The editors' syntax files (editors/) cannot include the language's word table
// (src/common/keywords.hpp), so each lists the keywords itself; these tests hold the lists to the
// table: every reserved word is coloured as a keyword, every word coloured as a keyword is one,
// and the contextual words appear in the rules that colour them only in their context.
#include "common/keywords.hpp"

#include <catch2/catch.hpp>

#include <hatp/hatp.hpp>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

std::string read_file(const std::string& relative) {
    std::ifstream in(std::string(HATP_SOURCE_DIR) + "/" + relative, std::ios::binary);
    std::stringstream content;
    content << in.rdbuf();
    return content.str();
}

std::set<std::string> words_in(const std::string& text) {
    std::set<std::string> words;
    const std::regex word("[A-Za-z_][A-Za-z0-9_]*");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), word); it != std::sregex_iterator(); ++it)
        words.insert(it->str());
    return words;
}

const std::set<std::string>& reserved() {
    static const std::set<std::string> words(hatp::lexicon::reserved_words.begin(),
                                             hatp::lexicon::reserved_words.end());
    return words;
}

// The reserved words match the editor's plain keyword lists exactly, and each contextual word is
// somewhere in the file (in the context rules).
void check_against_table(const std::set<std::string>& listed, const std::string& file_text) {
    for (const std::string& word : listed) {
        INFO("listed as a keyword: " << word);
        CHECK(reserved().count(word) == 1);
    }
    for (const std::string& word : reserved()) {
        INFO("reserved word not listed: " << word);
        CHECK(listed.count(word) == 1);
    }
    const std::set<std::string> all = words_in(file_text);
    for (std::string_view word : hatp::lexicon::contextual_words) {
        INFO("contextual word missing: " << word);
        CHECK(all.count(std::string(word)) == 1);
    }
}

} // namespace

TEST_CASE("the public keywords() are the reserved words, then the contextual ones") {
    const std::vector<std::string>& words = hatp::keywords();
    REQUIRE(words.size() == hatp::lexicon::reserved_words.size() + hatp::lexicon::contextual_words.size());
    for (std::size_t i = 0; i < hatp::lexicon::reserved_words.size(); ++i)
        CHECK(words[i] == hatp::lexicon::reserved_words[i]);
    for (std::size_t i = 0; i < hatp::lexicon::contextual_words.size(); ++i)
        CHECK(words[hatp::lexicon::reserved_words.size() + i] == hatp::lexicon::contextual_words[i]);
}

TEST_CASE("Vim's syntax file lists the language's keywords") {
    const std::string text = read_file("editors/vim/syntax/hatp.vim");
    REQUIRE_FALSE(text.empty());
    std::set<std::string> listed;
    const std::regex line(R"(syntax keyword (\w+) ([^\n]*))");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), line); it != std::sregex_iterator(); ++it) {
        if ((*it)[1] == "hatpTodo") continue;
        for (const std::string& word : words_in((*it)[2])) listed.insert(word);
    }
    listed.erase("contained");
    check_against_table(listed, text);
}

TEST_CASE("Emacs' hatp-mode lists the language's keywords") {
    const std::string text = read_file("editors/emacs/hatp-mode.el");
    REQUIRE_FALSE(text.empty());
    std::set<std::string> listed;
    // `(defconst hatp--clause-keywords '("pre" …))` and `(regexp-opt '("bool" "int") 'symbols)`
    const std::regex list(R"((?:defconst hatp--[a-z-]+-keywords\s*|regexp-opt )'\(([^)]*)\))");
    const std::regex quoted("\"([A-Za-z_]+)\"");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), list); it != std::sregex_iterator(); ++it) {
        const std::string items = (*it)[1];
        for (auto q = std::sregex_iterator(items.begin(), items.end(), quoted); q != std::sregex_iterator(); ++q)
            listed.insert((*q)[1]);
    }
    check_against_table(listed, text);
}

TEST_CASE("the VS Code TextMate grammar lists the language's keywords") {
    const std::string text = read_file("editors/vscode/syntaxes/hatp.tmLanguage.json");
    REQUIRE_FALSE(text.empty());
    std::set<std::string> listed;
    // `"match": "\\b(if|else)\\b"` and `"match": "\\bself\\b"`: a rule that is only keywords
    const std::regex rule(R"re("match": "\\\\b\(?([a-z|]+)\)?\\\\b")re");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), rule); it != std::sregex_iterator(); ++it)
        for (const std::string& word : words_in((*it)[1])) listed.insert(word);
    check_against_table(listed, text);
}
