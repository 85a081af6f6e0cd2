// JSON configs (load_study for .json files, to_json_config) and the helpers that configs
// and decks share (files, text positions, parameter leaves, speed ranges, grids, warnings).
//
// The parameter keys of a config are not listed here: they are the `path`s of the library's
// parameter_fields() and track_fields(), read at run time (docs/config.md).
#include <fcntl.h>
#include <fmt/core.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "../detail.hpp"
#include "creep_config.hpp"
#include "track_table.hpp"

namespace fr9dof::io {
using namespace detail;  // this file implements both

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

// ==========================================================================================
// Files and text

InputKind input_kind_for(const fs::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".json" ? InputKind::json : InputKind::deck;
}

namespace detail {

namespace {

std::string lower_first(std::string s) {
    if (!s.empty()) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
    return s;
}

bool is_continuation_byte(unsigned char c) { return (c & 0xC0) == 0x80; }

}  // namespace

}  // namespace detail

std::string read_input_file(const fs::path& file, std::size_t max_bytes) {
    const std::string name = file.string();
    // Opened without blocking (a FIFO with no writer would block open(2)), then refused
    // unless it is a regular file: a FIFO or a device (/dev/zero) has no end to read to.
    const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        const int e = errno;
        if (e == EISDIR) throw IoError(no_input, name, "is a folder, not a file");
        throw IoError(no_input, name, "cannot open: " + detail::lower_first(std::strerror(e)));
    }
    struct FdCloser {
        int fd;
        ~FdCloser() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        throw IoError(no_input, name, "cannot read: " + detail::lower_first(std::strerror(errno)));
    if (S_ISDIR(st.st_mode)) throw IoError(no_input, name, "is a folder, not a file");
    if (!S_ISREG(st.st_mode)) {
        const char* kind = S_ISFIFO(st.st_mode)                          ? "a FIFO (named pipe)"
                           : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device"
                           : S_ISSOCK(st.st_mode)                        ? "a socket"
                                                                         : "not a regular file";
        throw IoError(no_input, name,
                      fmt::format("is {}; fr9dof reads only regular files", kind));
    }
    auto too_large = [&] {
        return IoError(data_error, name,
                       fmt::format("file is larger than the limit of {} MiB", max_bytes >> 20));
    };
    if (static_cast<unsigned long long>(st.st_size) > max_bytes) throw too_large();
    std::string text;
    text.reserve(static_cast<std::size_t>(st.st_size));
    char buffer[65536];
    for (;;) {
        const ssize_t got = ::read(fd, buffer, sizeof buffer);
        if (got < 0) {
            if (errno == EINTR || errno == EAGAIN) continue;
            throw IoError(no_input, name,
                          "cannot read: " + detail::lower_first(std::strerror(errno)));
        }
        if (got == 0) break;
        if (text.size() + static_cast<std::size_t>(got) > max_bytes) throw too_large();
        text.append(buffer, static_cast<std::size_t>(got));
    }
    return text;
}

namespace detail {

TextPosition position_of(std::string_view text, std::size_t byte_offset) {
    byte_offset = std::min(byte_offset, text.size());
    TextPosition p;
    std::size_t i = 0;
    if (text.substr(0, 3) == "\xEF\xBB\xBF" && byte_offset >= 3) i = 3;  // BOM: no column
    for (; i < byte_offset; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') {
            ++p.line;
            p.column = 1;
        } else if (!is_continuation_byte(c)) {
            ++p.column;
        }
    }
    return p;
}

std::size_t find_invalid_utf8(std::string_view s) {
    std::size_t i = 0;
    const std::size_t n = s.size();
    while (i < n) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c < 0x80) {
            ++i;
            continue;
        }
        std::size_t len = 0;
        std::uint32_t cp = 0;
        if (c >= 0xC2 && c <= 0xDF) {
            len = 2;
            cp = c & 0x1F;
        } else if (c >= 0xE0 && c <= 0xEF) {
            len = 3;
            cp = c & 0x0F;
        } else if (c >= 0xF0 && c <= 0xF4) {
            len = 4;
            cp = c & 0x07;
        } else {
            return i;
        }
        if (i + len > n) return i;
        for (std::size_t k = 1; k < len; ++k) {
            const auto d = static_cast<unsigned char>(s[i + k]);
            if (!is_continuation_byte(d)) return i;
            cp = (cp << 6) | (d & 0x3F);
        }
        if ((len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
            (cp >= 0xD800 && cp <= 0xDFFF))
            return i;
        i += len;
    }
    return std::string_view::npos;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    const std::size_t n = a.size(), m = b.size();
    if (n > 200 || m > 200) return std::max(n, m);  // keys are short; bound the work
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i) {
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    }
    return d[n][m];
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
    std::string lowered(word);
    std::transform(lowered.begin(), lowered.end(), lowered.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const std::string* best = nullptr;
    std::size_t best_distance = std::numeric_limits<std::size_t>::max();
    for (const auto& c : candidates) {
        std::string lc = c;
        std::transform(lc.begin(), lc.end(), lc.begin(),
                       [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
        const std::size_t d = lc == lowered ? 0 : edit_distance(lowered, lc) + 1;
        if (d < best_distance) {
            best_distance = d;
            best = &c;
        }
    }
    if (best == nullptr) return "";
    const std::size_t limit = std::max<std::size_t>(2, word.size() / 3) + 1;
    // A word that is a prefix or an extension of a candidate ("mass" / "car_body_mass") helps too.
    const bool related =
        best_distance > limit && lowered.size() >= 3 && (best->find(lowered) != std::string::npos);
    if (best_distance > limit && !related) return "";
    return fmt::format(" (did you mean '{}'?)", *best);
}

std::string printable(std::string_view token) {
    std::string out;
    std::size_t shown = 0;
    for (std::size_t i = 0; i < token.size(); ++i) {
        if (++shown > 40) {
            out += "...";
            break;
        }
        const auto c = static_cast<unsigned char>(token[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += static_cast<char>(c);
        } else {
            out += fmt::format("\\x{:02x}", c);
        }
    }
    return out;
}

}  // namespace detail

std::string format_number(double v) {
    if (v == 0) return "0";  // no "-0"
    return fmt::format("{}", v);
}

namespace detail {

double clean_from_si(double si, Dimension dim, UnitSystem system) {
    const double raw = from_si(si, dim, system);
    if (!std::isfinite(raw) || !std::isfinite(si)) return raw;
    if (raw == 0) return 0.0;
    for (int digits = 1; digits <= 17; ++digits) {
        const std::string text = fmt::format("{:.{}g}", raw, digits);
        double candidate = 0;
        const auto r = std::from_chars(text.data(), text.data() + text.size(), candidate);
        if (r.ec != std::errc()) continue;
        if (to_si(candidate, dim, system) == si) return candidate;
    }
    return raw;
}

}  // namespace detail

std::string describe_unit_system(UnitSystem s) {
    return s == UnitSystem::US ? "US (slug, ft, lb, s, rad)" : "SI (kg, m, N, s, rad)";
}

namespace detail {

// ==========================================================================================
// Parameter leaves

namespace {

bool all_digits(std::string_view s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

std::vector<std::string> split_path(std::string_view path) {
    std::vector<std::string> out;
    std::string current;
    for (const char c : path) {
        if (c == '/' || c == '.' || c == '[' || c == ']') {
            if (!current.empty()) out.push_back(std::move(current));
            current.clear();
        } else {
            current += c;
        }
    }
    if (!current.empty()) out.push_back(std::move(current));
    return out;
}

std::string join(const std::vector<std::string>& parts, std::size_t count, char sep = '/') {
    std::string out;
    for (std::size_t i = 0; i < count && i < parts.size(); ++i) {
        if (i) out += sep;
        out += parts[i];
    }
    return out;
}

std::string escape_pointer_token(std::string_view token) {
    std::string out;
    for (const char c : token) {
        if (c == '~') {
            out += "~0";
        } else if (c == '/') {
            out += "~1";
        } else {
            out += c;
        }
    }
    return out;
}

std::string upper(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return out;
}

struct LeafIndex {
    std::unordered_map<std::string, std::size_t> by_key;  // normalized paths and symbols
};

const LeafIndex& leaf_index();

}  // namespace

}  // namespace detail

double ParameterLeaf::get(const Study& c) const {
    return vehicle != nullptr ? vehicle->get(c.vehicle) : track->get(c.track.constants);
}


void ParameterLeaf::set(Study& c, double value_si) const {
    if (vehicle != nullptr) {
        vehicle->ref(c.vehicle) = value_si;
    } else {
        track->ref(c.track.constants) = value_si;
    }
}


const double* ParameterLeaf::address(const Study& c) const {
    auto& m = const_cast<Study&>(c);
    return vehicle != nullptr ? &vehicle->ref(m.vehicle) : &track->ref(m.track.constants);
}


const std::vector<ParameterLeaf>& parameter_leaves() {
    static const std::vector<ParameterLeaf> leaves = [] {
        std::vector<ParameterLeaf> out;
        std::vector<std::vector<std::string>> original;
        // One leaf per field of the vehicle and track tables; `owner` is the leaf's pointer
        // member for the field's type (ParameterLeaf::vehicle or ParameterLeaf::track).
        auto add = [&](const auto& fields, auto owner) {
            for (const auto& f : fields) {
                ParameterLeaf leaf;
                leaf.symbol = f.symbol;
                leaf.description = f.description;
                leaf.dimension = f.dimension;
                leaf.*owner = &f;
                out.push_back(leaf);
                original.push_back(split_path(f.path));
            }
        };
        add(parameter_fields(), &ParameterLeaf::vehicle);
        add(track_fields(), &ParameterLeaf::track);
        // Numeric segments index arrays: renumber them 0.. in order, whatever base the
        // library uses ("axles/1" or "axles/0").
        std::map<std::string, std::set<long long>> indices;
        for (const auto& segs : original)
            for (std::size_t k = 0; k < segs.size(); ++k)
                if (all_digits(segs[k]) && segs[k].size() < 12)
                    indices[join(segs, k)].insert(std::stoll(segs[k]));
        for (std::size_t i = 0; i < out.size(); ++i) {
            const auto& segs = original[i];
            for (std::size_t k = 0; k < segs.size(); ++k) {
                std::string seg = segs[k];
                if (all_digits(seg) && seg.size() < 12) {
                    const auto& set = indices[join(segs, k)];
                    const auto pos = std::distance(set.begin(), set.find(std::stoll(seg)));
                    seg = std::to_string(pos);
                }
                out[i].segments.push_back(seg);
                out[i].pointer += "/" + escape_pointer_token(seg);
            }
        }
        return out;
    }();
    return leaves;
}

namespace detail {

namespace {

const LeafIndex& leaf_index() {
    static const LeafIndex index = [] {
        LeafIndex ix;
        const auto& leaves = parameter_leaves();
        // Exact names first (the library's path, the pointer, the symbol), then 1-based
        // array indices, which must not shadow an exact name.
        for (std::size_t i = 0; i < leaves.size(); ++i) {
            const auto& l = leaves[i];
            const std::string_view lib_path =
                l.vehicle != nullptr ? l.vehicle->path : l.track->path;
            const auto orig = split_path(lib_path);
            ix.by_key.emplace(join(orig, orig.size()), i);
            ix.by_key.emplace(join(l.segments, l.segments.size()), i);
            ix.by_key.emplace("#" + upper(l.symbol), i);
        }
        for (std::size_t i = 0; i < leaves.size(); ++i) {
            auto one_based = leaves[i].segments;
            for (auto& s : one_based)
                if (all_digits(s)) s = std::to_string(std::stoll(s) + 1);
            ix.by_key.emplace(join(one_based, one_based.size()), i);
        }
        return ix;
    }();
    return index;
}

}  // namespace

const ParameterLeaf* find_leaf_for_problem(std::string_view field) {
    const auto& leaves = parameter_leaves();
    const auto& ix = leaf_index();
    const auto segs = split_path(field);
    if (auto it = ix.by_key.find(join(segs, segs.size())); it != ix.by_key.end())
        return &leaves[it->second];
    if (auto it = ix.by_key.find("#" + upper(field)); it != ix.by_key.end())
        return &leaves[it->second];
    // Struct member names ("front.lateral_stiffness", "axles[0].conicity"): match the tail,
    // each given segment a prefix of the leaf's one; accept a unique match only.
    const ParameterLeaf* found = nullptr;
    int matches = 0;
    for (const auto& l : leaves) {
        if (segs.empty() || segs.size() > l.segments.size()) continue;
        const std::size_t offset = l.segments.size() - segs.size();
        bool ok = true;
        for (std::size_t k = 0; k < segs.size() && ok; ++k)
            ok = l.segments[offset + k].rfind(segs[k], 0) == 0;
        if (ok) {
            found = &l;
            ++matches;
        }
    }
    return matches == 1 ? found : nullptr;
}

void set_all_parameters_nan(Study& c) {
    for (const auto& l : parameter_leaves()) l.set(c, std::numeric_limits<double>::quiet_NaN());
}

// ==========================================================================================
// Shared rules

std::vector<ItemIssue> expand_speed_range(double from, double to, double step,
                                          std::vector<double>& speeds) {
    std::vector<ItemIssue> issues;
    speeds.clear();
    if (!(from > 0))
        issues.push_back({"from", fmt::format("value {} must be > 0", format_number(from))});
    if (!(to > 0)) issues.push_back({"to", fmt::format("value {} must be > 0", format_number(to))});
    if (step == 0) {
        issues.push_back({"step", "value 0 must not be 0: the speed range would never end"});
    } else if (to > from && step < 0) {
        issues.push_back(
            {"step", fmt::format("value {} must be > 0 for a range from {} up to {}: "
                                 "the speed range would never end",
                                 format_number(step), format_number(from), format_number(to))});
    } else if (to < from && step > 0) {
        issues.push_back(
            {"step", fmt::format("value {} gives no speeds from {} down to {}: a "
                                 "decreasing range needs a negative step",
                                 format_number(step), format_number(from), format_number(to))});
    }
    if (!issues.empty()) return issues;
    const double n = std::floor((to - from) / step + 1e-9) + 1;
    if (!std::isfinite(n) || n > static_cast<double>(kMaxSpeeds)) {
        issues.push_back(
            {"step",
             fmt::format("value {} gives {} speeds from {} to {}, more than the limit of {}",
                         format_number(step),
                         std::isfinite(n) ? format_number(n) : std::string("countless"),
                         format_number(from), format_number(to), kMaxSpeeds)});
        return issues;
    }
    const auto count = static_cast<std::size_t>(n);
    speeds.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        double v = from + static_cast<double>(i) * step;
        if (i + 1 == count && std::abs(v - to) <= 1e-9 * std::abs(to)) v = to;
        speeds.push_back(v);
    }
    return issues;
}

std::vector<ItemIssue> build_fr9dof_grid(double fstart, double ppd, double fstop,
                                         std::vector<double>& f_hz) {
    std::vector<ItemIssue> issues;
    f_hz.clear();
    if (!(fstart > 0))
        issues.push_back({"fstart_hz", fmt::format("value {} must be > 0", format_number(fstart))});
    if (!(ppd >= 1) || ppd != std::floor(ppd))
        issues.push_back({"points_per_decade",
                          fmt::format("value {} must be a whole number >= 1", format_number(ppd))});
    if (fstart > 0 && !(fstop > fstart))
        issues.push_back({"fstop_hz", fmt::format("value {} must be > the start frequency {}",
                                                  format_number(fstop), format_number(fstart))});
    if (!issues.empty()) return issues;
    // FR9DOF: ppd steps through the first decade, then steps of 10^(0.5/ppd) up to the first
    // point above fstop.
    double estimate = ppd + 1;
    if (fstop > 10 * fstart) estimate += std::ceil(2 * ppd * std::log10(fstop / (10 * fstart))) + 1;
    if (!std::isfinite(estimate) || estimate > static_cast<double>(kMaxGridPoints)) {
        issues.push_back(
            {"points_per_decade",
             fmt::format("value {} gives about {} frequencies from {} to {} Hz, more "
                         "than the limit of {}",
                         format_number(ppd), format_number(std::round(estimate)),
                         format_number(fstart), format_number(fstop), kMaxGridPoints)});
        return issues;
    }
    try {
        f_hz = fr9dof_grid(fstart, static_cast<int>(ppd), fstop, kMaxGridPoints);
    } catch (const InvalidParameter& e) {
        for (const auto& p : e.problems())
            issues.push_back(
                {"", fmt::format("{}: value {} {}", p.field, format_number(p.value), p.rule)});
    } catch (const Error& e) {
        issues.push_back({"", detail::lower_first(e.what())});
    }
    return issues;
}

}  // namespace detail

std::string check_evaluation_count(std::size_t speeds, std::size_t frequencies) {
    const double total = static_cast<double>(speeds) * static_cast<double>(frequencies);
    if (total > static_cast<double>(kMaxEvaluations))
        return fmt::format("{} speeds x {} frequencies = {} evaluations, more than the limit of {}",
                           speeds, frequencies, format_number(total), kMaxEvaluations);
    const double bytes = total * kRunBytesPerPoint;
    if (bytes > kMaxRunBytes)
        return fmt::format("{} speeds x {} frequencies need about {:.1f} GB of memory and output "
                           "({:.1f} kB per speed and frequency), more than the limit of {:.0f} GiB; "
                           "ask for fewer speeds or frequencies",
                           speeds, frequencies, bytes / 1e9, kRunBytesPerPoint / 1e3,
                           kMaxRunBytes / (1024.0 * 1024 * 1024));
    return "";
}

std::string check_speed_range(double v, UnitSystem system) {
    if (v >= kMinSpeed && v <= kMaxSpeed) return "";
    const auto unit = unit_label(Dimension::speed, system);
    return fmt::format("speed {} {} is outside the plausible range {:g} .. {:g} {} ({:g} .. {:g} "
                       "m/s)",
                       format_number(speed_in_units(v, system)), unit,
                       speed_in_units(kMinSpeed, system), speed_in_units(kMaxSpeed, system), unit,
                       kMinSpeed, kMaxSpeed);
}

namespace detail {

namespace {

struct PlausibleRange {
    double& (*ref)(VehicleParams&);
    double lo_si, hi_si;  // a range that covers real freight cars with a margin [SI]
};

const PlausibleRange kPlausibleRanges[] = {
    {[](VehicleParams& p) -> double& { return p.car_body_mass; }, 2.0e3, 1.46e5},
    {[](VehicleParams& p) -> double& { return p.wheelset_mass; }, 400, 3000},
    {[](VehicleParams& p) -> double& { return p.bolster_mass; }, 100, 2500},
    {[](VehicleParams& p) -> double& { return p.sideframe_mass; }, 80, 1500},
    {[](VehicleParams& p) -> double& { return p.semi_gauge; }, 0.4, 1.0},
    {[](VehicleParams& p) -> double& { return p.wheel_radius; }, 0.2, 0.7},
    {[](VehicleParams& p) -> double& { return p.semi_wheelbase; }, 0.5, 1.6},
    {[](VehicleParams& p) -> double& { return p.semi_sideframe_spacing; }, 0.6, 1.4},
    {[](VehicleParams& p) -> double& { return p.front_truck_distance; }, 2.0, 15.0},
    {[](VehicleParams& p) -> double& { return p.rear_truck_distance; }, 2.0, 15.0},
};

}  // namespace

void add_unit_plausibility_warnings(Study& c,
                                    const std::function<std::string(const ParameterLeaf&)>& where,
                                    const std::string& hint) {
    const UnitSystem given = c.unit_system;
    const UnitSystem other = given == UnitSystem::US ? UnitSystem::SI : UnitSystem::US;
    for (const auto& range : kPlausibleRanges) {
        const double* address = &range.ref(c.vehicle);
        const ParameterLeaf* leaf = nullptr;
        for (const auto& l : parameter_leaves())
            if (l.address(c) == address) leaf = &l;
        if (leaf == nullptr) continue;
        const double si = *address;
        if (!std::isfinite(si)) continue;
        const double value = clean_from_si(si, leaf->dimension, given);
        const double as_other_si = to_si(value, leaf->dimension, other);
        const bool plausible = si >= range.lo_si && si <= range.hi_si;
        const bool plausible_other = as_other_si >= range.lo_si && as_other_si <= range.hi_si;
        if (plausible || !plausible_other) continue;
        c.warnings.push_back(fmt::format(
            "{}: {} = {} {} looks like a value in {} units ({} {} would be {} {}): {}",
            where(*leaf), leaf->symbol, format_number(value), unit_label(leaf->dimension, given),
            to_string(other), format_number(value), unit_label(leaf->dimension, other),
            fmt::format("{:.4g}", clean_from_si(as_other_si, leaf->dimension, given)),
            unit_label(leaf->dimension, given), hint));
    }
}

// ==========================================================================================
// JSON text

namespace {

// The corrections' config keys come from the library's single table (D1..D9).
const std::vector<fr9dof::CorrectionField>& correction_table() { return fr9dof::correction_fields(); }

// "transfer" (unset = by the number of speeds) and "extended" (default false, written back
// only when true) are read and written beside these.
const char* const kOutputKeys[] = {"report", "csv", "rms", "plots", "results_json"};
bool OutputSelection::*const kOutputMembers[] = {&OutputSelection::report, &OutputSelection::csv,
                                                 &OutputSelection::rms, &OutputSelection::plots,
                                                 &OutputSelection::results_json};

const char* formulation_name(Formulation f) {
    return f == Formulation::fr9dof ? "fr9dof" : "corrected";
}

/// The tree of parameter groups built from the leaves' pointers.
struct ParamNode {
    std::vector<std::pair<std::string, ParamNode>> members;
    bool is_array = false;
    const ParameterLeaf* leaf = nullptr;

    ParamNode* child(const std::string& name) {
        for (auto& m : members)
            if (m.first == name) return &m.second;
        return nullptr;
    }
    const ParamNode* child(const std::string& name) const {
        return const_cast<ParamNode*>(this)->child(name);
    }
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& m : members) out.push_back(m.first);
        return out;
    }
    void collect_leaves(std::vector<const ParameterLeaf*>& out) const {
        if (leaf != nullptr) out.push_back(leaf);
        for (const auto& m : members) m.second.collect_leaves(out);
    }
};

const ParamNode& parameter_tree() {
    static const ParamNode root = [] {
        ParamNode r;
        for (const auto& leaf : parameter_leaves()) {
            ParamNode* node = &r;
            for (const auto& seg : leaf.segments) {
                ParamNode* next = node->child(seg);
                if (next == nullptr) {
                    node->members.emplace_back(seg, ParamNode{});
                    next = &node->members.back().second;
                }
                node = next;
            }
            node->leaf = &leaf;
        }
        // Mark arrays (all members numeric) recursively.
        std::function<void(ParamNode&)> mark = [&](ParamNode& n) {
            n.is_array = !n.members.empty() &&
                         std::all_of(n.members.begin(), n.members.end(),
                                     [](const auto& m) { return all_digits(m.first); });
            for (auto& m : n.members) mark(m.second);
        };
        mark(r);
        return r;
    }();
    return root;
}

/// A DOM builder for nlohmann's SAX parser that keeps key order, finds duplicate keys (all of
/// them, the first value is kept) and bounds nesting and sizes.
class DomBuilder {
public:
    struct Failure {
        bool syntax = false;       // a parse error from nlohmann
        std::size_t position = 0;  // byte after the failing character
        int id = 0;                // nlohmann exception id
        std::string message;       // nlohmann's message (or ours for limits)
        std::string pointer;       // where, for limits
    };

    explicit DomBuilder(ojson& root) : root_(root) {}

    bool null() { return put(ojson(nullptr)); }
    bool boolean(bool v) { return put(ojson(v)); }
    bool number_integer(ojson::number_integer_t v) { return put(ojson(v)); }
    bool number_unsigned(ojson::number_unsigned_t v) { return put(ojson(v)); }
    bool number_float(ojson::number_float_t v, const ojson::string_t& text) {
        // The text as written, where the double does not print back the same (1e-400 reads
        // as 0, 1e308 prints as 1e+308): messages quote the value as the user wrote it.
        return put(ojson(v), text.size() <= 64 && ojson(v).dump() != text ? &text : nullptr);
    }
    bool string(ojson::string_t& v) { return put(ojson(std::move(v))); }
    bool binary(ojson::binary_t& v) { return put(ojson(std::move(v))); }
    bool start_object(std::size_t) { return open(true); }
    bool start_array(std::size_t) { return open(false); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }

    bool key(ojson::string_t& k) {
        if (discard_depth_ > 0) return true;
        Frame& f = frames_.back();
        f.key = k;
        if (!f.keys.insert(k).second) {
            duplicates_.push_back(f.pointer + "/" + escape_pointer_token(k));
            discard_next_ = true;
        } else if (f.keys.size() > kMaxJsonObjectMembers) {
            return limit(f.pointer,
                         fmt::format("object has more than {} members", kMaxJsonObjectMembers));
        }
        return true;
    }

    bool parse_error(std::size_t position, const std::string&, const ojson::exception& ex) {
        failure_.syntax = true;
        failure_.position = position;
        failure_.id = ex.id;
        failure_.message = ex.what();
        failed_ = true;
        return false;
    }

    bool failed() const { return failed_; }
    const Failure& failure() const { return failure_; }
    const std::vector<std::string>& duplicates() const { return duplicates_; }

private:
    struct Frame {
        ojson* value;
        std::string pointer;
        bool is_object;
        std::string key;
        std::set<std::string> keys;
    };

    bool limit(const std::string& pointer, std::string message) {
        failure_.syntax = false;
        failure_.pointer = pointer;
        failure_.message = std::move(message);
        failed_ = true;
        return false;
    }

    // Where the next value goes: nullptr when it is discarded.
    ojson* slot(std::string& pointer) {
        if (frames_.empty()) {
            pointer.clear();
            return &root_;
        }
        Frame& f = frames_.back();
        if (f.is_object) {
            pointer = f.pointer + "/" + escape_pointer_token(f.key);
            if (discard_next_) {
                discard_next_ = false;
                return nullptr;
            }
            auto& members = static_cast<std::vector<std::pair<const std::string, ojson>>&>(
                f.value->get_ref<ojson::object_t&>());
            members.emplace_back(f.key, ojson());
            return &members.back().second;
        }
        auto& elements = f.value->get_ref<ojson::array_t&>();
        if (elements.size() >= kMaxJsonArrayElements) return nullptr;
        pointer = f.pointer + "/" + std::to_string(elements.size());
        elements.emplace_back();
        return &elements.back();
    }

    bool put(ojson v, const std::string* written = nullptr) {
        if (discard_depth_ > 0) return true;
        if (!frames_.empty() && !frames_.back().is_object &&
            frames_.back().value->size() >= kMaxJsonArrayElements)
            return limit(frames_.back().pointer,
                         fmt::format("array has more than {} elements", kMaxJsonArrayElements));
        std::string pointer;
        ojson* s = slot(pointer);
        if (s != nullptr) *s = std::move(v);
        if (s != nullptr && written != nullptr && written_.size() < kMaxWritten)
            written_.emplace(pointer, *written);
        return true;
    }

public:
    /// JSON pointer -> the number's text as written, for the numbers whose double prints
    /// differently (at most kMaxWritten of them).
    const std::map<std::string, std::string>& written() const { return written_; }

private:
    static constexpr std::size_t kMaxWritten = 100000;
    std::map<std::string, std::string> written_;

    bool open(bool object) {
        if (++depth_ > kMaxJsonDepth)
            return limit(frames_.empty() ? "" : frames_.back().pointer,
                         fmt::format("values are nested deeper than {} levels", kMaxJsonDepth));
        if (discard_depth_ > 0) {
            ++discard_depth_;
            return true;
        }
        if (!frames_.empty() && !frames_.back().is_object &&
            frames_.back().value->size() >= kMaxJsonArrayElements)
            return limit(frames_.back().pointer,
                         fmt::format("array has more than {} elements", kMaxJsonArrayElements));
        std::string pointer;
        ojson* s = slot(pointer);
        if (s == nullptr) {
            discard_depth_ = 1;
            return true;
        }
        *s = object ? ojson::object() : ojson::array();
        frames_.push_back(Frame{s, pointer, object, {}, {}});
        return true;
    }

    bool close() {
        --depth_;
        if (discard_depth_ > 0) {
            --discard_depth_;
            return true;
        }
        if (!frames_.empty()) frames_.pop_back();
        return true;
    }

    ojson& root_;
    std::vector<Frame> frames_;
    std::vector<std::string> duplicates_;
    bool discard_next_ = false;
    int discard_depth_ = 0;
    int depth_ = 0;
    bool failed_ = false;
    Failure failure_;
};

std::string describe_json(const ojson& v) {
    switch (v.type()) {
        case ojson::value_t::null:
            return "null";
        case ojson::value_t::boolean:
            return v.get<bool>() ? "true" : "false";
        case ojson::value_t::string:
            return "the string \"" + printable(v.get<std::string>()) + "\"";
        case ojson::value_t::array:
            return "an array";
        case ojson::value_t::object:
            return "an object";
        case ojson::value_t::binary:
            return "binary data";
        default:
            return "the number " + v.dump();
    }
}

bool is_word_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '+' || c == '-' || c == '.' ||
           c == '_';
}

/// The reader of one JSON config. Every problem goes to errors_; read() throws them together.
class JsonConfigReader {
public:
    JsonConfigReader(std::string_view text, std::string name)
        : text_(text), name_(std::move(name)) {}

    Study read() {
        Study cfg;
        cfg.source = name_;
        cfg.source_kind = "json";
        set_all_parameters_nan(cfg);

        if (const auto bad = find_invalid_utf8(text_); bad != std::string_view::npos) {
            located_error(bad,
                          fmt::format("invalid UTF-8 byte 0x{:02x}: a config must be UTF-8 text",
                                      static_cast<unsigned char>(text_[bad])));
            throw IoErrors(std::move(errors_));
        }
        if (text_.find_first_not_of(" \t\r\n") == std::string_view::npos ||
            text_ == "\xEF\xBB\xBF") {
            errors_.emplace_back(data_error, name_, "the file is empty: expected a JSON object");
            throw IoErrors(std::move(errors_));
        }

        ojson root;
        DomBuilder builder(root);
        ojson::sax_parse(text_.begin(), text_.end(), &builder);
        for (const auto& d : builder.duplicates())
            error(d, "duplicate key: the key appears more than once in its object");
        if (builder.failed()) {
            report_parse_failure(builder.failure());
            throw IoErrors(std::move(errors_));
        }
        as_written_ = builder.written();
        read_root(root, cfg);
        if (!errors_.empty()) throw IoErrors(std::move(errors_));
        if (root.contains("sweep")) {
            try {
                cfg.sweep = read_sweep(nlohmann::json::parse(root.at("sweep").dump()), cfg, name_);
            } catch (const IoError& e) {
                errors_.push_back(e);
            }
            if (cfg.sweep)
                for (auto& e : sweep_errors(cfg, name_)) errors_.push_back(std::move(e));
            if (cfg.sweep) check_sweep_table_coverage(cfg, root.at("sweep"));
            if (!errors_.empty()) throw IoErrors(std::move(errors_));
        }
        return cfg;
    }

private:
    // --- messages
    std::string where(const std::string& pointer) const {
        return pointer.empty() ? name_ : name_ + ": " + pointer;
    }
    void error(const std::string& pointer, const std::string& message) {
        errors_.emplace_back(data_error, where(pointer), message);
    }
    void located_error(std::size_t offset, const std::string& message) {
        const auto p = position_of(text_, offset);
        errors_.emplace_back(data_error, fmt::format("{}:{}:{}", name_, p.line, p.column), message);
    }

    void report_parse_failure(const DomBuilder::Failure& f) {
        if (!f.syntax) {
            error(f.pointer, f.message);
            return;
        }
        // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 5: detail".
        std::string detail = f.message;
        if (const auto colon = detail.find(": ", detail.find("column")); colon != std::string::npos)
            detail = detail.substr(colon + 2);
        else if (const auto bracket = detail.find("] "); bracket != std::string::npos)
            detail = detail.substr(bracket + 2);
        std::size_t offset = f.position > 0 ? f.position - 1 : 0;
        offset = std::min(offset, text_.size());
        // The word around the failure (NaN, Infinity, an unquoted name, a number).
        std::size_t start = std::min(offset, text_.size());
        while (start > 0 && is_word_char(text_[start - 1])) --start;
        std::size_t end = start;
        while (end < text_.size() && is_word_char(text_[end])) ++end;
        std::string word(text_.substr(start, end - start));
        std::string bare = word;
        if (!bare.empty() && (bare[0] == '+' || bare[0] == '-')) bare = bare.substr(1);
        std::transform(bare.begin(), bare.end(), bare.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });

        if (offset < text_.size() && text_[offset] == '/' && offset + 1 < text_.size() &&
            (text_[offset + 1] == '/' || text_[offset + 1] == '*')) {
            located_error(offset,
                          "comments are not allowed in a JSON config (use \"label\" to "
                          "describe the study)");
        } else if (bare == "nan" || bare == "inf" || bare == "infinity") {
            located_error(start, fmt::format("'{}' is not a number: non-finite values are not "
                                             "allowed (JSON has no NaN or Infinity)",
                                             printable(word)));
        } else if (f.id == 406) {  // number overflow
            located_error(start, fmt::format("number {} is out of range: values must be finite",
                                             printable(word)));
        } else if (f.position > text_.size() ||
                   detail.find("unexpected end of input") != std::string::npos) {
            located_error(text_.size(),
                          "unexpected end of file (is the file truncated?): " + detail);
        } else if (!bare.empty() && std::isalpha(static_cast<unsigned char>(bare[0])) != 0 &&
                   bare != "true" && bare != "false" && bare != "null") {
            located_error(start, fmt::format("'{}' is not a JSON value (strings need double "
                                             "quotes): {}",
                                             printable(word), detail));
        } else {
            located_error(offset, detail);
        }
    }

    // --- typed accessors
    bool expect_object(const ojson& v, const std::string& ptr, const std::string& what) {
        if (v.is_object()) return true;
        error(ptr, fmt::format("expected {}, got {}", what, describe_json(v)));
        return false;
    }

    void unknown_keys(const ojson& obj, const std::string& ptr,
                      const std::vector<std::string>& known) {
        for (const auto& item : obj.items()) {
            if (std::find(known.begin(), known.end(), item.key()) != known.end()) continue;
            error(ptr + "/" + escape_pointer_token(item.key()),
                  fmt::format("unknown key '{}'{}", printable(item.key()),
                              did_you_mean(item.key(), known)));
        }
    }

    std::optional<double> number(const ojson& v, const std::string& ptr, const std::string& unit) {
        if (!v.is_number()) {
            error(ptr, fmt::format("expected a number{}, got {}",
                                   unit.empty() ? "" : " [" + unit + "]", describe_json(v)));
            return std::nullopt;
        }
        const double x = v.get<double>();
        if (!std::isfinite(x)) {
            error(ptr, "value is not finite");
            return std::nullopt;
        }
        return x;
    }

    std::optional<bool> boolean(const ojson& v, const std::string& ptr) {
        if (!v.is_boolean()) {
            error(ptr, fmt::format("expected true or false, got {}", describe_json(v)));
            return std::nullopt;
        }
        return v.get<bool>();
    }

    std::optional<std::string> string(const ojson& v, const std::string& ptr) {
        if (!v.is_string()) {
            error(ptr, fmt::format("expected a string, got {}", describe_json(v)));
            return std::nullopt;
        }
        return v.get<std::string>();
    }

    // --- the document
    void read_root(const ojson& root, Study& cfg) {
        if (!root.is_object()) {
            error("", fmt::format("a config must be a JSON object, got {}", describe_json(root)));
            return;
        }
        const ParamNode& tree = parameter_tree();
        std::vector<std::string> known = {
            "$schema",         "unit_system", "label",          "formulation", "corrections",
            "stability_check", "speeds",      "frequency_grid", "outputs",     "sweep",
            "band_cutoff_warning", "ride"};
        for (const auto& name : tree.names()) known.push_back(name);
        unknown_keys(root, "", known);

        if (root.contains("$schema")) string(root["$schema"], "/$schema");

        // unit_system first: every value depends on it.
        bool units_known = false;
        if (!root.contains("unit_system")) {
            error("/unit_system",
                  "missing: every config states its units, \"US\" (slug, ft, lb, "
                  "s, rad) or \"SI\" (kg, m, N, s, rad)");
        } else if (auto s = string(root["unit_system"], "/unit_system")) {
            if (*s == "US") {
                cfg.unit_system = UnitSystem::US;
                units_known = true;
            } else if (*s == "SI") {
                cfg.unit_system = UnitSystem::SI;
                units_known = true;
            } else {
                error("/unit_system", fmt::format("'{}' is not a unit system: use \"US\" (slug, "
                                                  "ft, lb, s, rad) or \"SI\" (kg, m, N, s, rad)",
                                                  printable(*s)));
            }
        }
        const UnitSystem us = cfg.unit_system;

        if (root.contains("label")) {
            if (auto s = string(root["label"], "/label")) {
                if (std::any_of(s->begin(), s->end(),
                                [](unsigned char c) { return c < 0x20 || c == 0x7F; }))
                    error("/label",
                          "the label must be one line of text without control characters");
                else if (const auto chars = static_cast<std::size_t>(std::count_if(
                             s->begin(), s->end(),
                             [](char c) { return !detail::is_continuation_byte(static_cast<unsigned char>(c)); }));
                         chars > kMaxLabelLength)
                    error("/label", fmt::format("the label has {} characters, more than the limit "
                                                "of {} (FR9DOF's card 4)",
                                                chars, kMaxLabelLength));
                else {
                    // Blanks at both ends are not part of a label (as on FR9DOF's card 4).
                    const auto first = s->find_first_not_of(' ');
                    cfg.label = first == std::string::npos
                                    ? std::string()
                                    : s->substr(first, s->find_last_not_of(' ') - first + 1);
                }
            }
        }

        Formulation formulation = Formulation::corrected;
        if (root.contains("formulation")) {
            if (auto s = string(root["formulation"], "/formulation")) {
                if (*s == "fr9dof") {
                    formulation = Formulation::fr9dof;
                } else if (*s != "corrected") {
                    error(
                        "/formulation",
                        fmt::format("'{}' is not a formulation: use \"fr9dof\" or \"corrected\"{}",
                                    printable(*s), did_you_mean(*s, {"fr9dof", "corrected"})));
                }
            }
        }
        cfg.analysis.model = ModelOptions::for_formulation(formulation);
        if (root.contains("corrections")) read_corrections(root["corrections"], cfg);

        if (root.contains("stability_check"))
            if (auto b = boolean(root["stability_check"], "/stability_check"))
                cfg.analysis.check_stability = *b;
        if (root.contains("band_cutoff_warning"))
            if (auto x = number(root["band_cutoff_warning"], "/band_cutoff_warning", "")) {
                if (*x >= 0 && *x <= 1)
                    cfg.analysis.band_cutoff_warning = *x;
                else
                    error("/band_cutoff_warning",
                          fmt::format("value {} must be a share between 0 and 1 (1: never warn)",
                                      format_number(*x)));
            }

        if (root.contains("outputs")) read_outputs(root["outputs"], cfg);
        if (root.contains("ride") && units_known) read_ride(root["ride"], cfg, us);

        if (root.contains("sweep") && !root["sweep"].is_object())
            error("/sweep",
                  fmt::format("expected an object, got {}", describe_json(root["sweep"])));

        // Parameters.
        read_params(root, tree, "", cfg, us, true);
        if (creep_form_ != nullptr) read_creep_form(*creep_form_, name_, cfg, errors_);
        check_problems(cfg, us);

        // Speeds and grid.
        if (!root.contains("speeds"))
            error("/speeds", fmt::format("missing: a list of speeds [{}] or {{\"from\", \"to\", "
                                         "\"step\"}}",
                                         unit_label(Dimension::speed, us)));
        else
            read_speeds(root["speeds"], cfg, us);
        if (!root.contains("frequency_grid"))
            error("/frequency_grid",
                  "missing: {\"kind\": \"fr9dof\", \"fstart_hz\", "
                  "\"points_per_decade\", \"fstop_hz\"} or a log, linear or "
                  "list grid");
        else
            read_grid(root["frequency_grid"], cfg);

        check_table_coverage(cfg);

        if (!cfg.speeds.empty() && !cfg.f_hz.empty())
            if (auto m = check_evaluation_count(cfg.speeds.size(), cfg.f_hz.size()); !m.empty())
                error("", m);

        if (units_known && errors_.empty()) {
            const std::string hint = us == UnitSystem::US ? "is \"unit_system\": \"US\" right?"
                                                          : "is \"unit_system\": \"SI\" right?";
            add_unit_plausibility_warnings(
                cfg, [this](const ParameterLeaf& l) { return where(l.pointer); }, hint);
        }
    }

    void read_corrections(const ojson& v, Study& cfg) {
        if (!expect_object(v, "/corrections", "an object of true/false per correction")) return;
        std::vector<std::string> known;
        for (const auto& c : correction_table()) known.emplace_back(c.name);
        unknown_keys(v, "/corrections", known);
        for (const auto& c : correction_table()) {
            const std::string name(c.name);
            if (!v.contains(name)) continue;
            if (auto b = boolean(v[name], "/corrections/" + name))
                cfg.analysis.model.corrections.*c.member = *b;
        }
    }

    // "ride": body points [length], coherence [-], peak_duration_s [s] or peak_distance
    // [length] (docs/config.md).
    void read_ride(const ojson& v, Study& cfg, UnitSystem us) {
        if (!expect_object(v, "/ride", "an object (body_points, coherence, peak_duration_s or "
                                        "peak_distance)"))
            return;
        unknown_keys(v, "/ride", {"body_points", "coherence", "peak_duration_s", "peak_distance"});
        ExtendedOptions o;
        const std::string lu(unit_label(Dimension::length, us));
        if (v.contains("coherence"))
            if (auto x = number(v["coherence"], "/ride/coherence", "-")) {
                if (*x >= -1 && *x <= 1)
                    o.coherence = *x;
                else
                    error("/ride/coherence",
                          fmt::format("value {} must be in [-1, 1] (the coherence gamma of "
                                      "alignment and crosslevel; 0: independent)",
                                      format_number(*x)));
            }
        if (v.contains("peak_duration_s") && v.contains("peak_distance"))
            error("/ride/peak_distance", "give peak_duration_s or peak_distance, not both");
        if (v.contains("peak_duration_s"))
            if (auto x = number(v["peak_duration_s"], "/ride/peak_duration_s", "s")) {
                if (*x > 0)
                    o.peak_duration_s = *x;
                else
                    error("/ride/peak_duration_s",
                          fmt::format("value {} must be > 0 [s]", format_number(*x)));
            }
        if (v.contains("peak_distance"))
            if (auto x = number(v["peak_distance"], "/ride/peak_distance", lu)) {
                if (*x > 0)
                    o.peak_distance = to_si(*x, Dimension::length, us);
                else
                    error("/ride/peak_distance",
                          fmt::format("value {} must be > 0 [{}]", format_number(*x), lu));
            }
        if (v.contains("body_points")) {
            const ojson& a = v["body_points"];
            if (!a.is_array() || a.empty()) {
                error("/ride/body_points",
                      fmt::format("expected a non-empty list of {{\"name\", \"distance_ahead\", "
                                  "\"height_above_cg\"}} [{}], got {}",
                                  lu, describe_json(a)));
            } else {
                for (std::size_t i = 0; i < a.size(); ++i) {
                    const std::string ptr = fmt::format("/ride/body_points/{}", i);
                    if (!expect_object(a[i], ptr, "an object {name, distance_ahead, height_above_cg}"))
                        continue;
                    unknown_keys(a[i], ptr, {"name", "distance_ahead", "height_above_cg"});
                    BodyPoint b;
                    bool ok = true;
                    for (const char* key : {"name", "distance_ahead", "height_above_cg"})
                        if (!a[i].contains(key)) {
                            error(ptr + "/" + key, "missing");
                            ok = false;
                        }
                    if (!ok) continue;
                    if (auto n = string(a[i]["name"], ptr + "/name")) {
                        const bool word = !n->empty() && n->size() <= 40 &&
                                          std::all_of(n->begin(), n->end(), [](unsigned char c) {
                                              return std::isalnum(c) != 0 || c == '_';
                                          });
                        if (!word)
                            error(ptr + "/name",
                                  fmt::format("'{}' must be 1-40 letters, digits or '_' (it "
                                              "names file columns)",
                                              printable(*n)));
                        for (const BodyPoint& other : o.body_points)
                            if (other.name == *n)
                                error(ptr + "/name", fmt::format("'{}' is given twice", printable(*n)));
                        b.name = *n;
                    }
                    if (auto x = number(a[i]["distance_ahead"], ptr + "/distance_ahead", lu))
                        b.distance_ahead = to_si(*x, Dimension::length, us);
                    if (auto x = number(a[i]["height_above_cg"], ptr + "/height_above_cg", lu))
                        b.height_above_cg = to_si(*x, Dimension::length, us);
                    o.body_points.push_back(b);
                }
            }
        }
        cfg.ride = o;
    }

    void read_outputs(const ojson& v, Study& cfg) {
        if (!expect_object(v, "/outputs", "an object of true/false per output")) return;
        std::vector<std::string> known(std::begin(kOutputKeys), std::end(kOutputKeys));
        known.push_back("transfer");
        known.push_back("tables");
        known.push_back("extended");
        unknown_keys(v, "/outputs", known);
        for (std::size_t i = 0; i < std::size(kOutputKeys); ++i) {
            if (!v.contains(known[i])) continue;
            if (auto b = boolean(v[known[i]], "/outputs/" + known[i]))
                cfg.outputs.*kOutputMembers[i] = *b;
        }
        if (v.contains("transfer"))
            if (auto b = boolean(v["transfer"], "/outputs/transfer")) cfg.outputs.transfer = *b;
        if (v.contains("tables"))
            if (auto b = boolean(v["tables"], "/outputs/tables")) cfg.outputs.tables = *b;
        if (v.contains("extended"))
            if (auto b = boolean(v["extended"], "/outputs/extended")) cfg.outputs.extended = *b;
    }

    void mark_bad(const ParamNode& node) {
        std::vector<const ParameterLeaf*> leaves;
        node.collect_leaves(leaves);
        for (const auto* l : leaves) bad_.insert(l->pointer);
    }

    void missing(const ParamNode& node, const std::string& ptr, UnitSystem us) {
        mark_bad(node);
        if (node.leaf != nullptr) {
            const auto& l = *node.leaf;
            error(ptr, fmt::format("missing parameter ({}: {} [{}]): physical parameters have no "
                                   "defaults",
                                   l.symbol, l.description, unit_label(l.dimension, us)));
            return;
        }
        std::vector<const ParameterLeaf*> leaves;
        node.collect_leaves(leaves);
        std::string symbols;
        for (std::size_t i = 0; i < leaves.size(); ++i) {
            if (i == 6) {
                symbols += ", ...";
                break;
            }
            symbols += (i ? ", " : "") + std::string(leaves[i]->symbol);
        }
        error(ptr, fmt::format("missing: {} parameter{} ({}): physical parameters have no defaults",
                               leaves.size(), leaves.size() == 1 ? "" : "s", symbols));
    }

    void read_params(const ojson& v, const ParamNode& node, const std::string& ptr, Study& cfg,
                     UnitSystem us, bool is_root) {
        if (node.leaf != nullptr) {
            const auto& l = *node.leaf;
            const auto x = number(v, ptr, std::string(unit_label(l.dimension, us)));
            if (!x) {
                bad_.insert(l.pointer);
                return;
            }
            const double si = to_si(*x, l.dimension, us);
            if (!std::isfinite(si)) {  // e.g. 1e308 slug: finite as written, not in kg
                error(ptr, fmt::format("value {} {} overflows the conversion to SI units ({}): "
                                       "the result is not a finite number",
                                       as_written(v, ptr), unit_label(l.dimension, us),
                                       unit_label(l.dimension, UnitSystem::SI)));
                bad_.insert(l.pointer);
                return;
            }
            l.set(cfg, si);
            written_[l.pointer] = as_written(v, ptr);
            return;
        }
        if (node.is_array) {
            if (!v.is_array()) {
                error(ptr, fmt::format("expected an array of {} objects, got {}",
                                       node.members.size(), describe_json(v)));
                mark_bad(node);
                return;
            }
            if (v.size() != node.members.size())
                error(ptr, fmt::format("expected {} elements (one per axle, front to rear), got {}",
                                       node.members.size(), v.size()));
            for (std::size_t i = 0; i < node.members.size(); ++i) {
                const std::string p = ptr + "/" + std::to_string(i);
                if (i < v.size())
                    read_params(v[i], node.members[i].second, p, cfg, us, false);
                else
                    mark_bad(node.members[i].second);
            }
            return;
        }
        if (ptr == "/creep" && is_creep_form(v)) {  // F11..F33 derived (creep_config.cpp)
            mark_bad(node);
            creep_form_ = &v;
            return;
        }
        if (!is_root) {
            if (!expect_object(v, ptr, "an object")) {
                mark_bad(node);
                return;
            }
            std::vector<std::string> names = node.names();
            if (ptr == "/track")  // tabulated spectra (lib/io/track_table.cpp)
                for (const char* t : {"alignment_table", "crosslevel_table"}) names.emplace_back(t);
            unknown_keys(v, ptr, names);
        }
        for (const auto& [name, child] : node.members) {
            const std::string p = ptr + "/" + escape_pointer_token(name);
            if (!v.contains(name))
                missing(child, p, us);
            else
                read_params(v[name], child, p, cfg, us, false);
        }
        if (ptr == "/track") read_track_tables(v, cfg);
    }

    // "/track/alignment_table", "/track/crosslevel_table" (docs/config.md "Tabulated spectra").
    void read_track_tables(const ojson& v, Study& cfg) {
        const auto dir = fs::path(name_).parent_path();
        auto err = [this](const std::string& p, const std::string& m) { error(p, m); };
        auto loc = [this](const IoError& e) { errors_.push_back(e); };
        if (v.contains("alignment_table"))
            detail::read_track_table(v["alignment_table"], "/track/alignment_table",
                                     TrackInput::alignment, dir, err, loc, cfg.track.alignment);
        if (v.contains("crosslevel_table"))
            detail::read_track_table(v["crosslevel_table"], "/track/crosslevel_table",
                                     TrackInput::crosslevel, dir, err, loc, cfg.track.crosslevel);
        // The file a table names, as written (outputs say where the spectrum came from).
        for (auto [key, file] : {std::pair{"alignment_table", &cfg.alignment_table_file},
                                 {"crosslevel_table", &cfg.crosslevel_table_file}})
            if (v.contains(key) && v[key].is_object() && v[key].contains("file") &&
                v[key]["file"].is_string())
                *file = v[key]["file"].get<std::string>();
    }

    // A table must define the spectrum over every speed's band 2 pi f / V (or have a
    // power-law tail there): checked here so that a run fails before it writes anything.
    void check_table_coverage(const Study& cfg) {
        if (cfg.speeds.empty() || cfg.f_hz.empty()) return;
        const auto [vmin, vmax] = std::minmax_element(cfg.speeds.begin(), cfg.speeds.end());
        // The band's extremes: the lowest frequency at the highest speed, the highest at the
        // lowest speed (fr9dof::table_coverage_gaps, the analysis' own check).
        const std::vector<TableGap> gaps =
            table_coverage_gaps(cfg.track, {*vmax, *vmin}, {cfg.f_hz.front(), cfg.f_hz.back()});
        const double l = to_si(1.0, Dimension::length, cfg.unit_system);
        for (const bool crosslevel : {false, true})
            for (const bool below : {true, false})
                for (const TableGap& g : gaps) {
                    if (g.crosslevel != crosslevel || g.lowest != below ||
                        g.speed_index != (below ? 0u : 1u))
                        continue;
                    const PsdTable& t = crosslevel ? *cfg.track.crosslevel : *cfg.track.alignment;
                    const char* side = below ? "below" : "above";
                    error(std::string("/") + g.table(),
                          fmt::format(
                              "the runs need the spectrum at {} rad/{} (2 pi f / V for the "
                              "grid's {} frequency and the {} speed) but the table covers "
                              "{} .. {} rad/{} and its \"{}\" rule is \"error\": widen the "
                              "table or give \"{}\": {{\"power_law_exponent\": p}}",
                              format_number(g.omega * l), unit_system_length(cfg.unit_system),
                              below ? "lowest" : "highest", below ? "highest" : "lowest",
                              format_number(t.omega.front() * l), format_number(t.omega.back() * l),
                              unit_system_length(cfg.unit_system), side, side));
                }
    }
    static const char* unit_system_length(UnitSystem s) { return s == UnitSystem::US ? "ft" : "m"; }

    // A sweep with its own "speeds" runs them, not the config's: each table must cover the
    // band 2 pi f / V of every sweep speed too (fr9dof::run_sweep would refuse it later,
    // unlocated). One error per table and side, at the sweep speed that needs the most.
    void check_sweep_table_coverage(const Study& cfg, const ojson& sweep) {
        const std::vector<double>& speeds = cfg.sweep->definition.speeds;
        if (!cfg.sweep->speeds_given || speeds.empty() || cfg.f_hz.empty() ||
            !sweep.contains("speeds"))
            return;  // the config's speeds: check_table_coverage did them
        const auto [vmin, vmax] = std::minmax_element(speeds.begin(), speeds.end());
        // Spatial frequencies in the config's units to 6 digits: what a reader compares, and
        // no conversion noise (3.048e-05 rad/ft, not 3.0480000000000006e-05).
        auto clean = [&](double om_si) {
            return fmt::format("{:.6g}", from_si(om_si, Dimension::spatial_frequency,
                                                 cfg.unit_system));
        };
        const char* len = unit_system_length(cfg.unit_system);
        const std::string vunit(unit_label(Dimension::speed, cfg.unit_system));
        const bool listed = sweep.at("speeds").is_array();
        // fr9dof::table_coverage_gaps: the analysis' own check, at every sweep speed.
        const std::vector<TableGap> gaps = table_coverage_gaps(cfg.track, speeds, cfg.f_hz);
        for (const bool crosslevel : {false, true}) {
            for (auto [v, side] : {std::pair{vmax, "below"}, {vmin, "above"}}) {
                const bool below = side == std::string("below");
                const auto i = static_cast<std::size_t>(v - speeds.begin());
                std::size_t outside = 0;
                const TableGap* gap = nullptr;
                for (const TableGap& g : gaps)
                    if (g.crosslevel == crosslevel && g.lowest == below) {
                        ++outside;
                        if (g.speed_index == i) gap = &g;
                    }
                if (gap == nullptr) continue;
                const PsdTable& t = crosslevel ? *cfg.track.crosslevel : *cfg.track.alignment;
                error(listed ? fmt::format("/sweep/speeds/{}", i) : std::string("/sweep/speeds"),
                      fmt::format(
                          "sweep speed {} {} needs the spectrum of /{} at {} rad/{} (2 pi f / V "
                          "for the grid's {} frequency) but the table covers {} .. {} rad/{} "
                          "and its \"{}\" rule is \"error\" ({} of the {} sweep speeds): widen "
                          "the table, give \"{}\": {{\"power_law_exponent\": p}} or change the "
                          "sweep's speeds",
                          format_number(speed_in_units(*v, cfg.unit_system)), vunit, gap->table(),
                          clean(gap->omega), len, below ? "lowest" : "highest",
                          clean(t.omega.front()), clean(t.omega.back()), len, side, outside,
                          speeds.size(), side));
            }
        }
    }

    void check_problems(Study& cfg, UnitSystem us) {
        std::vector<ParameterProblem> problems = cfg.vehicle.problems();
        for (auto& p : cfg.track.constants.problems()) problems.push_back(std::move(p));
        for (const auto& p : problems) {
            const ParameterLeaf* l = find_leaf_for_problem(p.field);
            if (l != nullptr) {
                if (bad_.count(l->pointer) != 0) continue;
                std::string value = format_number(clean_from_si(p.value, l->dimension, us));
                if (auto it = written_.find(l->pointer);
                    it != written_.end() &&
                    (p.value == l->get(cfg) || (std::isnan(p.value) && std::isnan(l->get(cfg)))))
                    value = it->second;
                error(l->pointer, fmt::format("value {} {}", value, p.rule));
            } else if (bad_.empty()) {
                error("",
                      fmt::format("{}: value {} [SI] {}", p.field, format_number(p.value), p.rule));
            }
        }
    }

    void read_speeds(const ojson& v, Study& cfg, UnitSystem us) {
        const std::string unit(unit_label(Dimension::speed, us));
        std::vector<double> speeds;
        if (v.is_array()) {
            if (v.empty()) {
                error("/speeds", "the list of speeds is empty");
                return;
            }
            if (v.size() > kMaxSpeeds) {
                error("/speeds",
                      fmt::format("{} speeds, more than the limit of {}", v.size(), kMaxSpeeds));
                return;
            }
            bool ok = true;
            for (std::size_t i = 0; i < v.size(); ++i) {
                const std::string p = "/speeds/" + std::to_string(i);
                auto x = number(v[i], p, unit);
                if (!x) {
                    ok = false;
                    continue;
                }
                if (!(*x > 0)) {
                    error(p, fmt::format("value {} must be > 0", as_written(v[i], p)));
                    ok = false;
                    continue;
                }
                if (auto m = check_speed_range(to_si(*x, Dimension::speed, us), us); !m.empty()) {
                    error(p, m);
                    ok = false;
                    continue;
                }
                speeds.push_back(*x);
            }
            if (!ok) return;
        } else if (v.is_object()) {
            unknown_keys(v, "/speeds", {"from", "to", "step"});
            double values[3] = {0, 0, 0};
            const char* keys[3] = {"from", "to", "step"};
            bool ok = true;
            for (int i = 0; i < 3; ++i) {
                const std::string p = std::string("/speeds/") + keys[i];
                if (!v.contains(keys[i])) {
                    error(p, fmt::format("missing: a speed range needs \"from\", \"to\" and "
                                         "\"step\" [{}] (the end is included)",
                                         unit));
                    ok = false;
                } else if (auto x = number(v[keys[i]], p, unit)) {
                    values[i] = *x;
                } else {
                    ok = false;
                }
            }
            if (!ok) return;
            for (const auto& issue : expand_speed_range(values[0], values[1], values[2], speeds))
                error("/speeds/" + issue.item, issue.message);
            if (speeds.empty()) return;
            for (int k = 0; k < 2; ++k)
                if (auto m = check_speed_range(to_si(values[k], Dimension::speed, us), us);
                    !m.empty()) {
                    error(std::string("/speeds/") + (k == 0 ? "from" : "to"), m);
                    speeds.clear();
                }
            if (speeds.empty()) return;
        } else {
            error("/speeds", fmt::format("expected a list of speeds [{}] or {{\"from\", \"to\", "
                                         "\"step\"}}, got {}",
                                         unit, describe_json(v)));
            return;
        }
        for (const double s : speeds) cfg.speeds.push_back(to_si(s, Dimension::speed, us));
    }

    void read_grid(const ojson& v, Study& cfg) {
        static const std::vector<std::string> kinds = {"fr9dof", "log", "linear", "list"};
        if (!expect_object(v, "/frequency_grid", "an object with a \"kind\"")) return;
        if (!v.contains("kind")) {
            error("/frequency_grid/kind",
                  "missing: one of \"fr9dof\", \"log\", \"linear\", \"list\"");
            return;
        }
        auto kind = string(v["kind"], "/frequency_grid/kind");
        if (!kind) return;
        if (std::find(kinds.begin(), kinds.end(), *kind) == kinds.end()) {
            error("/frequency_grid/kind",
                  fmt::format("'{}' is not a grid kind: use \"fr9dof\", \"log\", \"linear\" or "
                              "\"list\"{}",
                              printable(*kind), did_you_mean(*kind, kinds)));
            return;
        }
        std::vector<std::string> keys;
        if (*kind == "fr9dof") {
            keys = {"fstart_hz", "points_per_decade", "fstop_hz"};
        } else if (*kind == "list") {
            keys = {"f_hz"};
        } else {
            keys = {"from_hz", "to_hz", "points"};
        }
        std::vector<std::string> known = keys;
        known.insert(known.begin(), "kind");
        for (const auto& item : v.items()) {
            if (std::find(known.begin(), known.end(), item.key()) != known.end()) continue;
            static const std::vector<std::string> all = {
                "fstart_hz", "points_per_decade", "fstop_hz", "from_hz", "to_hz", "points", "f_hz"};
            std::string note = did_you_mean(item.key(), known);
            if (std::find(all.begin(), all.end(), item.key()) != all.end())
                note = fmt::format(" (it belongs to another kind of grid, not \"{}\")", *kind);
            error("/frequency_grid/" + escape_pointer_token(item.key()),
                  fmt::format("unknown key '{}'{}", printable(item.key()), note));
        }
        GridSpec spec;
        spec.kind = *kind;
        if (*kind == "list") {
            read_grid_list(v, cfg, spec);
            return;
        }
        double values[3] = {0, 0, 0};
        bool ok = true;
        for (int i = 0; i < 3; ++i) {
            const std::string p = "/frequency_grid/" + keys[i];
            if (!v.contains(keys[i])) {
                error(p, fmt::format("missing: a \"{}\" grid needs {}, {} and {}", *kind, keys[0],
                                     keys[1], keys[2]));
                ok = false;
            } else if (auto x = number(v[keys[i]], p, i == 1 ? "" : "Hz")) {
                values[i] = *x;
            } else {
                ok = false;
            }
        }
        if (!ok) return;
        std::vector<double> f;
        if (*kind == "fr9dof") {
            for (const auto& issue : build_fr9dof_grid(values[0], values[1], values[2], f))
                error("/frequency_grid" + (issue.item.empty() ? "" : "/" + issue.item),
                      issue.message);
            if (f.empty()) return;
            spec.fstart_hz = values[0];
            spec.points_per_decade = static_cast<int>(values[1]);
            spec.fstop_hz = values[2];
        } else {
            const double f0 = values[0], f1 = values[1], n = values[2];
            bool good = true;
            if (!(f0 > 0)) {
                error("/frequency_grid/from_hz",
                      fmt::format("value {} must be > 0", as_written(v["from_hz"], "/frequency_grid/from_hz")));
                good = false;
            }
            if (f0 > 0 && !(f1 > f0)) {
                error("/frequency_grid/to_hz", fmt::format("value {} must be > from_hz ({})",
                                                           as_written(v["to_hz"], "/frequency_grid/to_hz"),
                                                           as_written(v["from_hz"], "/frequency_grid/from_hz")));
                good = false;
            }
            if (!(n >= 2) || n != std::floor(n)) {
                error("/frequency_grid/points",
                      fmt::format("value {} must be a whole number >= 2", as_written(v["points"], "/frequency_grid/points")));
                good = false;
            } else if (n > static_cast<double>(kMaxGridPoints)) {
                error("/frequency_grid/points",
                      fmt::format("value {} is more than the limit of {} frequencies",
                                  v["points"].dump(), kMaxGridPoints));
                good = false;
            }
            if (!good) return;
            try {
                f = *kind == "log" ? log_grid(f0, f1, static_cast<std::size_t>(n))
                                   : linear_grid(f0, f1, static_cast<std::size_t>(n));
            } catch (const Error& e) {
                error("/frequency_grid", detail::lower_first(e.what()));
                return;
            }
            spec.fstart_hz = f0;
            spec.fstop_hz = f1;
            spec.points = static_cast<std::size_t>(n);
        }
        cfg.grid = spec;
        cfg.f_hz = std::move(f);
    }

    void read_grid_list(const ojson& v, Study& cfg, GridSpec& spec) {
        const std::string ptr = "/frequency_grid/f_hz";
        if (!v.contains("f_hz")) {
            error(ptr, "missing: a \"list\" grid needs f_hz, a list of frequencies [Hz]");
            return;
        }
        const ojson& list = v["f_hz"];
        if (!list.is_array()) {
            error(ptr,
                  fmt::format("expected a list of frequencies [Hz], got {}", describe_json(list)));
            return;
        }
        if (list.empty()) {
            error(ptr, "the frequency grid is empty");
            return;
        }
        if (list.size() == 1) {
            error(ptr, "1 frequency: a grid needs at least 2 (the rms values integrate the PSDs "
                       "over the grid)");
            return;
        }
        if (list.size() > kMaxGridPoints) {
            error(ptr, fmt::format("{} frequencies, more than the limit of {}", list.size(),
                                   kMaxGridPoints));
            return;
        }
        std::vector<double> f;
        bool ok = true;
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string p = ptr + "/" + std::to_string(i);
            auto x = number(list[i], p, "Hz");
            if (!x) {
                ok = false;
                continue;
            }
            if (!(*x > 0)) {
                error(p, fmt::format("value {} must be > 0", as_written(list[i], p)));
                ok = false;
            } else if (!f.empty() && !(*x > f.back())) {
                error(p, fmt::format("value {} must be > the previous frequency {}: the list must "
                                     "increase",
                                     as_written(list[i], p), format_number(f.back())));
                ok = false;
            }
            f.push_back(*x);
        }
        if (!ok) return;
        try {
            validate_grid(f);
        } catch (const Error& e) {
            error(ptr, detail::lower_first(e.what()));
            return;
        }
        spec.fstart_hz = f.front();
        spec.fstop_hz = f.back();
        spec.points = f.size();
        cfg.grid = spec;
        cfg.f_hz = std::move(f);
    }

    std::string_view text_;
    std::string name_;
    std::vector<IoError> errors_;
    std::set<std::string> bad_;                   // leaves already reported
    std::map<std::string, std::string> written_;  // leaf pointer -> value as written
    std::map<std::string, std::string> as_written_;  // pointer -> number text, where it differs

    /// A number as the user wrote it (1e-400, not the 0.0 it reads as).
    std::string as_written(const ojson& v, const std::string& ptr) const {
        if (const auto it = as_written_.find(ptr); it != as_written_.end()) return it->second;
        return v.dump();
    }
    const ojson* creep_form_ = nullptr;           // the "creep" form, read after the car
};

