// `fr9dof sweep CONFIG [--threads N] [--shard K/N] [-o OUTDIR]`: a parameter study over
// speeds x named parameters (docs/batch.md). Reads the config's "sweep" object, runs
// fr9dof::run_sweep and streams one JSON line per case (cases.jsonl) and one CSV row per
// case (summary.csv); sweep.json describes the columns and their units. No physics here.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "cli.hpp"
#include "fr9dof/sweep.hpp"
#include "input_detail.hpp"

namespace fr9dof::cli {
namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

struct SweepArgs {
    fs::path config;
    unsigned threads = 0;
    std::string shard = "1/1";
    fs::path outdir;
};

/// Name of the RMS column kTrackInputColumn in outputs.
constexpr const char* kTrackInputName = "track_input";

/// Reads the "sweep" object of a config: where errors point, and the unit system of values.
class SweepReader {
public:
    explicit SweepReader(const RunConfig& config) : config_(config) {}

    SweepDefinition read() {
        const auto& raw = config_.raw;
        if (!raw.is_object() || !raw.contains("sweep"))
            fail("/sweep", "no \"sweep\" object in the config (see docs/batch.md)");
        const auto& s = raw.at("sweep");
        if (!s.is_object()) fail("/sweep", "must be an object");
        for (const auto& [key, value] : s.items()) {
            (void)value;
            if (key != "speeds" && key != "parameters" && key != "creep_scale")
                fail("/sweep/" + key,
                     "unknown key (expected \"speeds\", \"parameters\", \"creep_scale\")");
        }

        SweepDefinition def;
        if (s.contains("speeds")) {
            for (double v : number_list(s.at("speeds"), "/sweep/speeds"))
                def.speeds.push_back(to_si(v, Dimension::speed, config_.unit_system));
        } else {
            def.speeds = config_.speeds;
        }
        if (def.speeds.empty()) fail("/sweep/speeds", "no speeds: give sweep.speeds or speeds");

        if (s.contains("parameters")) {
            const auto& p = s.at("parameters");
            if (p.is_object()) {
                // Object form: axes in the order of their names (JSON objects are unordered).
                for (const auto& [name, spec] : p.items())
                    def.axes.push_back(axis(name, spec, "/sweep/parameters/" + escape(name)));
            } else if (p.is_array()) {
                // Array form: axes in the given order; each entry names "path" or "name"+"paths".
                for (std::size_t i = 0; i < p.size(); ++i) {
                    const std::string ptr = fmt::format("/sweep/parameters/{}", i);
                    const auto& spec = p[i];
                    if (!spec.is_object()) fail(ptr, "must be an object");
                    std::string name;
                    if (spec.contains("name") && spec.at("name").is_string())
                        name = spec.at("name").get<std::string>();
                    else if (spec.contains("path") && spec.at("path").is_string())
                        name = spec.at("path").get<std::string>();
                    else
                        fail(ptr, "needs \"path\" (or \"name\" with \"paths\")");
                    def.axes.push_back(axis(name, spec, ptr));
                }
            } else {
                fail("/sweep/parameters", "must be an object or an array");
            }
        }
        if (s.contains("creep_scale")) {
            for (const auto& a : def.axes)
                if (a.name == "creep_scale")
                    fail("/sweep/creep_scale", "creep_scale is given twice (also in parameters)");
            def.axes.push_back(
                creep_scale_axis(number_list(s.at("creep_scale"), "/sweep/creep_scale")));
        }
        return def;
    }

private:
    [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
        throw CliError(ExitCode::data_error,
                       fmt::format("{}: {}", config_.source.string(), pointer), message);
    }

    static std::string escape(const std::string& key) {  // JSON pointer escaping (RFC 6901)
        std::string out;
        for (char c : key) {
            if (c == '~')
                out += "~0";
            else if (c == '/')
                out += "~1";
            else
                out += c;
        }
        return out;
    }

