// `fr9dof track-psd PROFILE.csv [-o OUTDIR] [--segment N] [--overlap X] [--fit-band LO,HI]`:
// Welch's spatial PSDs of a measured (or synthesized) profile, written as a table that a
// config can name (track_psd.csv) and as a plot (track_psd.svg), and the fit of eqs. 15-16
// printed (and in fit.txt).
// `fr9dof track-psd --synthesize CONFIG --length L --step DS [--seed S] -o PROFILE.csv`: a
// profile from the config's track spectra (eqs. 15-16 or its tables), seeded.
// docs/cli.md "track-psd"; the estimator is fr9dof/track_estimate.hpp, the files fr9dof/io/track.hpp.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "fr9dof/io/format.hpp"
#include "fr9dof/io/track.hpp"
#include "fr9dof/io/track_profile.hpp"
#include "fr9dof/track_estimate.hpp"

namespace fr9dof::cli {
namespace {

namespace fs = std::filesystem;

struct TrackPsdOptions {
    std::string profile;
    std::string output;
    std::size_t segment = 0;
    double overlap = 0.5;
    std::vector<std::string> fit_band_texts;
    bool force = false;
    // --synthesize
    std::string synthesize;
    double length = 0;  // [config length unit]
    double step = 0;    // [config length unit]
    std::uint64_t seed = 1;
};

void run_synthesize(const TrackPsdOptions& o) {
    if (o.output.empty()) throw CliError(usage, "", "--synthesize needs -o PROFILE.csv (- for stdout)");
    const io::Study config = io::load_study(o.synthesize);
    const UnitSystem s = config.unit_system;
    if (!(o.step > 0) || !(o.length > o.step))
        throw CliError(usage, "", "--synthesize needs --step DS > 0 and --length L > DS (config units)");
    io::ProfileSynthesis synthesis;
    synthesis.step_m = to_si(o.step, Dimension::length, s);
    synthesis.samples = io::synthesis_samples(o.length, o.step);  // bounded before the work
    synthesis.seed = o.seed;
    // The output checked before the work: never a device, a FIFO or a folder; "-": stdout.
    check_output_file(o.output, {fs::path(o.synthesize)});
    io::TrackProfileData p;
    try {
        p = io::synthesize_track_profile(config.track, synthesis);
    } catch (const InvalidParameter& e) {
        throw io::located_problems(e, o.synthesize);  // the spectra are the config's
    }
    write_output_file(o.output, io::render_profile_csv(p, s), {fs::path(o.synthesize)});
    if (!quiet())
        fmt::print(stderr, "fr9dof: {}\n",
                   io::synthesis_note(synthesis, o.step, s, o.output == "-" ? "<stdout>" : o.output));
}

void run_estimate(const TrackPsdOptions& o) {
    const io::TrackProfileData p = io::read_profile_csv(o.profile);
    const UnitSystem s = p.unit_system;
    const double l = to_si(1.0, Dimension::length, s);
    const std::string lu(unit_label(Dimension::length, s));
    WelchOptions w;
    w.segment_length = o.segment;
    w.overlap = o.overlap;
    // The options' rules are the command line's (64), named by their options.
    for (const auto& problem : w.problems())
        throw CliError(usage, problem.field == "overlap" ? "--overlap" : "--segment",
                       fmt::format("value {} {}", io::format_number(problem.value), problem.rule));
    double lo = kNaN, hi = kNaN;  // the library's default band [rad/m]
    if (!o.fit_band_texts.empty()) {
        const auto b = parse_number_list("--fit-band", o.fit_band_texts);
        if (b.size() != 2 || !(b[0] > 0) || !(b[1] > b[0]))
            throw CliError(usage, "", "--fit-band needs LO,HI with 0 < LO < HI [rad/" + lu + "]");
        lo = b[0] / l, hi = b[1] / l;
    }
    // The output folder checked and locked before the work (Ctrl-C removes what it made);
    // docs/cli.md's one rule: out/<input stem>[-<command>] under the current folder.
    const fs::path outdir =
        o.output.empty() ? fs::path("out") / (fs::path(o.profile).stem().string() + "-track-psd")
                         : fs::path(o.output);
    io::OutputFolder folder = output_folder(outdir, {fs::path(o.profile)}, o.force);
    io::TrackPsdAnalysis analysis;
    try {
        analysis = io::analyse_track_profile(p, w, lo, hi);
    } catch (const InvalidParameter& e) {
        throw io::located_problems(e, o.profile);  // the record's problems are the profile's
    }

    const std::vector<io::OutputFile> files = io::render_track_psd_outputs(o.profile, p, analysis);
    folder.write(files);
    folder.commit();
    fmt::print("{}", io::render_track_fit_text(o.profile, p, analysis));  // fit.txt
    if (!quiet()) fmt::print(stderr, "fr9dof: track-psd: written to {}\n", outdir.string());
}

}  // namespace

void register_track_psd_command(CLI::App& app) {
    auto o = std::make_shared<TrackPsdOptions>();
    CLI::App* cmd = app.add_subcommand(
        "track-psd",
        "Spatial PSDs of a track profile by Welch's method, as a table a config can name and a\n"
        "plot, and the fit of eqs. 15-16 (AX, OMGC, APHI, OMGS); or with --synthesize a\n"
        "profile from a config's track spectra (docs/cli.md)");
    cmd->add_option("PROFILE", o->profile,
                    "profile CSV: distance [m|ft], alignment [m|mm|ft|in], crosslevel [rad]");
    add_output_option(*cmd, "-o,--output", o->output,
                      "output folder (default out/<profile stem>-track-psd), or with --synthesize "
                      "the profile CSV (- for stdout)");
    cmd->add_option("--segment", o->segment,
                    "Welch segment length in samples, a power of 2 >= 16 (default: the largest "
                    "power of 2 <= N/8)");
    cmd->add_option("--overlap", o->overlap, "overlap of the segments, a share in [0, 1) (0.5)")
        ->check(CLI::Validator(check_number_text, ""));
    cmd->add_option("--fit-band", o->fit_band_texts,
                    "LO,HI: spatial frequencies of the fit [rad per the profile's length unit] "
                    "(default: the 4th ordinate to half the Nyquist frequency)");
    cmd->add_flag("--force", o->force, "replace an output folder holding other files");
    cmd->add_option("--synthesize", o->synthesize,
                    "CONFIG: write a profile synthesized from the config's track spectra");
    cmd->add_option("--length", o->length, "--synthesize: profile length [config length unit]")
        ->check(CLI::Validator(check_number_text, ""));
    cmd->add_option("--step", o->step, "--synthesize: sample step [config length unit]")
        ->check(CLI::Validator(check_number_text, ""));
    cmd->add_option("--seed", o->seed, "--synthesize: random seed (1)")
        ->check(CLI::Validator(check_seed_text, ""));
    cmd->callback([o] {
        if (!o->synthesize.empty()) {
            if (!o->profile.empty())
                throw CliError(usage, "", "give either PROFILE or --synthesize CONFIG, not both");
            run_synthesize(*o);
        } else {
            if (o->profile.empty()) throw CliError(usage, "", "PROFILE is required");
            run_estimate(*o);
        }
    });
}

}  // namespace fr9dof::cli
