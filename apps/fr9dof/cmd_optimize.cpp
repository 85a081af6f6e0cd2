// `fr9dof optimize CONFIG [-o OUTDIR] [--json] [--max-evaluations N] [--force]`
//
// Suspension optimization (fr9dof::optimize, the config's "optimize" object; docs/cli.md):
// writes the optimized config (optimized.json, loadable by every command), history.csv,
// convergence.svg, summary.txt and optimize.json into OUTDIR; prints the summary, or with
// --json the result object. Progress on a terminal. The first Ctrl-C stops the optimization
// and writes the best design found so far (status "interrupted", exit 130); a second one
// aborts without output. An infeasible result is written and exits 65.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "cli.hpp"
#include "fr9dof/io/optimize.hpp"
#include "fr9dof/optimize.hpp"

namespace fr9dof::cli {
namespace {

namespace fs = std::filesystem;

struct OptimizeArgs {
    std::string config;
    std::string outdir;
    bool json = false;
    bool force = false;
    int max_evaluations = 0;  // 0: the config's
};

void run_optimize(const OptimizeArgs& a) {
    const io::Study study = io::load_study(a.config);
    if (!study.optimize)
        throw CliError(data_error, study.source.string() + ": /optimize",
                       "no \"optimize\" object in the config (see docs/config.md)");
    if (!quiet()) print_input_warnings(study);
    const OptimizeProblem problem = io::optimize_problem(study);
    OptimizeOptions options = io::optimize_options(study);
    if (a.max_evaluations != 0) {
        if (a.max_evaluations < 1 || a.max_evaluations > 100000)
            throw CliError(usage, "", fmt::format("--max-evaluations {}: expected 1 .. 100000",
                                                  a.max_evaluations));
        options.max_evaluations = a.max_evaluations;
    }

    const fs::path outdir = a.outdir.empty()
                                ? fs::path("out") / (fs::path(a.config).stem().string() + "-optimize")
                                : fs::path(a.outdir);
    // Checked and locked before the computation.
    io::OutputFolder folder = output_folder(outdir, {fs::path(a.config), study.source}, a.force);
    folder.refuse_replacing_inputs(
        {"optimized.json", "history.csv", "convergence.svg", "summary.txt", "optimize.json"});

    static std::atomic<bool> interrupted{false};
    set_interrupt_flag(&interrupted);
    options.interrupted = [] { return interrupted.load(); };
    ProgressLine progress;
    if (progress.shown())
        options.progress = [&](const DesignEvaluation& e, double best) {
            progress.update(io::optimize_progress_text(study, e, best, options.max_evaluations));
        };

    const OptimizeResult result = optimize(problem, options);
    set_interrupt_flag(nullptr);
    progress.clear();

    folder.write(io::render_optimize_outputs(study, result));
    folder.commit();

    if (a.json)
        fmt::print("{}", io::optimize_result_json(study, result));
    else
        fmt::print("{}written: {}\n", io::optimize_summary_text(study, result), outdir.string());
    std::fflush(stdout);
    if (result.status == OptimizeStatus::infeasible)
        throw CliError(data_error, study.source.string() + ": /optimize",
                       result.message + fmt::format(" ({} holds it)", outdir.string()));
    if (result.status == OptimizeStatus::interrupted) {
        fmt::print(stderr, "fr9dof: {}: interrupted: the folder holds the best design found so far\n",
                   outdir.string());
        std::fflush(stderr);
        std::exit(130);
    }
}

}  // namespace

void register_optimize_command(CLI::App& app) {
    auto a = std::make_shared<OptimizeArgs>();
    CLI::App* cmd = app.add_subcommand(
        "optimize",
        "Optimize the suspension (the config's \"optimize\" object: design variables, objective,\n"
        "constraints; NLopt): writes optimized.json, history.csv, convergence.svg, summary.txt");
    add_config_argument(*cmd, a->config);
    cmd->add_option("-o,--output", a->outdir, "output folder (default out/<config stem>-optimize)");
    cmd->add_flag("--json", a->json,
                  "print the result as one JSON object (variables, objective, constraints with "
                  "value and active, status, iterations)");
    cmd->add_option("--max-evaluations", a->max_evaluations,
                    "evaluations of the design at most (default: the config's solver, 200)");
    cmd->add_flag("--force", a->force,
                  "write into an existing OUTDIR even when it holds files fr9dof did not write");
    cmd->callback([a] { run_optimize(*a); });
}

}  // namespace fr9dof::cli
