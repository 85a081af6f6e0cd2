// A study's speeds analysed (analyse_study), every file of a run in memory
// (render_run_outputs) and the plots of a results.json text (render_plots_from_results):
// what `fr9dof run` and `fr9dof plot` compute and write.
#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <future>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "../input/input.hpp"  // read_results_json
#include "../plot/plot_detail.hpp"
#include "output_detail.hpp"
#include "fr9dof/io/ride.hpp"
#include "fr9dof/io/run.hpp"

namespace fr9dof::io {

std::vector<SpeedResult> analyse_study(const Study& study, const std::vector<double>& speeds,
                                       unsigned threads, const StudyProgress& progress) {
    if (!progress)
        return analyse_speeds(study.vehicle, study.track, speeds, study.f_hz, study.analysis,
                              threads);
    // In parts of a few speeds per thread, each on every thread: the progress moves and the
    // results are those of one call (each speed is computed alone).
    std::vector<SpeedResult> results;
    results.reserve(speeds.size());
    const std::size_t n = speeds.size();
    const unsigned used = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    const std::size_t part = 4 * std::size_t(used);
    for (std::size_t i = 0; i < n; i += part) {
        const std::size_t end = std::min(n, i + part);
        progress(end, n, speeds[end - 1]);
        const std::vector<double> some(speeds.begin() + std::ptrdiff_t(i),
                                       speeds.begin() + std::ptrdiff_t(end));
        for (auto& r : analyse_speeds(study.vehicle, study.track, some, study.f_hz,
                                      study.analysis, threads))
            results.push_back(std::move(r));
    }
    return results;
}

RunOutputs render_run_outputs(const Study& study, const std::vector<SpeedResult>& results) {
    RunOutputs out;
    std::vector<OutputFile>& files = out.files;
    const auto tags = speed_tags(study, results);
    const bool transfer = study.outputs.transfer_for(results.size());
    const TransferColumns columns = transfer ? TransferColumns::included : TransferColumns::left_out;
    // The report and the plots are rendered on threads of their own while this one writes
    // the tables and results.json (the sample run: 1.3, 1.7 and 2.8 ms of CPU, 6 ms on one
    // thread; bench/outputs.bench.cpp): the files and their order do not depend on it.
    std::future<std::string> report;
    if (study.outputs.report)
        report = std::async(std::launch::async, [&] { return render_report(study, results); });
    files.push_back({"report.txt", {}});
    if (study.outputs.csv && study.outputs.tables_for(results.size())) {
        for (std::size_t k = 0; k < results.size(); ++k) {
            for (TrackInput input : {TrackInput::alignment, TrackInput::crosslevel}) {
                files.push_back({fmt::format("{}_v{}.csv", input_name(input), tags[k]),
                                 render_input_csv(study, results[k], input, columns)});
            }
        }
    }
    if (study.outputs.rms) files.push_back({"rms.csv", render_rms_csv(study, results)});
    // The plots' files take their place in the list when they are done.
    std::future<std::vector<OutputFile>> plots;
    std::size_t plots_at = 0;
    if (study.outputs.plots) {
        plots = std::async(std::launch::async,
                           [&] { return detail::render_plots(detail::plot_data(study, results)); });
        plots_at = files.size();
    }
    // The extended responses, when the config asks for them ("ride") or the outputs do.
    std::vector<ExtendedResponses> extended;
    if (extended_outputs(study)) extended = compute_extended(study, results);
    // The ride warnings (ride_band_cut, few_crossings) once per code, as `fr9dof ride`
    // prints them (io::ride_console_messages).
    if (study.ride) {
        std::vector<std::string> seen;
        for (const ExtendedResponses& x : extended)
            for (const Warning& w : x.warnings) {
                if (std::find(seen.begin(), seen.end(), w.code) != seen.end()) continue;
                seen.push_back(w.code);
                out.warnings.push_back(w.message);
            }
    }
    // The ride files and the report's ride text on a thread of their own too (ride.json
    // and a PSD plot per speed: 115 ms of a 100-speed run on one thread).
    std::future<std::vector<OutputFile>> ride;
    std::future<std::string> ride_text;
    if (study.ride && extended_outputs(study)) {
        ride = std::async(std::launch::async,
                          [&] { return render_ride_outputs(study, results, extended); });
        if (study.outputs.report)
            ride_text = std::async(std::launch::async, [&] {
                return "\n" + render_ride_text(study, extended) + "\n" +
                       render_extended_text(study, extended);
            });
    }
    if (extended_outputs(study) && study.outputs.csv && study.outputs.tables_for(results.size())) {
        for (std::size_t k = 0; k < results.size(); ++k)
            files.push_back({fmt::format("extended_psd_v{}.csv", tags[k]),
                             render_extended_psd_csv(study, extended[k], columns)});
    }
    if (study.outputs.results_json) {
        // Non-finite numbers became null in results.json: say so, never silently.
        files.push_back({"results.json",
                         detail::write_results_json(study, results, &out.warnings,
                                                    extended_outputs(study) ? &extended : nullptr)});
    }
    // The ride files, when the config has a "ride" object; without it, the extended
    // outputs (outputs.extended, --outputs extended) still give the statistics table.
    if (ride.valid()) {
        for (auto& f : ride.get()) files.push_back(std::move(f));
    } else if (extended_outputs(study)) {
        files.push_back({"extended_rms.csv", render_extended_rms_csv(study, extended)});
    }
    if (plots.valid()) {
        std::vector<OutputFile> p = plots.get();
        files.insert(files.begin() + static_cast<std::ptrdiff_t>(plots_at),
                     std::make_move_iterator(p.begin()), std::make_move_iterator(p.end()));
    }
    if (report.valid()) {
        files.front().content = report.get();
        if (ride_text.valid()) files.front().content += ride_text.get();
    } else {
        files.erase(files.begin());
    }
    return out;
}

std::vector<OutputFile> render_plots_from_results(std::string_view text, const std::string& name) {
    return detail::render_plots(detail::read_results_json(text, name));
}

namespace {
const char* const kOutputNames[] = {"report", "csv",      "rms",   "plots",
                                    "results_json", "transfer", "tables", "extended"};
}  // namespace

OutputSelection output_selection_from_names(const std::vector<std::string>& list) {
    OutputSelection sel;
    sel.report = sel.csv = sel.rms = sel.plots = sel.results_json = false;
    sel.transfer = false;
    sel.extended = false;  // a list replaces the selection: no ride files unless named
    // "none" says nothing is written: with another name the list contradicts itself.
    if (list.size() > 1 && std::find(list.begin(), list.end(), "none") != list.end()) {
        std::vector<std::string> others;
        for (const auto& name : list)
            if (name != "none") others.push_back(name);
        throw IoError(usage, "--outputs",
                      fmt::format("'none' cannot go with other outputs ({}): give none alone, "
                                  "or the outputs to write",
                                  fmt::join(others, ", ")));
    }
    for (const auto& name : list) {
        if (name == "all") {
            sel.report = sel.csv = sel.rms = sel.plots = sel.results_json = true;
            sel.transfer = true;
            sel.tables = true;
            sel.extended = true;
        } else if (name == "none") {
        } else if (name == "report") {
            sel.report = true;
        } else if (name == "csv") {
            sel.csv = true;
            sel.tables = true;  // asked for per-speed tables: at any number of speeds
        } else if (name == "tables") {
            sel.tables = true;
        } else if (name == "rms") {
            sel.rms = true;
        } else if (name == "plots") {
            sel.plots = true;
        } else if (name == "results_json") {
            sel.results_json = true;
        } else if (name == "transfer") {
            sel.transfer = true;
        } else if (name == "extended") {
            sel.extended = true;  // the extended responses even without a "ride" object
        } else {
            std::vector<std::string> known(std::begin(kOutputNames), std::end(kOutputNames));
            known.insert(known.end(), {"all", "none"});
            throw IoError(usage, "--outputs",
                          fmt::format("unknown output '{}'{}: the outputs are {}, all, none", name,
                                      did_you_mean(name, known),
                                      fmt::join(kOutputNames, ", ")));
        }
    }
    return sel;
}

}  // namespace fr9dof::io
