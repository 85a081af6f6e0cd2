// The fast number writers of the large outputs (lib/io/number_text.hpp) against the
// standard formatting they replace: the same bytes for every value tried (exact equality,
// no tolerance). References: std::to_chars(general, precision), fmt's "{:.1f}"/"{:.2f}".
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "../lib/io/output/number_text.hpp"

namespace {

using fr9dof::io::detail::append_fixed;
using fr9dof::io::detail::append_general;

std::string standard_general(double v, int precision) {
    char buf[64];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general,
                                          precision).ptr);
}
std::string fast_general(double v, int precision) {
    std::string s;
    append_general(s, v, precision);
    return s;
}
std::string fast_fixed(double v, int decimals) {
    std::string s;
    append_fixed(s, v, decimals);
    return s;
}
std::string standard_fixed(double v, int decimals) {
    return decimals == 1 ? fmt::format("{:.1f}", v) : fmt::format("{:.2f}", v);
}

/// Counts the values whose texts differ, and keeps the first for the message.
struct Mismatch {
    long count = 0;
    std::string first;
    void check(const std::string& fast, const std::string& standard, double v) {
        if (fast == standard) return;
        if (count++ == 0) first = fmt::format("{:a}: fast '{}', standard '{}'", v, fast, standard);
    }
};

}  // namespace

TEST_CASE("append_general writes what std::to_chars general writes", "[io][format]") {
    Mismatch m;
    std::mt19937_64 rng(20261217);
    // Any finite double (random bit patterns: every exponent), both signs.
    for (int i = 0; i < 1'000'000; ++i) {
        const std::uint64_t bits = rng();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v)) continue;
        m.check(fast_general(v, 10), standard_general(v, 10), v);
    }
    // The values of the tables: 1e-20 .. 1e12, log-uniform.
    std::uniform_real_distribution<double> decade(-20, 12);
    for (int i = 0; i < 1'000'000; ++i) {
        const double v = std::pow(10.0, decade(rng)) * (i % 2 == 0 ? 1 : -1);
        m.check(fast_general(v, 10), standard_general(v, 10), v);
    }
    // Decimal values with 11 digits ending in 5 (ties of the 10-digit rounding in decimal,
    // near-ties in binary), with 10 digits and fewer, across the fixed/scientific switch
    // (exponents -5..11), 9.999999999x (the carry to the next decade), powers of ten.
    for (int e = -25; e <= 25; ++e) {
        const double p = std::pow(10.0, e);
        for (long k = 0; k < 20'000; ++k) {
            const double mantissa = 1.0 + static_cast<double>(rng() % 900'000'000'000ULL) * 1e-11;
            for (double v : {mantissa * p, (std::floor(mantissa * 1e9) + 0.5) * 1e-9 * p,
                             std::floor(mantissa * 1e9) * 1e-9 * p, 9.9999999995 * p,
                             9.99999999949 * p, 9.99999999951 * p, p, 0.5 * p, 1.5 * p}) {
                m.check(fast_general(v, 10), standard_general(v, 10), v);
                m.check(fast_general(-v, 10), standard_general(-v, 10), -v);
            }
        }
    }
    // 12 digits (extended_psd_v<speed>.csv), log-uniform and with ties of the 12th digit.
    for (int i = 0; i < 1'000'000; ++i) {
        const double v = std::pow(10.0, decade(rng));
        m.check(fast_general(v, 12), standard_general(v, 12), v);
        const double tie = (std::floor(v * 1e11 / std::pow(10.0, std::floor(std::log10(v)))) + 0.5) *
                           std::pow(10.0, std::floor(std::log10(v))) * 1e-11;
        m.check(fast_general(tie, 12), standard_general(tie, 12), tie);
    }
    // Other precisions (the fast path serves 1..12, the rest is the standard's).
    for (int precision = 1; precision <= 17; ++precision)
        for (int i = 0; i < 50'000; ++i) {
            const double v = std::pow(10.0, decade(rng));
            m.check(fast_general(v, precision), standard_general(v, precision), v);
        }
    for (double v : {0.0, -0.0, std::numeric_limits<double>::min(),
                     std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(),
                     -std::numeric_limits<double>::max(), 1e-5, 1e-4, 9.9999999999e-5, 1e9, 1e10,
                     9999999999.5, 1234567890.5, 0.1, 0.2, 0.3})
        for (int precision : {1, 6, 10, 12})
            m.check(fast_general(v, precision), standard_general(v, precision), v);
    INFO(m.first);
    CHECK(m.count == 0);
}

TEST_CASE("append_fixed writes what fmt's {:.1f} and {:.2f} write", "[io][format]") {
    Mismatch m;
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> coordinate(-3000, 3000);
    for (int decimals : {1, 2}) {
        for (int i = 0; i < 1'000'000; ++i) {
            const double v = coordinate(rng);
            m.check(fast_fixed(v, decimals), standard_fixed(v, decimals), v);
        }
        // Exact binary ties (k/8, k/16: 0.125, 0.375, ...), decimal near-ties (k/1000),
        // tiny negatives ("-0.00"), -0, large values (the fallback).
        for (int k = -40'000; k <= 40'000; ++k) {
            for (double v : {k / 8.0, k / 16.0, k / 1000.0, k / 200.0, k * 1e-6, k * 1e3,
                             k * 1e5}) {
                m.check(fast_fixed(v, decimals), standard_fixed(v, decimals), v);
            }
        }
        for (double v : {0.0, -0.0, -0.004, -0.04, 0.05, 0.005, 0.015, 0.025, 1e7, 1e8, 1e9,
                         1e15, 1e20, -1e20, 99999999.995, 2.675, 1.005})
            m.check(fast_fixed(v, decimals), standard_fixed(v, decimals), v);
    }
    INFO(m.first);
    CHECK(m.count == 0);
}
