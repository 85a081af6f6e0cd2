// Text and file utilities of the input wing: reading an input file within its limits, text
// positions (line and column of a byte), UTF-8 checks, did-you-mean suggestions, printable
// tokens and JSON pointer segments. Leaves: they call nothing else of the I/O library.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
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

#include "input.hpp"

namespace fr9dof::io {
using namespace detail;  // this file implements both

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

// ==========================================================================================
// Files and text


namespace detail {

std::string lower_first(std::string s) {
    if (!s.empty()) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
    return s;
}

bool is_continuation_byte(unsigned char c) { return (c & 0xC0) == 0x80; }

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

std::string read_results_file(const fs::path& file) {
    struct stat st {};
    if (::stat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        static_cast<unsigned long long>(st.st_size) > kMaxResultsBytes) {
        const double mib = double(st.st_size) / (1024.0 * 1024.0);
        throw IoError(data_error, file.string(),
                      fmt::format("results file of {:.0f} MiB: reading it takes about 21 times "
                                  "its size ({:.1f} GiB), more than the 4 GiB a command may "
                                  "use; plot reads results.json up to {} MiB (plot a run of "
                                  "fewer speeds or frequencies)",
                                  mib, 21 * mib / 1024, kMaxResultsBytes >> 20));
    }
    return read_input_file(file, kMaxResultsBytes);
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
        const std::size_t d = lc == lowered ? 0 : detail::edit_distance(lowered, lc) + 1;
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

namespace detail {

bool is_json_number(std::string_view s) {
    std::size_t i = 0;
    auto digits = [&] {
        const std::size_t from = i;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])) != 0) ++i;
        return i - from;
    };
    if (i < s.size() && s[i] == '-') ++i;
    const std::size_t int_from = i;
    const std::size_t int_digits = digits();
    if (int_digits == 0 || (int_digits > 1 && s[int_from] == '0')) return false;
    if (i < s.size() && s[i] == '.') {
        ++i;
        if (digits() == 0) return false;
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (digits() == 0) return false;
    }
    return i == s.size();
}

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

std::string join(const std::vector<std::string>& parts, std::size_t count, char sep) {
    std::string out;
    for (std::size_t i = 0; i < count && i < parts.size(); ++i) {
        if (i) out += sep;
        out += parts[i];
    }
    return out;
}

std::string shown_pointer_token(std::string_view token) {
    if (token.size() <= 64) return escape_pointer_token(token);
    return escape_pointer_token(printable(token.substr(0, 40)).substr(0, 40)) + "...";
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

}  // namespace detail
}  // namespace fr9dof::io
