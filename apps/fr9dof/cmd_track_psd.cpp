// `fr9dof track-psd PROFILE.csv [-o OUTDIR] [--segment N] [--overlap X] [--fit-band LO,HI]`:
// Welch's spatial PSDs of a measured (or synthesized) profile, written as a table that a
// config can name (track_psd.csv) and as a plot (track_psd.svg), and the fit of eqs. 15-16
// printed (and in fit.txt).
// `fr9dof track-psd --synthesize CONFIG --length L --step DS [--seed S] -o PROFILE.csv`: a
// profile from the config's track spectra (eqs. 15-16 or its tables), seeded.
// docs/cli.md "track-psd"; the estimator is fr9dof/track_estimate.hpp, the files fr9dof/io/track.hpp.
#include <fmt/core.h>
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "fr9dof/io/track.hpp"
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

std::size_t next_power_of_two(double n) {
    std::size_t p = 16;
    while (double(p) < n) p *= 2;
    return p;
}

void run_synthesize(const TrackPsdOptions& o) {
    const io::Study config = io::load_study(o.synthesize);
    const UnitSystem s = config.unit_system;
    if (o.output.empty()) throw CliError(usage, "", "--synthesize needs -o PROFILE.csv");
    if (!(o.step > 0) || !(o.length > o.step))
        throw CliError(usage, "", "--synthesize needs --step DS > 0 and --length L > DS (config units)");
    const double ds = to_si(o.step, Dimension::length, s);
    const std::size_t n = next_power_of_two(o.length / o.step);
    const TrackSpectra& spectra = config.track;
    // The band: the profile's own, from its fundamental 2 pi / (N ds) to Nyquist pi / ds.
    const double wmin = 6.283185307179586 / (double(n) * ds), wmax = 3.141592653589793 / ds;
    io::TrackProfileData p;
    p.alignment = synthesize_sampled_profile(&alignment_spatial_psd, spectra, {ds, n, wmin, wmax, o.seed});
    p.crosslevel = synthesize_sampled_profile(&crosslevel_spatial_psd, spectra,
                                              {ds, n, wmin, wmax, o.seed ^ 0x9E3779B97F4A7C15ull});
    for (std::size_t i = 0; i < n; ++i) p.distance.push_back(double(i) * ds);
    write_output_file(o.output, io::render_profile_csv(p, s));
    if (!quiet())
        fmt::print(stderr,
                   "fr9dof: track-psd: {} samples at {:g} {} ({:g} {}, the next power of 2 of "
                   "--length / --step), seed {}, written to {}\n",
                   n, o.step, unit_label(Dimension::length, s),
                   from_si(double(n) * ds, Dimension::length, s),
                   unit_label(Dimension::length, s), o.seed, o.output);
}

