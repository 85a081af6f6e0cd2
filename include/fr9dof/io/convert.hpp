/// @file io/convert.hpp
/// @brief `fr9dof convert` as one library call (docs/cli.md "convert"): a study written as
/// a JSON config or an FR9DOF deck and read back to check it holds the very same study.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fr9dof/export.hpp"
#include "fr9dof/io/config.hpp"
#include "fr9dof/io/study.hpp"

namespace fr9dof::io {

/// @brief A study converted: the text to write and what the format could not hold.
struct ConvertedStudy {
    std::string text;                   ///< the config (write_config) or deck (write_deck)
    std::vector<std::string> warnings;  ///< a deck's deck_dropped_parts(), else none
};

/// @brief Writes `study` as `kind` and checks that it reads back (check_reads_back():
/// bit-identical values unless an SI study is written in US units, where a decimal may not
/// reach every double). A JSON config is written in `unit_system` (none: the study's); a
/// deck is always in US units.
/// @param[in] input the input's name, where the refusal of a deck is located
/// @param[in] output the output's name in messages ("<stdout>" for standard output)
/// @throws IoError 65 at `input` when a deck is asked of a study with tabulated track
/// spectra (a deck has no place for them); write_deck()'s and check_reads_back()'s errors
FR9DOF_IO_API ConvertedStudy convert_study(Study study, InputKind kind,
                                           std::optional<UnitSystem> unit_system,
                                           const std::string& input, const std::string& output);

}  // namespace fr9dof::io
