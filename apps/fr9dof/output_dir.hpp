// Output folders and atomic writes of the CLI (atomic_file.cpp). The files themselves are
// rendered by the I/O library (fr9dof/io/results.hpp); this side only puts them on disk.
//
// An output folder is replaced as one unit (docs/reliability.md, "Output folders"): the new
// set is written into a private temporary folder beside the target, ".NAME.fr9dof-tmp-PID-N",
// then swapped in (the old folder renamed aside to ".NAME.fr9dof-old-PID", the new renamed
// in, the old removed). A lock file ".NAME.fr9dof-lock" beside the target (flock) refuses a
// second writer at once; SIGINT/SIGTERM remove the temporaries and exit 130/143; the
// temporaries of a killed run are recognised by name and dead process id and removed (an
// old folder whose swap was interrupted is put back).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"

namespace fr9dof::cli::detail {

using io::OutputFile;

/// True when `name` is a file name the output side writes (report.txt, results.json,
/// rms.csv, <input>_v<tag>.csv, extended_psd_v<tag>.csv, *.svg, ride.json, ride.csv, extended_rms.csv, the sweep's cases.jsonl, summary.csv, sweep.json):
/// such files in OUTDIR are replaced without --force.
bool is_output_file_name(const std::string& name);

/// What a new output set keeps of the folder it replaces.
enum class Keep {
    foreign,  ///< run, sweep: with --force the files fr9dof did not write (never its outputs)
    all,      ///< plot: every file the new set does not replace (results.json, the tables)
};

/// One output folder being replaced: created (and checked, locked) before the computation,
/// filled with write() or through staging(), swapped in by commit(). Destroyed without
/// commit() it removes its temporaries and every folder it created: the target is left as
/// it was, byte for byte.
class OutputFolder {
public:
    /// Checks the target (not a file, not a dangling link, no foreign files unless force,
    /// no input inside it that the new set would replace or drop), creates missing parent
    /// folders, takes the lock and removes stale temporaries of killed runs.
    /// @throws CliError 73 (another writer holds the lock, a foreign file, an input in the way)
    OutputFolder(std::filesystem::path target, std::vector<std::filesystem::path> inputs,
                 bool force, Keep keep);
    ~OutputFolder();
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    /// The private temporary folder, created on first use. @throws CliError 73
    const std::filesystem::path& staging();
    /// Writes each file into the temporary folder. @throws CliError 73/74
    void write(const std::vector<OutputFile>& files);
    /// Refuses a planned file name that would replace an input. @throws CliError 73
    void refuse_replacing_inputs(const std::vector<std::string>& names) const;
    /// Carries over what `keep` keeps, swaps the new folder in, removes the old one and
    /// syncs the parent folder once. @throws CliError 73/74 (the target then unchanged)
    void commit();

    const std::filesystem::path& target() const { return target_; }

    struct State;  ///< the paths and the lock (atomic_file.cpp), shared with the signal thread

private:
    std::shared_ptr<State> state_;
    std::filesystem::path target_;
    std::vector<std::filesystem::path> inputs_;
    bool force_;
    Keep keep_;
};

/// Refuses an output file that is one of the inputs (by file identity, st_dev/st_ino; by
/// normalised name when it does not exist yet). @throws CliError 73
void refuse_output_is_input(const std::filesystem::path& output,
                            const std::vector<std::filesystem::path>& inputs);

}  // namespace fr9dof::cli::detail
