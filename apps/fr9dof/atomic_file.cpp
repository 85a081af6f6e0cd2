// Output on disk: single files are written to a temporary name beside them and renamed over
// the final name; output folders are written into a private temporary folder beside the
// target and swapped in as one unit (output_dir.hpp, docs/reliability.md).
//
// Durability: by default nothing is fsync'ed (even one fsync of the folder was a third of
// the sample run's wall time on a busy disk): a process that is killed never leaves a
// half-written result under a final name, but after a power loss within the kernel's
// writeback delay (about 30 s) the newest files may be missing or incomplete. With --sync
// every file is fsync'ed before its rename, the staging folder before the swap and the
// parent after it (docs/cli.md, "Output folders and durability").
#include <fcntl.h>
#include <fmt/core.h>
#include <pthread.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <system_error>
#include <thread>

#include "cli.hpp"
#include "output_dir.hpp"

namespace fr9dof::cli {
namespace fs = std::filesystem;

namespace {

std::string errno_text(int err) { return std::strerror(err); }

/// Writes all of content to fd. @return 0 or the errno of the failure
int write_all(int fd, const std::string& content) {
    const char* data = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, data, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    return 0;
}

/// Creates `path` (which must not exist) holding content. @throws CliError 73/74
void write_new_file(const fs::path& path, const std::string& content, const std::string& shown) {
    // 0666 & ~umask: the same permissions as an ordinary new file (mkstemp would give 0600).
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0)
        throw CliError(cant_create, shown, fmt::format("cannot create file: {}", errno_text(errno)));
    int err = write_all(fd, content);
    if (err == 0 && sync_outputs() && ::fsync(fd) != 0) err = errno;
    if (::close(fd) != 0 && err == 0) err = errno;
    if (err != 0) {
        std::error_code ec;
        fs::remove(path, ec);
        throw CliError(io_error, shown, fmt::format("write error: {}", errno_text(err)));
    }
}

/// With --sync, fsync of a folder, so that the renames in it are on disk (errors ignored:
/// some file systems do not sync folders); without it nothing.
void sync_folder(const fs::path& dir) {
    if (!sync_outputs()) return;
    const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    (void)::fsync(fd);
    ::close(fd);
}

struct Identity {
    dev_t dev = 0;
    ino_t ino = 0;
};

bool identity_of(const fs::path& p, Identity& id) {
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) return false;
    id.dev = st.st_dev;
    id.ino = st.st_ino;
    return true;
}

/// The input among `inputs` that `p` is (same st_dev/st_ino), or nullptr.
const fs::path* input_identical_to(const fs::path& p, const std::vector<fs::path>& inputs) {
    Identity a;
    if (!identity_of(p, a)) return nullptr;
    for (const auto& in : inputs) {
        Identity b;
        if (!in.empty() && identity_of(in, b) && a.dev == b.dev && a.ino == b.ino) return &in;
    }
    return nullptr;
}

bool process_alive(long pid) {
    if (pid <= 0) return false;
    if (pid == static_cast<long>(::getpid())) return false;  // an earlier run with our pid
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

/// The pid in "<prefix><pid>[-...]", or -1.
long pid_after(const std::string& name, const std::string& prefix) {
    if (name.rfind(prefix, 0) != 0) return -1;
    std::size_t i = prefix.size();
    long pid = 0;
    std::size_t digits = 0;
    while (i < name.size() && name[i] >= '0' && name[i] <= '9' && digits < 10) {
        pid = pid * 10 + (name[i] - '0');
        ++i;
        ++digits;
    }
    if (digits == 0 || (i < name.size() && name[i] != '-')) return -1;
    return pid;
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::string& content) {
    static std::atomic<unsigned> counter{0};
    const fs::path tmp =
        path.parent_path() / fmt::format(".{}.tmp-{}-{}", path.filename().string(),
                                         static_cast<long>(::getpid()), counter.fetch_add(1));
    write_new_file(tmp, content, path.string());
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw CliError(cant_create, path.string(),
                       fmt::format("cannot create file: {}", ec.message()));
    }
    sync_folder(path.parent_path());
}

