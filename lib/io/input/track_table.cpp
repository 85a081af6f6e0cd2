// Track files: PSD tables (CSV and the config's table objects) and profile CSVs
// (include/fr9dof/io/track.hpp, docs/cli.md "Track files", docs/config.md "Tabulated spectra").
#include "track_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>

#include "input.hpp"
#include "fr9dof/io/config.hpp"
#include "fr9dof/io/format.hpp"
#include "fr9dof/io/track.hpp"

namespace fr9dof::io {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr std::size_t kMaxErrors = 20;  // per file: the first ones say what is wrong

// ------------------------------------------------------------------------------------------
// Units.

/// A length unit of a track file: "m" or "ft" (units.hpp's foot).
std::optional<double> length_unit(std::string_view name) {
    if (name == "m") return 1.0;
    if (name == "ft") return to_si(1.0, Dimension::length, UnitSystem::US);
    return std::nullopt;
}

/// The abscissa of a table: spatial frequency per rad or per cycle, or wavelength.
struct Abscissa {
    enum class Kind { rad, cycles, wavelength } kind = Kind::rad;
    std::string length;     ///< "m" | "ft"
    double length_m = 1.0;  ///< [m] per length unit

    /// Omega [rad/m] of a value as written.
    double omega(double x) const {
        switch (kind) {
            case Kind::rad: return x / length_m;
            case Kind::cycles: return kTwoPi * x / length_m;
            case Kind::wavelength: return kTwoPi / (x * length_m);
        }
        return x;
    }
};

const char* kAbscissaRule =
    "spatial_frequency [rad/m | cycles/m | rad/ft | cycles/ft] or wavelength [m | ft]";

/// "spatial_frequency" + "cycles/m", or "wavelength" + "ft"; nothing when unknown.
std::optional<Abscissa> parse_abscissa(std::string_view name, std::string_view unit) {
    Abscissa a;
    if (name == "wavelength") {
        auto l = length_unit(unit);
        if (!l) return std::nullopt;
        a.kind = Abscissa::Kind::wavelength;
        a.length = std::string(unit);
        a.length_m = *l;
        return a;
    }
    if (name != "spatial_frequency") return std::nullopt;
    const auto slash = unit.find('/');
    if (slash == std::string_view::npos) return std::nullopt;
    const auto per = unit.substr(0, slash), len = unit.substr(slash + 1);
    auto l = length_unit(len);
    if (!l || (per != "rad" && per != "cycles")) return std::nullopt;
    a.kind = per == "rad" ? Abscissa::Kind::rad : Abscissa::Kind::cycles;
    a.length = std::string(len);
    a.length_m = *l;
    return a;
}

/// A PSD unit: L^2/(rad/L), L^2/(cycles/L) (alignment) or rad^2/(rad/L), rad^2/(cycles/L)
/// (crosslevel), L = m | ft.
struct PsdUnit {
    bool per_cycle = false;
    std::string length;
    double si_factor = 1.0;  ///< value as written -> SI
};

std::string psd_unit_rule(TrackInput input) {
    return input == TrackInput::alignment
               ? "m^2/(rad/m), m^2/(cycles/m), ft^2/(rad/ft) or ft^2/(cycles/ft)"
               : "rad^2/(rad/m), rad^2/(cycles/m), rad^2/(rad/ft) or rad^2/(cycles/ft)";
}

std::optional<PsdUnit> parse_psd_unit(std::string_view unit, TrackInput input) {
    // <numerator>^2/(<per>/<L>)
    const auto open = unit.find("^2/(");
    if (open == std::string_view::npos || unit.empty() || unit.back() != ')') return std::nullopt;
    const auto num = unit.substr(0, open);
    const auto inner = unit.substr(open + 4, unit.size() - open - 5);
    const auto slash = inner.find('/');
    if (slash == std::string_view::npos) return std::nullopt;
    const auto per = inner.substr(0, slash), len = inner.substr(slash + 1);
    auto l = length_unit(len);
    if (!l || (per != "rad" && per != "cycles")) return std::nullopt;
    PsdUnit u;
    u.per_cycle = per == "cycles";
    u.length = std::string(len);
    if (input == TrackInput::alignment) {
        if (num != len) return std::nullopt;  // m^2/(.../m) or ft^2/(.../ft) only
        u.si_factor = *l * *l * *l;
    } else {
        if (num != "rad") return std::nullopt;
        u.si_factor = *l;
    }
    if (u.per_cycle) u.si_factor /= kTwoPi;
    return u;
}

std::string psd_unit_label(TrackInput input, UnitSystem s) {
    const char* l = s == UnitSystem::US ? "ft" : "m";
    return input == TrackInput::alignment ? fmt::format("{0}^2/(rad/{0})", l)
                                          : fmt::format("rad^2/(rad/{})", l);
}

/// The number of a cell, the whole cell as written, or nothing.
std::optional<double> read_number(std::string_view cell) {
    std::string s(cell);
    if (s.empty()) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(x)) return std::nullopt;
    return x;
}

