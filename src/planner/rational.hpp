// Exact values for the search (extensions.md X8.2).
//
// A policy's value is a sum of integer step costs and means over human choices, so it is a
// rational number. Comparing such values as doubles lets rounding decide ties (2 + 1/3 and
// 1 + 4/3 differ in the last bit), so the search keeps every value as an exact fraction and
// converts to a double only for the public result. Numerator and denominator are 128-bit,
// always in lowest terms with a positive denominator; an operation whose exact result does not
// fit throws `RationalOverflow` (the search reports it as a LIMIT rather than round).
#pragma once

#include "common/errors.hpp"

#include <cstdint>

namespace hatp::planner {

// A limit of the library's own (common/errors.hpp): the plan ends with status LIMIT.
struct RationalOverflow : LimitReached {
    RationalOverflow() : LimitReached("an exact policy value does not fit in 128-bit fractions") {}
};

class Rational {
public:
    __extension__ typedef __int128 Int;

    constexpr Rational() = default;
    constexpr Rational(std::int64_t integer) : num_(integer) {}  // NOLINT: costs are integers

    static Rational fraction(Int num, Int den) {
        if (den == 0) throw RationalOverflow{};
        if (den < 0) {
            num = negate(num);
            den = negate(den);
        }
        const Int g = gcd(num < 0 ? negate(num) : num, den);
        Rational r;
        r.num_ = g > 1 ? num / g : num;
        r.den_ = g > 1 ? den / g : den;
        return r;
    }

    Int numerator() const { return num_; }
    Int denominator() const { return den_; }
    bool is_integer() const { return den_ == 1; }

    friend Rational operator+(const Rational& a, const Rational& b) {
        if (a.den_ == 1 && b.den_ == 1) {
            Rational r;
            r.num_ = add(a.num_, b.num_);
            return r;
        }
        // a/b + c/d = (a·(l/b) + c·(l/d)) / l with l = lcm(b, d).
        const Int g = gcd(a.den_, b.den_);
        const Int l = mul(a.den_ / g, b.den_);
        return fraction(add(mul(a.num_, l / a.den_), mul(b.num_, l / b.den_)), l);
    }
    Rational& operator+=(const Rational& b) { return *this = *this + b; }
    friend Rational operator*(const Rational& a, std::int64_t k) {
        const Int g = gcd(k < 0 ? -static_cast<Int>(k) : static_cast<Int>(k), a.den_);
        if (g == 0) return Rational{};
        return fraction(mul(a.num_, static_cast<Int>(k) / g), a.den_ / g);
    }
    Rational divided_by(std::int64_t k) const {
        if (k == 0) throw RationalOverflow{};
        const Int g = gcd(num_ < 0 ? negate(num_) : num_, k < 0 ? -static_cast<Int>(k) : static_cast<Int>(k));
        const Int kk = static_cast<Int>(k) / (g == 0 ? 1 : g);
        return fraction(g == 0 ? num_ : num_ / g, mul(den_, kk));
    }

    friend bool operator==(const Rational& a, const Rational& b) { return a.num_ == b.num_ && a.den_ == b.den_; }
    friend bool operator<(const Rational& a, const Rational& b) {
        if (a.den_ == b.den_) return a.num_ < b.num_;
        return compare(a.num_, a.den_, b.num_, b.den_) < 0;
    }
    friend bool operator>(const Rational& a, const Rational& b) { return b < a; }
    friend bool operator<=(const Rational& a, const Rational& b) { return !(b < a); }

    double to_double() const {
        if (den_ == 1) return static_cast<double>(num_);
        // Both exact as doubles: one correctly rounded division.
        constexpr Int exact = Int{1} << 53;
        if (num_ < exact && -num_ < exact && den_ < exact) return static_cast<double>(num_) / static_cast<double>(den_);
        // Integer part plus the remainder, so large numerators keep their precision.
        const Int whole = num_ / den_;
        const Int rest = num_ % den_;
        return static_cast<double>(whole) + static_cast<double>(rest) / static_cast<double>(den_);
    }

private:
    static Int negate(Int v) {
        Int r;
        if (__builtin_sub_overflow(Int{0}, v, &r)) throw RationalOverflow{};
        return r;
    }
    static Int add(Int a, Int b) {
        Int r;
        if (__builtin_add_overflow(a, b, &r)) throw RationalOverflow{};
        return r;
    }
    static Int mul(Int a, Int b) {
        Int r;
        if (__builtin_mul_overflow(a, b, &r)) throw RationalOverflow{};
        return r;
    }
    static Int gcd(Int a, Int b) {  // a, b >= 0
        while (b != 0) {
            const Int t = a % b;
            a = b;
            b = t;
        }
        return a;
    }
    // Sign of a/b - c/d (b, d > 0) without overflow: compare floors, then the reciprocals of the
    // fractional parts (a continued-fraction walk).
    static int compare(Int a, Int b, Int c, Int d) {
        for (;;) {
            Int qa = a / b, ra = a % b;
            if (ra < 0) { ra += b; --qa; }
            Int qc = c / d, rc = c % d;
            if (rc < 0) { rc += d; --qc; }
            if (qa != qc) return qa < qc ? -1 : 1;
            if (ra == 0 || rc == 0) {
                if (ra == rc) return 0;
                return ra == 0 ? -1 : 1;
            }
            // ra/b vs rc/d  <=>  d/rc vs b/ra (reversed)
            a = d; c = b;
            b = rc; d = ra;
        }
    }

    Int num_ = 0;
    Int den_ = 1;
};

} // namespace hatp::planner