    /// [v, ...], {"from": a, "to": b, "count": n} (n points, ends included) or
    /// {"from": a, "to": b, "step": h} (as the config's speed ranges, end included).
    std::vector<double> number_list(const nlohmann::json& j, const std::string& ptr) const {
        std::vector<double> out;
        if (j.is_array()) {
            for (std::size_t i = 0; i < j.size(); ++i) {
                if (!j[i].is_number()) fail(fmt::format("{}/{}", ptr, i), "must be a number");
                out.push_back(j[i].get<double>());
            }
        } else if (j.is_object()) {
            for (const auto& [key, value] : j.items()) {
                (void)value;
                if (key != "from" && key != "to" && key != "count" && key != "step")
                    fail(ptr + "/" + escape(key),
                         "unknown key (expected \"from\", \"to\" and "
                         "\"count\" or \"step\")");
            }
            for (const char* key : {"from", "to"})
                if (!j.contains(key)) fail(ptr, fmt::format("range needs \"{}\"", key));
            if (j.contains("count") == j.contains("step"))
                fail(ptr, "range needs exactly one of \"count\" and \"step\"");
            const auto& from = j.at("from");
            const auto& to = j.at("to");
            if (!from.is_number()) fail(ptr + "/from", "must be a number");
            if (!to.is_number()) fail(ptr + "/to", "must be a number");
            const double a = from.get<double>(), b = to.get<double>();
            if (j.contains("step")) {
                if (!j.at("step").is_number()) fail(ptr + "/step", "must be a number");
                const auto issues =
                    detail::expand_speed_range(a, b, j.at("step").get<double>(), out);
                if (!issues.empty()) fail(ptr + "/" + issues.front().item, issues.front().message);
            } else {
                const auto& count = j.at("count");
                if (!count.is_number_integer() || count.get<long long>() < 1 ||
                    count.get<long long>() > 10'000'000)
                    fail(ptr + "/count", "must be an integer from 1 to 10000000");
                const auto n = static_cast<std::size_t>(count.get<long long>());
                for (std::size_t i = 0; i < n; ++i)
                    out.push_back(n == 1 ? a : a + (b - a) * double(i) / double(n - 1));
            }
        } else {
            fail(ptr,
                 "must be an array of numbers or a range {\"from\", \"to\", \"count\" | \"step\"}");
        }
        if (out.empty()) fail(ptr, "must list at least one value");
        return out;
    }

    std::optional<Dimension> dimension_of(const std::string& path) const {
        for (const auto& f : parameter_fields())
            if (f.path == path) return f.dimension;
        for (const auto& f : track_fields())
            if (f.path == path) return f.dimension;
        return std::nullopt;
    }

    SweepAxis axis(const std::string& name, const nlohmann::json& spec,
                   const std::string& ptr) const {
        if (!spec.is_object()) fail(ptr, "must be an object with \"scale\" or \"values\"");
        if (name == "creep_scale") {
            if (!spec.contains("scale") || spec.contains("values") || spec.contains("paths"))
                fail(ptr, "creep_scale takes \"scale\" only");
            return creep_scale_axis(number_list(spec.at("scale"), ptr + "/scale"));
        }
        for (const auto& [key, value] : spec.items()) {
            (void)value;
            if (key != "scale" && key != "values" && key != "paths" && key != "path" &&
                key != "name")
                fail(ptr + "/" + escape(key),
                     "unknown key (expected \"scale\", \"values\", \"paths\", \"path\", \"name\")");
        }
        SweepAxis a;
        a.name = name;
        if (spec.contains("paths")) {
            const auto& paths = spec.at("paths");
            if (!paths.is_array() || paths.empty())
                fail(ptr + "/paths", "must be a non-empty array");
            for (std::size_t i = 0; i < paths.size(); ++i) {
                if (!paths[i].is_string())
                    fail(fmt::format("{}/paths/{}", ptr, i), "must be a string");
                a.paths.push_back(paths[i].get<std::string>());
            }
        } else if (spec.contains("path")) {
            if (!spec.at("path").is_string()) fail(ptr + "/path", "must be a string");
            a.paths.push_back(spec.at("path").get<std::string>());
        } else {
            a.paths.push_back(name);
        }
        std::optional<Dimension> dim;
        for (std::size_t i = 0; i < a.paths.size(); ++i) {
            const auto d = dimension_of(a.paths[i]);
            const std::string where =
                spec.contains("paths") ? fmt::format("{}/paths/{}", ptr, i) : ptr;
            if (!d)
                fail(where, fmt::format("\"{}\" is not a parameter path (see `fr9dof validate` or "
                                        "docs/config.md for the paths)",
                                        a.paths[i]));
            if (dim && *d != *dim)
                fail(where, "all paths of one axis must have the same dimension");
            dim = d;
        }
        const bool has_scale = spec.contains("scale"), has_values = spec.contains("values");
        if (has_scale == has_values) fail(ptr, "needs exactly one of \"scale\" and \"values\"");
        if (has_scale) {
            a.kind = AxisKind::scale;
            a.values = number_list(spec.at("scale"), ptr + "/scale");
        } else {
            a.kind = AxisKind::value;
            for (double v : number_list(spec.at("values"), ptr + "/values"))
                a.values.push_back(to_si(v, *dim, config_.unit_system));
        }
        return a;
    }

