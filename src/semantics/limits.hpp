// The sizes the checker accepts, so that a checked domain can be compiled and planned within
// bounded memory and bounded work per evaluation (docs/limits.md).
//
// Sizes multiply — an attribute's instances are the product of its parameters' domains, nested
// quantifiers evaluate their body for every combination of their domains — so the products are
// computed saturated (never wrapping around) and compared with these limits. A domain past a
// limit gets a diagnostic (E0305, E0601, E0602, E0603) instead of being compiled.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace hatp::sema::limits {

// Attribute instances, per attribute (E0305) and in the whole domain (E0601). Every search state
// holds a value per instance, so this also bounds the size of one state.
constexpr std::uint64_t max_instances = 1'000'000;
// Quantifiers nested inside one another in one expression or effect, with those of an
// enclosing effect `forall` (E0602).
constexpr int max_quantifier_nesting = 16;
// The product of the domain sizes of nested quantifiers: how many times the innermost body may
// be evaluated in one evaluation (E0603).
constexpr std::uint64_t max_quantifier_product = 1'000'000;

// a * b, or the largest value when that overflows.
inline std::uint64_t saturating_product(std::uint64_t a, std::uint64_t b) {
    std::uint64_t product = 0;
    if (__builtin_mul_overflow(a, b, &product)) return std::numeric_limits<std::uint64_t>::max();
    return product;
}

// A saturated count for a message: the number, or "more than" the largest when it saturated.
inline std::string count_text(std::uint64_t count) {
    if (count == std::numeric_limits<std::uint64_t>::max()) return "more than 18446744073709551615";
    return std::to_string(count);
}

}  // namespace hatp::sema::limits
