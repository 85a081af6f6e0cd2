// `fr9dof sweep CONFIG [--threads N] [--shard K/N] [-o OUTDIR]`: a parameter study over
// speeds x named parameters (docs/batch.md). Reads the config's "sweep" object, runs
// fr9dof::run_sweep and streams one JSON line per case (cases.jsonl) and one CSV row per
// case (summary.csv); sweep.json describes the columns and their units. With a "ride"
// object in the config, each case's ride indices too. The I/O library
// reads the sweep and renders every line; this file streams them into files.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "cli.hpp"
#include "fr9dof/io/track.hpp"
#include "fr9dof/sweep.hpp"

namespace fr9dof::cli {
namespace {

namespace fs = std::filesystem;

struct SweepArgs {
    fs::path config;
    unsigned threads = 0;
    std::string shard = "1/1";
    std::string outdir;
    bool force = false;
};

/// K/N -> (K-1, N); 1 <= K <= N.
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
    const auto slash = text.find('/');
    auto bad = [&]() -> std::pair<std::size_t, std::size_t> {
        throw CliError(ExitCode::usage, "",
                       fmt::format("--shard {}: expected K/N with 1 <= K <= N", text));
    };
    if (slash == std::string::npos) return bad();
    std::size_t k = 0, n = 0;
    try {
        std::size_t used_k = 0, used_n = 0;
        const std::string ks = text.substr(0, slash), ns = text.substr(slash + 1);
        if (ks.empty() || ns.empty() || ks[0] == '-' || ns[0] == '-') return bad();
        k = std::stoul(ks, &used_k);
        n = std::stoul(ns, &used_n);
        if (used_k != ks.size() || used_n != ns.size()) return bad();
    } catch (const std::exception&) {
        return bad();
    }
    if (k < 1 || n < 1 || k > n) return bad();
    return {k - 1, n};
}

void run_sweep_command(const SweepArgs& args) {
    const auto [shard_index, shard_count] = parse_shard(args.shard);
    // The I/O library reads the sweep and checks every variant as it loads the config.
    const io::Study config = io::load_study(args.config);
    print_input_warnings(config);
    if (!config.sweep)
        throw CliError(data_error, config.source.string() + ": /sweep",
                       "no \"sweep\" object in the config (see docs/batch.md)");
    const SweepDefinition& def = config.sweep->definition;

    // docs/cli.md's one rule: out/<input stem>[-<command>] under the current folder.
    const fs::path outdir = args.outdir.empty()
                                ? fs::path("out") / (config.source.stem().string() + "-sweep")
                                : fs::path(args.outdir);
    // Checked and locked before the computation; the sweep follows run's folder rules.
    io::OutputFolder folder = output_folder(outdir, {args.config, config.source}, args.force);
    folder.refuse_replacing_inputs({"cases.jsonl", "summary.csv", "sweep.json"});

    SweepOptions options;
    options.analysis = config.analysis;
    // Threads: at most the CPUs this process may use (its affinity mask; 0 means all of them).
    const unsigned cpus = usable_cpus();
    options.threads = args.threads == 0 ? cpus : args.threads;
    if (args.threads > cpus) {
        if (!quiet())
            fmt::print(stderr,
                       "fr9dof: warning: --threads {}: capped at the {} CPU{} this process may use\n",
                       args.threads, cpus, cpus == 1 ? "" : "s");
        options.threads = cpus;
    }
    options.shard_index = shard_index;
    options.shard_count = shard_count;
    // The config's "ride" object: every case's ride indices at its body points (cases.jsonl
    // "ride", summary.csv's last columns, sweep.json "ride"); none without it.
    options.ride = config.ride;

    // Streamed into the folder's temporary files: they get their names when it is swapped
    // in, so a failed or interrupted sweep leaves neither its rows nor a temporary.
    io::OutputStream cases = folder.stream("cases.jsonl");
    io::OutputStream summary_csv = folder.stream("summary.csv");
    summary_csv << io::sweep_csv_header(config, def);

    const auto t0 = std::chrono::steady_clock::now();
    // Progress on a terminal: cases done of this shard's, at most 5 updates a second.
    ProgressLine progress;
    const std::size_t to_run = io::shard_case_count(def, shard_index, shard_count);
    std::size_t done = 0;
    const SweepSummary summary =
        run_sweep(config.vehicle, config.track, config.f_hz, def, options,
                  [&](const SweepCaseResult& r) {
                      if (progress.shown()) {
                          ++done;
                          progress.update(fmt::format("sweep: case {}/{}", done, to_run),
                                          done == to_run);
                      }
                      cases << io::sweep_case_line(config, def, r);
                      summary_csv << io::sweep_csv_row(config, def, r);
                  });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    progress.clear();

    cases.close();
    summary_csv.close();
    folder.write({{"sweep.json", io::sweep_description_json(config, def, summary, shard_index,
                                                            shard_count)}});
    folder.commit();

    fmt::print("{}", io::sweep_summary_line(config, summary, shard_index, shard_count, seconds,
                                            outdir.string()));
}

}  // namespace

void register_sweep_command(CLI::App& app) {
    auto args = std::make_shared<SweepArgs>();
    auto* sub = app.add_subcommand(
        "sweep",
        "Run a parameter study: speeds x named parameters (the config's \"sweep\" object), on all "
        "cores; writes cases.jsonl, summary.csv and sweep.json");
    sub->add_option("CONFIG", args->config, "JSON config with a \"sweep\" object (docs/batch.md)")
        ->required();
    sub->add_option("--threads", args->threads,
                    "worker threads (default 0: the CPUs this process may use, its affinity; "
                    "more are capped at that)");
    sub->add_option("--shard", args->shard,
                    "K/N: run only the cases with index % N == K-1 (batch jobs; default 1/1)");
    add_output_option(*sub, "-o,--output,--outdir", args->outdir,
                      "output folder, as for run (default out/<config stem>-sweep; --outdir is "
                      "the older name)");
    sub->add_flag("--force", args->force,
                  "write into an existing OUTDIR even when it holds files fr9dof did not write "
                  "(they are kept; the input is never overwritten)");
    sub->callback([args] { run_sweep_command(*args); });
}

}  // namespace fr9dof::cli
