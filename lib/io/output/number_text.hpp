// Fast number texts for the large outputs (CSV tables, SVG coordinates): the same bytes as
// the standard formatting they replace, at a fraction of its cost. Each falls back to the
// standard formatter where its own rounding could differ (values within 1e-6 of a rounding
// tie), so the text is always the one std::to_chars / fmt would give; tests/number_text
// .test.cpp checks both against the standard on millions of values.
#pragma once

#include <string>

namespace fr9dof::io::detail {

/// Appends v with `decimals` (1 or 2) digits after the point: fmt's "{:.1f}" / "{:.2f}"
/// (printf's "%.1f" / "%.2f"), "-0.00" for a small negative value included. v finite.
void append_fixed(std::string& out, double v, int decimals);

/// Appends v with `precision` (1..17; the fast path serves 1..12) significant digits in
/// printf's "%.{precision}g" style: what std::to_chars(first, last, v,
/// std::chars_format::general, precision) writes. v finite.
void append_general(std::string& out, double v, int precision);

/// Appends a number field of a CSV file, the one convention of every CSV fr9dof writes
/// (docs/cli.md, "Conventions"): 10 significant digits (append_general), nothing for a
/// non-finite value (an empty field), "0" for -0.
void append_csv_number(std::string& out, double v);

/// append_csv_number as a string.
std::string csv_number(double v);

/// Appends the shortest decimal that round-trips, std::to_chars's choice of fixed or
/// exponent form ("1102", "1e+15"), "0" for -0: the numbers of results.json and every JSON
/// fr9dof streams. (format_number, fmt's "{}", writes integers from 1e16 on in exponent
/// form, 1e15 in full: the text of messages and configs; the two differ there only.) v finite.
void append_shortest(std::string& out, double v);

/// append_shortest as a string; non-finite values as "nan", "inf", "-inf".
std::string shortest(double v);

}  // namespace fr9dof::io::detail
