// Atomic output: every file is written to a temporary name in its own folder, flushed and
// synced, then renamed over the final name (rename(2) is atomic within one file system).
// A failure removes the temporaries, so no half-written file is ever left behind.
#include <fcntl.h>
#include <fmt/core.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <system_error>

#include "cli.hpp"
#include "output_dir.hpp"

namespace fr9dof::cli {
namespace fs = std::filesystem;

namespace {

std::string errno_text(int err) { return std::strerror(err); }

/// A temporary name beside `path`: ".<name>.tmp-<pid>-<counter>", unique within the process.
fs::path temporary_name(const fs::path& path, int attempt) {
    static std::atomic<unsigned> counter{0};
    const auto ticks = static_cast<unsigned long long>(
        std::chrono::steady_clock::now().time_since_epoch().count());
    return path.parent_path() / fmt::format(".{}.tmp-{}-{}-{}", path.filename().string(),
                                            static_cast<long>(::getpid()), counter.fetch_add(1),
                                            (ticks + static_cast<unsigned>(attempt)) % 100000);
}

/// Writes content to a new temporary file beside `path`; returns its name.
/// @throws CliError 73 when it cannot be created, 74 on a write error (temporary removed)
fs::path write_temporary(const fs::path& path, const std::string& content) {
    fs::path tmp;
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        tmp = temporary_name(path, attempt);
        // 0666 & ~umask: the same permissions as an ordinary new file (mkstemp would give 0600).
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) {
        throw CliError(cant_create, path.string(),
                       fmt::format("cannot create file: {}", errno_text(errno)));
    }
    const char* data = content.data();
    std::size_t left = content.size();
    int err = 0;
    while (left > 0) {
        const ssize_t n = ::write(fd, data, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            err = errno;
            break;
        }
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    if (err == 0 && ::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) err = errno;
    if (::close(fd) != 0 && err == 0) err = errno;
    if (err != 0) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw CliError(io_error, path.string(), fmt::format("write error: {}", errno_text(err)));
    }
    return tmp;
}

/// Renames tmp over path. @throws CliError 73 (temporary removed)
void commit(const fs::path& tmp, const fs::path& path) {
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw CliError(cant_create, path.string(),
                       fmt::format("cannot create file: {}", ec.message()));
    }
}

bool same_file(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    if (!fs::exists(a, ec) || !fs::exists(b, ec)) {
        // Not existing yet: compare the normalised absolute names.
        const auto na = fs::weakly_canonical(fs::absolute(a, ec), ec);
        const auto nb = fs::weakly_canonical(fs::absolute(b, ec), ec);
        return !ec && na == nb;
    }
    const bool eq = fs::equivalent(a, b, ec);
    return !ec && eq;
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::string& content) {
    const fs::path tmp = write_temporary(path, content);
    commit(tmp, path);
}

namespace detail {

bool ensure_output_dir(const fs::path& outdir) {
    std::error_code ec;
    const auto st = fs::status(outdir, ec);
    if (fs::exists(st)) {
        if (!fs::is_directory(st)) {
            throw CliError(cant_create, outdir.string(),
                           "output folder exists and is not a folder");
        }
        return false;
    }
    fs::create_directories(outdir, ec);
    if (ec) {
        throw CliError(cant_create, outdir.string(),
                       fmt::format("cannot create output folder: {}", ec.message()));
    }
    return true;
}

void write_files_atomically(const fs::path& outdir, const std::vector<OutputFile>& files) {
    std::vector<std::pair<fs::path, fs::path>> staged;  // temporary, final
    staged.reserve(files.size());
    try {
        for (const auto& f : files) {
            const fs::path final_path = outdir / f.name;
            staged.emplace_back(write_temporary(final_path, f.content), final_path);
        }
    } catch (...) {
        std::error_code ec;
        for (const auto& s : staged) fs::remove(s.first, ec);
        throw;
    }
    // Every content is on disk: now rename. A rename can only fail on an odd file system
    // state (a folder of the same name, permissions changed meanwhile); then the
    // remaining temporaries are removed and the files already renamed are complete.
    for (std::size_t i = 0; i < staged.size(); ++i) {
        try {
            commit(staged[i].first, staged[i].second);
        } catch (...) {
            std::error_code ec;
            for (std::size_t k = i + 1; k < staged.size(); ++k) fs::remove(staged[k].first, ec);
            throw;
        }
    }
}

bool is_output_file_name(const std::string& name) {
    auto ends_with = [&](std::string_view suffix) {
        return name.size() >= suffix.size() &&
               name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    auto starts_with = [&](std::string_view prefix) { return name.rfind(prefix, 0) == 0; };
    if (name == "report.txt" || name == "results.json" || name == "rms.csv") return true;
    if (ends_with(".svg")) return true;
    if (ends_with(".csv") && (starts_with("alignment_v") || starts_with("crosslevel_v")))
        return true;
    // Left-over temporaries of an interrupted run (killed between write and rename).
    if (starts_with(".") && name.find(".tmp-") != std::string::npos) return true;
    return false;
}

void refuse_overwriting_input(const fs::path& outdir, const std::vector<std::string>& names,
                              const fs::path& input) {
    if (input.empty()) return;
    if (same_file(outdir, input)) {
        throw CliError(cant_create, outdir.string(),
                       "output folder is the input file; choose another -o");
    }
    for (const auto& n : names) {
        if (same_file(outdir / n, input)) {
            throw CliError(cant_create, (outdir / n).string(),
                           "refusing to overwrite the input file; choose another -o");
        }
    }
}

void precheck_output_dir(const fs::path& outdir, const fs::path& input, bool force) {
    refuse_overwriting_input(outdir, {}, input);
    // The input lies in OUTDIR under a name an output would take (e.g. results.json).
    if (!input.empty() && is_output_file_name(input.filename().string())) {
        refuse_overwriting_input(outdir, {input.filename().string()}, input);
    }
    std::error_code ec;
    const auto st = fs::status(outdir, ec);
    if (!fs::exists(st)) return;
    if (!fs::is_directory(st)) {
        throw CliError(cant_create, outdir.string(), "output folder exists and is not a folder");
    }
    if (force) return;
    for (const auto& entry : fs::directory_iterator(outdir, ec)) {
        const std::string name = entry.path().filename().string();
        if (!is_output_file_name(name)) {
            throw CliError(cant_create, outdir.string(),
                           fmt::format("output folder holds \"{}\", which fr9dof did not write; "
                                       "use --force to write into it anyway",
                                       name));
        }
    }
    if (ec) {
        throw CliError(cant_create, outdir.string(),
                       fmt::format("cannot read output folder: {}", ec.message()));
    }
}

void write_output_set(const fs::path& outdir, const std::vector<OutputFile>& files) {
    const bool created = ensure_output_dir(outdir);
    try {
        write_files_atomically(outdir, files);
    } catch (...) {
        if (created) {
            std::error_code ec;
            fs::remove(outdir, ec);  // only removes it when empty
        }
        throw;
    }
}

}  // namespace detail
}  // namespace fr9dof::cli
