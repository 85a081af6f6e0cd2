// Fast number texts: number_text.hpp. Both writers round a scaled value to an integer in
// double arithmetic and leave to the standard formatter the values where that rounding
// could differ from the rounding of the exact binary value: those within a margin (far
// wider than the arithmetic's error) of a tie.
#include "number_text.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>

namespace fr9dof::io::detail {

void append_fixed(std::string& out, double v, int decimals) {
    const double t = std::fabs(v) * (decimals == 1 ? 10.0 : 100.0);
    const double whole = std::floor(t);
    const double frac = t - whole;
    // t carries the rounding error of one product, at most 1.1e-16 t <= 1.1e-8 below 1e8:
    // away from a tie by 1e-6 the rounding of t is the rounding of the exact value.
    if (!(t < 1e8) || std::fabs(frac - 0.5) < 1e-6) {
        if (decimals == 1)
            fmt::format_to(std::back_inserter(out), "{:.1f}", v);
        else
            fmt::format_to(std::back_inserter(out), "{:.2f}", v);
        return;
    }
    auto n = static_cast<unsigned long>(whole) + (frac > 0.5 ? 1 : 0);
    char buf[24];
    char* p = buf + sizeof buf;
    for (int i = 0; i < decimals; ++i) {
        *--p = static_cast<char>('0' + n % 10);
        n /= 10;
    }
    *--p = '.';
    do {
        *--p = static_cast<char>('0' + n % 10);
        n /= 10;
    } while (n != 0);
    if (std::signbit(v)) *--p = '-';
    out.append(p, buf + sizeof buf);
}

namespace {

void append_general_standard(std::string& out, double v, int precision) {
    char buf[64];
    out.append(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision).ptr);
}

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                             1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                             1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// a * 10^k with at most two roundings (each power exact up to 10^22), NaN beyond 10^+-44.
double scale_by_pow10(double a, int k) {
    if (k >= 0) {
        if (k <= 22) return a * kPow10[k];
        if (k <= 44) return a * kPow10[22] * kPow10[k - 22];
    } else {
        k = -k;
        if (k <= 22) return a / kPow10[k];
        if (k <= 44) return a / kPow10[22] / kPow10[k - 22];
    }
    return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

void append_general(std::string& out, double v, int precision) {
    // The P significant digits are the integer nearest to m = |v| 10^(P-1-E), E the decimal
    // exponent. m carries at most two roundings, |error| <= 2.2e-16 m < 2.2e-16 10^P (2.2e-6
    // for P = 10, 2.2e-4 for P = 12): away from a tie of that rounding by a margin 20 times
    // wider (at least 1e-4) the digits are those of the exact binary value, which is what
    // the standard's rounding gives. Zero, subnormals, P > 12, decimal exponents beyond
    // 10^(P-45) .. 10^(P+43) and near-ties: the standard's text.
    const double a = std::fabs(v);
    if (precision < 1 || precision > 12 || !(a >= std::numeric_limits<double>::min()) ||
        !(a <= std::numeric_limits<double>::max())) {
        append_general_standard(out, v, precision);
        return;
    }
    const int P = precision;
    // E from the binary exponent: a = f 2^b, f in [0.5, 1), so log10 a lies in
    // [(b-1) log10 2, b log10 2): the estimate is E or E - 1.
    int b = 0;
    (void)std::frexp(a, &b);
    int e = static_cast<int>(std::floor((b - 1) * 0.30102999566398120));
    double m = scale_by_pow10(a, P - 1 - e);
    if (m >= kPow10[P]) {  // the estimate one low
        ++e;
        m = scale_by_pow10(a, P - 1 - e);
    } else if (m < kPow10[P - 1]) {
        --e;
        m = scale_by_pow10(a, P - 1 - e);
    }
    const double whole = std::floor(m);
    const double frac = m - whole;
    const double margin = std::max(1e-4, 20 * 2.3e-16 * kPow10[P]);
    if (!(m >= kPow10[P - 1] && m < kPow10[P]) || std::fabs(frac - 0.5) < margin) {
        append_general_standard(out, v, precision);
        return;
    }
    auto digits = static_cast<unsigned long long>(whole) + (frac > 0.5 ? 1 : 0);
    if (digits == static_cast<unsigned long long>(kPow10[P])) {  // 9.99..95 -> 10.0..0
        digits /= 10;
        ++e;
    }
    char d[20];
    const int n0 = P;
    for (int i = n0 - 1; i >= 0; --i) {
        d[i] = static_cast<char>('0' + digits % 10);
        digits /= 10;
    }
    int n = n0;
    const bool negative = std::signbit(v);
    while (n > 1 && d[n - 1] == '0') --n;  // %g drops trailing zeros
    char buf[48];
    char* q = buf;
    if (negative) *q++ = '-';
    if (e >= -4 && e < precision) {  // %g: fixed notation
        if (e >= 0) {
            for (int i = 0; i <= e; ++i) *q++ = i < n ? d[i] : '0';
            if (n > e + 1) {
                *q++ = '.';
                for (int i = e + 1; i < n; ++i) *q++ = d[i];
            }
        } else {
            *q++ = '0';
            *q++ = '.';
            for (int i = 0; i < -e - 1; ++i) *q++ = '0';
            for (int i = 0; i < n; ++i) *q++ = d[i];
        }
    } else {  // scientific, at least two exponent digits
        *q++ = d[0];
        if (n > 1) {
            *q++ = '.';
            for (int i = 1; i < n; ++i) *q++ = d[i];
        }
        *q++ = 'e';
        *q++ = e < 0 ? '-' : '+';
        const int ae = e < 0 ? -e : e;
        if (ae >= 100) *q++ = static_cast<char>('0' + ae / 100);
        *q++ = static_cast<char>('0' + ae / 10 % 10);
        *q++ = static_cast<char>('0' + ae % 10);
    }
    out.append(buf, q);
}

void append_csv_number(std::string& out, double v) {
    if (!std::isfinite(v)) return;
    if (v == 0) v = 0;  // no "-0"
    append_general(out, v, 10);
}

void append_shortest(std::string& out, double v) {
    if (v == 0) v = 0;  // no "-0"
    char buf[32];
    out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string shortest(double v) {
    std::string out;
    if (std::isfinite(v)) {
        append_shortest(out, v);
    } else {
        char buf[32];
        out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    }
    return out;
}

std::string csv_number(double v) {
    std::string s;
    append_csv_number(s, v);
    return s;
}

}  // namespace fr9dof::io::detail