// ---------------------------------------------------------------------------- JSON writing

}  // namespace

nlohmann::json json_number(double v) {
    if (v == std::floor(v) && std::abs(v) < 1e15) return static_cast<std::int64_t>(v);
    return v;
}

namespace {

void put_at(nlohmann::json& root, const std::vector<std::string>& segments, nlohmann::json value) {
    nlohmann::json* node = &root;
    for (const auto& seg : segments) {
        if (all_digits(seg)) {
            if (!node->is_array()) *node = nlohmann::json::array();
            const auto i = static_cast<std::size_t>(std::stoull(seg));
            while (node->size() <= i) node->push_back(nlohmann::json::object());
            node = &(*node)[i];
        } else {
            if (!node->is_object()) *node = nlohmann::json::object();
            node = &(*node)[seg];
        }
    }
    *node = std::move(value);
}

// Key orders for dump_config_json.
std::vector<std::string> preferred_order(const std::vector<std::string>& path) {
    if (path.empty()) {
        std::vector<std::string> order = {"$schema",         "unit_system",
                                          "label",           "formulation",
                                          "corrections",     "stability_check",
                                          "band_cutoff_warning", "outputs",
                                          "speeds",          "frequency_grid"};
        for (const auto& n : parameter_tree().names()) order.push_back(n);
        order.push_back("ride");
        order.push_back("sweep");
        return order;
    }
    if (path.size() == 1 && path[0] == "ride")
        return {"body_points", "coherence", "peak_duration_s", "peak_distance"};
    if (path.size() == 3 && path[0] == "ride" && path[1] == "body_points") {
        return {"name", "distance_ahead", "height_above_cg"};
    }
    if (path.size() == 1 && path[0] == "frequency_grid")
        return {"kind",   "fstart_hz", "points_per_decade", "fstop_hz", "from_hz", "to_hz",
                "points", "f_hz"};
    if (path.size() == 1 && path[0] == "speeds") return {"from", "to", "step"};
    if (path.size() == 1 && path[0] == "outputs") {
        std::vector<std::string> order(std::begin(kOutputKeys), std::end(kOutputKeys));
        order.push_back("transfer");
        order.push_back("extended");
        return order;
    }
    if (path.size() == 1 && path[0] == "corrections") {
        std::vector<std::string> order;
        for (const auto& c : correction_table()) order.emplace_back(c.name);
        return order;
    }
    if (path[0] == "sweep") return {};
    const ParamNode* node = &parameter_tree();
    for (const auto& seg : path) {
        node = node->child(seg);
        if (node == nullptr) return {};
    }
    return node->names();
}

void dump_value(std::string& out, const nlohmann::json& v, int indent,
                std::vector<std::string>& path) {
    const std::string pad(static_cast<std::size_t>(indent) + 2, ' ');
    const std::string closing(static_cast<std::size_t>(indent), ' ');
    if (v.is_object()) {
        if (v.empty()) {
            out += "{}";
            return;
        }
        std::vector<std::string> keys;
        for (const auto& k : preferred_order(path))
            if (v.contains(k)) keys.push_back(k);
        for (const auto& item : v.items())
            if (std::find(keys.begin(), keys.end(), item.key()) == keys.end())
                keys.push_back(item.key());
        out += "{\n";
        for (std::size_t i = 0; i < keys.size(); ++i) {
            out += pad + nlohmann::json(keys[i]).dump() + ": ";
            path.push_back(keys[i]);
            dump_value(out, v[keys[i]], indent + 2, path);
            path.pop_back();
            out += i + 1 < keys.size() ? ",\n" : "\n";
        }
        out += closing + "}";
        return;
    }
    if (v.is_array()) {
        if (v.empty()) {
            out += "[]";
            return;
        }
        const bool scalars = std::all_of(
            v.begin(), v.end(), [](const nlohmann::json& e) { return !e.is_structured(); });
        if (scalars) {
            std::vector<std::string> items;
            std::size_t total = 0;
            for (const auto& e : v) {
                items.push_back(e.dump());
                total += items.back().size() + 2;
            }
            if (total + static_cast<std::size_t>(indent) < 90) {
                out += "[";
                for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
                out += "]";
                return;
            }
            out += "[\n" + pad;
            std::size_t column = pad.size();
            for (std::size_t i = 0; i < items.size(); ++i) {
                const std::string piece = items[i] + (i + 1 < items.size() ? "," : "");
                if (column > pad.size() && column + 1 + piece.size() > 96) {
                    out += "\n" + pad;
                    column = pad.size();
                } else if (column > pad.size()) {
                    out += " ";
                    ++column;
                }
                out += piece;
                column += piece.size();
            }
            out += "\n" + closing + "]";
            return;
        }
        out += "[\n";
        for (std::size_t i = 0; i < v.size(); ++i) {
            out += pad;
            path.push_back(std::to_string(i));
            dump_value(out, v[i], indent + 2, path);
            path.pop_back();
            out += i + 1 < v.size() ? ",\n" : "\n";
        }
        out += closing + "]";
        return;
    }
    out += v.dump();
}

}  // namespace

