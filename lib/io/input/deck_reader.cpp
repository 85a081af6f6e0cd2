// FR9DOF card decks: the 19 cards of the manual's "Input Formats", read with Fortran
// list-directed rules (parse_deck), and written back (write_deck). Always US customary units.
//
// Reading follows what FR9DOF's READ (1,*) statements did, with two extensions (docs/config.md):
//   - a READ takes values from as many lines as it needs and skips the rest of its last line;
//     values are separated by blanks or a comma; r*c repeats c r times; D/d exponents and a
//     sign-only exponent (1.5+3) are accepted; '/' ends the card; columns 73-80 are ignored;
//   - card 4 (the label) is the whole next line, 80 columns (FORMAT 20A4);
//   - extension: lines with C, c or * in column 1 followed by a blank (or nothing) are comments,
//     and comments of the form "C FR9DOF-AXLE-LAYOUT PER-AXLE|PER-COEFFICIENT" and
//     "C FR9DOF-FORMULATION FR9DOF|CORRECTED" are directives. FR9DOF ignored what follows
//     card 19, so directives placed there keep a deck readable by the original program.
#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "deck_cards.hpp"

namespace fr9dof::io {
namespace detail {
namespace {

// ------------------------------------------------------------------------ Fortran values

struct ParsedValue {
    bool ok = false;
    double value = 0;
    std::size_t repeat = 1;
    bool null = false;  // "r*": r null values
    std::string error;
};

bool is_fortran_real(std::string_view s, std::string& normalized) {
    std::size_t i = 0;
    std::string mantissa;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
        if (s[i] == '-') mantissa += '-';
        ++i;
    }
    std::size_t digits = 0;
    bool point = false;
    std::string body;
    while (i < s.size() &&
           (std::isdigit(static_cast<unsigned char>(s[i])) || (s[i] == '.' && !point))) {
        if (s[i] == '.') {
            point = true;
        } else {
            ++digits;
        }
        body += s[i];
        ++i;
    }
    if (digits == 0) return false;
    if (body.front() == '.') body.insert(body.begin(), '0');
    mantissa += body;
    std::string exponent;
    if (i < s.size()) {
        const char e = s[i];
        if (e == 'e' || e == 'E' || e == 'd' || e == 'D') {
            ++i;
        } else if (e != '+' && e != '-') {
            return false;
        }
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) exponent += s[i++];
        // Leading zeros of the exponent do not count (Fortran reads 1E0000001 as 10).
        std::size_t exp_digits = 0, significant = 0;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
            if (s[i] != '0' || significant > 0) {
                exponent += s[i];
                ++significant;
            }
            ++i;
            ++exp_digits;
        }
        if (exp_digits == 0 || significant > 6) return false;
        if (significant == 0) exponent += '0';
    }
    if (i != s.size()) return false;
    normalized = exponent.empty() ? mantissa : mantissa + "e" + exponent;
    return true;
}

ParsedValue parse_value(std::string_view token) {
    ParsedValue out;
    std::string_view constant = token;
    if (const auto star = token.find('*'); star != std::string_view::npos) {
        const std::string_view count = token.substr(0, star);
        constant = token.substr(star + 1);
        const bool digits = !count.empty() && std::all_of(count.begin(), count.end(), [](char ch) {
            return std::isdigit(static_cast<unsigned char>(ch)) != 0;
        });
        unsigned long long r = 0;
        const bool parsed =
            digits &&
            std::from_chars(count.data(), count.data() + count.size(), r).ec == std::errc();
        if (!parsed || r == 0 || r > 1'000'000'000ULL) {
            out.error = fmt::format("'{}': bad repeat count '{}' (r*c needs a whole number r >= 1)",
                                    printable(token), printable(count));
            return out;
        }
        out.repeat = static_cast<std::size_t>(r);
        if (constant.empty()) {
            out.null = true;
            out.error = fmt::format("'{}' gives {} null value{}: fr9dof needs every value",
                                    printable(token), r, r == 1 ? "" : "s");
            return out;
        }
    }
    std::string normalized;
    if (!is_fortran_real(constant, normalized)) {
        std::string bare(constant);
        if (!bare.empty() && (bare[0] == '+' || bare[0] == '-')) bare.erase(0, 1);
        std::transform(bare.begin(), bare.end(), bare.begin(),
                       [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
        if (bare == "nan" || bare == "inf" || bare == "infinity" || bare.rfind("nan(", 0) == 0)
            out.error = fmt::format("'{}' is not a finite number: values must be finite",
                                    printable(constant));
        else
            out.error = fmt::format("'{}' is not a number", printable(constant));
        return out;
    }
    double value = 0;
    const auto r = std::from_chars(normalized.data(), normalized.data() + normalized.size(), value);
    if (r.ec != std::errc() || r.ptr != normalized.data() + normalized.size() ||
        !std::isfinite(value)) {
        out.error = fmt::format("'{}' is out of the range of a double", printable(constant));
        return out;
    }
    out.ok = true;
    out.value = value;
    return out;
}

// ------------------------------------------------------------------------------ the reader

struct Line {
    std::size_t number = 0;  // 1-based
    std::size_t offset = 0;  // byte offset of its first character in the text
    std::string_view text;   // without the line end
    bool comment = false;
};

struct Token {
    enum Kind { value, null, slash } kind = value;
    std::string_view text;
    std::size_t column = 1;
};

struct ItemValue {
    bool set = false;       // a good number
    bool reported = false;  // an error was reported for it (no further checks)
    double value = 0;
    std::string token;
    std::size_t line = 0, column = 0;
};

std::size_t columns_before(std::string_view s, std::size_t byte) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < byte && i < s.size(); ++i)
        if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) ++n;
    return n;
}