/// Why a cell is not a number (the message, without location), or "" when it is one. The
/// rule is the config's: a JSON number (an optional '-', digits without leading zeros, an
/// optional fraction and exponent), finite; strtod's other forms (hex, a leading '+',
/// "inf", "nan") are refused.
std::string number_problem(std::string_view cell) {
    if (!read_number(cell)) {
        std::string text(cell);
        char* end = nullptr;
        errno = 0;
        const double x = std::strtod(text.c_str(), &end);
        // 1e-400 and 1e400 are numbers, out of the range of a double; inf and nan are not.
        if (end == text.c_str() + text.size() && errno == ERANGE && detail::is_json_number(cell))
            return fmt::format("'{}' is out of the range of a double ({} in magnitude): "
                               "values must be finite and, unless 0, above 2.2e-308",
                               detail::printable(cell), x == 0 ? "too small" : "too large");
        return fmt::format("'{}' is not a finite number", detail::printable(cell));
    }
    if (!detail::is_json_number(cell))
        return fmt::format("'{}' is not a decimal number: numbers are written as in JSON "
                           "(-12.5, 3e-4; no '+', hex or leading zeros)",
                           detail::printable(cell));
    return {};
}

/// A cell's number, or nothing (number_problem says why).
std::optional<double> parse_number(std::string_view cell) {
    if (!number_problem(cell).empty()) return std::nullopt;
    return read_number(cell);
}

// ------------------------------------------------------------------------------------------
// CSV text.

struct Cell {
    std::string_view text;  ///< trimmed
    std::size_t offset;     ///< byte offset of the cell in the file
};
struct Row {
    std::vector<Cell> cells;
    std::size_t offset;  ///< of the line
};

/// The rows of a CSV text, without blank lines and lines starting with '#'.
std::vector<Row> split_rows(std::string_view text) {
    std::vector<Row> rows;
    std::size_t pos = 0;
    if (text.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        const auto first = line.find_first_not_of(" \t");
        if (first != std::string_view::npos && line[first] != '#') {
            Row r;
            r.offset = pos;
            std::size_t c = 0;
            for (;;) {
                std::size_t comma = line.find(',', c);
                if (comma == std::string_view::npos) comma = line.size();
                std::string_view cell = line.substr(c, comma - c);
                std::size_t lead = 0;
                while (lead < cell.size() && (cell[lead] == ' ' || cell[lead] == '\t')) ++lead;
                cell.remove_prefix(lead);
                while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\t'))
                    cell.remove_suffix(1);
                r.cells.push_back({cell, pos + c + lead});
                if (comma == line.size()) break;
                c = comma + 1;
            }
            rows.push_back(std::move(r));
        }
        pos = end + 1;
    }
    return rows;
}

/// "name [unit]" -> name, unit (unit empty when no brackets).
std::pair<std::string, std::string> split_header(std::string_view cell) {
    const auto open = cell.find('[');
    if (open == std::string_view::npos || cell.back() != ']') return {std::string(cell), ""};
    std::string_view name = cell.substr(0, open);
    while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
    return {std::string(name), std::string(cell.substr(open + 1, cell.size() - open - 2))};
}