namespace detail {

// ---------------------------------------------------------------------------------------
// Output folders

struct OutputFolder::State {
    fs::path target;   // absolute, normalised
    std::string shown; // as the user wrote it
    fs::path parent;   // its folder
    std::string name;  // its file name
    fs::path lock_path;
    int lock_fd = -1;
    fs::path staging;
    bool staging_made = false;
    std::vector<fs::path> created;  // parent folders this run created, outermost first
    bool in_place = false;  // the target is, or holds, the current folder: not renamed
    bool done = false;
};

namespace {

// The folders being written, for the signal thread (guarded by g_mutex; a commit holds it
// for the whole swap, so a signal never lands between the two renames).
std::mutex g_mutex;
std::vector<std::shared_ptr<OutputFolder::State>> g_active;
/// The signal taken by the signal thread (0: none), set before it waits for g_mutex, so a
/// swap that holds the mutex sees it and undoes itself (commit()).
std::atomic<int> g_signal{0};
/// The folders swapped in before a signal arrived (the signal thread says so).
std::vector<std::string> g_completed;

/// Test hook (docs/reliability.md): FR9DOF_TEST_SWAP_PAUSE_MS=N pauses a swap for N ms
/// between moving the earlier folder aside and moving the new one in, so that a test can
/// signal the process in the middle of the swap. Unset (or 0) in normal use.
int swap_pause_ms() {
    const char* v = std::getenv("FR9DOF_TEST_SWAP_PAUSE_MS");
    if (v == nullptr) return 0;
    const int ms = std::atoi(v);
    return ms > 0 && ms <= 60000 ? ms : 0;
}

/// Removes the temporaries, the lock and the folders this run created. Needs g_mutex.
void discard(OutputFolder::State& s) {
    if (s.done) return;
    std::error_code ec;
    if (s.staging_made) fs::remove_all(s.staging, ec);
    if (s.lock_fd >= 0) {
        ::unlink(s.lock_path.c_str());  // while holding the lock (see take_lock)
        ::close(s.lock_fd);
        s.lock_fd = -1;
    }
    for (auto it = s.created.rbegin(); it != s.created.rend(); ++it) fs::remove(*it, ec);
    s.done = true;
}

void unregister(const std::shared_ptr<OutputFolder::State>& s) {
    for (auto it = g_active.begin(); it != g_active.end(); ++it)
        if (*it == s) {
            g_active.erase(it);
            return;
        }
}

/// SIGINT and SIGTERM are blocked in every thread and taken by one thread that removes the
/// temporaries of every folder being written and exits 128 + signal (130, 143). Started by
/// the first OutputFolder, before any worker thread exists (they inherit the mask).
void install_signal_thread() {
    static std::once_flag once;
    std::call_once(once, [] {
        sigset_t set;
        sigemptyset(&set);
        sigaddset(&set, SIGINT);
        sigaddset(&set, SIGTERM);
        if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) return;
        std::thread([set] {
            int sig = 0;
            while (sigwait(&set, &sig) != 0) {
            }
            g_signal.store(sig);
            std::lock_guard<std::mutex> lock(g_mutex);
            for (const auto& shown : g_completed)
                fmt::print(stderr,
                           "fr9dof: {}: interrupted ({}) after this output folder was complete: "
                           "it holds the new outputs\n",
                           shown, sig == SIGINT ? "SIGINT" : "SIGTERM");
            for (auto& s : g_active) {
                discard(*s);
                fmt::print(stderr,
                           "fr9dof: {}: interrupted ({}): the temporary files are removed, the "
                           "output folder is left as it was\n",
                           s->shown, sig == SIGINT ? "SIGINT" : "SIGTERM");
            }
            if (g_active.empty() && g_completed.empty())
                fmt::print(stderr, "fr9dof: interrupted ({})\n", sig == SIGINT ? "SIGINT" : "SIGTERM");
            std::fflush(stderr);
            ::_exit(128 + sig);
        }).detach();
    });
}

/// Creates the missing folders above `dir` and dir itself; records what it created.
void create_folders(const fs::path& dir, std::vector<fs::path>& created, const std::string& shown) {
    std::vector<fs::path> missing;
    fs::path p = dir;
    for (;;) {
        struct stat st {};
        if (::stat(p.c_str(), &st) == 0) {
            if (!S_ISDIR(st.st_mode))
                throw CliError(cant_create, shown,
                               fmt::format("cannot create output folder: {} is not a folder",
                                           p.string()));
            break;
        }
        if (errno != ENOENT)
            throw CliError(cant_create, shown,
                           fmt::format("cannot create output folder: {}: {}", p.string(),
                                       errno_text(errno)));
        struct stat lst {};
        if (::lstat(p.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode))
            throw CliError(cant_create, shown,
                           fmt::format("cannot create output folder: {} is a symbolic link to "
                                       "nothing",
                                       p.string()));
        missing.push_back(p);
        if (!p.has_parent_path() || p.parent_path() == p) break;
        p = p.parent_path();
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST)
            throw CliError(cant_create, shown,
                           fmt::format("cannot create output folder: {}: {}", it->string(),
                                       errno_text(errno)));
        created.push_back(*it);
    }
}

