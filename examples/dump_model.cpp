// Dumps the matrices of the sample hopper car's model at some speeds as JSON, for
// bench/numpy_reference.py (the vectorised NumPy implementation the benchmarks compare to).
//
//   example_dump_model [--speeds V1,V2,...] [--grid fr9dof | --grid log:N] > model.json
//
// Defaults: --speeds 12.192 (40 ft/s, the manual's sample run) --grid fr9dof
// (fr9dof_grid(0.1, 40, 20)); --grid log:N is log_grid(0.1, 20, N). Speeds in m/s.
//
// Per speed it writes M, C(V), K, the input matrices, the axle delay distances, the
// response quantities as a matrix polynomial in w (q = (R0 + w R1 + w^2 R2) x, found by
// probing response_quantities() with unit vectors, checked at other frequencies), and the
// RMS values analyse_speed() computes, so that the NumPy side can check its numbers.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fr9dof/eigen.hpp"  // Eigen views of the library's plain matrices
#include "fr9dof/fr9dof.hpp"

namespace {

using cd = std::complex<double>;
using ResponseMatrix = Eigen::Matrix<cd, fr9dof::kQuantities, fr9dof::kDofs>;

void print_real(const char* name, const Eigen::MatrixXd& m, bool comma = true) {
    std::printf("\"%s\": [", name);
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        std::printf("%s[", i ? ", " : "");
        for (Eigen::Index j = 0; j < m.cols(); ++j) std::printf("%s%.17g", j ? ", " : "", m(i, j));
        std::printf("]");
    }
    std::printf("]%s\n", comma ? "," : "");
}

void print_complex(const char* name, const ResponseMatrix& m) {
    std::printf("\"%s\": {", name);
    print_real("re", m.real());
    print_real("im", m.imag(), false);
    std::printf("},\n");
}

void print_vector(const char* name, const std::vector<double>& v, bool comma = true) {
    std::printf("\"%s\": [", name);
    for (std::size_t i = 0; i < v.size(); ++i) std::printf("%s%.17g", i ? ", " : "", v[i]);
    std::printf("]%s\n", comma ? "," : "");
}

/// Response matrix at w: column k = response_quantities(model, w, e_k).
ResponseMatrix response_matrix(const fr9dof::VehicleModel& model, double w) {
    ResponseMatrix r;
    for (int k = 0; k < fr9dof::kDofs; ++k) {
        fr9dof::Vector9c e = fr9dof::Vector9c::Zero();
        e(k) = 1.0;
        r.col(k) = fr9dof::as_eigen(fr9dof::response_quantities(model, w, e));
    }
    return r;
}

/// R0 + w R1 + w^2 R2 through w = 1, 2, 3 (exact for a quadratic); false if w = 5, 0.5 disagree.
bool response_polynomial(const fr9dof::VehicleModel& model, ResponseMatrix& r0, ResponseMatrix& r1,
                         ResponseMatrix& r2) {
    const ResponseMatrix a = response_matrix(model, 1), b = response_matrix(model, 2),
                         c = response_matrix(model, 3);
    // Newton form: divided differences on nodes 1, 2, 3.
    const ResponseMatrix d1 = b - a, d2 = (c - b - d1) / 2.0;  // f[1,2], f[1,2,3]
    r2 = d2;
    r1 = d1 - 3.0 * d2;
    r0 = a - r1 - r2;
    for (double w : {5.0, 0.5, 40.0}) {
        const ResponseMatrix fit = r0 + w * r1 + w * w * r2;
        const ResponseMatrix got = response_matrix(model, w);
        if ((fit - got).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + got.cwiseAbs().maxCoeff()))
            return false;
    }
    return true;
}