/// Collects located errors of one text file.
class Errors {
public:
    Errors(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {}
    void at(std::size_t offset, const std::string& message) {
        if (list_.size() >= kMaxErrors) return;
        const auto p = detail::position_of(text_, offset);
        list_.emplace_back(data_error, fmt::format("{}:{}:{}", name_, p.line, p.column), message);
    }
    void file(const std::string& message) { list_.emplace_back(data_error, name_, message); }
    bool empty() const { return list_.empty(); }
    void throw_if_any() {
        if (!list_.empty()) throw IoErrors(std::move(list_));
    }

private:
    std::string_view text_;
    std::string name_;
    std::vector<IoError> list_;
};

/// The data rows of a CSV table (every row after the header): calls `read_row(row)` for each
/// row with the header's number of fields; a row with another number is reported at its line
/// and skipped. The one row loop of the PSD-table and profile readers.
template <class F>
void for_each_data_row(const std::vector<Row>& rows, Errors& errors, F&& read_row) {
    const std::size_t fields = rows.front().cells.size();
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const Row& row = rows[r];
        if (row.cells.size() != fields) {
            errors.at(row.offset,
                      fmt::format("{} fields, the header has {}", row.cells.size(), fields));
            continue;
        }
        read_row(row);
    }
}

/// Strictly monotonic in the order written (either direction); reports the first break.
bool check_monotonic(const std::vector<double>& x, const std::vector<std::size_t>& offsets,
                     const std::vector<std::string>& written, const std::string& what,
                     const std::function<void(std::size_t, const std::string&)>& report) {
    if (x.size() < 2) return true;
    // Spatial frequencies increase; wavelengths increase or decrease (either, throughout).
    const bool up = what.find("wavelength") == std::string::npos || x[1] > x[0];
    for (std::size_t i = 1; i < x.size(); ++i)
        if (up ? !(x[i] > x[i - 1]) : !(x[i] < x[i - 1])) {
            report(i, fmt::format("{} {} is not sorted: the values must {} strictly down the "
                                  "table (previous {})",
                                  what, written[i], up ? "increase" : "decrease",
                                  written[i - 1]));
            (void)offsets;
            return false;
        }
    return true;
}

/// Omega [rad/m] ascending with the psd values [SI] from the table as written.
void fill_table(const Abscissa& a, const PsdUnit& u, const std::vector<double>& x,
                const std::vector<double>& s, PsdTable& t) {
    t.omega.clear();
    t.psd.clear();
    for (std::size_t i = 0; i < x.size(); ++i) {
        t.omega.push_back(a.omega(x[i]));
        t.psd.push_back(s[i] * u.si_factor);
    }
    if (t.omega.size() >= 2 && t.omega[1] < t.omega[0]) {
        std::reverse(t.omega.begin(), t.omega.end());
        std::reverse(t.psd.begin(), t.psd.end());
    }
}

}  // namespace

// ------------------------------------------------------------------------------------------
// PSD table CSV.

