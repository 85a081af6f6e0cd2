// The one located JSON reader of the input wing: nlohmann's SAX parser under a DOM builder
// that keeps key order, finds every duplicate key, bounds nesting and sizes and keeps each
// number's text as written; syntax errors located FILE:LINE:COL with what went wrong in the
// user's words (a comment, NaN, an unquoted name, a truncated file).
#include "json_reader.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace fr9dof::io::detail {

namespace {

using ojson = nlohmann::ordered_json;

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

bool is_word_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '+' || c == '-' || c == '.' ||
           c == '_';
}

/// The reader of one document's text: its errors go to `errors`.
class DocumentReader {
public:
    DocumentReader(std::string_view text, const std::string& name, std::vector<IoError>& errors,
                   JsonSyntaxWords words)
        : text_(text), name_(name), errors_(errors), words_(words) {}

    std::optional<JsonDocument> read() {
        if (!check_encoding()) return std::nullopt;
        if (words_ == JsonSyntaxWords::explained && !check_text()) return std::nullopt;

        ojson root;
        DomBuilder builder(root);
        ojson::sax_parse(text_.begin(), text_.end(), &builder);
        for (const auto& d : builder.duplicates())
            error(d, "duplicate key: the key appears more than once in its object");
        if (builder.failed()) {
            if (words_ == JsonSyntaxWords::explained || !builder.failure().syntax)
                report_parse_failure(builder.failure());
            else
                report_parser_words(builder.failure());
            return std::nullopt;
        }
        JsonDocument doc;
        doc.root = std::move(root);
        doc.written = builder.written();
        return doc;
    }

private:
    /// UTF-16 or UTF-32 text and NUL bytes, which nlohmann's parser takes for the end of the
    /// input (a config followed by NUL and garbage would pass, UTF-16 would read as a
    /// truncated file): refused at the byte, with what the file looks like.
    bool check_encoding() {
        const auto u = [&](std::size_t i) {
            return i < text_.size() ? static_cast<unsigned char>(text_[i]) : 0x100u;
        };
        const char* bom = nullptr;
        if (u(0) == 0xFF && u(1) == 0xFE) bom = "UTF-16LE";
        if (u(0) == 0xFE && u(1) == 0xFF) bom = "UTF-16BE";
        const std::size_t nul = text_.find('\0');
        if (bom == nullptr && nul == std::string_view::npos) return true;
        const bool wide = bom != nullptr || (text_.size() >= 2 && (u(0) == 0 || u(1) == 0));
        const char* kind = bom != nullptr ? bom : u(1) == 0 ? "UTF-16LE" : "UTF-16BE";
        if (wide)
            located_error(bom != nullptr ? 0 : nul,
                          fmt::format("the file is {} text ({}): a file fr9dof reads must be "
                                      "UTF-8; convert it (iconv -f {} -t UTF-8)",
                                      kind, bom != nullptr ? "its byte order mark" : "a NUL byte "
                                                                                     "in every "
                                                                                     "character",
                                      kind));
        else
            located_error(nul, "NUL byte (0x00): a JSON file must be UTF-8 text without NUL "
                               "bytes (is something appended to it, or is it binary?)");
        return false;
    }

    /// Invalid UTF-8 and an empty file, named before the parser words them its way.
    bool check_text() {
        if (const auto bad = find_invalid_utf8(text_); bad != std::string_view::npos) {
            located_error(bad,
                          fmt::format("invalid UTF-8 byte 0x{:02x}: a config must be UTF-8 text",
                                      static_cast<unsigned char>(text_[bad])));
            return false;
        }
        if (text_.find_first_not_of(" \t\r\n") == std::string_view::npos ||
            text_ == "\xEF\xBB\xBF") {
            errors_.emplace_back(data_error, name_, "the file is empty: expected a JSON object");
            return false;
        }
        return true;
    }

    /// A syntax error in the parser's words, at the character it failed on.
    void report_parser_words(const DomBuilder::Failure& f) {
        // nlohmann: "[json.exception.parse_error.101] parse error at line 1, column 1: syntax
        // error while parsing value - ..."; keep what follows the location.
        std::string what = f.message;
        const auto at = what.find(": ", what.find("parse error"));
        if (at != std::string::npos) what = what.substr(at + 2);
        located_error(f.position == 0 ? 0 : f.position - 1, what);
    }

    void error(const std::string& pointer, const std::string& message) {
        errors_.push_back(pointer_error(name_, pointer, message));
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

    std::string_view text_;
    const std::string& name_;
    std::vector<IoError>& errors_;
    JsonSyntaxWords words_;
};

}  // namespace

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

std::optional<JsonDocument> read_json_document(std::string_view text, const std::string& name,
                                               std::vector<IoError>& errors,
                                               JsonSyntaxWords words) {
    return DocumentReader(text, name, errors, words).read();
}

}  // namespace fr9dof::io::detail
