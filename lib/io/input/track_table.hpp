// Private to the I/O library: the config's "track/alignment_table" and
// "track/crosslevel_table" objects (docs/config.md "Tabulated spectra").
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "fr9dof/io/error.hpp"
#include "fr9dof/track_table.hpp"
#include "fr9dof/vehicle.hpp"

namespace fr9dof::io::detail {

/// Reads one table object at `pointer` into `out` (SI), reporting every problem through
/// `error(pointer, message)`; a named CSV file is read relative to `config_dir`, its own
/// errors (FILE:LINE:COL) go to `located`.
void read_track_table(const nlohmann::ordered_json& v, const std::string& pointer,
                      TrackInput input, const std::filesystem::path& config_dir,
                      const std::function<void(const std::string&, const std::string&)>& error,
                      const std::function<void(const IoError&)>& located,
                      std::optional<PsdTable>& out);

/// The table object of `table` in `system` (inline points), for writing a config back.
nlohmann::ordered_json track_table_to_json(const PsdTable& table, TrackInput input,
                                           UnitSystem system);

}  // namespace fr9dof::io::detail