PsdTable parse_psd_table_csv(std::string_view text, const std::string& name, TrackInput input) {
    Errors errors(text, name);
    const auto rows = split_rows(text);
    const char* wanted = input == TrackInput::alignment ? "alignment_psd" : "crosslevel_psd";
    if (rows.empty()) {
        errors.file(fmt::format("the file is empty: expected a header '{}, {} [...]'",
                                kAbscissaRule, wanted));
        errors.throw_if_any();
    }
    const Row& header = rows.front();
    // Not a structured binding: the row loop's lambda uses xname, and C++17 lambdas cannot
    // capture structured bindings (GCC accepts it, clang refuses: the fuzz build).
    const auto first_header = split_header(header.cells[0].text);
    const std::string& xname = first_header.first;
    const std::string& xunit = first_header.second;
    const auto abscissa = parse_abscissa(xname, xunit);
    if (!abscissa)
        errors.at(header.cells[0].offset,
                  fmt::format("first column '{}' is not {}", detail::printable(header.cells[0].text),
                              kAbscissaRule));
    // The PSD column: named after the input, or the only other one named "psd".
    std::size_t col = 0;
    for (std::size_t c = 1; c < header.cells.size(); ++c)
        if (split_header(header.cells[c].text).first == wanted) col = c;
    if (col == 0 && header.cells.size() == 2 && split_header(header.cells[1].text).first == "psd")
        col = 1;
    if (col == 0) {
        errors.at(header.offset,
                  fmt::format("no column '{} [unit]' (nor a single 'psd [unit]' column) in the "
                              "header",
                              wanted));
        errors.throw_if_any();
    }
    const auto [sname, sunit] = split_header(header.cells[col].text);
    const auto psd_unit = parse_psd_unit(sunit, input);
    if (!psd_unit)
        errors.at(header.cells[col].offset,
                  fmt::format("unit '{}' of column '{}' is not one of {}", detail::printable(sunit),
                              sname, psd_unit_rule(input)));
    if (abscissa && psd_unit && abscissa->length != psd_unit->length)
        errors.at(header.cells[col].offset,
                  fmt::format("mixed units: the psd is per {} but the first column is in {} "
                              "units: use one length unit in a table",
                              psd_unit->length, abscissa->length));
    errors.throw_if_any();

    std::vector<double> x, s;
    std::vector<std::size_t> offsets;
    std::vector<std::string> written;
    for_each_data_row(rows, errors, [&](const Row& row) {
        const auto xv = parse_number(row.cells[0].text);
        const auto sv = parse_number(row.cells[col].text);
        bool ok = true;
        if (!xv) {
            errors.at(row.cells[0].offset, number_problem(row.cells[0].text));
            ok = false;
        } else if (!(*xv > 0)) {
            errors.at(row.cells[0].offset,
                      fmt::format("{} {} must be > 0", xname, row.cells[0].text));
            ok = false;
        }
        if (!sv) {
            errors.at(row.cells[col].offset, number_problem(row.cells[col].text));
            ok = false;
        } else if (!(*sv > 0)) {
            errors.at(row.cells[col].offset,
                      fmt::format("psd {} must be > 0 (negative or zero values have no "
                                  "logarithm: log-log interpolation)",
                                  row.cells[col].text));
            ok = false;
        }
        if (!ok) return;
        x.push_back(*xv);
        s.push_back(*sv);
        offsets.push_back(row.cells[0].offset);
        written.emplace_back(row.cells[0].text);
    });
    if (errors.empty() && x.size() < 2)
        errors.file(fmt::format("{} data rows: a table needs at least 2", x.size()));
    if (errors.empty())
        check_monotonic(x, offsets, written, xname,
                        [&](std::size_t i, const std::string& m) { errors.at(offsets[i], m); });
    errors.throw_if_any();
    PsdTable t;
    fill_table(*abscissa, *psd_unit, x, s, t);
    return t;
}

PsdTable read_psd_table_csv(const std::filesystem::path& file, TrackInput input) {
    const std::string text = read_input_file(file);
    return parse_psd_table_csv(text, file.string(), input);
}

std::string render_psd_table_csv(const std::vector<double>& omega,
                                 const std::vector<double>& alignment,
                                 const std::vector<double>& crosslevel, UnitSystem system) {
    const double l = to_si(1.0, Dimension::length, system);  // [m] per length unit
    std::string out = fmt::format("spatial_frequency [rad/{}],alignment_psd [{}],crosslevel_psd [{}]\r\n",
                                  system == UnitSystem::US ? "ft" : "m",
                                  psd_unit_label(TrackInput::alignment, system),
                                  psd_unit_label(TrackInput::crosslevel, system));
    for (std::size_t i = 0; i < omega.size(); ++i)
        out += fmt::format("{},{},{}\r\n", format_number(omega[i] * l),
                           format_number(alignment[i] / (l * l * l)),
                           format_number(crosslevel[i] / l));
    return out;
}

// ------------------------------------------------------------------------------------------
// Profile CSV.

