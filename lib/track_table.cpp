// Tabulated track spectra (include/fr9dof/track_table.hpp, docs/model.md section 14).
#include "fr9dof/track_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "detail/text.hpp"
#include "fr9dof/units.hpp"

namespace fr9dof {

namespace {
}  // namespace

std::vector<ParameterProblem> PsdTable::problems(const std::string& field) const {
    std::vector<ParameterProblem> out;
    if (omega.size() != psd.size())
        out.push_back({field, double(psd.size()),
                       "needs one psd value per spatial frequency (" +
                           detail::number_text(omega.size()) + " frequencies)"});
    if (omega.size() < 2)
        out.push_back({field, double(omega.size()), "needs at least 2 points"});
    for (std::size_t i = 0; i < omega.size(); ++i) {
        const std::string at = field + "[" + detail::number_text(i) + "]";
        if (!(std::isfinite(omega[i]) && omega[i] > 0))
            out.push_back({at + ".omega", omega[i], "spatial frequency must be finite and > 0"});
        else if (i > 0 && !(omega[i] > omega[i - 1]))
            out.push_back({at + ".omega", omega[i],
                           "spatial frequencies must increase strictly (previous " +
                               detail::number_text(omega[i - 1]) + ")"});
    }
    for (std::size_t i = 0; i < psd.size(); ++i)
        if (!(std::isfinite(psd[i]) && psd[i] > 0))
            out.push_back({field + "[" + detail::number_text(i) + "].psd", psd[i],
                           "psd must be finite and > 0 (log-log interpolation)"});
    for (const TableTail* t : {&below, &above})
        if (t->kind == TableTail::Kind::power_law && !std::isfinite(t->exponent))
            out.push_back({field + (t == &below ? ".below" : ".above"), t->exponent,
                           "power-law exponent must be finite"});
    return out;
}

bool PsdTable::defined_at(double om) const noexcept {
    if (omega.empty() || !(om > 0)) return false;
    if (om < omega.front()) return below.kind == TableTail::Kind::power_law;
    if (om > omega.back()) return above.kind == TableTail::Kind::power_law;
    return true;
}

double PsdTable::operator()(double om) const noexcept {
    if (!defined_at(om)) return kNaN;
    if (om < omega.front()) return psd.front() * std::pow(om / omega.front(), below.exponent);
    if (om > omega.back()) return psd.back() * std::pow(om / omega.back(), above.exponent);
    // First point > om (om <= back, so i <= n - 1), the segment [i - 1, i].
    auto it = std::upper_bound(omega.begin(), omega.end(), om);
    std::size_t i = std::size_t(it - omega.begin());
    if (i >= omega.size()) return psd.back();  // om == back
    if (i == 0) return psd.front();
    const double x0 = std::log(omega[i - 1]), x1 = std::log(omega[i]);
    const double y0 = std::log(psd[i - 1]), y1 = std::log(psd[i]);
    const double t = (std::log(om) - x0) / (x1 - x0);
    return std::exp(y0 + t * (y1 - y0));
}

std::vector<ParameterProblem> TrackSpectra::problems() const {
    std::vector<ParameterProblem> out = constants.problems();
    if (alignment)
        for (auto& p : alignment->problems("track/alignment_table")) out.push_back(std::move(p));
    if (crosslevel)
        for (auto& p : crosslevel->problems("track/crosslevel_table")) out.push_back(std::move(p));
    return out;
}

double alignment_spatial_psd(const TrackSpectra& t, double om) {
    return t.alignment ? (*t.alignment)(om) : alignment_spatial_psd(t.constants, om);
}

double crosslevel_spatial_psd(const TrackSpectra& t, double om) {
    return t.crosslevel ? (*t.crosslevel)(om) : crosslevel_spatial_psd(t.constants, om);
}

double alignment_temporal_psd(const TrackSpectra& t, double V, double f_hz) {
    if (!t.alignment) return alignment_temporal_psd(t.constants, V, f_hz);
    return 2 * kPi / V * (*t.alignment)(2 * kPi * f_hz / V);
}

double crosslevel_temporal_psd(const TrackSpectra& t, double V, double f_hz, double c) {
    if (!t.crosslevel) return crosslevel_temporal_psd(t.constants, V, f_hz, c);
    return c * kPi / V * (*t.crosslevel)(2 * kPi * f_hz / V);
}

std::string tables_replacing(const TrackSpectra& t, std::string_view path) {
    // Which equation each constant enters (track_psd.hpp): eq. (15) A_a, Omega_c; eq. (16)
    // A_s, Omega_c, Omega_s. Found by the field's address, not by how its path is spelled.
    TrackPsdParams probe{};
    for (const auto& f : track_fields()) {
        if (f.path != path) continue;
        const double* address = &f.ref(probe);
        const bool in_15 = address == &probe.alignment_constant ||
                           address == &probe.rolloff_frequency;
        const bool in_16 = address == &probe.crosslevel_constant ||
                           address == &probe.rolloff_frequency ||
                           address == &probe.crosslevel_rolloff;
        if ((in_15 && !t.alignment) || (in_16 && !t.crosslevel)) return {};
        if (in_15 && in_16) return "track/alignment_table and track/crosslevel_table";
        return in_15 ? "track/alignment_table" : "track/crosslevel_table";
    }
    return {};
}

std::vector<TableGap> table_coverage_gaps(const TrackSpectra& t, const std::vector<double>& speeds,
                                          const std::vector<double>& f_hz) {
    std::vector<TableGap> gaps;
    if (!t.tabulated() || f_hz.empty()) return gaps;
    for (const bool crosslevel : {false, true}) {
        const std::optional<PsdTable>& table = crosslevel ? t.crosslevel : t.alignment;
        if (!table) continue;
        for (std::size_t i = 0; i < speeds.size(); ++i) {
            const double v = speeds[i];
            for (const bool lowest : {true, false}) {
                const double f = lowest ? f_hz.front() : f_hz.back();
                const double om = 2 * kPi * f / v;  // the analysis' arithmetic
                if (!table->defined_at(om)) gaps.push_back({crosslevel, i, v, lowest, f, om});
            }
        }
    }
    return gaps;
}

std::vector<ParameterProblem> table_coverage_problems(const TrackSpectra& t,
                                                      const std::vector<double>& speeds,
                                                      const std::vector<double>& f_hz,
                                                      std::size_t max_problems) {
    std::vector<ParameterProblem> problems;
    bool listing = true;  // whether the current speed's gaps are listed
    const TableGap* previous = nullptr;
    const auto gaps = table_coverage_gaps(t, speeds, f_hz);
    for (const TableGap& g : gaps) {
        if (previous == nullptr || previous->crosslevel != g.crosslevel ||
            previous->speed_index != g.speed_index)
            listing = problems.size() < max_problems;  // checked once per table and speed
        previous = &g;
        if (!listing) continue;
        const PsdTable& table = g.crosslevel ? *t.crosslevel : *t.alignment;
        problems.push_back(
            {"speeds[" + std::to_string(g.speed_index) + "]", g.speed,
             "[m/s]: its band needs the spectrum at 2 pi f / V = " + detail::number_text(g.omega) +
                 " rad/m (f = " + detail::number_text(g.f_hz) + " Hz), outside " + g.table() +
                 " [" + detail::number_text(table.omega.front()) + ", " +
                 detail::number_text(table.omega.back()) +
                 "] rad/m whose tail rule there is error: widen the table or give a "
                 "power-law tail"});
    }
    return problems;
}

PsdTable sample_table(double (*spatial_psd)(const TrackPsdParams&, double),
                      const TrackPsdParams& constants, double omega_min, double omega_max,
                      std::size_t points) {
    PsdTable t;
    const std::size_t n = std::max<std::size_t>(points, 2);
    t.omega.resize(n);
    t.psd.resize(n);
    const double l0 = std::log(omega_min), l1 = std::log(omega_max);
    for (std::size_t i = 0; i < n; ++i) {
        t.omega[i] = i == 0       ? omega_min
                     : i + 1 == n ? omega_max
                                  : std::exp(l0 + (l1 - l0) * double(i) / double(n - 1));
        t.psd[i] = spatial_psd(constants, t.omega[i]);
    }
    return t;
}

}  // namespace fr9dof