void run_estimate(const TrackPsdOptions& o) {
    const io::TrackProfileData p = io::read_profile_csv(o.profile);
    const UnitSystem s = p.unit_system;
    const double ds = p.distance[1] - p.distance[0];
    const double l = to_si(1.0, Dimension::length, s);
    const std::string lu(unit_label(Dimension::length, s));
    WelchOptions w;
    w.segment_length = o.segment;
    w.overlap = o.overlap;
    const PsdEstimate ea = welch_psd(p.alignment, ds, w);
    const PsdEstimate ec = welch_psd(p.crosslevel, ds, w);
    // Fit band: from the 4th ordinate (the linear detrend and the window take the lowest
    // bins) to half the Nyquist frequency, unless --fit-band [rad/length unit].
    double lo = ea.omega.at(std::min<std::size_t>(3, ea.omega.size() - 1));
    double hi = 0.5 * 3.141592653589793 / ds;
    if (!o.fit_band_texts.empty()) {
        const auto b = parse_number_list("--fit-band", o.fit_band_texts);
        if (b.size() != 2 || !(b[0] > 0) || !(b[1] > b[0]))
            throw CliError(usage, "", "--fit-band needs LO,HI with 0 < LO < HI [rad/" + lu + "]");
        lo = b[0] / l, hi = b[1] / l;
    }
    const SpectrumFit fa = fit_alignment(ea, lo, hi);
    const SpectrumFit fc = fit_crosslevel(ec, fa.rolloff, lo, hi, fa.rolloff_rel_error);

    const fs::path outdir = o.output.empty() ? fs::path("track_psd") : fs::path(o.output);
    io::OutputFolder folder = output_folder(outdir, {fs::path(o.profile)}, o.force);

    auto pct = [](double e) { return fmt::format("{:.2g} %", 100 * e); };
    std::string text = fmt::format(
        "fr9dof track-psd: {}\n"
        "profile: {} samples, step {:g} {}, length {:g} {}\n"
        "welch: Hann window, segment {} samples ({:g} {}), overlap {:g} %, linear detrend per "
        "segment, {} segments; relative standard error of an ordinate {:.3g} (nu = {:.0f} "
        "degrees of freedom, a Gaussian track's)\n"
        "fit of eqs. 15-16 by least squares of ln S over {:.4g} .. {:.4g} rad/{} ({} ordinates); "
        "standard errors from the ordinates' log-chi^2 scatter and their neighbour correlation\n"
        "  AX   = {:.5g} {}  (standard error {})\n"
        "  OMGC = {:.5g} {}  (standard error {})\n"
        "  APHI = {:.5g} {}  (standard error {}, with OMGC's)\n"
        "  OMGS = {:.5g} {}  (standard error {})\n"
        "fit error (rms of ln S_estimate - ln S_fit): alignment {:.3g}, crosslevel {:.3g}\n",
        o.profile, p.distance.size(), from_si(ds, Dimension::length, s), lu,
        from_si(ds * double(p.distance.size()), Dimension::length, s), lu, ea.segment_length,
        from_si(ds * double(ea.segment_length), Dimension::length, s), lu, 100 * o.overlap,
        ea.segments, ea.relative_error, 2 / (ea.relative_error * ea.relative_error), lo * l, hi * l,
        lu, fa.points,
        from_si(fa.constant, Dimension::alignment_psd_constant, s),
        unit_label(Dimension::alignment_psd_constant, s), pct(fa.constant_rel_error),
        from_si(fa.rolloff, Dimension::spatial_frequency, s),
        unit_label(Dimension::spatial_frequency, s), pct(fa.rolloff_rel_error),
        from_si(fc.constant, Dimension::crosslevel_psd_constant, s),
        unit_label(Dimension::crosslevel_psd_constant, s), pct(fc.constant_rel_error),
        from_si(fc.rolloff, Dimension::spatial_frequency, s),
        unit_label(Dimension::spatial_frequency, s), pct(fc.rolloff_rel_error),
        fa.rms_log_residual, fc.rms_log_residual);

    TrackPsdParams fit{fa.constant, fc.constant, fa.rolloff, fc.rolloff};
    std::vector<double> sa_fit, sc_fit;
    for (double om : ea.omega) {
        sa_fit.push_back(alignment_spatial_psd(fit, om));
        sc_fit.push_back(crosslevel_spatial_psd(fit, om));
    }
    const std::vector<io::TrackCurve> ca = {{"Welch estimate", ea.omega, ea.psd, "#1f77b4", ""},
                                            {"eq. 15 fit", ea.omega, sa_fit, "#d62728", "6 4"}};
    const std::vector<io::TrackCurve> cc = {{"Welch estimate", ec.omega, ec.psd, "#1f77b4", ""},
                                            {"eq. 16 fit", ec.omega, sc_fit, "#d62728", "6 4"}};
    // The table from the 4th ordinate on: the linear detrend and the window's leakage bias
    // the lowest bins of a segment (docs/model.md section 15).
    const std::size_t first = std::min<std::size_t>(3, ea.omega.size() - 2);
    auto from = [first](const std::vector<double>& v) {
        return std::vector<double>(v.begin() + std::ptrdiff_t(first), v.end());
    };
    folder.write({{"track_psd.csv",
                   io::render_psd_table_csv(from(ea.omega), from(ea.psd), from(ec.psd), s)},
                  {"track_psd.svg", io::render_track_psd_svg("track-psd: " + o.profile, ca, cc, s)},
                  {"fit.txt", text}});
    folder.commit();
    fmt::print("{}", text);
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
    cmd->add_option("-o,--output", o->output,
                    "output folder (default track_psd), or with --synthesize the profile CSV");
    cmd->add_option("--segment", o->segment,
                    "Welch segment length in samples, a power of 2 >= 16 (default: the largest "
                    "power of 2 <= N/8)");
    cmd->add_option("--overlap", o->overlap, "overlap of the segments, a share in [0, 1) (0.5)");
    cmd->add_option("--fit-band", o->fit_band_texts,
                    "LO,HI: spatial frequencies of the fit [rad per the profile's length unit] "
                    "(default: the 4th ordinate to half the Nyquist frequency)");
    cmd->add_flag("--force", o->force, "replace an output folder holding other files");
    cmd->add_option("--synthesize", o->synthesize,
                    "CONFIG: write a profile synthesized from the config's track spectra");
    cmd->add_option("--length", o->length, "--synthesize: profile length [config length unit]");
    cmd->add_option("--step", o->step, "--synthesize: sample step [config length unit]");
    cmd->add_option("--seed", o->seed, "--synthesize: random seed (1)");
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
