// Embedding example: the sample hopper car at 40 ft/s in FR9DOF's formulation, with each
// of FR9DOF's defects corrected alone, and fully corrected. Prints the RMS values
// (US units) so that the effect of each correction can be read off (docs/model.md sec. 8).
//
//   example_compare_formulations            # table on stdout
#include <cmath>
#include <cstdio>
#include <fr9dof/fr9dof.hpp>
#include <string>
#include <vector>

using namespace fr9dof;

namespace {
double rms_us(const InputResponse& r, int q) {
    const Dimension d = q != kTrackInputColumn ? quantity_dimension(q)
                        : r.input == TrackInput::alignment ? Dimension::length
                                                            : Dimension::dimensionless;
    return r.rms[q] / si_factor(d, UnitSystem::US);
}
}  // namespace

int main() {
    const VehicleParams car = sample_hopper_car();  // [SI]
    const TrackPsdParams track = sample_track();
    const double speed = to_si(40.0, Dimension::speed, UnitSystem::US);
    const std::vector<double> grid = fr9dof_grid(0.1, 40, 20.0);

    struct Variant {
        std::string name;
        Corrections c;
    };
    std::vector<Variant> variants;
    const Corrections none = Corrections::for_formulation(Formulation::fr9dof);
    variants.push_back({"fr9dof", none});
    for (const auto& cf : correction_fields()) {  // each correction alone
        Corrections c = none;
        c.*cf.member = true;
        variants.push_back({std::string(cf.tag) + " " + std::string(cf.name).substr(0, 14), c});
    }
    variants.push_back({"corrected", Corrections::for_formulation(Formulation::corrected)});

    const int cols[] = {0, 2, 3, 6, 8, 9, 10, 11, 12, 13, 14};
    const char* labels[] = {"xTF", "thWF", "xTR", "xC", "phiC", "F1", "F2", "F3", "F4", "CPpos", "CPF"};
    for (TrackInput in : {TrackInput::alignment, TrackInput::crosslevel}) {
        std::printf("\n%s input, RMS (ft, rad, lb):\n%-20s", in == TrackInput::alignment ? "alignment" : "crosslevel", "variant");
        for (const char* l : labels) std::printf(" %9s", l);
        std::printf("\n");
        double base[11] = {};
        for (std::size_t v = 0; v < variants.size(); ++v) {
            AnalysisOptions opt;
            opt.model.corrections = variants[v].c;
            opt.check_stability = false;
            const SpeedResult r = analyse_speed(car, TrackSpectra(track), speed, grid, opt);
            const InputResponse& ir = in == TrackInput::alignment ? r.alignment : r.crosslevel;
            std::printf("%-20s", variants[v].name.c_str());
            for (int k = 0; k < 11; ++k) {
                const double x = rms_us(ir, cols[k]);
                if (v == 0) {
                    base[k] = x;
                    std::printf(" %9.3e", x);
                } else {
                    std::printf(" %+8.1f%%", 100.0 * (x / base[k] - 1.0));
                }
            }
            std::printf("\n");
        }
    }
    return 0;
}