/// Byte index where column `col`+1 starts (the first `col` columns are kept).
std::size_t byte_of_column(std::string_view s, std::size_t col) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) {
            if (n == col) return i;
            ++n;
        }
    }
    return s.size();
}

bool is_blank(char ch) { return ch == ' ' || ch == '\t'; }
/// A separator of list-directed values: a blank, a tab, or a stray carriage return.
bool is_separator(char ch) { return is_blank(ch) || ch == '\r'; }

std::string to_upper(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::toupper(ch)); });
    return s;
}

class DeckReader {
public:
    DeckReader(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {
        // Classic Mac OS line ends (CR only, no LF anywhere): each CR ends a line. The copy
        // has the same bytes otherwise, so lines and columns of messages stay right.
        if (text_.find('\n') == std::string_view::npos &&
            text_.find('\r') != std::string_view::npos) {
            cr_only_text_.assign(text_.begin(), text_.end());
            std::replace(cr_only_text_.begin(), cr_only_text_.end(), '\r', '\n');
            text_ = cr_only_text_;
        }
    }

    Study read() {
        Study cfg;
        cfg.source = name_;
        cfg.source_kind = "deck";
        cfg.unit_system = UnitSystem::US;
        set_all_parameters_nan(cfg);

        check_bytes();
        split_lines();
        read_directives();
        cfg.deck_axle_layout = per_coefficient_ ? "per_coefficient" : "per_axle";
        const Formulation formulation =
            fr9dof_formulation_ ? Formulation::fr9dof : Formulation::corrected;
        cfg.analysis.model = ModelOptions::for_formulation(formulation);

        const std::vector<Card> cards = deck_cards(per_coefficient_);
        std::vector<std::vector<ItemValue>> values(cards.size());
        std::size_t done = 0;
        for (; done < cards.size(); ++done) {
            const Card& card = cards[done];
            const bool ok =
                card.items.empty() ? read_label(card, cfg) : read_card(card, values[done]);
            if (!ok) {
                report_end_of_file(cards, done);
                break;
            }
        }
        if (done == cards.size()) warn_trailing_lines();

        assign(cards, values, cfg);
        if (!errors_.empty()) fail();
        if (auto m = check_evaluation_count(cfg.speeds.size(), cfg.f_hz.size()); !m.empty()) {
            errors_.emplace_back(data_error, name_, m);
            fail();
        }
        add_unit_plausibility_warnings(
            cfg,
            [&](const ParameterLeaf& l) {
                for (std::size_t k = 0; k < cards.size(); ++k)
                    for (std::size_t i = 0; i < cards[k].items.size(); ++i)
                        if (leaf_of(cards[k].items[i]) == &l)
                            return fmt::format("{}:{}:{}", name_, values[k][i].line,
                                               values[k][i].column);
                return name_;
            },
            "decks are in US units (slug, ft, lb, s, rad)");
        std::vector<std::string> deck_warnings;
        for (const auto& [where, message] : warnings_)
            deck_warnings.push_back(where + ": " + message);
        cfg.warnings.insert(cfg.warnings.begin(), deck_warnings.begin(), deck_warnings.end());
        return cfg;
    }

private:
    /// Throws every error, preceded by the warnings so far (they often explain the errors,
    /// e.g. a label card made of numbers).
    [[noreturn]] void fail() {
        std::vector<IoError> all;
        for (const auto& [where, message] : warnings_)
            all.emplace_back(data_error, where, "warning: " + message);
        for (auto& e : errors_) all.push_back(std::move(e));
        throw IoErrors(std::move(all));
    }

    // --- messages
    std::string at(std::size_t line, std::size_t column) const {
        return fmt::format("{}:{}:{}", name_, line, column);
    }
    void error_at(std::size_t line, std::size_t column, std::string message) {
        errors_.emplace_back(data_error, at(line, column), std::move(message));
    }
    void warn_at(std::size_t line, std::size_t column, const std::string& message) {
        warnings_.emplace_back(at(line, column), message);
    }
    TextPosition end_position() const {
        std::size_t end = text_.size();
        while (end > 0 && std::isspace(static_cast<unsigned char>(text_[end - 1]))) --end;
        return position_of(text_, end);
    }

    // --- bytes and lines
    void check_bytes() {
        if (const auto bad = find_invalid_utf8(text_); bad != std::string_view::npos) {
            const auto p = position_of(text_, bad);
            error_at(
                p.line, p.column,
                fmt::format("invalid UTF-8 byte 0x{:02x}: a deck must be text (ASCII or UTF-8)",
                            static_cast<unsigned char>(text_[bad])));
            fail();
        }
        for (std::size_t i = 0; i < text_.size(); ++i) {
            const auto ch = static_cast<unsigned char>(text_[i]);
            if ((ch < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') || ch == 0x7F) {
                const auto p = position_of(text_, i);
                error_at(p.line, p.column,
                         fmt::format("control character 0x{:02x}: a deck must be text", ch));
                fail();
            }
        }
    }

    void split_lines() {
        std::size_t start = text_.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
        std::size_t number = 1;
        while (start <= text_.size()) {
            std::size_t end = text_.find('\n', start);
            const bool last = end == std::string_view::npos;
            if (last) end = text_.size();
            std::string_view line = text_.substr(start, end - start);
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            if (!(last && line.empty() && start == text_.size() && number > 1)) {
                Line l;
                l.number = number;
                l.offset = start;
                l.text = line;
                l.comment = !line.empty() && (line[0] == 'C' || line[0] == 'c' || line[0] == '*') &&
                            (line.size() == 1 || is_blank(line[1]));
                lines_.push_back(l);
            }
            if (last) break;
            start = end + 1;
            ++number;
        }
    }

    // --- directives
    void read_directives() {
        static const std::vector<std::string> kKnown = {"FR9DOF-AXLE-LAYOUT", "FR9DOF-FORMULATION"};
        std::map<std::string, std::pair<std::string, std::size_t>> seen;  // keyword -> value, line
        for (const auto& line : lines_) {
            if (!line.comment) continue;
            std::size_t i = 1;
            while (i < line.text.size() && is_blank(line.text[i])) ++i;
            const std::size_t keyword_column = columns_before(line.text, i) + 1;
            std::vector<std::string> words;
            std::string word;
            for (std::size_t k = i; k <= line.text.size(); ++k) {
                if (k == line.text.size() || is_blank(line.text[k])) {
                    if (!word.empty()) words.push_back(word);
                    word.clear();
                } else {
                    word += line.text[k];
                }
            }
            if (words.empty() || to_upper(words[0]).rfind("FR9DOF-", 0) != 0) continue;
            const std::string keyword = to_upper(words[0]);
            if (std::find(kKnown.begin(), kKnown.end(), keyword) == kKnown.end()) {
                error_at(line.number, keyword_column,
                         fmt::format("unknown directive '{}'{}: the directives are "
                                     "FR9DOF-AXLE-LAYOUT and FR9DOF-FORMULATION",
                                     printable(words[0]), did_you_mean(keyword, kKnown)));
                continue;
            }
            std::string value = words.size() > 1 ? to_upper(words[1]) : "";
            std::replace(value.begin(), value.end(), '_', '-');
            const std::vector<std::string> allowed =
                keyword == "FR9DOF-AXLE-LAYOUT"
                    ? std::vector<std::string>{"PER-AXLE", "PER-COEFFICIENT"}
                    : std::vector<std::string>{"FR9DOF", "CORRECTED"};
            if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
                error_at(line.number, keyword_column,
                         fmt::format("directive {} needs {} or {}, got '{}'{}", keyword, allowed[0],
                                     allowed[1], printable(words.size() > 1 ? words[1] : ""),
                                     value.empty() ? "" : did_you_mean(value, allowed)));
                continue;
            }
            if (auto it = seen.find(keyword); it != seen.end()) {
                if (it->second.first != value)
                    error_at(line.number, keyword_column,
                             fmt::format("directive {} {} conflicts with {} {} on line {}", keyword,
                                         value, keyword, it->second.first, it->second.second));
                continue;
            }
            seen[keyword] = {value, line.number};
            if (keyword == "FR9DOF-AXLE-LAYOUT") per_coefficient_ = value == "PER-COEFFICIENT";
            if (keyword == "FR9DOF-FORMULATION")  // FR9DOF | CORRECTED, checked above
                fr9dof_formulation_ = parse_formulation(value) == Formulation::fr9dof;
        }
    }

    // --- cards
    const Line* next_record() {
        while (next_line_ < lines_.size() && lines_[next_line_].comment) ++next_line_;
        if (next_line_ >= lines_.size()) return nullptr;
        return &lines_[next_line_++];
    }

    std::vector<Token> tokenize(const Line& line, bool warn = true) {
        std::string_view s = line.text.substr(0, byte_of_column(line.text, kListColumns));
        // Text in columns 73-80 is a sequence number: ignored. Warn when it looks like data.
        if (warn && s.size() < line.text.size()) {
            const std::string_view rest = line.text.substr(s.size());
            const bool split_token =
                !s.empty() && !is_separator(s.back()) && !is_separator(rest.front());
            if (rest.find_first_not_of(" \t") != std::string_view::npos &&
                (split_token || columns_before(line.text, line.text.size()) > 80))
                warn_at(line.number, kListColumns + 1,
                        fmt::format("text after column 72 ignored ('{}'): columns 73-80 hold "
                                    "sequence numbers",
                                    printable(rest)));
        }
        std::vector<Token> tokens;
        std::size_t i = 0;
        while (i < s.size()) {
            const char ch = s[i];
            if (is_separator(ch)) {
                ++i;
            } else if (ch == ',') {
                tokens.push_back({Token::null, s.substr(i, 1), columns_before(line.text, i) + 1});
                ++i;
            } else if (ch == '/') {
                tokens.push_back({Token::slash, s.substr(i, 1), columns_before(line.text, i) + 1});
                break;
            } else {
                std::size_t j = i;
                while (j < s.size() && !is_separator(s[j]) && s[j] != ',' && s[j] != '/') ++j;
                tokens.push_back(
                    {Token::value, s.substr(i, j - i), columns_before(line.text, i) + 1});
                i = j;
            }
        }
        return tokens;
    }

    /// One READ (1,*) of a list-directed card. Returns false at the end of the file.
    bool read_card(const Card& card, std::vector<ItemValue>& values) {
        const std::size_t n = card.items.size();
        values.assign(n, ItemValue{});
        std::size_t filled = 0;
        bool after_separator = true;  // the start of a READ counts as after a comma
        std::size_t first_line = 0;
        bool bad_line = false;
        while (filled < n) {
            const Line* line = next_record();
            if (line == nullptr) {
                filled_at_eof_ = filled;
                return false;
            }
            const auto tokens = tokenize(*line);
            const bool has_values = std::any_of(tokens.begin(), tokens.end(), [](const Token& t) {
                return t.kind != Token::slash;
            });
            if (first_line == 0 && has_values)
                first_line = line->number;
            else if (has_values && continued_.empty())
                continued_ = fmt::format(
                    "{} starts on line {} and takes values from line {}: a card "
                    "with too few values takes those of the next card",
                    card_title(card), first_line, line->number);
            std::size_t k = 0;
            for (; k < tokens.size() && filled < n; ++k) {
                const Token& tok = tokens[k];
                if (tok.kind == Token::slash) {
                    error_at(
                        line->number, tok.column,
                        fmt::format("{}: '/' ends the card before {}: fr9dof needs every value",
                                    card_title(card), card.items[filled].symbol));
                    for (; filled < n; ++filled) values[filled].reported = true;
                    return true;
                }
                if (tok.kind == Token::null) {
                    if (after_separator) {
                        error_at(line->number, tok.column,
                                 fmt::format("{}: null value (nothing before this comma) for {}: "
                                             "fr9dof needs every value",
                                             card_title(card), card.items[filled].symbol));
                        values[filled].reported = true;
                        values[filled].line = line->number;
                        values[filled].column = tok.column;
                        ++filled;
                    }
                    after_separator = true;
                    continue;
                }
                after_separator = false;
                const ParsedValue pv = parse_value(tok.text);
                const std::size_t take = std::min(pv.repeat, n - filled);
                if (!pv.ok) {
                    bad_line = true;
                    std::string message = fmt::format("{}: {} ({})", card_title(card), pv.error,
                                                      item_description(card.items[filled]));
                    if (card.number == 5 && label_blank_line_ != 0 && !pv.null) {
                        // The blank line was taken as the label and the label as card 5: the
                        // rest would only repeat the shift.
                        message += fmt::format(
                            "; the label card, line {}, is blank: FR9DOF takes "
                            "the line after card 3 as the label",
                            label_blank_line_);
                        error_at(line->number, tok.column, message);
                        fail();
                    }
                    error_at(line->number, tok.column, message);
                }
                for (std::size_t r = 0; r < take; ++r, ++filled) {
                    ItemValue& iv = values[filled];
                    iv.line = line->number;
                    iv.column = tok.column;
                    iv.token = std::string(tok.text);
                    iv.set = pv.ok;
                    iv.reported = !pv.ok;
                    iv.value = pv.value;
                }
                if (pv.ok && pv.repeat > take)
                    warn_at(line->number, tok.column,
                            fmt::format("{}: '{}' repeats {} times, {} more than the card holds; "
                                        "the rest is ignored",
                                        card_title(card), printable(tok.text), pv.repeat,
                                        pv.repeat - take));
            }
            if (bad_line && filled < n) {
                // After a bad value the card ends with its line: taking the next card's values
                // would only add errors that are not there.
                for (; filled < n; ++filled) values[filled].reported = true;
                return true;
            }
            // FR9DOF skips the rest of the line; warn when that holds numbers.
            for (; k < tokens.size(); ++k) {
                if (tokens[k].kind == Token::slash) break;
                if (tokens[k].kind == Token::value && parse_value(tokens[k].text).ok) {
                    warn_at(line->number, tokens[k].column,
                            fmt::format("{}: extra value '{}' ignored: the card holds {} value{} "
                                        "and FR9DOF skips the rest of the line",
                                        card_title(card), printable(tokens[k].text), n,
                                        n == 1 ? "" : "s"));
                    break;
                }
            }
        }
        return true;
    }

    bool read_label(const Card&, Study& cfg) {
        const Line* line = next_record();
        if (line == nullptr) {
            filled_at_eof_ = 0;
            return false;
        }
        std::string_view s = line->text;
        const std::size_t cut = byte_of_column(s, kMaxLabelLength);
        if (cut < s.size() && s.substr(cut).find_first_not_of(" \t") != std::string_view::npos)
            warn_at(
                line->number, kMaxLabelLength + 1,
                "card 4 (LABEL): text after column 80 ignored: the label card holds 80 columns");
        s = s.substr(0, cut);
        const auto first = s.find_first_not_of(" \t");
        const auto last = s.find_last_not_of(" \t");
        cfg.label =
            first == std::string_view::npos ? "" : std::string(s.substr(first, last - first + 1));
        // A label is one line of text: a tab becomes a blank, other control characters (a
        // stray carriage return) are errors, as in a JSON label.
        for (std::size_t i = 0; i < cfg.label.size(); ++i) {
            const auto ch = static_cast<unsigned char>(cfg.label[i]);
            if (ch == '\t') {
                cfg.label[i] = ' ';
            } else if (ch < 0x20 || ch == 0x7F) {
                error_at(
                    line->number, columns_before(line->text, first + i) + 1,
                    fmt::format("card 4 (LABEL): control character 0x{:02x} in the label", ch));
                cfg.label.clear();
                break;
            }
        }
        if (cfg.label.empty()) label_blank_line_ = line->number;
        // A label made of numbers suggests that the label card is missing.
        std::size_t numbers = 0, words = 0;
        for (const auto& tok : tokenize(*line, false)) {
            if (tok.kind != Token::value) continue;
            ++words;
            if (parse_value(tok.text).ok) ++numbers;
        }
        if (words >= 2 && numbers == words)
            warn_at(line->number, 1,
                    fmt::format("card 4 (LABEL): the label '{}' is only numbers: is the label card "
                                "missing?",
                                printable(cfg.label)));
        return true;
    }

    void report_end_of_file(const std::vector<Card>& cards, std::size_t index) {
        hit_end_of_file_ = true;
        const TextPosition p = end_position();
        const Card& card = cards[index];
        std::string message;
        const std::size_t filled = filled_at_eof_;
        if (filled > 0) {
            std::string missing;
            for (std::size_t i = filled; i < card.items.size(); ++i)
                missing += (i > filled ? ", " : "") + card.items[i].symbol;
            message = fmt::format("end of file in {}: {} of {} values read, missing {}",
                                  card_title(card), filled, card.items.size(), missing);
            if (index + 2 < cards.size())
                message += fmt::format("; cards {} to 19 are missing too", cards[index + 1].number);
            else if (index + 1 < cards.size())
                message += "; card 19 is missing too";
        } else if (index + 1 < cards.size()) {
            message = fmt::format(
                "end of file: cards {} to 19 are missing (the first one is {}): an "
                "FR9DOF deck has 19 cards",
                card.number, card_title(card));
        } else {
            message = fmt::format("end of file: {} is missing: an FR9DOF deck has 19 cards",
                                  card_title(card));
        }
        if (index == 0 && std::all_of(lines_.begin(), lines_.end(), [](const Line& l) {
                return l.comment || l.text.find_first_not_of(" \t") == std::string_view::npos;
            }))
            message = "the file is empty: an FR9DOF deck has 19 cards (docs/config.md)";
        error_at(p.line, p.column, message);
        if (!continued_.empty()) errors_.emplace_back(data_error, name_, "note: " + continued_);
    }

    void warn_trailing_lines() {
        while (next_line_ < lines_.size()) {
            const Line& line = lines_[next_line_++];
            if (line.comment || line.text.find_first_not_of(" \t") == std::string_view::npos)
                continue;
            warn_at(line.number, 1,
                    "text after card 19 ignored: a deck holds one car (FR9DOF stopped reading "
                    "after card 19)");
            break;
        }
    }

    // --- values into the Study, with every rule
    void assign(const std::vector<Card>& cards, const std::vector<std::vector<ItemValue>>& values,
                Study& cfg) {
        std::map<Slot, const ItemValue*> controls;
        std::map<Slot, const DeckItem*> control_items;
        std::map<const ParameterLeaf*, std::pair<const Card*, std::size_t>> where;
        for (std::size_t k = 0; k < cards.size(); ++k) {
            for (std::size_t i = 0; i < cards[k].items.size(); ++i) {
                const DeckItem& item = cards[k].items[i];
                const ItemValue& iv = values[k].size() > i ? values[k][i] : ItemValue{};
                if (item.slot != Slot::vehicle && item.slot != Slot::track) {
                    controls[item.slot] = values[k].size() > i ? &values[k][i] : nullptr;
                    control_items[item.slot] = &item;
                    continue;
                }
                const ParameterLeaf* leaf = leaf_of(item);
                if (leaf == nullptr) continue;
                where[leaf] = {&cards[k], i};
                if (iv.set) leaf->set(cfg, to_si(iv.value, leaf->dimension, UnitSystem::US));
            }
        }
        auto control = [&](Slot s) -> const ItemValue* {
            auto it = controls.find(s);
            return it == controls.end() || it->second == nullptr || !it->second->set ? nullptr
                                                                                     : it->second;
        };
        const bool complete = errors_.empty();
        // After an early end of file the values that were read may belong to other cards (a
        // READ takes the values it lacks from the next line): their rules would only mislead.
        const bool check_rules = !hit_end_of_file_;

        // Speeds (card 1).
        const ItemValue* ivo = control(Slot::speed_from);
        const ItemValue* ivf = control(Slot::speed_to);
        const ItemValue* idv = control(Slot::speed_step);
        if (ivo && ivf && idv) {
            std::vector<double> speeds;
            for (const auto& issue :
                 expand_speed_range(ivo->value, ivf->value, idv->value, speeds)) {
                const ItemValue* iv = issue.item == "from" ? ivo : issue.item == "to" ? ivf : idv;
                const char* sym = issue.item == "from" ? "IVO" : issue.item == "to" ? "IVF" : "IDV";
                error_at(iv->line, iv->column,
                         fmt::format("{}: {} {}", card_title(cards[0]), sym, issue.message));
            }
            if (!speeds.empty())
                for (const ItemValue* iv : {ivo, ivf})
                    if (auto m = check_speed_range(to_si(iv->value, Dimension::speed, UnitSystem::US),
                                                   UnitSystem::US);
                        !m.empty()) {
                        error_at(iv->line, iv->column,
                                 fmt::format("{}: {} {}", card_title(cards[0]),
                                             iv == ivo ? "IVO" : "IVF", m));
                        speeds.clear();
                    }
            for (const double s : speeds)
                cfg.speeds.push_back(to_si(s, Dimension::speed, UnitSystem::US));
        }

        // Grid (card 2).
        const ItemValue* fstart = control(Slot::fstart);
        const ItemValue* fstep = control(Slot::fstep);
        const ItemValue* fstop = control(Slot::fstop);
        if (fstart && fstep && fstop) {
            std::vector<double> f;
            for (const auto& issue :
                 build_fr9dof_grid(fstart->value, fstep->value, fstop->value, f)) {
                const ItemValue* iv = issue.item == "fstart_hz"  ? fstart
                                      : issue.item == "fstop_hz" ? fstop
                                                                 : fstep;
                const char* sym = issue.item == "fstart_hz"  ? "FSTART"
                                  : issue.item == "fstop_hz" ? "FSTOP"
                                                             : "FSTEP";
                error_at(iv->line, iv->column,
                         fmt::format("{}: {} {}", card_title(cards[1]), sym, issue.message));
            }
            if (!f.empty()) {
                cfg.grid.kind = "fr9dof";
                cfg.grid.fstart_hz = fstart->value;
                cfg.grid.points_per_decade = static_cast<int>(fstep->value);
                cfg.grid.fstop_hz = fstop->value;
                cfg.grid.points = 0;
                if (f.size() > kFr9dofGridLimit)
                    warn_at(
                        fstep->line, fstep->column,
                        fmt::format("card 2 (FSTART, FSTEP, FSTOP): the grid has {} frequencies; "
                                    "FR9DOF stopped beyond {}",
                                    f.size(), kFr9dofGridLimit));
                cfg.f_hz = std::move(f);
            }
        }

        // Library rules, located at the value's token.
        if (!check_rules) return;
        auto located = [&](const ParameterProblem& p,
                           const ParameterLeaf& leaf) -> std::optional<IoError> {
            auto it = where.find(&leaf);
            if (it == where.end()) {
                if (complete) return unlocated_problem(p, name_);
                return std::nullopt;
            }
            const Card& card = *it->second.first;
            const std::size_t i = it->second.second;
            const auto& card_values = values[static_cast<std::size_t>(card.number - 1)];
            if (i >= card_values.size() || !card_values[i].set)
                return std::nullopt;  // reported or never read
            const ItemValue& iv = card_values[i];
            std::string shown = iv.token;
            if (const auto star = shown.find('*'); star != std::string::npos)
                shown = shown.substr(star + 1);
            if (to_si(iv.value, leaf.dimension, UnitSystem::US) != p.value)
                shown = problem_value(p, leaf, UnitSystem::US);
            return IoError(data_error, at(iv.line, iv.column),
                           fmt::format("{}: {} {}", card_title(card), card.items[i].symbol,
                                       problem_message(shown, p.rule)));
        };
        for (auto& e : located_parameter_errors(cfg, name_, complete, located))
            errors_.push_back(std::move(e));
    }

    std::string cr_only_text_;  // the text with CR line ends made LF (see the constructor)
    std::string_view text_;
    std::string name_;
    std::vector<Line> lines_;
    std::size_t next_line_ = 0;
    std::vector<IoError> errors_;
    std::vector<std::pair<std::string, std::string>> warnings_;  // where, message
    bool per_coefficient_ = false;
    bool fr9dof_formulation_ = false;
    std::size_t filled_at_eof_ = 0;
    bool hit_end_of_file_ = false;
    std::size_t label_blank_line_ = 0;
    std::string continued_;
};

}  // namespace

}  // namespace detail

Study parse_deck(std::string_view text, const std::string& name) {
    return detail::DeckReader(text, name).read();
}

}  // namespace fr9dof::io
