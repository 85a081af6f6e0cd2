// `fr9dof plot RESULTS.json [-o OUTDIR]`: re-renders the SVG plots of a run from its
// results.json, with the same code as `run` (svg_plot.cpp). OUTDIR defaults to the folder
// of RESULTS.json, so the plots of a run are replaced in place.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli.hpp"
#include "output_detail.hpp"

namespace fr9dof::cli {
namespace fs = std::filesystem;

namespace {

struct PlotOptions {
    std::string results;
    std::string outdir;
};

nlohmann::json read_results(const fs::path& file) {
    std::error_code ec;
    if (!fs::exists(file, ec)) throw CliError(no_input, file.string(), "no such file");
    if (fs::is_directory(file, ec))
        throw CliError(no_input, file.string(), "is a folder, not a file");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw CliError(no_input, file.string(), "cannot open file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw CliError(no_input, file.string(), "read error");
    const std::string text = buffer.str();
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // Locate the byte offset as LINE:COL.
        std::size_t line = 1, col = 1;
        for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
            if (text[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        // nlohmann's text: "[json.exception.parse_error.101] parse error at line 1, column 1:
        // syntax error while parsing value - ..."; keep what follows the location.
        std::string what = e.what();
        const auto p = what.find(": ", what.find("parse error"));
        if (p != std::string::npos) what = what.substr(p + 2);
        throw CliError(data_error, fmt::format("{}:{}:{}", file.string(), line, col), what);
    }
}

void plot(const PlotOptions& o) {
    const fs::path file(o.results);
    const nlohmann::json j = read_results(file);
    if (!j.is_object() || !j.contains("runs"))
        throw CliError(data_error, file.string() + ": /runs", "not a results.json of fr9dof run");
    const auto files = detail::render_plots(j, file.string());
    fs::path outdir = o.outdir.empty() ? file.parent_path() : fs::path(o.outdir);
    if (outdir.empty()) outdir = ".";
    std::vector<std::string> names;
    for (const auto& f : files) names.push_back(f.name);
    detail::refuse_overwriting_input(outdir, names, file);
    const bool created = detail::ensure_output_dir(outdir);
    try {
        detail::write_files_atomically(outdir, files);
    } catch (...) {
        if (created) {
            std::error_code ec;
            fs::remove(outdir, ec);
        }
        throw;
    }
    fmt::print(stderr, "fr9dof: wrote {} plots to {}\n", files.size(), outdir.string());
}

}  // namespace

void register_plot_command(CLI::App& app) {
    auto o = std::make_shared<PlotOptions>();
    CLI::App* cmd =
        app.add_subcommand("plot", "Re-render the SVG plots of a run from its results.json");
    cmd->add_option("RESULTS", o->results, "results.json written by `fr9dof run`")->required();
    cmd->add_option("-o,--output", o->outdir,
                    "folder for the SVG files (default: the folder of RESULTS)");
    cmd->callback([o] { plot(*o); });
}

}  // namespace fr9dof::cli
