// The published FR9DOF sample run (manual chapter 4: open hopper car, 40 ft/s) against
// the "fr9dof" formulation: matrices to the printed 3 digits, every PSD column (median
// relative error < 0.1 %, >= 95 % of each table's cells within 1 %), all 32 RMS values
// within one unit of the printed third digit.
#include <catch2/catch.hpp>
#include <cmath>

#include "fr9dof/fr9dof.hpp"
#include "support/approx.hpp"
#include "support/reference.hpp"

using namespace fr9dof;
using fr9dof::test::column_stats;
using fr9dof::test::read_numeric;

namespace {

constexpr double kSpeedUs = 40.0;  // [ft/s]

struct Sample {
    std::vector<double> grid;  // the printed FREQ column [Hz]
    SpeedResult result;
};

const Sample& sample() {
    static const Sample s = [] {
        Sample out;
        const auto t = read_numeric("psd_alignment.csv");
        for (Eigen::Index k = 0; k < t.values.rows(); ++k) out.grid.push_back(t.values(k, 0));
        AnalysisOptions opt;
        opt.model = ModelOptions::for_formulation(Formulation::fr9dof);
        opt.check_stability = false;
        out.result = analyse_speed(sample_hopper_car(), TrackSpectra(sample_track()),
                                   to_si(kSpeedUs, Dimension::speed, UnitSystem::US), out.grid, opt);
        return out;
    }();
    return s;
}

double psd_to_us(int column, TrackInput input) {
    const Dimension d = column != kTrackInputColumn ? quantity_dimension(column)
                        : input == TrackInput::alignment ? Dimension::length
                                                          : Dimension::dimensionless;
    const double f = si_factor(d, UnitSystem::US);
    return 1.0 / (f * f);
}

// Checks one printed table; columns[i] is the quantity of printed column i+1.
void check_table(const std::string& file, const InputResponse& r, const std::vector<int>& columns) {
    const auto t = read_numeric(file);
    std::size_t cells = 0, within = 0;
    for (std::size_t i = 0; i < columns.size(); ++i) {
        const int q = columns[i];
        const Eigen::VectorXd model = as_eigen(r.psd).col(q) * psd_to_us(q, r.input);
        const auto s = column_stats(model, t.values.col(Eigen::Index(i + 1)));
        INFO(file << " column " << t.header[i + 1] << ": median relative error " << s.median_rel
                  << ", " << s.within << "/" << s.cells << " cells within 1 %");
        CHECK(s.median_rel < 1e-3);
        cells += s.cells;
        within += s.within;
    }
    INFO(file << ": " << within << "/" << cells << " cells within 1 %");
    CHECK(double(within) >= 0.95 * double(cells));
}

}  // namespace

TEST_CASE("sample run: K, C and M equal the printed matrices to 3 digits", "[sample][matrices]") {
    const VehicleModel& m = sample().result.model;
    const std::pair<const char*, const Matrix9*> mats[] = {
        {"K.csv", &m.stiffness}, {"C.csv", &m.damping}, {"M.csv", &m.mass}};
    for (const auto& [file, mat] : mats) {
        const auto printed = fr9dof::test::read_matrix9(file);
        for (int i = 0; i < 9; ++i)
            for (int j = 0; j < 9; ++j) {
                const double us = (*mat)(i, j) / matrix_entry_si_factor(i, j, UnitSystem::US);
                INFO(file << " (" << i + 1 << "," << j + 1 << "): model " << us << ", printed "
                          << printed(i, j));
                if (printed(i, j) == 0.0)
                    CHECK(std::abs(us) == 0.0);  // printed zeros are zeros
                else
                    CHECK(fr9dof::test::within_rel(fr9dof::test::round_sig(us, 3), printed(i, j), 1e-9, 0.0));
            }
    }
}

TEST_CASE("sample run: DOF PSD tables for alignment and crosslevel", "[sample][psd]") {
    const std::vector<int> dofs = {0, 1, 2, 3, 4, 5, 6, 7, 8};
    check_table("psd_alignment.csv", sample().result.alignment, dofs);
    check_table("psd_crosslevel.csv", sample().result.crosslevel, dofs);
}

TEST_CASE("sample run: contact and centerplate force PSD tables", "[sample][forces]") {
    const std::vector<int> cols = {kAxleForce0, kAxleForce0 + 1, kAxleForce0 + 2, kAxleForce0 + 3,
                                   kCenterplatePosition, kCenterplateForce};
    check_table("force_psd_alignment.csv", sample().result.alignment, cols);
    check_table("force_psd_crosslevel.csv", sample().result.crosslevel, cols);
}

TEST_CASE("sample run: the 32 printed RMS values", "[sample][rms]") {
    const auto table = fr9dof::test::read_csv(fr9dof::test::reference_path("rms.csv"));
    int checked = 0;
    for (const auto& row : table.rows) {
        const std::string& tab = row[0];
        const std::string& name = row[1];
        const double printed = std::stod(row[2]);
        const InputResponse& r = tab.find("alignment") != std::string::npos
                                     ? sample().result.alignment
                                     : sample().result.crosslevel;
        int q = -1;
        if (name.rfind("RMS(", 0) == 0) {
            const int k = std::stoi(name.substr(4));
            q = k == 10 ? kTrackInputColumn : k - 1;
        } else if (name.rfind("AXLE", 0) == 0) {
            q = kAxleForce0 + std::stoi(name.substr(4)) - 1;
        } else if (name == "CP_POSITION") {
            q = kCenterplatePosition;
        } else if (name == "CP_FORCE") {
            q = kCenterplateForce;
        }
        REQUIRE(q >= 0);
        const double model = r.rms[q] * std::sqrt(psd_to_us(q, r.input));
        // One unit of the printed third digit.
        const double unit = std::pow(10.0, std::floor(std::log10(std::abs(printed))) - 2);
        INFO(tab << " " << name << ": model " << model << ", printed " << printed);
        CHECK(std::abs(model - printed) <= unit * 1.0000001);
        ++checked;
    }
    CHECK(checked == 32);
}

TEST_CASE("sample run: fr9dof grid of the manual has 146 points up to 20.535 Hz", "[sample][grid]") {
    const auto f = fr9dof_grid(0.1, 40, 20.0);
    REQUIRE(f.size() == 146);
    const auto& printed = sample().grid;
    REQUIRE(printed.size() == 146);
    for (std::size_t k = 0; k < f.size(); ++k) // printed with 5 decimals; the original grid is single precision (2.1e-5 at the top)
        CHECK(fr9dof::test::within_rel(f[k], printed[k], 2.5e-5, 5.01e-6));
}