std::vector<double> parse_list(const char* text) {
    std::vector<double> out;
    const char* p = text;
    while (*p) {
        char* end = nullptr;
        out.push_back(std::strtod(p, &end));
        if (end == p) return {};
        p = *end == ',' ? end + 1 : end;
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<double> speeds = {12.192};
    std::string grid = "fr9dof";
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--speeds") && i + 1 < argc) {
            speeds = parse_list(argv[++i]);
        } else if (!std::strcmp(argv[i], "--grid") && i + 1 < argc) {
            grid = argv[++i];
        } else {
            std::fprintf(stderr, "usage: %s [--speeds V1,V2,...] [--grid fr9dof|log:N]\n", argv[0]);
            return 64;
        }
    }
    if (speeds.empty()) {
        std::fprintf(stderr, "dump_model: bad --speeds\n");
        return 64;
    }
    try {
        std::vector<double> f;
        if (grid == "fr9dof")
            f = fr9dof::fr9dof_grid(0.1, 40, 20);
        else if (grid.rfind("log:", 0) == 0)
            f = fr9dof::log_grid(0.1, 20, std::strtoul(grid.c_str() + 4, nullptr, 10));
        else {
            std::fprintf(stderr, "dump_model: bad --grid %s\n", grid.c_str());
            return 64;
        }
        const fr9dof::VehicleParams car = fr9dof::sample_hopper_car();
        const fr9dof::TrackPsdParams track = fr9dof::sample_track();
        fr9dof::AnalysisOptions options;
        options.check_stability = false;
        const fr9dof::Corrections& cor = options.model.corrections;

        std::vector<double> omega;
        {
            const fr9dof::TransferSolver solver(
                fr9dof::build_model(car, speeds.front(), options.model));
            for (double fk : f) omega.push_back(solver.omega_of(fk));
        }
        std::printf("{\n\"formulation\": \"%s\",\n",
                    std::string(fr9dof::to_string(options.model.formulation())).c_str());
        std::printf("\"delay_sign\": %d,\n", cor.delay_lags ? -1 : 1);
        std::printf("\"crosslevel_factor_over_pi\": %.17g,\n",
                    cor.crosslevel_psd_two_pi ? 2.0 : 1.28);
        std::printf(
            "\"track\": {\"alignment_constant\": %.17g, \"crosslevel_constant\": %.17g, "
            "\"rolloff_frequency\": %.17g, \"crosslevel_rolloff\": %.17g},\n",
            track.alignment_constant, track.crosslevel_constant, track.rolloff_frequency,
            track.crosslevel_rolloff);
        print_vector("f_hz", f);
        print_vector("omega", omega);
        std::printf("\"models\": [\n");
        for (std::size_t s = 0; s < speeds.size(); ++s) {
            const fr9dof::SpeedResult r = fr9dof::analyse_speed(car, fr9dof::TrackSpectra(track), speeds[s], f, options);
            const fr9dof::VehicleModel& m = r.model;
            ResponseMatrix r0, r1, r2;
            if (!response_polynomial(m, r0, r1, r2)) {
                std::fprintf(stderr,
                             "dump_model: the response quantities are not a quadratic matrix "
                             "polynomial in w times x in this formulation\n");
                return 70;
            }
            std::printf("%s{\n\"speed\": %.17g,\n", s ? ",\n" : "", m.speed);
            print_real("M", fr9dof::as_eigen(m.mass));
            print_real("C", fr9dof::as_eigen(m.damping));
            print_real("K", fr9dof::as_eigen(m.stiffness));
            print_real("Ba0", fr9dof::as_eigen(m.alignment_constant));
            print_real("Ba1", fr9dof::as_eigen(m.alignment_rate));
            print_real("Bc0", fr9dof::as_eigen(m.crosslevel_constant));
            print_real("Bc1", fr9dof::as_eigen(m.crosslevel_rate));
            print_vector("axle_delay_distance", std::vector<double>(m.axle_delay_distance.begin(),
                                                                    m.axle_delay_distance.end()));
            print_complex("R0", r0);
            print_complex("R1", r1);
            print_complex("R2", r2);
            print_vector("rms_alignment",
                         std::vector<double>(r.alignment.rms.begin(), r.alignment.rms.end()));
            print_vector("rms_crosslevel",
                         std::vector<double>(r.crosslevel.rms.begin(), r.crosslevel.rms.end()),
                         false);
            std::printf("}");
        }
        std::printf("\n]\n}\n");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dump_model: %s\n", e.what());
        return 70;
    }
    return 0;
}
