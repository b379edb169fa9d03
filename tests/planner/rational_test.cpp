// Exact values of the search (extensions.md X8.2): fractions in lowest terms, exact comparison
// however far apart the denominators, and an overflow that is reported, never rounded.
#include "planner/rational.hpp"

#include <catch2/catch.hpp>

using hatp::planner::Rational;
using hatp::planner::RationalOverflow;

TEST_CASE("rational: sums and means stay exact and in lowest terms") {
    const Rational third = Rational(1).divided_by(3);
    const Rational a = Rational(2) + third;                   // 7/3
    const Rational b = Rational(1) + Rational(4).divided_by(3);  // 7/3
    CHECK(a == b);
    CHECK_FALSE(a < b);
    CHECK_FALSE(b < a);
    CHECK(a.numerator() == 7);
    CHECK(a.denominator() == 3);
    CHECK((Rational(6).divided_by(4)).denominator() == 2);
    CHECK((third + third + third).is_integer());
    CHECK((Rational(5) * 3) == Rational(15));
    CHECK((Rational(-3).divided_by(6)).numerator() == -1);
    // Doubles would call these two different: 2 + 1/3 > 1 + 4/3 after rounding.
    CHECK(2.0 + 1.0 / 3.0 != 1.0 + 4.0 / 3.0);
}

TEST_CASE("rational: comparisons of fractions whose cross products would overflow") {
    const Rational::Int big = Rational::Int{1} << 100;
    const Rational x = Rational::fraction(big + 1, big);  // 1 + 2^-100
    const Rational y = Rational::fraction(big + 3, big + 2);  // 1 + 1/(2^100 + 2)
    CHECK(y < x);
    CHECK_FALSE(x < y);
    CHECK(Rational(1) < y);
    CHECK(Rational::fraction(-big - 1, big) < Rational(-1));
}

TEST_CASE("rational: conversion to double is the nearest double") {
    CHECK(Rational(7).divided_by(3).to_double() == 7.0 / 3.0);
    CHECK((Rational(1236067) + Rational(1).divided_by(2)).to_double() == 1236067.5);
    CHECK(Rational(15).divided_by(4).to_double() == 3.75);
}

TEST_CASE("rational: an exact result that does not fit throws instead of rounding") {
    const Rational::Int big = Rational::Int{1} << 120;
    const Rational huge = Rational::fraction(big, 1);
    const auto add_many = [&] {
        Rational sum;
        for (int k = 0; k < 200; ++k) sum += huge;
        return sum;
    };
    CHECK_THROWS_AS(add_many(), RationalOverflow);
    CHECK_THROWS_AS(huge * 1024, RationalOverflow);
    const Rational tiny = Rational::fraction(1, big);
    CHECK_THROWS_AS(tiny.divided_by(1 << 20), RationalOverflow);
}
