// JsonOut: a JSON text written straight into one string, the writer of results.json and
// ride.json (no DOM: a 100-speed results.json is 12 MB). Internal to the I/O library.
#pragma once

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "number_text.hpp"

namespace fr9dof::io::detail {

/// A JSON text written straight into one string (no DOM, no repeated concatenation):
/// objects one member per line, indented by 2; arrays of numbers on one line.
/// Non-finite numbers are written as null and counted per array ("where").
class JsonOut {
public:
    explicit JsonOut(std::string& out) : out_(out) {}

    void begin_object(bool one_line = false) { open('{', one_line); }
    void end_object() { close('}'); }
    void begin_array(bool one_line = false) { open('[', one_line); }
    void end_array() { close(']'); }
    void key(std::string_view k) {
        separator();
        string_literal(k);
        out_ += ": ";
        after_key_ = true;
    }
    void value(std::string_view v) {
        separator();
        string_literal(v);
    }
    void value(const char* v) { value(std::string_view(v)); }
    void value(bool v) {
        separator();
        out_ += v ? "true" : "false";
    }
    void null() {
        separator();
        out_ += "null";
    }
    void integer(long long v) {
        separator();
        fmt::format_to(std::back_inserter(out_), "{}", v);
    }
    /// A number (shortest text that round-trips), null when not finite.
    void number(double v, std::string_view where) {
        separator();
        if (!raw_number(v)) note(where, 1);
    }
    /// An array of numbers on one line; f maps each element to the value written.
    template <class Range, class F>
    void numbers(const Range& values, std::string_view where, F f) {
        separator();
        out_ += '[';
        int bad = 0;
        bool first = true;
        for (const auto& x : values) {
            if (!first) out_ += ", ";
            first = false;
            if (!raw_number(f(x))) ++bad;
        }
        out_ += ']';
        if (bad > 0) note(where, bad);
    }
    template <class Range>
    void numbers(const Range& values, std::string_view where) {
        numbers(values, where, [](double x) { return x; });
    }
    /// Non-finite findings since the last take(): (where, count).
    std::vector<std::pair<std::string, int>> take() { return std::exchange(found_, {}); }

private:
    struct Level {
        bool one_line;
        bool empty;
    };
    void open(char c, bool one_line = false) {
        separator();
        out_ += c;
        stack_.push_back({one_line || (!stack_.empty() && stack_.back().one_line), true});
    }
    void close(char c) {
        const Level l = stack_.back();
        stack_.pop_back();
        if (!l.empty && !l.one_line) newline();
        out_ += c;
    }
    void newline() {
        out_ += '\n';
        out_.append(2 * stack_.size(), ' ');
    }
    void separator() {
        if (after_key_) {
            after_key_ = false;
            return;
        }
        if (stack_.empty()) return;
        Level& l = stack_.back();
        if (!l.empty) out_ += l.one_line ? ", " : ",";
        if (!l.one_line) newline();
        l.empty = false;
    }
    bool raw_number(double v) {
        if (!std::isfinite(v)) {
            out_ += "null";
            return false;
        }
        append_shortest(out_, v);  // shortest round trip, no "-0"
        return true;
    }
    void string_literal(std::string_view t) {
        out_ += '"';
        for (const char ch : t) {
            const auto u = static_cast<unsigned char>(ch);
            if (ch == '"' || ch == '\\') {
                out_ += '\\';
                out_ += ch;
            } else if (ch == '\n') {
                out_ += "\\n";
            } else if (ch == '\r') {
                out_ += "\\r";
            } else if (ch == '\t') {
                out_ += "\\t";
            } else if (u < 0x20) {
                fmt::format_to(std::back_inserter(out_), "\\u{:04x}", u);
            } else {
                out_ += ch;
            }
        }
        out_ += '"';
    }
    void note(std::string_view where, int n) { found_.emplace_back(std::string(where), n); }

    std::string& out_;
    std::vector<Level> stack_;
    bool after_key_ = false;
    std::vector<std::pair<std::string, int>> found_;
};

}  // namespace fr9dof::io::detail