    const RunConfig& config_;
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

/// The unit of a quantity's RMS in the output unit system.
Dimension rms_dimension(TrackInput input, int column) {
    if (column == kTrackInputColumn)
        return input == TrackInput::alignment ? Dimension::length : Dimension::dimensionless;
    return quantity_dimension(column);
}

std::string column_name(int column) {
    return column == kTrackInputColumn ? std::string(kTrackInputName)
                                       : std::string(quantity_names()[column]);
}

double axis_value_out(const SweepAxis& axis, double v, UnitSystem us) {
    if (axis.kind == AxisKind::scale) return v;
    for (const auto& f : parameter_fields())
        if (f.path == axis.paths.front()) return from_si(v, f.dimension, us);
    for (const auto& f : track_fields())
        if (f.path == axis.paths.front()) return from_si(v, f.dimension, us);
    return v;
}

std::string axis_unit(const SweepAxis& axis, UnitSystem us) {
    if (axis.kind == AxisKind::scale) return "-";
    for (const auto& f : parameter_fields())
        if (f.path == axis.paths.front()) return std::string(unit_label(f.dimension, us));
    for (const auto& f : track_fields())
        if (f.path == axis.paths.front()) return std::string(unit_label(f.dimension, us));
    return "";
}

/// Shortest round-trip text of a double; "nan", "inf" as such (CSV).
std::string num(double v) {
    if (std::isnan(v)) return "nan";
    return fmt::format("{}", v);
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

/// A streamed output file: written as NAME.tmp, renamed to NAME by commit().
class StreamedFile {
public:
    explicit StreamedFile(fs::path path) : path_(std::move(path)), tmp_(path_.string() + ".tmp") {
        out_.open(tmp_, std::ios::binary | std::ios::trunc);
        if (!out_) throw CliError(ExitCode::cant_create, tmp_.string(), "cannot create file");
    }
    StreamedFile(const StreamedFile&) = delete;
    StreamedFile& operator=(const StreamedFile&) = delete;
    ~StreamedFile() {
        if (!committed_) {
            out_.close();
            std::error_code ec;
            fs::remove(tmp_, ec);
        }
    }
    std::ofstream& stream() { return out_; }
    void check() {
        if (!out_) throw CliError(ExitCode::io_error, tmp_.string(), "write error");
    }
    void close() {
        out_.flush();
        check();
        out_.close();
        if (out_.fail()) throw CliError(ExitCode::io_error, tmp_.string(), "write error on close");
    }
    void commit() {
        std::error_code ec;
        fs::rename(tmp_, path_, ec);
        if (ec)
            throw CliError(ExitCode::cant_create, path_.string(), "cannot rename: " + ec.message());
        committed_ = true;
    }

private:
    fs::path path_, tmp_;
    std::ofstream out_;
    bool committed_ = false;
};

ojson case_line(const SweepCaseResult& r, const SweepDefinition& def, UnitSystem us) {
    ojson j;
    j["case"] = r.index;
    j["speed"] = from_si(r.speed, Dimension::speed, us);
    ojson params = ojson::object();
    for (std::size_t k = 0; k < def.axes.size(); ++k)
        params[def.axes[k].name] = axis_value_out(def.axes[k], r.axis_values[k], us);
    j["parameters"] = std::move(params);
    if (r.stability.checked) {
        j["stable"] = r.stability.stable;
        j["max_real_part"] = r.stability.max_real_part;
    } else {
        j["stable"] = nullptr;
        j["max_real_part"] = nullptr;
    }
    ojson rms;
    for (const auto input : {TrackInput::alignment, TrackInput::crosslevel}) {
        const auto& values = input == TrackInput::alignment ? r.alignment_rms : r.crosslevel_rms;
        ojson col;
        for (int c = 0; c < kSpectra; ++c)
            col[column_name(c)] = from_si(values[c], rms_dimension(input, c), us);  // NaN -> null
        rms[input == TrackInput::alignment ? "alignment" : "crosslevel"] = std::move(col);
    }
    j["rms"] = std::move(rms);
    std::map<std::string, int> codes;
    for (const auto& w : r.warnings) ++codes[w.code];
    ojson warnings = ojson::object();
    for (const auto& [code, n] : codes) warnings[code] = n;
    j["warnings"] = std::move(warnings);
    if (!r.error.empty()) j["error"] = r.error;
    return j;
}

std::string csv_header(const SweepDefinition& def, UnitSystem us) {
    std::string h = fmt::format("case,speed [{}]", unit_label(Dimension::speed, us));
    for (const auto& a : def.axes)
        h += "," + csv_field(fmt::format("{} [{}]", a.name, axis_unit(a, us)));
    h += ",stable,max_real_part [1/s]";
    for (const auto input : {TrackInput::alignment, TrackInput::crosslevel})
        for (int c = 0; c < kSpectra; ++c)
            h += fmt::format(",{}/{} [{}]",
                             input == TrackInput::alignment ? "alignment" : "crosslevel",
                             column_name(c), unit_label(rms_dimension(input, c), us));
    return h + ",warnings,error\n";
}

std::string csv_row(const SweepCaseResult& r, const SweepDefinition& def, UnitSystem us) {
    std::string row = fmt::format("{},{}", r.index, num(from_si(r.speed, Dimension::speed, us)));
    for (std::size_t k = 0; k < def.axes.size(); ++k)
        row += "," + num(axis_value_out(def.axes[k], r.axis_values[k], us));
    row += r.stability.checked ? (r.stability.stable ? ",true," : ",false,") : ",,";
    row += r.stability.checked ? num(r.stability.max_real_part) : std::string();
    for (const auto input : {TrackInput::alignment, TrackInput::crosslevel}) {
        const auto& values = input == TrackInput::alignment ? r.alignment_rms : r.crosslevel_rms;
        for (int c = 0; c < kSpectra; ++c)
            row += "," + num(from_si(values[c], rms_dimension(input, c), us));
    }
    std::map<std::string, int> codes;
    for (const auto& w : r.warnings) ++codes[w.code];
    std::string warn;
    for (const auto& [code, n] : codes)
        warn += fmt::format("{}{}:{}", warn.empty() ? "" : ";", code, n);
    return row + "," + csv_field(warn) + "," + csv_field(r.error) + "\n";
}

ojson describe(const RunConfig& config, const SweepDefinition& def, const SweepSummary& summary,
               std::size_t shard_index, std::size_t shard_count) {
    const UnitSystem us = config.unit_system;
    ojson j;
    j["fr9dof_version"] = version_string();
    j["transfer_kernel"] = transfer_kernel_version();
    j["config"] = config.source.string();
    j["label"] = config.label;
    j["unit_system"] = std::string(to_string(us));
    j["formulation"] = std::string(to_string(config.analysis.model.formulation));
    j["check_stability"] = config.analysis.check_stability;
    j["grid"] = {{"points", config.f_hz.size()},
                 {"fstart_hz", config.f_hz.empty() ? 0.0 : config.f_hz.front()},
                 {"fstop_hz", config.f_hz.empty() ? 0.0 : config.f_hz.back()}};
    ojson speeds = ojson::array();
    for (double v : def.speeds) speeds.push_back(from_si(v, Dimension::speed, us));
    j["speeds"] = std::move(speeds);
    ojson axes = ojson::array();
    for (const auto& a : def.axes) {
        ojson values = ojson::array();
        for (double v : a.values) values.push_back(axis_value_out(a, v, us));
        axes.push_back({{"name", a.name},
                        {"paths", a.paths},
                        {"kind", a.kind == AxisKind::scale ? "scale" : "values"},
                        {"unit", axis_unit(a, us)},
                        {"values", std::move(values)}});
    }
    j["axes"] = std::move(axes);
    j["case_order"] =
        "index = ((i_0 n_1 + i_1) n_2 + ...) n_speeds + i_speed (first axis slowest, speed "
        "fastest)";
    j["cases_total"] = summary.cases_total;
    j["shard"] = {{"k", shard_index + 1}, {"n", shard_count}};
    j["cases_run"] = summary.cases_run;
    j["unstable"] = summary.unstable;
    j["failed"] = summary.failed;
    ojson units;
    units["speed"] = std::string(unit_label(Dimension::speed, us));
    units["max_real_part"] = "1/s";
    for (const auto input : {TrackInput::alignment, TrackInput::crosslevel}) {
        ojson col;
        for (int c = 0; c < kSpectra; ++c)
            col[column_name(c)] = std::string(unit_label(rms_dimension(input, c), us));
        units["rms"][input == TrackInput::alignment ? "alignment" : "crosslevel"] = std::move(col);
    }
    j["units"] = std::move(units);
    j["files"] = {"cases.jsonl", "summary.csv"};
    return j;
}

void run_sweep_command(const SweepArgs& args) {
    const auto [shard_index, shard_count] = parse_shard(args.shard);
    const RunConfig config = load_run_config(args.config);
    for (const auto& w : config.warnings)
        fmt::print(stderr, "fr9dof: {}: warning: {}\n", config.source.string(), w);
    const SweepDefinition def = SweepReader(config).read();
    {  // every problem of every variant before any output exists
        auto problems = sweep_problems(config.vehicle, config.track, def);
        if (!problems.empty()) throw InvalidParameter(std::move(problems));
    }

    fs::path outdir = args.outdir;
    if (outdir.empty()) outdir = fs::path(config.source.stem().string() + "-sweep");
    std::error_code ec;
    fs::create_directories(outdir, ec);
    if (ec)
        throw CliError(ExitCode::cant_create, outdir.string(),
                       "cannot create folder: " + ec.message());

    SweepOptions options;
    options.threads = args.threads;
    options.shard_index = shard_index;
    options.shard_count = shard_count;

    const UnitSystem us = config.unit_system;
    StreamedFile cases(outdir / "cases.jsonl");
    StreamedFile summary_csv(outdir / "summary.csv");
    summary_csv.stream() << csv_header(def, us);

    const auto t0 = std::chrono::steady_clock::now();
    const SweepSummary summary =
        run_sweep(config.vehicle, config.track, config.f_hz, config.analysis, def, options,
                  [&](const SweepCaseResult& r) {
                      cases.stream() << case_line(r, def, us).dump() << '\n';
                      summary_csv.stream() << csv_row(r, def, us);
                      cases.check();
                      summary_csv.check();
                  });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    cases.close();
    summary_csv.close();
    cases.commit();
    summary_csv.commit();
    write_file_atomically(outdir / "sweep.json",
                          describe(config, def, summary, shard_index, shard_count).dump(2) + "\n");

    fmt::print(
        "sweep: {} of {} cases (shard {}/{}), {} frequencies, {} threads, {:.2f} s, "
        "{} unstable, {} failed -> {}\n",
        summary.cases_run, summary.cases_total, shard_index + 1, shard_count, config.f_hz.size(),
        summary.threads, seconds, summary.unstable, summary.failed, outdir.string());
}

}  // namespace

void register_sweep_command(CLI::App& app) {
    auto args = std::make_shared<SweepArgs>();
    auto* sub = app.add_subcommand(
        "sweep",
        "Run a parameter study: speeds x named parameters (the config's \"sweep\" object), on all "
        "cores; writes cases.jsonl, summary.csv and sweep.json");
    sub->add_option("config", args->config, "JSON config with a \"sweep\" object (docs/batch.md)")
        ->required();
    sub->add_option("--threads", args->threads, "worker threads (default 0: all cores)");
    sub->add_option("--shard", args->shard,
                    "K/N: run only the cases with index % N == K-1 (batch jobs; default 1/1)");
    sub->add_option("-o,--outdir", args->outdir, "output folder (default CONFIGNAME-sweep)");
    sub->callback([args] { run_sweep_command(*args); });
}

}  // namespace fr9dof::cli