/// flock on the lock file beside the target; refused at once when another process holds it.
void take_lock(OutputFolder::State& s, const std::string& shown) {
    for (int attempt = 0; attempt < 20; ++attempt) {
        const int fd = ::open(s.lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (fd < 0)
            throw CliError(cant_create, shown,
                           fmt::format("cannot create the lock file {}: {}", s.lock_path.string(),
                                       errno_text(errno)));
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            const int err = errno;
            char buf[32] = {};
            const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
            ::close(fd);
            if (err == EWOULDBLOCK) {
                std::string holder = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
                while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' '))
                    holder.pop_back();
                throw CliError(
                    cant_create, shown,
                    fmt::format("another fr9dof{} is writing this output folder (lock {}); "
                                "wait for it to finish or choose another -o",
                                holder.empty() ? "" : " (process " + holder + ")",
                                s.lock_path.string()));
            }
            throw CliError(cant_create, shown,
                           fmt::format("cannot lock {}: {}", s.lock_path.string(),
                                       errno_text(err)));
        }
        // The holder removes the lock file before it unlocks: make sure ours is still the
        // file under that name, or a third process could lock a new one meanwhile.
        struct stat a {}, b {};
        if (::fstat(fd, &a) == 0 && ::stat(s.lock_path.c_str(), &b) == 0 && a.st_dev == b.st_dev &&
            a.st_ino == b.st_ino) {
            const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
            if (::ftruncate(fd, 0) == 0) (void)::pwrite(fd, pid.data(), pid.size(), 0);
            s.lock_fd = fd;
            return;
        }
        ::close(fd);
    }
    throw CliError(cant_create, shown, fmt::format("cannot lock {}", s.lock_path.string()));
}

/// Removes the temporaries of killed runs for this target; an old folder whose swap was
/// interrupted between the two renames is put back when the target is missing.
void remove_stale(const OutputFolder::State& s) {
    const std::string tmp_prefix = "." + s.name + ".fr9dof-tmp-";
    const std::string old_prefix = "." + s.name + ".fr9dof-old-";
    std::error_code ec;
    std::vector<fs::path> stale_tmp, stale_old;
    for (const auto& e : fs::directory_iterator(s.parent, ec)) {
        const std::string n = e.path().filename().string();
        if (const long pid = pid_after(n, tmp_prefix); pid >= 0 && !process_alive(pid))
            stale_tmp.push_back(e.path());
        else if (const long opid = pid_after(n, old_prefix); opid >= 0 && !process_alive(opid))
            stale_old.push_back(e.path());
    }
    for (const auto& p : stale_tmp) fs::remove_all(p, ec);
    for (const auto& p : stale_old) {
        std::error_code e2;
        if (!fs::exists(fs::symlink_status(s.target, e2))) {
            fs::rename(p, s.target, e2);
            if (!e2) {
                fmt::print(stderr,
                           "fr9dof: warning: {}: put back the earlier output folder that an "
                           "interrupted run had moved aside ({})\n",
                           s.target.string(), p.filename().string());
                continue;
            }
        }
        fs::remove_all(p, e2);
    }
}