TrackProfileData parse_profile_csv(std::string_view text, const std::string& name) {
    Errors errors(text, name);
    const auto rows = split_rows(text);
    if (rows.empty()) {
        errors.file("the file is empty: expected a header 'distance [m|ft],alignment [m|ft|mm|in],"
                    "crosslevel [rad]'");
        errors.throw_if_any();
    }
    const Row& header = rows.front();
    int cd = -1, ca = -1, cc = -1;
    double fd = 1, fa = 1;
    std::string distance_unit = "m";  // as the header gives it
    TrackProfileData p;
    for (std::size_t c = 0; c < header.cells.size(); ++c) {
        const auto [n, u] = split_header(header.cells[c].text);
        const std::size_t off = header.cells[c].offset;
        if (n == "distance") {
            cd = int(c);
            if (auto l = length_unit(u)) {
                fd = *l;
                distance_unit = std::string(u);
                p.unit_system = u == "ft" ? UnitSystem::US : UnitSystem::SI;
            } else
                errors.at(off, fmt::format("unit '{}' of distance is not m or ft",
                                           detail::printable(u)));
        } else if (n == "alignment") {
            ca = int(c);
            const double ft = to_si(1.0, Dimension::length, UnitSystem::US);
            if (u == "m") fa = 1;
            else if (u == "mm") fa = 1e-3;
            else if (u == "ft") fa = ft;
            else if (u == "in") fa = ft / 12;
            else
                errors.at(off, fmt::format("unit '{}' of alignment is not m, mm, ft or in",
                                           detail::printable(u)));
        } else if (n == "crosslevel") {
            cc = int(c);
            if (u != "rad")
                errors.at(off, fmt::format("unit '{}' of crosslevel is not rad (a crosslevel "
                                           "angle; divide a height difference by the gauge)",
                                           detail::printable(u)));
        } else {
            errors.at(off, fmt::format("unknown column '{}': a profile has distance, alignment "
                                       "and crosslevel, each with its unit in brackets",
                                       detail::printable(header.cells[c].text)));
        }
    }
    for (auto [c, n] : {std::pair{cd, "distance"}, {ca, "alignment"}, {cc, "crosslevel"}})
        if (c < 0) errors.at(header.offset, fmt::format("no column '{} [unit]' in the header", n));
    errors.throw_if_any();
    std::vector<std::size_t> offsets;
    for_each_data_row(rows, errors, [&](const Row& row) {
        double v[3];
        bool ok = true;
        const int cols[3] = {cd, ca, cc};
        for (int k = 0; k < 3; ++k) {
            const Cell& cell = row.cells[std::size_t(cols[k])];
            auto x = parse_number(cell.text);
            if (!x) {
                errors.at(cell.offset, number_problem(cell.text));
                ok = false;
            } else
                v[k] = *x;
        }
        if (!ok) return;
        p.distance.push_back(v[0] * fd);
        p.alignment.push_back(v[1] * fa);
        p.crosslevel.push_back(v[2]);
        offsets.push_back(row.cells[std::size_t(cd)].offset);
    });
    if (errors.empty() && p.distance.size() < 2)
        errors.file(fmt::format("{} data rows: a profile needs at least 2", p.distance.size()));
    if (errors.empty()) {
        const double h = p.distance[1] - p.distance[0];
        for (std::size_t i = 1; i < p.distance.size(); ++i) {
            const double d = p.distance[i] - p.distance[i - 1];
            if (!(d > 0)) {
                errors.at(offsets[i], "distance is not increasing: the samples must be in order "
                                      "of increasing distance");
                break;
            }
            if (std::abs(d - h) > 1e-6 * h) {
                // In the profile's own length unit (fd: the factor to m).
                errors.at(offsets[i],
                          fmt::format("uneven spacing: step {:.12g} {} here, {:.12g} {} at the "
                                      "start (the samples must be evenly spaced to within 1e-6 "
                                      "of the step; resample the profile)",
                                      d / fd, distance_unit, h / fd, distance_unit));
                break;
            }
        }
    }
    errors.throw_if_any();
    return p;
}

TrackProfileData read_profile_csv(const std::filesystem::path& file) {
    const std::string text = read_input_file(file, kMaxProfileBytes);  // what --synthesize writes
    return parse_profile_csv(text, file.string());
}

std::string render_profile_csv(const TrackProfileData& p, UnitSystem system) {
    const char* l = system == UnitSystem::US ? "ft" : "m";
    std::string out = fmt::format("distance [{0}],alignment [{0}],crosslevel [rad]\r\n", l);
    for (std::size_t i = 0; i < p.distance.size(); ++i)
        out += fmt::format("{},{},{}\r\n",
                           format_number(from_si(p.distance[i], Dimension::length, system)),
                           format_number(from_si(p.alignment[i], Dimension::length, system)),
                           format_number(p.crosslevel[i]));
    return out;
}

