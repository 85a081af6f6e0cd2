// report.txt: the run laid out like the FR9DOF listing (manual, "PROGRAM OUTPUT" items
// 1-12 and the FORMAT statements of the listing), in the config's unit system:
//   label; parameter echo (MASS ... TRACK PROPERTIES) with symbol, description, value
//   (E10.4) and unit; formulation and corrections; then for each speed: VELOCITY=,
//   K-, C-, M-MATRIX (E9.3), the alignment PSD table (PSD(1)..PSD(9), E10.4) and RMS(1..10)
//   (E9.3), the same for crosslevel, the force PSD tables (AXLE 1..4, centerplate force
//   lateral position and magnitude) and force RMS values for both inputs; then the
//   warnings of the speed. Each table has a units line (FR9DOF printed none).
// Numbers use FR9DOF's E format with a leading zero ("0.1102E+04", "-0.480E+05"); zeros
// print as "0.0" as in the listing.
#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <iterator>
#include <string>

#include "../input/input.hpp"  // upper
#include "output_detail.hpp"

namespace fr9dof::io {
using namespace detail;  // this file implements both

namespace detail {

namespace {

std::string upper(std::string_view s) {
    std::string u(s);
    std::transform(u.begin(), u.end(), u.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return u;
}

/// "PSD(1), PSD(4), PSD(7): ft^2/Hz; PSD(2), ...: rad^2/Hz" (columns grouped by unit).
std::string units_line(const std::vector<std::pair<std::string, std::string>>& columns) {
    std::vector<std::pair<std::string, std::vector<std::string>>> groups;  // unit, labels
    for (const auto& column : columns) {
        const std::string& label = column.first;
        const std::string& unit = column.second;  // a structured binding: C++20 to capture
        auto it = std::find_if(groups.begin(), groups.end(),
                               [&](const auto& g) { return g.first == unit; });
        if (it == groups.end()) {
            groups.push_back({unit, {label}});
        } else {
            it->second.push_back(label);
        }
    }
    std::string out = " UNITS: ";
    for (std::size_t g = 0; g < groups.size(); ++g) {
        if (g > 0) out += "; ";
        for (std::size_t i = 0; i < groups[g].second.size(); ++i) {
            if (i > 0) out += ", ";
            out += groups[g].second[i];
        }
        out += " " + groups[g].first;
    }
    return out;
}

std::string humanise(std::string_view name) {
    std::string s(name);
    std::replace(s.begin(), s.end(), '_', ' ');
    return s;
}

class Report {
public:
    Report(const Study& config, const std::vector<SpeedResult>& results)
        : c_(config),
          r_(results),
          s_(config.unit_system),
          tables_(config.outputs.tables_for(results.size())) {
        // About 800 bytes per frequency and speed (4 tables), plus the matrices.
        std::size_t points = 0;
        for (const auto& r : results) points += r.f_hz.size();
        out_.reserve(8192 + results.size() * 8192 + (tables_ ? points * 820 : 0));
    }

    std::string render() {
        header();
        parameters();
        for (std::size_t k = 0; k < r_.size(); ++k) speed(k);
        summary();
        return out_;
    }

private:
    template <class... Args>
    void line(fmt::format_string<Args...> f, Args&&... args) {
        fmt::format_to(std::back_inserter(out_), f, std::forward<Args>(args)...);
        out_ += '\n';
    }
    void blank(int n = 1) {
        for (int i = 0; i < n; ++i) out_ += '\n';
    }
    std::string speed_text(double v_si) const {
        return fmt::format("{:g} {}", speed_in_units(v_si, s_), unit_label(Dimension::speed, s_));
    }

    void header() {
        line("{}", std::string(100, '='));
        line("          {}", c_.label.empty() ? std::string("(no label)") : c_.label);
        line("{}", std::string(100, '='));
        blank();
        line(
            " fr9dof {}: linear forced lateral response of a 9-DOF freight car (after FRA's "
            "FR9DOF)",
            version_string());
        line(" INPUT:        {} ({}{})", c_.source.string(), c_.source_kind,
             c_.deck_axle_layout.empty() ? std::string() : ", cards 11-14 " + c_.deck_axle_layout);
        line(" UNIT SYSTEM:  {} ({})", to_string(s_),
             s_ == UnitSystem::US ? "slug, ft, lb, s, rad" : "kg, m, N, s, rad");
        const auto& m = c_.analysis.model;
        line(" FORMULATION:  {}{}", to_string(m.formulation()),
             m.formulation() == Formulation::fr9dof
                 ? " (as the original program computed it, defects included)"
                 : " (the original's defects removed; docs/model.md)");
        const auto& k = m.corrections;
        std::string on, off;
        for (const auto& cf : correction_fields())
            (k.*cf.member ? on : off) += " " + std::string(cf.tag) + " " + std::string(cf.name);
        line(" CORRECTIONS IN FORCE:{}", on.empty() ? std::string(" none") : on);
        line(" CORRECTIONS NOT APPLIED (FR9DOF behaviour kept):{}",
             off.empty() ? std::string(" none") : off);
        line(" GRAVITY:      {} {}", fortran_e(from_si(m.gravity, Dimension::acceleration, s_), 4),
             unit_label(Dimension::acceleration, s_));
        std::string grid;
        if (c_.grid.kind == "fr9dof") {
            grid = fmt::format("fr9dof (FSTART {:g} Hz, FSTEP {} per decade, FSTOP {:g} Hz)",
                               c_.grid.fstart_hz, c_.grid.points_per_decade, c_.grid.fstop_hz);
        } else {
            grid = c_.grid.kind;
        }
        if (!c_.f_hz.empty()) {
            grid += fmt::format(": {} points, {:.5f} to {:.5f} Hz", c_.f_hz.size(), c_.f_hz.front(),
                                c_.f_hz.back());
        }
        line(" FREQUENCIES:  {}", grid);
        std::string speeds;
        for (double v : c_.speeds) speeds += (speeds.empty() ? "" : ", ") + speed_text(v);
        line(" SPEEDS:       {}", speeds);
        line(" STABILITY CHECK: {}", c_.analysis.check_stability ? "on" : "off");
        for (const auto& w : c_.warnings) line(" CONFIG WARNING: {}", w);
        blank(2);
    }

    /// "GAM1" -> "GAM", "ALAM12" -> "ALAM": the family of a per-axle symbol.
    static std::string_view symbol_stem(std::string_view symbol) {
        while (symbol.size() > 1 && std::isdigit(static_cast<unsigned char>(symbol.back())))
            symbol.remove_suffix(1);
        return symbol;
    }

    void parameters() {
        std::string_view section, stem;
        for (const auto& f : parameter_fields()) {
            if (f.section != section) {
                if (!section.empty()) blank(2);
                section = f.section;
                line("{:25}{}", "", upper(section));
                blank(2);
            } else if (symbol_stem(f.symbol) != stem && upper(section) == "WHEEL CHARACTERISTICS") {
                blank();  // the listing separates GAM, BDEL, DELO and ALAM1 by a blank line
            }
            stem = symbol_stem(f.symbol);
            param_line(f.symbol, f.description, from_si(f.get(c_.vehicle), f.dimension, s_),
                       f.dimension);
        }
        blank(2);
        line("{:25}TRACK PROPERTIES", "");
        blank(2);
        for (const auto& f : track_fields())
            param_line(f.symbol, f.description, from_si(f.get(c_.track.constants), f.dimension, s_),
                       f.dimension);
        blank(2);
    }

    void param_line(std::string_view symbol, std::string_view description, double value,
                    Dimension d) {
        const std::string unit =
            d == Dimension::dimensionless ? std::string() : std::string(unit_label(d, s_));
        std::string text = fmt::format("     {:<8}{:<58}= {:>11} {}", symbol,
                                       "(" + upper(description) + ")", fortran_e(value, 4), unit);
        while (!text.empty() && text.back() == ' ') text.pop_back();
        line("{}", text);
    }

    void speed(std::size_t k) {
        const SpeedResult& r = r_[k];
        line("{}", std::string(100, '='));
        line("   VELOCITY= {:.2f} {}      (speed {} of {})", speed_in_units(r.speed, s_),
             unit_label(Dimension::speed, s_), k + 1, r_.size());
        if (!r.stability.checked) {
            line("   STABILITY: not checked (--no-stability-check or config)");
        } else if (r.stability.stable) {
            line("   STABILITY: stable (largest eigenvalue real part {} 1/s)",
                 fortran_e(r.stability.max_real_part, 4));
        } else {
            line("   *** UNSTABLE AT THIS SPEED (largest eigenvalue real part {} 1/s) ***",
                 fortran_e(r.stability.max_real_part, 4));
            line(
                "   *** The linear forced response below is printed anyway, but an unstable "
                "system has no stationary response: do not use it as one ***");
            for (const auto& mode : r.stability.unstable_modes) line("   unstable mode: {}", mode);
        }
        blank();
        matrix("K-MATRIX", r.model.stiffness, MatrixKind::stiffness);
        matrix("C-MATRIX", r.model.damping, MatrixKind::damping);
        matrix("M-MATRIX", r.model.mass, MatrixKind::mass);
        dof_table(r, r.alignment, TrackInput::alignment);
        dof_table(r, r.crosslevel, TrackInput::crosslevel);
        force_table(r, r.alignment, TrackInput::alignment);
        force_table(r, r.crosslevel, TrackInput::crosslevel);
        speed_warnings(r);
    }

    void matrix(const char* title, const Matrix9& m_si, MatrixKind kind) {
        blank();
        line(" {}", title);
        // FR9DOF's "K(i,j)" is the generalised force of equation i per unit coordinate j.
        line(
            " UNITS: row i = equation of DOF i, column j = DOF j (1,4,7 lateral [{}], "
            "others angles [rad]):",
            unit_label(Dimension::length, s_));
        line("        lateral/lateral {}; lateral/angle {}; angle/lateral {}; angle/angle {}",
             matrix_unit(kind, 0, 0, s_), matrix_unit(kind, 0, 1, s_), matrix_unit(kind, 1, 0, s_),
             matrix_unit(kind, 1, 1, s_));
        blank();
        const Matrix9 m = matrix_in_units(m_si, s_);
        for (int i = 0; i < kDofs; ++i) {
            std::string row = " ";
            for (int j = 0; j < kDofs; ++j) row += fmt::format(" {:>11}", fortran_e(m(i, j), 3));
            line("{}", row);
        }
    }

    std::string row_flag(const SpeedResult& r, std::size_t i) const {
        if (i >= r.rcond.size()) return "";
        if (r.rcond[i] < kSingularRcond) return "  *SINGULAR*";
        if (r.rcond[i] < c_.analysis.ill_conditioned_rcond) return "  *ILL-CONDITIONED*";
        return "";
    }

    void dof_table(const SpeedResult& r, const InputResponse& resp, TrackInput input) {
        const bool align = input == TrackInput::alignment;
        blank(2);
        line("{:21}{}", "",
             align ? "*****PSD VALUES FOR ALIGNMENT INPUTS*****"
                   : "**** PSD VALUES FOR CROSS LEVEL INPUT ****");
        blank();
        if (tables_) {
            std::vector<std::pair<std::string, std::string>> cols{{"FREQUENCY", "Hz"}};
            for (int q = 0; q < kDofs; ++q)
                cols.emplace_back(fmt::format("PSD({})", q + 1), quantity_psd_unit(q, s_));
            line("{}", units_line(cols));
            blank();
            std::string head = fmt::format("  {:>10}", "FREQUENCY");
            for (int q = 0; q < kDofs; ++q)
                head += fmt::format(" {:>11}", fmt::format("PSD ({})", q + 1));
            line("{}", head);
        } else {
            lean_note(r);
        }
        for (std::size_t i = 0; tables_ && i < r.f_hz.size(); ++i) {
            fmt::format_to(std::back_inserter(out_), "  {:>10.5f}", r.f_hz[i]);
            for (int q = 0; q < kDofs; ++q)
                fmt::format_to(std::back_inserter(out_), " {:>11}",
                               fortran_e(resp.psd(static_cast<Index>(i), q) *
                                             spectrum_from_si_multiplier(q, input, s_),
                                         4));
            line("{}", row_flag(r, i));
        }
        blank(2);
        line("       {}", align ? "RMS VALUES-ALIGNMENT INPUT" : "RMS VALUES-CROSS LEVEL INPUT");
        blank();
        const auto& names = quantity_names();
        for (int c = 0; c < kDofs; ++c) {
            line("   RMS ({}) = {:>10} {:<4}   {}", c + 1,
                 fortran_e(resp.rms[c] * rms_from_si_multiplier(c, input, s_), 3),
                 quantity_unit(c, s_), humanise(names[c]));
        }
        line("  RMS (10) = {:>10} {:<4}   track input ({})",
             fortran_e(
                 resp.rms[kTrackInputColumn] * rms_from_si_multiplier(kTrackInputColumn, input, s_),
                 3),
             track_input_unit(input, s_), align ? "alignment" : "crosslevel");
        line("  (band {:.5f} to {:.5f} Hz, trapezoid rule)", r.f_hz.empty() ? 0.0 : r.f_hz.front(),
             r.f_hz.empty() ? 0.0 : r.f_hz.back());
    }

    void force_table(const SpeedResult& r, const InputResponse& resp, TrackInput input) {
        const bool align = input == TrackInput::alignment;
        blank(2);
        line("{:45}{}", "",
             align ? "PSD VALUES FOR ALIGNMENT INPUT" : "PSD VALUES FOR CROSS LEVEL INPUT");
        blank();
        if (tables_) {
            std::vector<std::pair<std::string, std::string>> cols{{"FREQUENCY", "Hz"}};
            for (int a = 0; a < kAxles; ++a)
                cols.emplace_back(fmt::format("AXLE {}", a + 1),
                                  quantity_psd_unit(kAxleForce0 + a, s_));
            cols.emplace_back("LATERAL POSITION", quantity_psd_unit(kCenterplatePosition, s_));
            cols.emplace_back("LATERAL MAGNITUDE", quantity_psd_unit(kCenterplateForce, s_));
            line("{}", units_line(cols));
            blank();
            line("  {:>14}   {:<47}   {}", "FREQUENCY (HZ)", "LATERAL CONTACT FORCES",
                 "CENTERPLATE FORCE");
            line("  {:>14}   {:>11} {:>11} {:>11} {:>11}   {:>18} {:>18}", "", "AXLE 1",
                 "AXLE 2", "AXLE 3", "AXLE 4", "LATERAL POSITION", "LATERAL MAGNITUDE");
        } else {
            lean_note(r);
        }
        for (std::size_t i = 0; tables_ && i < r.f_hz.size(); ++i) {
            const auto row_i = static_cast<Index>(i);
            auto cell = [&](int q) {
                return fortran_e(resp.psd(row_i, q) * spectrum_from_si_multiplier(q, input, s_), 4);
            };
            line("  {:>14.3f}   {:>11} {:>11} {:>11} {:>11}   {:>18} {:>18}{}", r.f_hz[i],
                 cell(kAxleForce0), cell(kAxleForce0 + 1), cell(kAxleForce0 + 2),
                 cell(kAxleForce0 + 3), cell(kCenterplatePosition), cell(kCenterplateForce),
                 row_flag(r, i));
        }
        blank(2);
        line("       {}", align ? "RMS VALUES -ALIGNMENT INPUT" : "RMS VALUES-CROSS LEVEL INPUT");
        blank();
        line("      LATERAL CONTACT FORCES");
        blank();
        auto rms = [&](int q) {
            return fortran_e(resp.rms[q] * rms_from_si_multiplier(q, input, s_), 3);
        };
        for (int a = 0; a < kAxles; ++a)
            line("           AXLE {} ={:>10} {}", a + 1, rms(kAxleForce0 + a),
                 quantity_unit(kAxleForce0 + a, s_));
        blank();
        line("      LATERAL POSITION OF RESULTANT CENTERPLATE FORCE ={:>10} {}",
             rms(kCenterplatePosition), quantity_unit(kCenterplatePosition, s_));
        blank();
        line("      LATERAL FORCE AT THE CENTERPLATE ={:>10} {}", rms(kCenterplateForce),
             quantity_unit(kCenterplateForce, s_));
    }

    /// In place of a PSD table (a run of many speeds, docs/cli.md "Lean outputs").
    void lean_note(const SpeedResult& r) {
        std::size_t flagged = 0;
        for (std::size_t i = 0; i < r.f_hz.size(); ++i) flagged += row_flag(r, i).empty() ? 0 : 1;
        line("  ({} frequencies: the table is left out for a run of {} speeds; it is in "
             "results.json, and --outputs report,tables prints it{})",
             r.f_hz.size(), r_.size(),
             flagged ? fmt::format("; {} singular or ill-conditioned frequencies", flagged) : "");
    }

    void speed_warnings(const SpeedResult& r) {
        const auto w = effective_warnings(r);
        blank(2);
        if (w.empty()) {
            line("   NO WARNINGS AT {}", speed_text(r.speed));
        } else {
            line("   WARNINGS AT {}:", speed_text(r.speed));
            for (const auto& x : w) {
                line("     [{}] {}{}", x.code, x.message,
                     std::isfinite(x.frequency_hz) ? fmt::format(" (at {:.5f} Hz)", x.frequency_hz)
                                                   : std::string());
            }
        }
        blank();
    }

    void summary() {
        line("{}", std::string(100, '='));
        std::size_t n_warn = 0, n_unstable = 0;
        for (const auto& r : r_) {
            const auto w = effective_warnings(r);
            n_warn += w.size();
            if (r.stability.checked && !r.stability.stable) ++n_unstable;
        }
        line(" END OF RUN: {} speed{}, {} unstable, {} warning{}", r_.size(),
             r_.size() == 1 ? "" : "s", n_unstable, n_warn, n_warn == 1 ? "" : "s");
        if (n_warn > 0) {
            for (const auto& r : r_)
                for (const auto& x : effective_warnings(r))
                    line("   {}: [{}] {}", speed_text(r.speed), x.code, x.message);
        }
    }

    const Study& c_;
    const std::vector<SpeedResult>& r_;
    UnitSystem s_;
    bool tables_ = true;  // the per-frequency PSD tables (OutputSelection::tables_for)
    std::string out_;
};

}  // namespace

}  // namespace detail

std::string render_report(const Study& config, const std::vector<SpeedResult>& results) {
    return Report(config, results).render();
}

}  // namespace fr9dof::io