/// Carries `from` (an entry of the old folder) into the new folder: a hard link for a file
/// (no copy of the bytes), a copy for a folder, the link itself for a symbolic link.
void carry_over(const fs::path& from, const fs::path& to) {
    std::error_code ec;
    const auto st = fs::symlink_status(from, ec);
    if (fs::is_symlink(st)) {
        fs::copy_symlink(from, to, ec);
    } else if (fs::is_regular_file(st)) {
        if (::link(from.c_str(), to.c_str()) != 0) {
            ec.clear();
            fs::copy_file(from, to, ec);
        }
    } else if (fs::is_directory(st)) {
        fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::copy_symlinks, ec);
    } else {
        ec = std::make_error_code(std::errc::not_supported);
    }
    if (ec)
        throw CliError(cant_create, from.string(),
                       fmt::format("cannot keep it in the new output folder: {}", ec.message()));
}

bool is_fr9dof_temporary(const std::string& name) {
    // Left-overs of earlier versions (".NAME.tmp-PID-...", "NAME.tmp") and of this one.
    if (name.size() > 1 && name[0] == '.' &&
        (name.find(".tmp-") != std::string::npos || name.find(".fr9dof-") != std::string::npos))
        return true;
    return name == "cases.jsonl.tmp" || name == "summary.csv.tmp";
}

}  // namespace

