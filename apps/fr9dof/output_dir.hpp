// Output folders and atomic writes of the CLI (atomic_file.cpp). The files themselves are
// rendered by the I/O library (fr9dof/io/results.hpp); this side only puts them on disk.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cli.hpp"

namespace fr9dof::cli::detail {

using io::OutputFile;

/// Creates the folder (and parents). @throws CliError 73 when impossible or not a folder
/// @return true when it did not exist before
bool ensure_output_dir(const std::filesystem::path& outdir);

/// Writes every file into outdir atomically as a set: all contents go to temporary files
/// in outdir first; if any of them fails, every temporary is removed and nothing is
/// renamed. Then each is renamed into place. @throws CliError 73/74
void write_files_atomically(const std::filesystem::path& outdir,
                            const std::vector<OutputFile>& files);

/// True when `name` is a file name the output side writes (report.txt, results.json,
/// rms.csv, <input>_v<tag>.csv, *.svg): such files in OUTDIR are overwritten without --force.
bool is_output_file_name(const std::string& name);

/// Refuses an output set that would overwrite `input` (the config or deck read).
/// @throws CliError 73
void refuse_overwriting_input(const std::filesystem::path& outdir,
                              const std::vector<std::string>& names,
                              const std::filesystem::path& input);

/// Checks OUTDIR before a run: not a file, not the input, and (unless force) holding no
/// file other than earlier fr9dof outputs. @throws CliError 73
void precheck_output_dir(const std::filesystem::path& outdir, const std::filesystem::path& input,
                         bool force);

/// Writes a set of files into outdir (created if needed) as one atomic set; a folder this
/// call created is removed again when the write fails. @throws CliError 73/74
void write_output_set(const std::filesystem::path& outdir, const std::vector<OutputFile>& files);

}  // namespace fr9dof::cli::detail
