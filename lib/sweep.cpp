// Parameter sweeps (include/fr9dof/sweep.hpp): case enumeration, validation of every
// variant, and the parallel runner that delivers results in case order.
//
// Determinism: a case is a pure function of (base parameters, sweep, index, grid,
// options); it is computed by analyse_speed() alone (and, with SweepOptions::ride, by
// extended_responses() of that result), on whichever thread takes it, and
// nothing is accumulated across cases. So the bits of a result do not depend on the
// thread count, the scheduling or the shard, and they are analyse_speed()'s own.
#include "fr9dof/sweep.hpp"


#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "fr9dof/error.hpp"
#include "fr9dof/frequency_grid.hpp"
#include "fr9dof/track_table.hpp"
#include "detail/analysis_work.hpp"
#include "detail/parallel.hpp"
#include "detail/text.hpp"

namespace fr9dof {
namespace {

/// Cap on the problems sweep_problems() lists (a bad axis over a big sweep repeats itself).
constexpr std::size_t kMaxProblems = 200;

/// Where an axis path points: a vehicle field, a track field or an input of the creep form.
struct FieldAccess {
    double& (*vehicle)(VehicleParams&) = nullptr;
    double& (*track)(TrackPsdParams&) = nullptr;
    double& (*form)(CreepForm&) = nullptr;
    bool creep_coefficient = false;  ///< a vehicle field that is one of F11, F12, F22, F33
    bool kalker_only = false;        ///< a creep form input of the "kalker" form only
};

bool is_creep_coefficient(double& (*ref)(VehicleParams&)) {
    VehicleParams probe{};
    const double* address = &ref(probe);
    return address == &probe.creep.lateral || address == &probe.creep.lateral_spin ||
           address == &probe.creep.spin || address == &probe.creep.longitudinal;
}

std::optional<FieldAccess> find_field(const std::string& path) {
    for (const auto& f : parameter_fields())
        if (f.path == path) return FieldAccess{f.ref, nullptr, nullptr, is_creep_coefficient(f.ref)};
    for (const auto& f : track_fields())
        if (f.path == path) return FieldAccess{nullptr, f.ref};
    if (const CreepFormField* c = find_creep_form_field(path))
        return FieldAccess{nullptr, nullptr, c->ref, false, c->kalker_only};
    return std::nullopt;
}

/// The axes with their paths resolved; unknown paths stay unresolved (nullopt).
struct ResolvedAxis {
    const SweepAxis* axis = nullptr;
    std::vector<std::optional<FieldAccess>> fields;
};

std::vector<ResolvedAxis> resolve(const SweepDefinition& sweep) {
    std::vector<ResolvedAxis> out;
    out.reserve(sweep.axes.size());
    for (const auto& axis : sweep.axes) {
        ResolvedAxis r;
        r.axis = &axis;
        for (const auto& path : axis.paths) r.fields.push_back(find_field(path));
        out.push_back(std::move(r));
    }
    return out;
}

/// The stages of a case (sweep.hpp): the car and track, the creep form's inputs, the
/// coefficients the form derived.
enum class Stage { car, form, coefficients };

void apply(const ResolvedAxis& r, double v, Stage stage, bool derived, VehicleParams& car,
           TrackPsdParams& track, CreepForm* form) {
    for (const auto& field : r.fields) {
        FR9DOF_CHECK(field.has_value(), "sweep axis '" + r.axis->name + "': unknown path");
        double* target = nullptr;
        if (field->form != nullptr) {
            if (stage != Stage::form || form == nullptr) continue;
            target = &field->form(*form);
        } else if (derived && field->creep_coefficient) {
            if (stage != Stage::coefficients) continue;
            target = &field->vehicle(car);
        } else {
            if (stage != Stage::car) continue;
            target = field->vehicle ? &field->vehicle(car) : &field->track(track);
        }
        if (r.axis->kind == AxisKind::scale)
            *target *= v;
        else
            *target = v;
    }
}

/// The car and track of the variant with value indices `idx`, in the order of sweep.hpp's
/// file comment. @throws InvalidParameter when the case's creep form inputs are bad
void build_variant(const VehicleParams& base_vehicle, const TrackPsdParams& base_track,
                   const std::vector<ResolvedAxis>& axes, const SweepDefinition& sweep,
                   const std::vector<std::size_t>& idx, VehicleParams& car,
                   TrackPsdParams& track) {
    car = base_vehicle;
    track = base_track;
    const bool derived = sweep.creep.has_value();
    for (std::size_t k = 0; k < axes.size(); ++k)
        apply(axes[k], sweep.axes[k].values[idx[k]], Stage::car, derived, car, track, nullptr);
    if (!derived) return;
    CreepForm form = *sweep.creep;
    if (form.static_wheel_load) {  // the case's car's, before the axes on the form's inputs
        form.wheel_load = static_wheel_load(car, form.gravity);
        form.static_wheel_load = false;
    }
    for (std::size_t k = 0; k < axes.size(); ++k)
        apply(axes[k], sweep.axes[k].values[idx[k]], Stage::form, derived, car, track, &form);
    car.creep = derive_creep(form, car);
    for (std::size_t k = 0; k < axes.size(); ++k)
        apply(axes[k], sweep.axes[k].values[idx[k]], Stage::coefficients, derived, car, track,
              nullptr);
}

/// Number of variants (product of the axes' sizes), or nullopt on overflow.
std::optional<std::size_t> variant_count(const SweepDefinition& sweep) {
    std::size_t n = 1;
    for (const auto& axis : sweep.axes) {
        const std::size_t k = axis.values.size();
        if (k != 0 && n > std::numeric_limits<std::size_t>::max() / k) return std::nullopt;
        n *= k;
    }
    return n;
}

/// Value indices of variant v (row major, first axis slowest).
std::vector<std::size_t> variant_indices(const SweepDefinition& sweep, std::size_t v) {
    std::vector<std::size_t> idx(sweep.axes.size(), 0);
    for (std::size_t k = sweep.axes.size(); k-- > 0;) {
        const std::size_t n = sweep.axes[k].values.size();
        idx[k] = v % n;
        v /= n;
    }
    return idx;
}

std::string problems_text(const InvalidParameter& e) {
    std::string text;
    for (const auto& p : e.problems()) {
        if (!text.empty()) text += "; ";
        text += p.field + ": value " + detail::number_text(p.value) + " " + p.rule;
    }
    return text.empty() ? std::string(e.what()) : text;
}

SweepCaseResult failed_result(SweepCaseResult r, std::string message) {
    r.alignment_rms.fill(kNaN);
    r.crosslevel_rms.fill(kNaN);
    r.alignment_cutoff_share.fill(kNaN);
    r.crosslevel_cutoff_share.fill(kNaN);
    r.ride.clear();
    r.error = std::move(message);
    return r;
}

/// One case, start to end: analyse_speed() on the case's parameters, of which the RMS
/// values, cutoff shares, stability flag and warnings are kept (the per-frequency tables
/// are dropped); with `ride`, extended_responses() of that result, of which the body
/// points' ride values are kept. fr9dof errors become the result's error; other exceptions propagate.
/// `scratch` is the calling thread's: its result's tables are reused from case to case, its
/// spectra hold the base tables (set by the caller) and get the case's constants.
/// What a thread reuses from case to case: the result's tables, and the spectra (the base
/// tables, copied once per thread; a case sets only the constants).
struct Scratch {
    SpeedResult result;
    TrackSpectra track;
};

SweepCaseResult compute_case(const VehicleParams& base_vehicle, const TrackSpectra& base_track,
                             const std::vector<ResolvedAxis>& axes, const SweepDefinition& sweep,
                             const std::vector<double>& f_hz, const AnalysisOptions& analysis,
                             const std::optional<ExtendedOptions>& ride, std::size_t index,
                             Scratch& scratch) {
    SpeedResult& s = scratch.result;
    SweepCaseResult r;
    r.index = index;
    const std::size_t n_speeds = sweep.speeds.size();
    r.speed = sweep.speeds[index % n_speeds];
    r.value_index = variant_indices(sweep, index / n_speeds);
    for (std::size_t k = 0; k < axes.size(); ++k)
        r.axis_values.push_back(sweep.axes[k].values[r.value_index[k]]);
    VehicleParams car;
    try {
        build_variant(base_vehicle, base_track.constants, axes, sweep, r.value_index, car,
                      scratch.track.constants);
        // The tables only for the ride indices; no rcond is kept, so the guard certifies.
        detail::SpeedWork work;
        work.tables = ride.has_value();
        work.certify_guard = true;
        detail::analyse_speed_work(car, scratch.track, r.speed, f_hz, analysis, s, work);
        if (ride) r.ride = std::move(extended_responses(s, *ride).body_points);
        r.alignment_rms = s.alignment.rms;
        r.crosslevel_rms = s.crosslevel.rms;
        r.alignment_cutoff_share = s.alignment.cutoff_share;
        r.crosslevel_cutoff_share = s.crosslevel.cutoff_share;
        r.stability = std::move(s.stability);
        r.warnings = std::move(s.warnings);
    } catch (const InvalidParameter& e) {
        return failed_result(std::move(r), problems_text(e));
    } catch (const Error& e) {
        return failed_result(std::move(r), e.what());
    }
    return r;
}

void count(SweepSummary& summary, const SweepCaseResult& r) {
    ++summary.cases_run;
    if (!r.error.empty()) ++summary.failed;
    if (r.stability.checked && !r.stability.stable) ++summary.unstable;
}


}  // namespace

SweepAxis scale_axis(const std::string& path, std::vector<double> factors) {
    return SweepAxis{path, {path}, AxisKind::scale, std::move(factors)};
}

SweepAxis value_axis(const std::string& path, std::vector<double> values_si) {
    return SweepAxis{path, {path}, AxisKind::value, std::move(values_si)};
}

SweepAxis creep_scale_axis(std::vector<double> factors) {
    // Find the four creep coefficients in parameter_fields() by the address they refer to,
    // so that this does not depend on how their paths are spelled.
    VehicleParams probe{};
    const std::array<const double*, 4> creep = {&probe.creep.lateral, &probe.creep.lateral_spin,
                                                &probe.creep.spin, &probe.creep.longitudinal};
    std::vector<std::string> paths(creep.size());
    for (const auto& f : parameter_fields()) {
        const double* address = &f.ref(probe);
        for (std::size_t i = 0; i < creep.size(); ++i)
            if (address == creep[i]) paths[i] = std::string(f.path);
    }
    for (const auto& p : paths)
        FR9DOF_CHECK(!p.empty(),
                     "internal: a creep coefficient is missing from parameter_fields()");
    return SweepAxis{"creep_scale", std::move(paths), AxisKind::scale, std::move(factors)};
}

std::size_t case_count(const SweepDefinition& sweep) {
    const auto variants = variant_count(sweep);
    const std::size_t n = sweep.speeds.size();
    if (!variants || (n != 0 && *variants > std::numeric_limits<std::size_t>::max() / n))
        throw InvalidParameter({{"sweep", kNaN, "has more cases than a size_t can count"}});
    return *variants * n;
}

SweepCase sweep_case(const VehicleParams& base_vehicle, const TrackSpectra& base_track,
                     const SweepDefinition& sweep, std::size_t index) {
    const std::size_t total = case_count(sweep);
    if (index >= total)
        throw InvalidParameter(
            {{"case index", double(index), "must be < the case count " + std::to_string(total)}});
    const auto axes = resolve(sweep);
    for (const auto& r : axes)
        for (std::size_t i = 0; i < r.fields.size(); ++i)
            if (!r.fields[i])
                throw InvalidParameter({{"axis " + r.axis->name + ": " + r.axis->paths[i],
                                         kNaN, "is not a parameter path"}});
    SweepCase c;
    c.index = index;
    c.speed = sweep.speeds[index % sweep.speeds.size()];
    c.value_index = variant_indices(sweep, index / sweep.speeds.size());
    for (std::size_t k = 0; k < axes.size(); ++k)
        c.axis_values.push_back(sweep.axes[k].values[c.value_index[k]]);
    c.track = base_track;  // the tables as they are; the constants get the case's axes
    build_variant(base_vehicle, base_track.constants, axes, sweep, c.value_index, c.vehicle,
                  c.track.constants);
    return c;
}

std::vector<ParameterProblem> sweep_problems(const VehicleParams& base_vehicle,
                                             const TrackSpectra& base_track,
                                             const SweepDefinition& sweep) {
    std::vector<ParameterProblem> problems;
    if (sweep.speeds.empty()) problems.push_back({"speeds", kNaN, "must list at least one speed"});
    for (std::size_t i = 0; i < sweep.speeds.size(); ++i) {
        const double v = sweep.speeds[i];
        if (!(std::isfinite(v) && v > 0))
            problems.push_back({"speeds[" + std::to_string(i) + "]", v, "must be finite and > 0 [m/s]"});
    }
    const auto axes = resolve(sweep);
    bool axes_ok = true;
    for (std::size_t k = 0; k < sweep.axes.size(); ++k) {
        const SweepAxis& axis = sweep.axes[k];
        const std::string name = axis.name.empty() ? "axes[" + std::to_string(k) + "]" : axis.name;
        if (axis.paths.empty()) {
            problems.push_back({name, kNaN, "must change at least one parameter"});
            axes_ok = false;
        }
        for (std::size_t i = 0; i < axis.paths.size(); ++i) {
            const auto& field = axes[k].fields[i];
            if (!field) {
                problems.push_back(
                    {name + ": " + axis.paths[i], kNaN,
                     "is not a parameter path (parameter_fields(), track_fields(), "
                     "creep_form_fields())"});
                axes_ok = false;
            } else if (field->form != nullptr && !sweep.creep) {
                problems.push_back(
                    {name + ": " + axis.paths[i], kNaN,
                     "is an input of a creep form, but F11..F33 are given as numbers (no "
                     "SweepDefinition::creep): derive them from a form to vary its inputs"});
                axes_ok = false;
            } else if (field->form != nullptr && field->kalker_only &&
                       sweep.creep->theory != CreepForm::Theory::kalker) {
                problems.push_back({name + ": " + axis.paths[i], kNaN,
                                    "is an input of the Kalker creep form only, and the form is "
                                    "the manual's eqs. 9-12"});
                axes_ok = false;
            } else if (field->creep_coefficient && sweep.creep && axis.kind == AxisKind::value) {
                problems.push_back(
                    {name + ": " + axis.paths[i], kNaN,
                     "is derived by the creep form: a value would contradict it (vary the "
                     "form's inputs, or scale the derived coefficients)"});
                axes_ok = false;
            } else if (field->track != nullptr) {
                if (const std::string tables = tables_replacing(base_track, axis.paths[i]);
                    !tables.empty()) {
                    problems.push_back(
                        {name + ": " + axis.paths[i], kNaN,
                         "enters only the spectra that " + tables +
                             " replace: the axis would change nothing (sweep a constant of an "
                             "input without a table, or give that input eq. 15-16 instead of "
                             "its table)"});
                    axes_ok = false;
                }
            }
        }
        if (axis.values.empty()) {
            problems.push_back({name, kNaN, "must list at least one value"});
            axes_ok = false;
        }
        for (std::size_t i = 0; i < axis.values.size(); ++i) {
            if (!std::isfinite(axis.values[i])) {
                problems.push_back(
                    {name + "[" + std::to_string(i) + "]", axis.values[i], "must be finite"});
                axes_ok = false;
            }
        }
    }
    const auto variants = variant_count(sweep);
    if (!variants) {
        problems.push_back({"sweep", kNaN, "has more cases than a size_t can count"});
        return problems;
    }
    // The tables do not change from variant to variant: their rules once, unlabelled.
    if (base_track.alignment)
        for (auto& p : base_track.alignment->problems("track/alignment_table"))
            problems.push_back(std::move(p));
    if (base_track.crosslevel)
        for (auto& p : base_track.crosslevel->problems("track/crosslevel_table"))
            problems.push_back(std::move(p));
    if (!axes_ok) return problems;  // variants cannot be built

    for (std::size_t v = 0; v < *variants && problems.size() < kMaxProblems; ++v) {
        const auto idx = variant_indices(sweep, v);
        std::string label;
        for (std::size_t k = 0; k < axes.size(); ++k)
            label += (label.empty() ? "" : ", ") + sweep.axes[k].name + "=" +
                     detail::number_text(sweep.axes[k].values[idx[k]]);
        VehicleParams car;
        TrackPsdParams track;
        std::vector<ParameterProblem> found;
        try {
            build_variant(base_vehicle, base_track.constants, axes, sweep, idx, car, track);
            found = car.problems();
        } catch (const InvalidParameter& e) {
            // The creep form's inputs of the variant; `car` and `track` are the variant's
            // but for F11..F33, so a bad mass behind a bad static wheel load is named too.
            found = car.problems();
            found.insert(found.end(), e.problems().begin(), e.problems().end());
        }
        const auto track_found = track.problems();
        found.insert(found.end(), track_found.begin(), track_found.end());
        for (auto& p : found) {
            if (!label.empty()) p.field = label + ": " + p.field;
            problems.push_back(std::move(p));
            if (problems.size() >= kMaxProblems) break;
        }
    }
    if (problems.size() >= kMaxProblems)
        problems.push_back(
            {"sweep", kNaN,
             "more problems not listed (first " + std::to_string(kMaxProblems) + " shown)"});
    return problems;
}

std::vector<ParameterProblem> SweepOptions::problems() const {
    std::vector<ParameterProblem> problems;
    if (shard_count == 0)
        problems.push_back({"shard_count", 0.0, "must be >= 1"});
    else if (shard_index >= shard_count)
        problems.push_back({"shard_index", double(shard_index),
                            "must be < shard_count " + std::to_string(shard_count)});
    for (auto& p : analysis.problems()) {
        p.field = "analysis." + p.field;
        problems.push_back(std::move(p));
    }
    if (ride)
        for (auto& p : ride->problems()) {
            p.field = "ride." + p.field;
            problems.push_back(std::move(p));
        }
    return problems;
}

SweepSummary run_sweep(const VehicleParams& base_vehicle, const TrackSpectra& base_track,
                       const std::vector<double>& f_hz, const SweepDefinition& sweep,
                       const SweepOptions& options, const SweepCallback& on_result) {
    const AnalysisOptions& analysis = options.analysis;
    {
        auto problems = sweep_problems(base_vehicle, base_track, sweep);
        for (auto& p : options.problems()) problems.push_back(std::move(p));
        if (!problems.empty()) throw InvalidParameter(std::move(problems));
    }
    validate_grid(f_hz);
    // Every sweep speed's band inside the tables, checked once for all cases before any runs.
    if (auto gaps = table_coverage_problems(base_track, sweep.speeds, f_hz, kMaxProblems);
        !gaps.empty())
        throw InvalidParameter(std::move(gaps));

    SweepSummary summary;
    summary.cases_total = case_count(sweep);
    const std::size_t stride = options.shard_count;
    const std::size_t first = options.shard_index;
    // Cases of the shard: first, first + stride, ... ; m of them.
    const std::size_t m =
        summary.cases_total > first ? (summary.cases_total - first - 1) / stride + 1 : 0;
    const auto axes = resolve(sweep);
    auto run_one = [&](std::size_t j, Scratch& scratch) {
        return compute_case(base_vehicle, base_track, axes, sweep, f_hz, analysis, options.ride,
                            first + j * stride, scratch);
    };

    unsigned threads = detail::thread_count(options.threads);
    if (m < threads) threads = static_cast<unsigned>(std::max<std::size_t>(1, m));
    summary.threads = threads;

    if (threads == 1) {
        Scratch scratch{SpeedResult{}, base_track};
        for (std::size_t j = 0; j < m; ++j) {
            const SweepCaseResult r = run_one(j, scratch);
            count(summary, r);
            if (on_result) on_result(r);
        }
        return summary;
    }

    // Workers take case numbers j in increasing order, but never more than `window` ahead
    // of the next one to deliver; finished results wait in slot j % window. The calling
    // thread delivers them in order, and computes cases itself while it waits.
    const std::size_t window =
        std::max<std::size_t>(options.max_pending != 0 ? options.max_pending : 4u * threads, 1);
    std::vector<std::optional<SweepCaseResult>> slots(window);
    std::mutex mutex;
    std::condition_variable work_cv;     // a worker may take more work / must stop
    std::condition_variable deliver_cv;  // a result is ready / a worker failed
    std::size_t next_j = 0;              // next case number to take
    std::size_t delivered = 0;           // cases delivered so far
    bool stop = false;
    std::exception_ptr failure;

    auto worker = [&] {
        Scratch scratch{SpeedResult{}, base_track};
        for (;;) {
            std::size_t j;
            {
                std::unique_lock<std::mutex> lock(mutex);
                work_cv.wait(lock,
                             [&] { return stop || next_j >= m || next_j < delivered + window; });
                if (stop || next_j >= m) return;
                j = next_j++;
            }
            try {
                SweepCaseResult r = run_one(j, scratch);
                std::lock_guard<std::mutex> lock(mutex);
                slots[j % window] = std::move(r);
                // The deliverer waits for case `delivered` only: waking it for any other
                // case would cost a context switch per case on a machine whose cores the
                // workers fill.
                if (j == delivered) deliver_cv.notify_one();
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!failure) failure = std::current_exception();
                stop = true;
                work_cv.notify_all();
                deliver_cv.notify_one();
                return;
            }
        }
    };