std::string dump_config_json(const nlohmann::json& config) {
    std::string out;
    std::vector<std::string> path;
    dump_value(out, config, 0, path);
    out += "\n";
    return out;
}

}  // namespace detail

// ==========================================================================================
// Public interface (fr9dof/io/config.hpp)

Study parse_config(std::string_view text, const std::string& name) {
    return detail::JsonConfigReader(text, name).read();
}

Study load_study_from_string(std::string_view text, const std::string& name, InputKind kind) {
    return kind == InputKind::json ? parse_config(text, name) : parse_deck(text, name);
}

Study load_study(const std::filesystem::path& file) {
    const std::string text = read_input_file(file);
    Study cfg = load_study_from_string(text, file.string(), input_kind_for(file));
    cfg.source = file;
    return cfg;
}

std::string write_config(const Study& study) {
    return detail::dump_config_json(detail::to_json_config(study));
}

ModelOptions model_options_with_override(const Study& study, const std::string& formulation) {
    if (formulation.empty()) return study.analysis.model;
    ModelOptions o = ModelOptions::for_formulation(formulation == "fr9dof" ? Formulation::fr9dof
                                                                           : Formulation::corrected);
    o.gravity = study.analysis.model.gravity;  // a property of the study, not the formulation
    return o;
}

const ParameterLeaf* find_parameter(std::string_view pointer_or_path) {
    if (pointer_or_path.empty()) return nullptr;
    const std::string_view path =
        pointer_or_path.front() == '/' ? pointer_or_path.substr(1) : pointer_or_path;
    for (const auto& leaf : parameter_leaves())
        if (std::string_view(leaf.pointer).substr(1) == path) return &leaf;
    return nullptr;
}

