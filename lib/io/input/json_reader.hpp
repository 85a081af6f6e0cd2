// Private to the input wing: the one located JSON reader (json_reader.cpp).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "input.hpp"

namespace fr9dof::io::detail {

/// A JSON document as the input wing reads it.
struct JsonDocument {
    nlohmann::ordered_json root;  ///< the values, keys in their written order
    /// JSON pointer -> the number's text as written, where it differs from the shortest text
    /// of its double (1e-400, 1e308): messages quote a value as the user wrote it.
    std::map<std::string, std::string> written;
};

/// How read_json_document words what makes a text no JSON document.
enum class JsonSyntaxWords {
    /// Configs, sweeps, creep forms and track tables: in the user's words (a comment, NaN, an
    /// unquoted name, a truncated file), an empty file and invalid UTF-8 named as such.
    explained,
    /// results.json for `fr9dof plot`: the parser's own words at its FILE:LINE:COL, as
    /// `plot` has always said them (the file is the tool's output, not a user's text).
    parser,
};

/// Reads the text of the JSON file `name` (nlohmann's SAX parser under a DOM builder that
/// keeps key order, bounds nesting and sizes by kMaxJson*, keeps the first value of a
/// duplicate key). Every problem is appended to `errors`: each duplicate key (FILE: /pointer),
/// invalid UTF-8, an empty file or a syntax error (FILE:LINE:COL, in the user's words: a
/// comment, NaN, an unquoted name, a truncated file; worded as `words` says), a limit
/// (FILE: /pointer).
/// @return the document, or nullopt when the text is no JSON document (its errors say why)
std::optional<JsonDocument> read_json_document(
    std::string_view text, const std::string& name, std::vector<IoError>& errors,
    JsonSyntaxWords words = JsonSyntaxWords::explained);

/// How a value is described in messages: "null", "true", "the string \"x\"", "an array",
/// "an object", "the number 5".
std::string describe_json(const nlohmann::ordered_json& v);

}  // namespace fr9dof::io::detail
