// The texts of include/fr9dof/io/format.hpp, every one defined here: the number texts of
// messages and configs (format_number, json_number), the listing's E format (fortran_e),
// XML escaping, the unit system's description and the dependency versions. The fast writers
// of the large tables are number_text.cpp; units.cpp has every unit label and factor.
#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "fr9dof/io/format.hpp"
#include "number_text.hpp"

namespace fr9dof::io {

std::string format_number(double v) {
    if (v == 0) return "0";  // no "-0"
    return fmt::format("{}", v);
}

std::string fortran_e(double value, int digits) {
    if (std::isnan(value)) return "NaN";
    if (std::isinf(value)) return value > 0 ? "Inf" : "-Inf";
    if (value == 0.0) return "0.0";
    digits = std::clamp(digits, 1, 30);
    // d.ddde+xx -> 0.dddd E+xx+1, in fixed buffers (no allocation for the usual widths).
    char sci[64];
    const auto res = std::to_chars(sci, sci + sizeof sci, std::fabs(value),
                                   std::chars_format::scientific, digits - 1);
    const std::string_view t(sci, static_cast<std::size_t>(res.ptr - sci));
    const auto e = t.find('e');
    char out[80];
    std::size_t k = 0;
    if (value < 0) out[k++] = '-';
    out[k++] = '0';
    out[k++] = '.';
    for (std::size_t i = 0; i < e; ++i)
        if (t[i] != '.') out[k++] = t[i];
    int exponent = 0;
    const bool negative = t[e + 1] == '-';
    for (std::size_t i = e + 2; i < t.size(); ++i) exponent = exponent * 10 + (t[i] - '0');
    exponent = (negative ? -exponent : exponent) + 1;
    out[k++] = 'E';
    out[k++] = exponent < 0 ? '-' : '+';
    exponent = std::abs(exponent);
    if (exponent < 10) out[k++] = '0';
    k = static_cast<std::size_t>(std::to_chars(out + k, out + sizeof out, exponent).ptr - out);
    return std::string(out, k);
}

std::string xml_escape(std::string_view s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string describe_unit_system(UnitSystem s) {
    return s == UnitSystem::US ? "US (slug, ft, lb, s, rad)" : "SI (kg, m, N, s, rad)";
}

std::string dependency_versions() {
    return fmt::format("fmt {}.{}.{}, nlohmann_json {}.{}.{}", FMT_VERSION / 10000,
                       FMT_VERSION / 100 % 100, FMT_VERSION % 100, NLOHMANN_JSON_VERSION_MAJOR,
                       NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH);
}

namespace detail {

nlohmann::json json_number(double v) {
    if (v == std::floor(v) && std::abs(v) < 1e15) return static_cast<std::int64_t>(v);
    return v;
}

}  // namespace detail

}  // namespace fr9dof::io
