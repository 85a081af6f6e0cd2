// Text of numbers for the core's messages, without fmt (the core depends on Eigen only).
#pragma once

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>

namespace fr9dof::detail {

/// The shortest decimal that reads back to `v`, as fmt's "{}" and Python's repr write it:
/// fixed notation for decimal exponents -5 .. 15 ("12.192", "1e-07" otherwise), "nan",
/// "inf", "-inf" for non-finite values.
inline std::string number_text(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
    const std::string sci(buf, r.ptr);
    const auto e = sci.find('e');
    const int exponent = e == std::string::npos ? 0 : std::atoi(sci.c_str() + e + 1);
    if (exponent < -5 || exponent >= 16) return sci;
    r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
    return std::string(buf, r.ptr);
}

/// An integer as text.
inline std::string number_text(std::size_t n) { return std::to_string(n); }

}  // namespace fr9dof::detail