bool is_output_file_name(const std::string& name) {
    auto ends_with = [&](std::string_view suffix) {
        return name.size() >= suffix.size() &&
               name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    auto starts_with = [&](std::string_view prefix) { return name.rfind(prefix, 0) == 0; };
    if (name == "report.txt" || name == "results.json" || name == "rms.csv") return true;
    if (name == "cases.jsonl" || name == "summary.csv" || name == "sweep.json") return true;
    if (name == "ride.json" || name == "ride.csv" || name == "extended_rms.csv") return true;
    if (ends_with(".svg")) return true;
    if (name == "track_psd.csv" || name == "fit.txt") return true;  // track-psd
    if (name == "time_history.csv" || name == "simulate_rms.csv") return true;  // simulate
    if (ends_with(".csv") && (starts_with("alignment_v") || starts_with("crosslevel_v") ||
                              starts_with("extended_psd_v")))
        return true;
    return is_fr9dof_temporary(name);
}

void refuse_output_is_input(const fs::path& output, const std::vector<fs::path>& inputs) {
    if (const fs::path* in = input_identical_to(output, inputs))
        throw CliError(cant_create, output.string(),
                       fmt::format("is the input {}; refusing to overwrite an input, choose "
                                   "another output name",
                                   in->string()));
}

OutputFolder::OutputFolder(fs::path target, std::vector<fs::path> inputs, bool force, Keep keep)
    : state_(std::make_shared<State>()),
      target_(std::move(target)),
      inputs_(std::move(inputs)),
      force_(force),
      keep_(keep) {
    const std::string shown = target_.string();
    State& s = *state_;
    std::error_code ec;
    fs::path abs = fs::absolute(target_, ec).lexically_normal();
    if (abs.filename().empty()) abs = abs.parent_path();
    // A symbolic link to a folder: the folder is the target (the link stays).
    const auto lst = fs::symlink_status(abs, ec);
    if (fs::is_symlink(lst)) {
        const auto st = fs::status(abs, ec);
        if (!fs::exists(st))
            throw CliError(cant_create, shown,
                           "output folder is a symbolic link to nothing; remove it or choose "
                           "another -o");
        if (!fs::is_directory(st))
            throw CliError(cant_create, shown, "output folder exists and is not a folder");
        abs = fs::canonical(abs, ec);
    } else if (fs::exists(lst) && !fs::is_directory(lst)) {
        throw CliError(cant_create, shown, "output folder exists and is not a folder");
    }
    s.target = abs;
    s.shown = shown;
    s.parent = abs.parent_path();
    {
        // A target that is (or holds) the current folder is not renamed away under the
        // user's shell: its files are renamed into it one by one instead (commit()).
        std::error_code e1;
        const fs::path cwd = fs::canonical(fs::current_path(e1), e1);
        const fs::path t = fs::weakly_canonical(abs, e1);
        const fs::path rel = cwd.lexically_relative(t);
        s.in_place = !e1 && !rel.empty() && *rel.begin() != "..";
    }
    s.name = abs.filename().string();
    s.lock_path = s.parent / ("." + s.name + ".fr9dof-lock");

    install_signal_thread();
    std::lock_guard<std::mutex> guard(g_mutex);
    try {
        create_folders(s.parent, s.created, shown);
        take_lock(s, shown);
        remove_stale(s);
        const auto st = fs::status(s.target, ec);
        if (fs::exists(st)) {
            if (!fs::is_directory(st))
                throw CliError(cant_create, shown, "output folder exists and is not a folder");
            for (const auto& e : fs::directory_iterator(s.target, ec)) {
                const std::string n = e.path().filename().string();
                const bool ours = is_output_file_name(n);
                if (!ours && !force)
                    throw CliError(cant_create, shown,
                                   fmt::format("output folder holds \"{}\", which fr9dof did not "
                                               "write; use --force to write into it anyway (it "
                                               "is kept)",
                                               n));
                if (ours && keep == Keep::foreign)
                    if (const fs::path* in = input_identical_to(e.path(), inputs_))
                        throw CliError(cant_create, (target_ / n).string(),
                                       fmt::format("is the input {}: the new outputs would "
                                                   "replace it; choose another -o",
                                                   in->string()));
            }
            if (ec)
                throw CliError(cant_create, shown,
                               fmt::format("cannot read output folder: {}", ec.message()));
            if (::access(s.target.c_str(), W_OK | X_OK) != 0)
                throw CliError(cant_create, shown,
                               fmt::format("cannot write output folder: {}", errno_text(errno)));
        }
        if (::access(s.parent.c_str(), W_OK | X_OK) != 0)
            throw CliError(cant_create, shown,
                           fmt::format("cannot write into {}: {}", s.parent.string(),
                                       errno_text(errno)));
    } catch (...) {
        discard(s);
        throw;
    }
    g_active.push_back(state_);
}

OutputFolder::~OutputFolder() {
    std::lock_guard<std::mutex> guard(g_mutex);
    discard(*state_);
    unregister(state_);
}

const fs::path& OutputFolder::staging() {
    State& s = *state_;
    if (!s.staging_made) {
        static std::atomic<unsigned> counter{0};
        std::lock_guard<std::mutex> guard(g_mutex);
        for (int attempt = 0; attempt < 100 && !s.staging_made; ++attempt) {
            s.staging = s.parent / fmt::format(".{}.fr9dof-tmp-{}-{}", s.name,
                                               static_cast<long>(::getpid()),
                                               counter.fetch_add(1));
            if (::mkdir(s.staging.c_str(), 0777) == 0) {
                s.staging_made = true;
            } else if (errno != EEXIST) {
                throw CliError(cant_create, target_.string(),
                               fmt::format("cannot create the temporary folder {}: {}",
                                           s.staging.string(), errno_text(errno)));
            }
        }
        if (!s.staging_made)
            throw CliError(cant_create, target_.string(), "cannot create a temporary folder");
    }
    return s.staging;
}

void OutputFolder::refuse_replacing_inputs(const std::vector<std::string>& names) const {
    for (const auto& n : names)
        if (const fs::path* in = input_identical_to(state_->target / n, inputs_))
            throw CliError(cant_create, (target_ / n).string(),
                           fmt::format("is the input {}: the new outputs would replace it; "
                                       "choose another -o",
                                       in->string()));
}

void OutputFolder::write(const std::vector<OutputFile>& files) {
    const fs::path& dir = staging();
    std::vector<std::string> names;
    for (const auto& f : files) names.push_back(f.name);
    refuse_replacing_inputs(names);
    for (const auto& f : files) write_new_file(dir / f.name, f.content, (target_ / f.name).string());
}

void OutputFolder::commit() {
    State& s = *state_;
    const fs::path& dir = staging();
    sync_folder(dir);  // --sync: the new files' names on disk before the swap
    std::unique_lock<std::mutex> guard(g_mutex);
    const std::string shown = target_.string();
    // Undone because of a signal: let the signal thread clean up and exit 130/143; this
    // thread never returns to print results.
    auto hand_over_to_signal_thread = [&guard] {
        guard.unlock();
        for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
    };
    std::error_code ec;
    const bool had_target = fs::is_directory(s.target, ec);
    if (had_target && s.in_place) {
        // Each file renamed over its final name (each rename atomic, the set not: only a
        // SIGKILL or a crash in this loop can leave a mix); then the earlier outputs that
        // the new set does not hold are removed (run, sweep).
        std::vector<std::string> fresh;
        for (const auto& e : fs::directory_iterator(dir, ec)) fresh.push_back(e.path().filename().string());
        for (const auto& n : fresh)
            if (::rename((dir / n).c_str(), (s.target / n).c_str()) != 0)
                throw CliError(cant_create, (target_ / n).string(),
                               fmt::format("cannot create file: {}", errno_text(errno)));
        if (keep_ == Keep::foreign) {
            std::vector<fs::path> stale;
            for (const auto& e : fs::directory_iterator(s.target, ec)) {
                const std::string n = e.path().filename().string();
                if (is_output_file_name(n) && !is_fr9dof_temporary(n) &&
                    std::find(fresh.begin(), fresh.end(), n) == fresh.end())
                    stale.push_back(e.path());
            }
            for (const auto& p : stale) fs::remove_all(p, ec);
        }
        fs::remove_all(dir, ec);
        s.staging_made = false;
        sync_folder(s.target);
    } else if (had_target) {
        // What the new set keeps of the old folder, by hard link or copy (the old folder
        // stays complete until the swap).
        for (const auto& e : fs::directory_iterator(s.target, ec)) {
            const std::string n = e.path().filename().string();
            if (fs::exists(fs::symlink_status(dir / n))) continue;  // replaced
            const bool ours = is_output_file_name(n);
            if (is_fr9dof_temporary(n)) continue;
            if (keep_ == Keep::foreign && ours) continue;  // an earlier output: dropped
            carry_over(e.path(), dir / n);
        }
        if (ec)
            throw CliError(cant_create, shown,
                           fmt::format("cannot read output folder: {}", ec.message()));
        const fs::path old =
            s.parent / fmt::format(".{}.fr9dof-old-{}", s.name, static_cast<long>(::getpid()));
        fs::remove_all(old, ec);
        if (::rename(s.target.c_str(), old.c_str()) != 0)
            throw CliError(cant_create, shown,
                           fmt::format("cannot move the earlier output folder aside: {}",
                                       errno_text(errno)));
        if (const int ms = swap_pause_ms(); ms > 0)
            std::this_thread::sleep_for(std::chrono::milliseconds(ms));
        if (::rename(dir.c_str(), s.target.c_str()) != 0) {
            const int err = errno;
            (void)::rename(old.c_str(), s.target.c_str());
            throw CliError(cant_create, shown,
                           fmt::format("cannot move the new output folder in: {}", errno_text(err)));
        }
        if (g_signal.load() != 0) {
            // A signal arrived during the swap (the signal thread waits for g_mutex): undo
            // it, so that 130/143 always means "the earlier folder as it was". The signal
            // thread then removes the staging folder and the lock.
            if (::rename(s.target.c_str(), dir.c_str()) == 0 &&
                ::rename(old.c_str(), s.target.c_str()) == 0)
                hand_over_to_signal_thread();
            // Cannot undo (should not happen): keep the new, complete set.
        }
        s.staging_made = false;
        fs::remove_all(old, ec);
        if (ec)
            fmt::print(stderr, "fr9dof: warning: cannot remove the earlier output folder {}: {}\n",
                       old.string(), ec.message());
    } else {
        if (::rename(dir.c_str(), s.target.c_str()) != 0)
            throw CliError(cant_create, shown,
                           fmt::format("cannot move the new output folder in: {}",
                                       errno_text(errno)));
        if (g_signal.load() != 0 && ::rename(s.target.c_str(), dir.c_str()) == 0)
            hand_over_to_signal_thread();  // as before the command: no folder
        s.staging_made = false;
    }
    sync_folder(s.parent);
    s.created.clear();  // they hold the result now
    discard(s);         // the lock
    unregister(state_);
    g_completed.push_back(shown);
}

}  // namespace detail
}  // namespace fr9dof::cli