namespace detail {

nlohmann::json to_json_config(const Study& config) {
    const UnitSystem us = config.unit_system;
    nlohmann::json j = nlohmann::json::object();
    j["unit_system"] = std::string(to_string(us));
    j["label"] = config.label;
    const Formulation f = config.analysis.model.formulation;
    j["formulation"] = detail::formulation_name(f);
    const Corrections defaults = Corrections::for_formulation(f);
    for (const auto& c : detail::correction_table())
        if (config.analysis.model.corrections.*c.member != defaults.*c.member)
            j["corrections"][std::string(c.name)] = config.analysis.model.corrections.*c.member;
    j["stability_check"] = config.analysis.check_stability;
    if (config.analysis.band_cutoff_warning != AnalysisOptions{}.band_cutoff_warning)
        j["band_cutoff_warning"] = config.analysis.band_cutoff_warning;
    for (std::size_t i = 0; i < std::size(detail::kOutputKeys); ++i)
        j["outputs"][detail::kOutputKeys[i]] = config.outputs.*detail::kOutputMembers[i];
    if (config.outputs.transfer) j["outputs"]["transfer"] = *config.outputs.transfer;
    if (config.outputs.tables) j["outputs"]["tables"] = *config.outputs.tables;
    // Only when given: configs without it (every example) convert unchanged.
    if (config.outputs.extended) j["outputs"]["extended"] = *config.outputs.extended;

    // Speeds: a range when they are evenly spaced (3 or more), else a list.
    std::vector<double> speeds;
    for (const double s : config.speeds) speeds.push_back(clean_from_si(s, Dimension::speed, us));
    bool range = speeds.size() >= 3;
    const double step =
        range ? clean_from_si(config.speeds[1] - config.speeds[0], Dimension::speed, us) : 0.0;
    if (range) {
        std::vector<double> expanded;
        const auto issues =
            detail::expand_speed_range(speeds.front(), speeds.back(), step, expanded);
        range = issues.empty() && expanded.size() == speeds.size();
        for (std::size_t i = 0; range && i < speeds.size(); ++i)
            range = std::abs(expanded[i] - speeds[i]) <= 1e-12 * std::abs(speeds[i]);
    }
    if (range) {
        j["speeds"] = {{"from", json_number(speeds.front())},
                       {"to", json_number(speeds.back())},
                       {"step", json_number(step)}};
    } else {
        j["speeds"] = nlohmann::json::array();
        for (const double s : speeds) j["speeds"].push_back(json_number(s));
    }

    const GridSpec& g = config.grid;
    nlohmann::json grid = {{"kind", g.kind}};
    if (g.kind == "fr9dof") {
        grid["fstart_hz"] = json_number(g.fstart_hz);
        grid["points_per_decade"] = g.points_per_decade;
        grid["fstop_hz"] = json_number(g.fstop_hz);
    } else if (g.kind == "list") {
        grid["f_hz"] = nlohmann::json::array();
        for (const double x : config.f_hz) grid["f_hz"].push_back(json_number(x));
    } else {
        grid["from_hz"] = json_number(g.fstart_hz);
        grid["to_hz"] = json_number(g.fstop_hz);
        grid["points"] = g.points;
    }
    j["frequency_grid"] = grid;

    for (const auto& leaf : parameter_leaves())
        detail::put_at(j, leaf.segments,
                       json_number(clean_from_si(leaf.get(config), leaf.dimension, us)));
    // A creep form that gives the study's F11..F33 is written as the form (a sweep may vary
    // its inputs); otherwise the four numbers above.
    if (auto form = creep_form_json(config)) j["creep"] = std::move(*form);

    if (config.ride) {
        const ExtendedOptions& o = *config.ride;
        nlohmann::json r = nlohmann::json::object();
        if (!o.body_points.empty()) {
            r["body_points"] = nlohmann::json::array();
            for (const BodyPoint& b : o.body_points)
                r["body_points"].push_back(
                    {{"name", b.name},
                     {"distance_ahead", json_number(clean_from_si(b.distance_ahead, Dimension::length, us))},
                     {"height_above_cg", json_number(clean_from_si(b.height_above_cg, Dimension::length, us))}});
        }
        r["coherence"] = json_number(o.coherence);
        if (o.peak_distance > 0)
            r["peak_distance"] = json_number(clean_from_si(o.peak_distance, Dimension::length, us));
        else
            r["peak_duration_s"] = json_number(o.peak_duration_s);
        j["ride"] = r;
    }
    if (config.track.alignment)
        j["track"]["alignment_table"] = nlohmann::json::parse(
            track_table_to_json(*config.track.alignment, TrackInput::alignment, us).dump());
    if (config.track.crosslevel)
        j["track"]["crosslevel_table"] = nlohmann::json::parse(
            track_table_to_json(*config.track.crosslevel, TrackInput::crosslevel, us).dump());
    if (config.sweep) j["sweep"] = sweep_to_json(*config.sweep, us);
    return j;
}

}  // namespace detail
}  // namespace fr9dof::io