// ------------------------------------------------------------------------------------------
// The config's table objects.

namespace detail {

void read_track_table(const nlohmann::ordered_json& v, const std::string& ptr, TrackInput input,
                      const std::filesystem::path& config_dir,
                      const std::function<void(const std::string&, const std::string&)>& error,
                      const std::function<void(const IoError&)>& located,
                      std::optional<PsdTable>& out) {
    const std::vector<std::string> known = {"file",     "points",   "spatial_frequency_unit",
                                            "wavelength_unit", "psd_unit", "sided",
                                            "below",    "above"};
    if (!v.is_object()) {
        error(ptr, "expected an object {\"file\": \"table.csv\"} or {\"spatial_frequency_unit\", "
                   "\"psd_unit\", \"points\": [[x, psd], ...]}, each with \"sided\": \"one\" or "
                   "\"two\"");
        return;
    }
    for (const auto& item : v.items())
        if (std::find(known.begin(), known.end(), item.key()) == known.end())
            error(ptr + "/" + detail::shown_pointer_token(item.key()), fmt::format("unknown key '{}'{}", printable(item.key()),
                                                      did_you_mean(item.key(), known)));
    bool ok = true;
    // One-sided or two-sided, stated.
    double sided = 1;
    if (!v.contains("sided")) {
        error(ptr + "/sided", "missing: \"one\" (one-sided, the convention of eqs. 15-16) or "
                              "\"two\" (two-sided: the values are doubled)");
        ok = false;
    } else if (v["sided"] == "two") {
        sided = 2;
    } else if (v["sided"] != "one") {
        error(ptr + "/sided",
              fmt::format("{} is not \"one\" or \"two\"", v["sided"].dump()));
        ok = false;
    }
    // Tails.
    PsdTable t;
    for (auto [key, tail] : {std::pair{"below", &t.below}, {"above", &t.above}}) {
        if (!v.contains(key)) continue;
        const auto& x = v[key];
        const std::string p = ptr + "/" + key;
        if (x == "error") {
            tail->kind = TableTail::Kind::error;
        } else if (x.is_object() && x.size() == 1 && x.contains("power_law_exponent") &&
                   x["power_law_exponent"].is_number() &&
                   std::isfinite(x["power_law_exponent"].get<double>())) {
            tail->kind = TableTail::Kind::power_law;
            tail->exponent = x["power_law_exponent"].get<double>();
        } else {
            error(p, fmt::format("{} is not \"error\" or {{\"power_law_exponent\": p}} (psd "
                                 "proportional to Omega^p beyond the table's end, p finite)",
                                 printable(x.dump())));
            ok = false;
        }
    }
    if (v.contains("file")) {
        for (const char* k : {"points", "spatial_frequency_unit", "wavelength_unit", "psd_unit"})
            if (v.contains(k))
                error(ptr + "/" + k, "a table with a \"file\" takes its units and points from "
                                     "the file's header and rows");
        if (!v["file"].is_string()) {
            error(ptr + "/file", fmt::format("expected a file name, got {}", printable(v["file"].dump())));
            return;
        }
        std::filesystem::path file = v["file"].get<std::string>();
        if (file.is_relative()) file = config_dir / file;
        try {
            PsdTable f = read_psd_table_csv(file, input);
            t.omega = std::move(f.omega);
            t.psd = std::move(f.psd);
        } catch (const IoErrors& e) {
            for (const auto& x : e.errors()) located(x);
            return;
        } catch (const IoError& e) {
            // A missing or unreadable table keeps its 66 (docs/reliability.md).
            located(IoError(e.code(), e.where(),
                            e.message() + " (named by " + ptr + "/file)"));
            return;
        }
    } else {
        const bool has_f = v.contains("spatial_frequency_unit"), has_w = v.contains("wavelength_unit");
        std::optional<Abscissa> a;
        if (has_f == has_w) {
            error(ptr, "give the abscissa's unit: \"spatial_frequency_unit\" (rad/m, cycles/m, "
                       "rad/ft, cycles/ft) or \"wavelength_unit\" (m, ft), one of them");
            ok = false;
        } else {
            const std::string key = has_f ? "spatial_frequency_unit" : "wavelength_unit";
            const auto& u = v[key];
            if (u.is_string())
                a = parse_abscissa(has_f ? "spatial_frequency" : "wavelength",
                                   u.get<std::string>());
            if (!a) {
                error(ptr + "/" + key, fmt::format("{} is not {}", printable(u.dump()),
                                                   has_f ? "rad/m, cycles/m, rad/ft or cycles/ft"
                                                         : "m or ft"));
                ok = false;
            }
        }
        std::optional<PsdUnit> su;
        if (!v.contains("psd_unit")) {
            error(ptr + "/psd_unit", "missing: the psd's unit, " + psd_unit_rule(input));
            ok = false;
        } else {
            if (v["psd_unit"].is_string()) su = parse_psd_unit(v["psd_unit"].get<std::string>(), input);
            if (!su) {
                error(ptr + "/psd_unit", fmt::format("{} is not {}", printable(v["psd_unit"].dump()),
                                                     psd_unit_rule(input)));
                ok = false;
            }
        }
        if (a && su && a->length != su->length) {
            error(ptr + "/psd_unit",
                  fmt::format("mixed units: the psd is per {} but the abscissa is in {} units: "
                              "use one length unit in a table",
                              su->length, a->length));
            ok = false;
        }
        if (!v.contains("points") || !v["points"].is_array()) {
            error(ptr + "/points", "expected an array of [abscissa, psd] pairs");
            return;
        }
        const auto& pts = v["points"];
        std::vector<double> x, s;
        std::vector<std::size_t> idx;
        std::vector<std::string> written;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const std::string p = ptr + "/points/" + std::to_string(i);
            const auto& e = pts[i];
            if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number()) {
                error(p, fmt::format("expected a pair [abscissa, psd] of numbers, got {}",
                                     printable(e.dump())));
                ok = false;
                continue;
            }
            const double xv = e[0].get<double>(), sv = e[1].get<double>();
            if (!(std::isfinite(xv) && xv > 0)) {
                error(p + "/0", fmt::format("value {} must be finite and > 0", e[0].dump()));
                ok = false;
            }
            if (!(std::isfinite(sv) && sv > 0)) {
                error(p + "/1", fmt::format("psd {} must be > 0 (negative or zero values have no "
                                            "logarithm: log-log interpolation)",
                                            e[1].dump()));
                ok = false;
            }
            x.push_back(xv);
            s.push_back(sv);
            idx.push_back(i);
            written.push_back(e[0].dump());
        }
        if (ok && x.size() < 2) {
            error(ptr + "/points", fmt::format("{} points: a table needs at least 2", x.size()));
            ok = false;
        }
        if (ok)
            ok = check_monotonic(x, idx, written, a->kind == Abscissa::Kind::wavelength
                                                      ? "wavelength"
                                                      : "spatial frequency",
                                 [&](std::size_t i, const std::string& m) {
                                     error(ptr + "/points/" + std::to_string(i) + "/0", m);
                                 });
        if (!ok) return;
        fill_table(*a, *su, x, s, t);
    }
    if (!ok) return;
    for (double& y : t.psd) y *= sided;
    out = std::move(t);
}

nlohmann::ordered_json track_table_to_json(const PsdTable& t, TrackInput input, UnitSystem system) {
    const double l = to_si(1.0, Dimension::length, system);
    const double f = input == TrackInput::alignment ? l * l * l : l;
    nlohmann::ordered_json j;
    j["spatial_frequency_unit"] = system == UnitSystem::US ? "rad/ft" : "rad/m";
    j["psd_unit"] = psd_unit_label(input, system);
    j["sided"] = "one";
    auto tail = [](const TableTail& x) -> nlohmann::ordered_json {
        if (x.kind == TableTail::Kind::error) return "error";
        return {{"power_law_exponent", x.exponent}};
    };
    j["below"] = tail(t.below);
    j["above"] = tail(t.above);
    auto pts = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < t.omega.size(); ++i)
        pts.push_back({t.omega[i] * l, t.psd[i] / f});
    j["points"] = std::move(pts);
    return j;
}

}  // namespace detail

}  // namespace fr9dof::io
