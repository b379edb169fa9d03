// A token-level mutator for `.hatp` text, shared by the harnesses that fuzz whole domains.
//
// Byte-level mutations of a domain almost always produce a syntax error in the first few bytes,
// so the checker's and planner's deeper code is rarely reached. This mutator cuts the input into
// tokens (identifiers and keywords, numbers, operators and punctuation, whitespace, comments)
// and edits whole tokens — deletes, duplicates or swaps one, replaces one by another token of the
// input or by a word of the language's dictionary — so that most mutants still parse. Now and
// then it hands over to libFuzzer's own byte mutator, which keeps the search unbiased.
#pragma once

#include <hatp/hatp.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <string_view>
#include <vector>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace hatp::fuzz {

// The words a mutant may gain: every reserved word (from the one table the language has), the
// operators and punctuation, and a few names and numbers that the example domains use.
inline const std::vector<std::string>& dictionary() {
    static const std::vector<std::string> words = [] {
        std::vector<std::string> out = hatp::keywords();
        for (const char* extra : {"(", ")", "{", "}", ";", ",", ":", "=", "==", "!=", "<", "<=", ">", ">=", "+",
                                  "-", "*", "/", "%", "+=", "-=", "->", "|", ".", "robot", "human", "self",
                                  "kitchen", "room", "0", "1", "2", "-1", "9223372036854775807", "\n", " "})
            out.emplace_back(extra);
        return out;
    }();
    return words;
}

// Splits text into tokens; concatenating them gives the text back.
inline std::vector<std::string_view> tokenize(std::string_view text) {
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    auto is_word = [](unsigned char c) { return c == '_' || (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    while (i < text.size()) {
        const std::size_t start = i;
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (is_word(c)) {
            while (i < text.size() && is_word(static_cast<unsigned char>(text[i]))) ++i;
        } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
        } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
            while (i < text.size() && text[i] != '\n') ++i;
        } else if (i + 1 < text.size() && std::strchr("=!<>+-", c) && std::strchr("=>", text[i + 1])) {
            i += 2;
        } else {
            ++i;
        }
        tokens.push_back(text.substr(start, i - start));
    }
    return tokens;
}

// One token-level mutation of data[0, size) in place; returns the new size (≤ max_size).
inline std::size_t mutate_tokens(std::uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed) {
    std::minstd_rand random(seed);
    if (size == 0 || random() % 8 == 0) return LLVMFuzzerMutate(data, size, max_size);
    const std::string original(reinterpret_cast<const char*>(data), size);
    std::vector<std::string_view> tokens = tokenize(original);
    const auto& words = dictionary();
    auto pick = [&](std::size_t n) { return static_cast<std::size_t>(random() % n); };
    const int edits = 1 + static_cast<int>(random() % 3);
    std::vector<std::string> owned;  // replacement words stay alive while `tokens` points at them
    owned.reserve(static_cast<std::size_t>(edits));
    for (int e = 0; e < edits && !tokens.empty(); ++e) {
        const std::size_t at = pick(tokens.size());
        switch (random() % 5) {
        case 0: tokens.erase(tokens.begin() + static_cast<std::ptrdiff_t>(at)); break;
        case 1: tokens.insert(tokens.begin() + static_cast<std::ptrdiff_t>(at), tokens[at]); break;
        case 2: std::swap(tokens[at], tokens[pick(tokens.size())]); break;
        case 3: tokens[at] = tokens[pick(tokens.size())]; break;
        default:
            owned.push_back(words[pick(words.size())]);
            tokens.insert(tokens.begin() + static_cast<std::ptrdiff_t>(at), owned.back());
            break;
        }
    }
    std::string out;
    for (std::string_view token : tokens) out += token;
    if (out.size() > max_size) out.resize(max_size);
    std::memcpy(data, out.data(), out.size());
    return out.size();
}

} // namespace hatp::fuzz