    {
        auto stop_all = [&] {
            std::lock_guard<std::mutex> lock(mutex);
            stop = true;
            work_cv.notify_all();
        };
        // threads - 1 workers; the calling thread is the last one: it computes cases
        // too whenever the next result to deliver is not ready yet, so no thread sits
        // idle waiting and none is woken per case (a context switch per case otherwise).
        // The pool joins its workers when it goes out of scope, after stop_all().
        detail::WorkerThreads pool(threads - 1, worker);
        summary.threads = pool.size() + 1;
        try {
            Scratch scratch{SpeedResult{}, base_track};
            while (delivered < m) {
                std::unique_lock<std::mutex> lock(mutex);
                if (failure) break;
                if (slots[delivered % window]) {
                    SweepCaseResult r = std::move(*slots[delivered % window]);
                    slots[delivered % window].reset();
                    ++delivered;
                    work_cv.notify_all();
                    lock.unlock();
                    count(summary, r);
                    if (on_result) on_result(r);
                    continue;
                }
                if (next_j < m && next_j < delivered + window) {
                    const std::size_t j = next_j++;
                    lock.unlock();
                    std::optional<SweepCaseResult> r;
                    try {
                        r = run_one(j, scratch);
                    } catch (...) {
                        lock.lock();
                        if (!failure) failure = std::current_exception();
                        break;
                    }
                    lock.lock();
                    slots[j % window] = std::move(r);
                    continue;
                }
                deliver_cv.wait(lock, [&] { return failure || slots[delivered % window]; });
            }
        } catch (...) {
            stop_all();
            throw;  // the pool joins the workers first
        }
        stop_all();
    }
    if (failure) std::rethrow_exception(failure);
    return summary;
}

}  // namespace fr9dof
