// The load dispatch of the input wing: a .json file to the config reader, anything else to
// the deck reader (fr9dof/io/config.hpp).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

#include "input.hpp"

namespace fr9dof::io {

InputKind input_kind_for(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".json" ? InputKind::json : InputKind::deck;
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

}  // namespace fr9dof::io
