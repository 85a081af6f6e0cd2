// Exact parameter sensitivities (fr9dof/sensitivity.hpp, docs/model.md section 16): the
// model's builders on dual numbers give dM, dC, dK, dB, dl and the response coefficients'
// derivatives; one LU of Z per frequency gives dX for every parameter and both inputs.
#include "fr9dof/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include "fr9dof/ride.hpp"
#include "fr9dof/transfer.hpp"
#include "detail/certified_solve.hpp"
#include "detail/eigen_view.hpp"
#include "detail/model_builder.hpp"

namespace fr9dof {

namespace {

using detail::Dual;
using cd = std::complex<double>;
using Mat9 = Eigen::Matrix<double, 9, 9>;
using Mat9c = Eigen::Matrix<cd, 9, 9>;
using Vec9c = Eigen::Matrix<cd, 9, 1>;

/// The derivative of a dual along direction i (0 for a constant: an empty gradient).
inline double der(const Dual& d, Eigen::Index i) {
    return d.derivatives().size() == 0 ? 0.0 : d.derivatives()(i);
}

int vehicle_field_index(std::string_view path) {
    const auto& f = parameter_fields();
    for (std::size_t i = 0; i < f.size(); ++i)
        if (f[i].path == path) return int(i);
    return -1;
}

/// Seeds of the builders: one P-vector per parameter field, and the speed's P-vector.
struct Seeds {
    std::vector<Eigen::VectorXd> fields;
    Eigen::VectorXd speed;
};

Seeds make_seeds(const VehicleParams& car, const std::vector<SensitivityParameter>& p,
                 Eigen::Index extra = 0) {
    const Eigen::Index P = Eigen::Index(p.size()) + extra;
    Seeds s;
    s.fields.assign(parameter_fields().size(), Eigen::VectorXd::Zero(P));
    s.speed = Eigen::VectorXd::Zero(P);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto ii = Eigen::Index(i);
        switch (p[i].kind) {
            case SensitivityKind::vehicle: s.fields[std::size_t(p[i].field)](ii) = 1; break;
            case SensitivityKind::speed: s.speed(ii) = 1; break;
            case SensitivityKind::creep_scale:
                // d F_k / d s = F_k at s = 1: the direction of the four coefficients.
                for (const char* path : {"creep/f11", "creep/f12", "creep/f22", "creep/f33"}) {
                    const int k = vehicle_field_index(path);
                    s.fields[std::size_t(k)](ii) = parameter_fields()[std::size_t(k)].get(car);
                }
                break;
            case SensitivityKind::track: break;  // the model does not depend on the track
        }
    }
    return s;
}

/// Plain matrices of values and of derivatives of the dual model.
struct ModelParts {
    Mat9 M, C, K;
    Eigen::Matrix<double, 9, 8> Ba0, Ba1;
    Eigen::Matrix<double, 9, 4> Bc0, Bc1;
    std::array<double, kAxles> l{};
};

template <int R, int Cc>
void split(const FixedMatrix<Dual, R, Cc>& m, Eigen::Index i, Eigen::Matrix<double, R, Cc>& out) {
    for (int c = 0; c < Cc; ++c)
        for (int r = 0; r < R; ++r) out(r, c) = der(m(r, c), i);
}

ModelParts derivative_parts(const detail::ModelMatrices<Dual>& m, Eigen::Index i) {
    ModelParts d;
    split(m.mass, i, d.M);
    split(m.damping, i, d.C);
    split(m.stiffness, i, d.K);
    split(m.alignment_constant, i, d.Ba0);
    split(m.alignment_rate, i, d.Ba1);
    split(m.crosslevel_constant, i, d.Bc0);
    split(m.crosslevel_rate, i, d.Bc1);
    for (int a = 0; a < kAxles; ++a) d.l[std::size_t(a)] = der(m.axle_delay_distance[std::size_t(a)], i);
    return d;
}

/// Response coefficients in doubles: values or one direction's derivatives.
struct Coefficients {
    struct Axle { double a_x, bx_per_w, a_t, bt_per_w, a_w, bw_per_w, stat_a, stat_c; };
    std::array<Axle, kAxles> axle{};
    double wc = 0, t65 = 0, h2 = 0;
};

Coefficients coefficient_values(const detail::ResponseCoefficients<Dual>& c) {
    Coefficients o;
    for (std::size_t a = 0; a < kAxles; ++a) {
        const auto& x = c.axle[a];
        o.axle[a] = {x.a_x.value(), x.bx_per_w.value(), x.a_t.value(), x.bt_per_w.value(),
                     x.a_w.value(), x.bw_per_w.value(), x.static_alignment.value(),
                     x.static_crosslevel.value()};
    }
    o.wc = c.wc.value();
    o.t65 = c.t65.value();
    o.h2 = c.h2.value();
    return o;
}

Coefficients coefficient_derivatives(const detail::ResponseCoefficients<Dual>& c, Eigen::Index i) {
    Coefficients o;
    for (std::size_t a = 0; a < kAxles; ++a) {
        const auto& x = c.axle[a];
        o.axle[a] = {der(x.a_x, i), der(x.bx_per_w, i), der(x.a_t, i), der(x.bt_per_w, i),
                     der(x.a_w, i), der(x.bw_per_w, i), der(x.static_alignment, i),
                     der(x.static_crosslevel, i)};
    }
    o.wc = der(c.wc, i);
    o.t65 = der(c.t65, i);
    o.h2 = der(c.h2, i);
    return o;
}

/// The part of the 15 quantities (ResponseEvaluator::evaluate, lib/response.cpp) that the
/// coefficients c multiply, for X = x, plus the static term when `with_static`: q = dofs(x)
/// + coupled(c, x) + static(c). Real-bilinear in (c, x), so d q = dofs(dx) + coupled(c, dx)
/// + coupled(dc, x) + static(dc).
void coupled(const Coefficients& c, double w, double g, bool complex_product, TrackInput input,
             const Vec9c& x, bool with_static, Eigen::Matrix<cd, kQuantities, 1>& out) {
    const double T64 = -w * w;
    const double body_r = x(8).real() + T64 * x(6).real() / g;
    const double body_i = x(8).imag() + T64 * x(6).imag() / g;
    out(kCenterplatePosition) += cd(c.t65 * T64 * x(8).real() - c.h2 * body_r,
                                    c.t65 * T64 * x(8).imag() - c.h2 * body_i);
    out(kCenterplateForce) += cd(c.wc * body_r, c.wc * body_i);
    for (int ax = 0; ax < kAxles; ++ax) {
        const int b = ax < 2 ? 0 : 3;
        const auto& a = c.axle[std::size_t(ax)];
        const double b_x = a.bx_per_w * w, b_t = a.bt_per_w * w, b_w = a.bw_per_w * w;
        const double stat =
            with_static ? (input == TrackInput::alignment ? a.stat_a : a.stat_c) : 0.0;
        const double x1r = x(b).real(), x1i = x(b).imag(), x2r = x(b + 1).real(),
                     x2i = x(b + 1).imag(), x3r = x(b + 2).real(), x3i = x(b + 2).imag();
        double fr, fi;
        if (complex_product) {
            fr = a.a_x * x1r - b_x * x1i + a.a_t * x2r - b_t * x2i + a.a_w * x3r - b_w * x3i + stat;
            fi = a.a_x * x1i + b_x * x1r + a.a_t * x2i + b_t * x2r + a.a_w * x3i + b_w * x3r;
        } else {  // FR9DOF [D4]
            fr = b_x * x1i + a.a_x * x1r + b_t * x2i + a.a_t * x2r + b_w * x3i + a.a_w * x3r + stat;
            fi = b_x * x1r + a.a_x * x1i + b_t * x2r + a.a_t * x2i + b_w * x3r + a.a_w * x3i + stat;
        }
        out(kAxleForce0 + ax) += cd(fr, fi);
    }
}

/// coupled() into split real and imaginary parts (re[q], im[q], q = 9..14), x as 9 complex
/// values: the same operations, for the per-point loops of speed_sensitivity.
inline void coupled_split(const Coefficients& c, double w, double g, bool complex_product,
                          TrackInput input, const cd* x, bool with_static, double* re,
                          double* im) {
    const double T64 = -w * w;
    const double body_r = x[8].real() + T64 * x[6].real() / g;
    const double body_i = x[8].imag() + T64 * x[6].imag() / g;
    re[kCenterplatePosition] += c.t65 * T64 * x[8].real() - c.h2 * body_r;
    im[kCenterplatePosition] += c.t65 * T64 * x[8].imag() - c.h2 * body_i;
    re[kCenterplateForce] += c.wc * body_r;
    im[kCenterplateForce] += c.wc * body_i;
    for (int ax = 0; ax < kAxles; ++ax) {
        const int b = ax < 2 ? 0 : 3;
        const auto& a = c.axle[std::size_t(ax)];
        const double b_x = a.bx_per_w * w, b_t = a.bt_per_w * w, b_w = a.bw_per_w * w;
        const double stat =
            with_static ? (input == TrackInput::alignment ? a.stat_a : a.stat_c) : 0.0;
        const double x1r = x[b].real(), x1i = x[b].imag(), x2r = x[b + 1].real(),
                     x2i = x[b + 1].imag(), x3r = x[b + 2].real(), x3i = x[b + 2].imag();
        double fr, fi;
        if (complex_product) {
            fr = a.a_x * x1r - b_x * x1i + a.a_t * x2r - b_t * x2i + a.a_w * x3r - b_w * x3i + stat;
            fi = a.a_x * x1i + b_x * x1r + a.a_t * x2i + b_t * x2r + a.a_w * x3i + b_w * x3r;
        } else {  // FR9DOF [D4]
            fr = b_x * x1i + a.a_x * x1r + b_t * x2i + a.a_t * x2r + b_w * x3i + a.a_w * x3r + stat;
            fi = b_x * x1r + a.a_x * x1i + b_t * x2r + a.a_t * x2i + b_w * x3r + a.a_w * x3i + stat;
        }
        re[kAxleForce0 + ax] += fr;
        im[kAxleForce0 + ax] += fi;
    }
}

/// True when any response coefficient has a derivative (else coupled(dc, ...) adds zeros).
bool any_nonzero(const Coefficients& c) {
    for (const auto& a : c.axle)
        for (double v : {a.a_x, a.bx_per_w, a.a_t, a.bt_per_w, a.a_w, a.bw_per_w, a.stat_a, a.stat_c})
            if (v != 0) return true;
    return c.wc != 0 || c.t65 != 0 || c.h2 != 0;
}

/// Temporal track PSDs of eqs. (15)-(16) on a scalar T (lib/track_psd.cpp, operand for
/// operand), for their derivatives with respect to the constants and the speed.
template <class T>
T alignment_psd_t(const T& A, const T& oc, const T& V, double f_hz) {
    const double w = 2 * kPi * f_hz;
    const double w2 = w * w;
    const T v2 = V * V, oc2 = oc * oc;
    return 2 * kPi * A * V / w2 / (1 + w2 / v2 / oc2);
}
template <class T>
T crosslevel_psd_t(const T& As, const T& oc, const T& os, const T& V, double f_hz, double c) {
    const double w = 2 * kPi * f_hz;
    const double w2 = w * w;
    const T v2 = V * V, oc2 = oc * oc, os2 = os * os;
    return c * kPi * As * V * v2 * oc2 / (w2 + v2 * os2) / (w2 + v2 * oc2);
}

/// The track constants and speed as duals seeded along the parameters.
struct TrackDuals {
    Dual A, As, oc, os, V;
};

TrackDuals track_duals(const TrackPsdParams& t, double speed,
                       const std::vector<SensitivityParameter>& p) {
    const Eigen::Index P = Eigen::Index(p.size());
    TrackDuals d{Dual(t.alignment_constant, Eigen::VectorXd::Zero(P)),
                 Dual(t.crosslevel_constant, Eigen::VectorXd::Zero(P)),
                 Dual(t.rolloff_frequency, Eigen::VectorXd::Zero(P)),
                 Dual(t.crosslevel_rolloff, Eigen::VectorXd::Zero(P)),
                 Dual(speed, Eigen::VectorXd::Zero(P))};
    TrackPsdParams probe{};
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto ii = Eigen::Index(i);
        if (p[i].kind == SensitivityKind::speed) d.V.derivatives()(ii) = 1;
        if (p[i].kind != SensitivityKind::track) continue;
        const double* a = &track_fields()[std::size_t(p[i].field)].ref(probe);
        if (a == &probe.alignment_constant) d.A.derivatives()(ii) = 1;
        if (a == &probe.crosslevel_constant) d.As.derivatives()(ii) = 1;
        if (a == &probe.rolloff_frequency) d.oc.derivatives()(ii) = 1;
        if (a == &probe.crosslevel_rolloff) d.os.derivatives()(ii) = 1;
    }
    return d;
}

/// Right and left null vectors of Q(s) = s^2 M + s C + K, s refined by Newton's method.
struct QuadraticEigen {
    cd s;
    Vec9c v, w;
};

/// exact_last: the null vectors at the final s, from one more SVD (critical_speed_sensitivity,
/// whose Newton iteration on V calls this at every step); else, after a converged step, the
/// last iteration's (speed_sensitivity's least damped mode).
QuadraticEigen quadratic_eigen(const Mat9& M, const Mat9& C, const Mat9& K, cd s,
                               bool exact_last = true) {
    QuadraticEigen e;
    for (int it = 0; it < 3; ++it) {
        const Mat9c Q = (s * s) * M.cast<cd>() + s * C.cast<cd>() + K.cast<cd>();
        Eigen::JacobiSVD<Mat9c> svd(Q, Eigen::ComputeFullU | Eigen::ComputeFullV);
        e.v = svd.matrixV().col(8);
        e.w = svd.matrixU().col(8);
        const Mat9c dQ = (2.0 * s) * M.cast<cd>() + C.cast<cd>();
        const cd num = e.w.dot(Q * e.v), den = e.w.dot(dQ * e.v);  // dot: w^H (.)
        if (den == cd(0)) break;
        const cd step = num / den;
        s -= step;
        if (std::abs(step) <= 1e-15 * std::abs(s)) {
            if (exact_last) break;
            // Converged: the last step moved s by at most 1e-15 |s|, so the null vectors
            // just computed are those at s to that order (one 9x9 SVD fewer; ds/dp is a
            // ratio of forms in v and w, so it moves by that order too).
            e.s = s;
            return e;
        }
    }
    e.s = s;
    const Mat9c Q = (s * s) * M.cast<cd>() + s * C.cast<cd>() + K.cast<cd>();
    Eigen::JacobiSVD<Mat9c> svd(Q, Eigen::ComputeFullU | Eigen::ComputeFullV);
    e.v = svd.matrixV().col(8);
    e.w = svd.matrixU().col(8);
    return e;
}

/// ds/dp = -(w^H (s^2 dM + s dC + dK) v) / (w^H (2 s M + C) v).
cd eigenvalue_derivative(const QuadraticEigen& e, const Mat9& M, const Mat9& C,
                         const ModelParts& d) {
    const cd s = e.s;
    const Mat9c dQ = (s * s) * d.M.cast<cd>() + s * d.C.cast<cd>() + d.K.cast<cd>();
    const Mat9c Qs = (2.0 * s) * M.cast<cd>() + C.cast<cd>();
    return -e.w.dot(dQ * e.v) / e.w.dot(Qs * e.v);
}

void check_tables(const TrackSpectra& track, const std::vector<SensitivityParameter>& p) {
    std::vector<ParameterProblem> problems;
    for (const auto& q : p) {
        if (q.kind == SensitivityKind::speed && track.tabulated())
            problems.push_back({q.path, kNaN,
                                "the speed derivative needs the track psd of eqs. (15)-(16): the "
                                "derivative of a tabulated psd is not available"});
    }
    if (!problems.empty()) throw InvalidParameter(std::move(problems));
}

double elasticity_of(double p, double y, double dy) {
    if (!(y != 0) || !std::isfinite(y)) return kNaN;
    return p / y * dy;
}

}  // namespace

// -------------------------------------------------------------------------------------------
// Parameters

double SensitivityParameter::value(const VehicleParams& car, const TrackPsdParams& track,
                                   double speed) const {
    switch (kind) {
        case SensitivityKind::vehicle: return parameter_fields()[std::size_t(field)].get(car);
        case SensitivityKind::track: return track_fields()[std::size_t(field)].get(track);
        case SensitivityKind::creep_scale: return 1.0;
        case SensitivityKind::speed: return speed;
    }
    return kNaN;
}

std::vector<std::string> sensitivity_parameter_paths() {
    std::vector<std::string> out;
    for (const auto& f : parameter_fields()) out.emplace_back(f.path);
    for (const auto& f : track_fields()) out.emplace_back(f.path);
    out.emplace_back("creep/scale");
    out.emplace_back("speed");
    return out;
}

std::optional<SensitivityParameter> find_sensitivity_parameter(std::string_view path) {
    if (!path.empty() && path.front() == '/') path.remove_prefix(1);
    SensitivityParameter p;
    p.path = std::string(path);
    const auto& vf = parameter_fields();
    for (std::size_t i = 0; i < vf.size(); ++i)
        if (vf[i].path == path) {
            p.kind = SensitivityKind::vehicle;
            p.field = int(i);
            p.dimension = vf[i].dimension;
            return p;
        }
    const auto& tf = track_fields();
    for (std::size_t i = 0; i < tf.size(); ++i)
        if (tf[i].path == path) {
            p.kind = SensitivityKind::track;
            p.field = int(i);
            p.dimension = tf[i].dimension;
            return p;
        }
    if (path == "creep/scale") {
        p.kind = SensitivityKind::creep_scale;
        p.dimension = Dimension::dimensionless;
        return p;
    }
    if (path == "speed") {
        p.kind = SensitivityKind::speed;
        p.dimension = Dimension::speed;
        return p;
    }
    return std::nullopt;
}

std::vector<SensitivityParameter> sensitivity_parameters(const std::vector<std::string>& paths) {
    std::vector<SensitivityParameter> out;
    std::vector<ParameterProblem> problems;
    for (const auto& s : paths) {
        auto p = find_sensitivity_parameter(s);
        if (!p) {
            problems.push_back({s, kNaN, "is not a parameter (sensitivity_parameter_paths())"});
            continue;
        }
        const bool repeated = std::any_of(out.begin(), out.end(), [&](const SensitivityParameter& q) {
            return q.path == p->path;
        });
        if (repeated) {
            problems.push_back({s, kNaN, "is given twice"});
            continue;
        }
        out.push_back(std::move(*p));
    }
    if (!problems.empty()) throw InvalidParameter(std::move(problems));
    return out;
}

std::vector<ParameterProblem> SensitivityOptions::problems() const {
    std::vector<ParameterProblem> out = analysis.problems();
    if (!(coherence >= -1 && coherence <= 1))
        out.push_back({"coherence", coherence, "must be a coherence between -1 and 1"});
    return out;
}

// -------------------------------------------------------------------------------------------
// Matrices

std::vector<ModelDerivative> model_derivatives(const VehicleParams& car, double speed,
                                               const std::vector<SensitivityParameter>& p,
                                               const ModelOptions& options) {
    (void)build_model(car, speed, options);  // validates
    const Seeds seeds = make_seeds(car, p);
    const auto m = detail::build_model_dual(car, Dual(speed, seeds.speed), options, seeds.fields);
    std::vector<ModelDerivative> out(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        const ModelParts d = derivative_parts(m, Eigen::Index(i));
        ModelDerivative& o = out[i];
        detail::as_eigen(o.mass) = d.M;
        detail::as_eigen(o.damping) = d.C;
        detail::as_eigen(o.stiffness) = d.K;
        detail::as_eigen(o.alignment_constant) = d.Ba0;
        detail::as_eigen(o.alignment_rate) = d.Ba1;
        detail::as_eigen(o.crosslevel_constant) = d.Bc0;
        detail::as_eigen(o.crosslevel_rate) = d.Bc1;
        o.axle_delay_distance = d.l;
    }
    return out;
}

// -------------------------------------------------------------------------------------------
// The forced response

namespace {

/// What every frequency point of a sensitivity needs: the analysis, the derivatives of the
/// model and of the response coefficients, the sparsity of each parameter's dZ and dB.
struct ZEntry { int r, c; double dk, dm, dc; };
struct BEntry { int r, c; double b0, b1; };
struct SparseDerivative { std::vector<ZEntry> z; std::vector<BEntry> ba, bc; bool delay = false; };

struct Prepared {
    SpeedResult r;
    std::size_t P = 0;
    Seeds seeds;
    std::vector<ModelParts> dm;
    std::vector<Coefficients> dc;
    Coefficients c0;
    std::vector<SparseDerivative> sp;
    std::vector<BEntry> ba_model, bc_model;  ///< the nonzeros of the model's B0, B1
    std::vector<double> dV;
    bool track_terms = false;
    TrackDuals td;
    double sgn = 1, g = 0, cross_factor = 1;
    bool cp = false;
};

Prepared prepare(const VehicleParams& car, const TrackSpectra& track, double speed,
                 const std::vector<double>& f_hz, const std::vector<SensitivityParameter>& params,
                 const AnalysisOptions& analysis) {
    check_tables(track, params);
    Prepared o;
    o.r = analyse_speed(car, track, speed, f_hz, analysis);
    const ModelOptions& mo = analysis.model;
    const std::size_t P = params.size();
    o.P = P;
    o.seeds = make_seeds(car, params);
    const Dual Vd(speed, o.seeds.speed);
    const auto dual_model = detail::build_model_dual(car, Vd, mo, o.seeds.fields);
    const auto dual_resp = detail::response_coefficients_dual(car, Vd, mo, o.seeds.fields);
    o.dm.resize(P);
    o.dc.resize(P);
    for (std::size_t i = 0; i < P; ++i) {
        o.dm[i] = derivative_parts(dual_model, Eigen::Index(i));
        o.dc[i] = coefficient_derivatives(dual_resp, Eigen::Index(i));
    }
    o.c0 = coefficient_values(dual_resp);
    // The nonzeros of each parameter's dZ and dB (a parameter enters few entries): the
    // per-frequency products run over them only.
    o.sp.resize(P);
    for (std::size_t i = 0; i < P; ++i) {
        const ModelParts& d = o.dm[i];
        auto& s = o.sp[i];
        for (int c = 0; c < 9; ++c)
            for (int r = 0; r < 9; ++r)
                if (d.K(r, c) != 0 || d.M(r, c) != 0 || d.C(r, c) != 0)
                    s.z.push_back({r, c, d.K(r, c), d.M(r, c), d.C(r, c)});
        for (int c = 0; c < 8; ++c)
            for (int r = 0; r < 9; ++r)
                if (d.Ba0(r, c) != 0 || d.Ba1(r, c) != 0) s.ba.push_back({r, c, d.Ba0(r, c), d.Ba1(r, c)});
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 9; ++r)
                if (d.Bc0(r, c) != 0 || d.Bc1(r, c) != 0) s.bc.push_back({r, c, d.Bc0(r, c), d.Bc1(r, c)});
        s.delay = o.seeds.speed(Eigen::Index(i)) != 0 ||
                  std::any_of(d.l.begin(), d.l.end(), [](double x) { return x != 0; });
    }
    const VehicleModel& vm = o.r.model;
    for (int c = 0; c < 8; ++c)
        for (int r = 0; r < 9; ++r)
            if (vm.alignment_constant(r, c) != 0 || vm.alignment_rate(r, c) != 0)
                o.ba_model.push_back({r, c, vm.alignment_constant(r, c), vm.alignment_rate(r, c)});
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 9; ++r)
            if (vm.crosslevel_constant(r, c) != 0 || vm.crosslevel_rate(r, c) != 0)
                o.bc_model.push_back({r, c, vm.crosslevel_constant(r, c), vm.crosslevel_rate(r, c)});
    o.dV.assign(P, 0.0);
    for (std::size_t i = 0; i < P; ++i) o.dV[i] = o.seeds.speed(Eigen::Index(i));
    o.track_terms = std::any_of(params.begin(), params.end(), [](const auto& p) {
        return p.kind == SensitivityKind::track || p.kind == SensitivityKind::speed;
    });
    o.td = track_duals(track.constants, speed, params);
    o.sgn = mo.corrections.delay_lags ? -1.0 : 1.0;
    o.g = mo.gravity;
    o.cp = mo.corrections.complex_force_product;
    o.cross_factor = mo.corrections.crosslevel_psd_two_pi ? 2.0 : 1.28;
    return o;
}

/// The block's right-hand sides in the lanes' layout (detail::solve_block_split): the real
/// part of entry j of right-hand side r (of nr) at lane l is at split_at(r, j, nr) + l, its
/// imaginary part nr kLanes further on: for one entry and lane, the right-hand sides are
/// kLanes apart (the per-parameter loops read them in order).
constexpr std::size_t kLanes = kTransferBlock;
constexpr std::size_t split_at(std::size_t r, int j, std::size_t nr) {
    return (std::size_t(j) * 2 * nr + r) * kLanes;
}

/// One frequency point: the transfer functions, the track PSDs, and per parameter i the
/// DOFs' derivatives dX (columns 2i alignment, 2i + 1 crosslevel, 9 entries each, in the
/// block's right-hand-side buffer) and the PSDs' (dSa, dSc).
struct Point {
    std::size_t k = 0;
    double f = 0, w = 0;
    Vec9c Xa, Xc;
    Eigen::Matrix<cd, kQuantities, 1> qa, qc;
    double Sa = 0, Sc = 0;
    Dual dSa, dSc;
    const double* dX = nullptr;  ///< this point's lane of the block's buffer (split_at)
    std::size_t nrhs = 0;        ///< 2 P
    Eigen::Matrix<cd, 4, 1> u4;  ///< U_a = exp(j sgn w l_a / V)

    /// Entry j of right-hand side (solution) r, r < 2 P.
    cd dx(std::size_t r, int j) const {
        const double* e = dX + split_at(r, j, nrhs);
        return {e[0], e[nrhs * kLanes]};
    }
    Vec9c dx(std::size_t r) const {
        Vec9c v;
        for (int j = 0; j < 9; ++j) v(j) = dx(r, j);
        return v;
    }
};

/// The 2 P right-hand sides dF/dp - dZ/dp X of the block's points pts[l], l < n, into b (the
/// lanes' layout, split_at; column 2 i alignment, 2 i + 1 crosslevel, b zero on entry; lanes
/// l >= n stay zero), from each parameter's nonzeros of dZ and dB:
///   - dZ X with dZ = dK - w^2 dM + j w dC, + (dB0 + j w dB1) U, + (B0 + j w B1) dU.
/// The loops over the lanes are innermost: the same operations for every point, on
/// contiguous lanes. Complex products written out (the values are finite).
void build_rhs(const Prepared& pr, const Point* pts, int n, const VehicleModel& model,
               double speed, double* b) {
    constexpr int L = int(kLanes);
    const std::size_t P = pr.P;
    const std::size_t nr = 2 * P, im = nr * kLanes;
    const double sgn = pr.sgn;
    alignas(64) double w[L] = {}, w2[L] = {};
    alignas(64) double xar[9][L] = {}, xai[9][L] = {}, xcr[9][L] = {}, xci[9][L] = {};
    alignas(64) double u4r[4][L] = {}, u4i[4][L] = {};
    for (int l = 0; l < n; ++l) {
        const Point& pt = pts[l];
        w[l] = pt.w;
        w2[l] = pt.w * pt.w;
        for (int j = 0; j < 9; ++j) {
            xar[j][l] = pt.Xa(j).real();
            xai[j][l] = pt.Xa(j).imag();
            xcr[j][l] = pt.Xc(j).real();
            xci[j][l] = pt.Xc(j).imag();
        }
        for (int a = 0; a < 4; ++a) {
            u4r[a][l] = pt.u4(a).real();
            u4i[a][l] = pt.u4(a).imag();
        }
    }
    for (std::size_t i = 0; i < P; ++i) {
        const SparseDerivative& x = pr.sp[i];
        const std::size_t ia = 2 * i, ic = 2 * i + 1;
        for (const ZEntry& e : x.z) {
            double* const are = b + split_at(ia, e.r, nr);
            double* const aim = are + im;
            double* const cre = b + split_at(ic, e.r, nr);
            double* const cim = cre + im;
            const double* const pr_ = xar[e.c];
            const double* const pi_ = xai[e.c];
            const double* const qr_ = xcr[e.c];
            const double* const qi_ = xci[e.c];
            for (int l = 0; l < L; ++l) {
                const double zr = e.dk - w2[l] * e.dm, zi = w[l] * e.dc;
                are[l] -= zr * pr_[l] - zi * pi_[l];
                aim[l] -= zr * pi_[l] + zi * pr_[l];
                cre[l] -= zr * qr_[l] - zi * qi_[l];
                cim[l] -= zr * qi_[l] + zi * qr_[l];
            }
        }
        for (const BEntry& e : x.ba) {  // U_a for the columns 2a, 2a + 1
            double* const re = b + split_at(ia, e.r, nr);
            double* const bim = re + im;
            const double* const ur = u4r[e.c / 2];
            const double* const ui = u4i[e.c / 2];
            for (int l = 0; l < L; ++l) {
                const double br = e.b0, bi = w[l] * e.b1;
                re[l] += br * ur[l] - bi * ui[l];
                bim[l] += br * ui[l] + bi * ur[l];
            }
        }
        for (const BEntry& e : x.bc) {
            double* const re = b + split_at(ic, e.r, nr);
            double* const bim = re + im;
            const double* const ur = u4r[e.c];
            const double* const ui = u4i[e.c];
            for (int l = 0; l < L; ++l) {
                const double br = e.b0, bi = w[l] * e.b1;
                re[l] += br * ur[l] - bi * ui[l];
                bim[l] += br * ui[l] + bi * ur[l];
            }
        }
        if (x.delay) {
            // dU_a/dp = U_a j sgn w (dl_a V - l_a dV) / V^2, times the model's B0 + j w B1
            // (its nonzeros)
            const ModelParts& d = pr.dm[i];
            alignas(64) double dur[4][L], dui[4][L];
            for (int a = 0; a < 4; ++a) {
                const double la = model.axle_delay_distance[std::size_t(a)];
                for (int l = 0; l < L; ++l) {
                    const double dph =
                        sgn * w[l] * (d.l[std::size_t(a)] * speed - la * pr.dV[i]) / (speed * speed);
                    dur[a][l] = u4r[a][l] * 0.0 - u4i[a][l] * dph;  // U_a (0 + j dph)
                    dui[a][l] = u4r[a][l] * dph + u4i[a][l] * 0.0;
                }
            }
            alignas(64) double tar[9][L] = {}, tai[9][L] = {}, tcr[9][L] = {}, tci[9][L] = {};
            for (const BEntry& e : pr.ba_model)
                for (int l = 0; l < L; ++l) {
                    const double br = e.b0, bi = w[l] * e.b1;
                    tar[e.r][l] += br * dur[e.c / 2][l] - bi * dui[e.c / 2][l];
                    tai[e.r][l] += br * dui[e.c / 2][l] + bi * dur[e.c / 2][l];
                }
            for (const BEntry& e : pr.bc_model)
                for (int l = 0; l < L; ++l) {
                    const double br = e.b0, bi = w[l] * e.b1;
                    tcr[e.r][l] += br * dur[e.c][l] - bi * dui[e.c][l];
                    tci[e.r][l] += br * dui[e.c][l] + bi * dur[e.c][l];
                }
            for (int r = 0; r < 9; ++r)
                for (int l = 0; l < L; ++l) {
                    b[split_at(ia, r, nr) + std::size_t(l)] += tar[r][l];
                    b[split_at(ia, r, nr) + im + std::size_t(l)] += tai[r][l];
                    b[split_at(ic, r, nr) + std::size_t(l)] += tcr[r][l];
                    b[split_at(ic, r, nr) + im + std::size_t(l)] += tci[r][l];
                }
        }
    }
    // Lanes l >= n: w, X and U are zero there, so every entry stays 0.
}

/// Calls visit(point) at every frequency the analysis did not find singular, in frequency
/// order. The points are taken kTransferBlock at a time: one lane-kernel LU of Z at each
/// (detail::factor_block, the factors TransferSolver::solve uses) solves the 2 P right-hand
/// sides dF/dp - dZ/dp X of all of them (detail::solve_block); a point whose lane pivots
/// are not usable (never one the analysis kept, whose solve used the same factors) falls back
/// to Eigen's LU.
template <class Visit>
void for_each_point(const Prepared& pr, const TrackSpectra& track, double speed,
                    const std::vector<double>& f_hz, Visit&& visit) {
    const SpeedResult& r = pr.r;
    const VehicleModel& model = r.model;
    const std::size_t P = pr.P;
    const auto PI = Eigen::Index(P);
    const std::size_t nrhs = 2 * P;
    const TransferSolver solver(model);
    const double sgn = pr.sgn;

    constexpr int B = kTransferBlock;
    std::array<Point, B> pts;
    std::vector<double> rhs(nrhs * 9 * 2 * kLanes, 0.0), spare;
    detail::BlockFactors lu;
    int n = 0;

    // Solves and visits the n points gathered.
    auto flush = [&] {
        if (n == 0) return;
        if (P > 0) {
            double omega[B];
            for (int l = 0; l < n; ++l) omega[l] = pts[std::size_t(l)].w;
            detail::factor_block(model, omega, n, lu);
            build_rhs(pr, pts.data(), n, model, speed, rhs.data());
            detail::solve_block_split(lu, int(nrhs), rhs.data());
            for (int l = 0; l < n; ++l) {
                if (!lu.singular[l]) continue;
                const Point& pt = pts[std::size_t(l)];
                spare.resize(rhs.size());
                const cd jw(0.0, pt.w);
                const Mat9c Z = detail::as_eigen(model.stiffness).cast<cd>() -
                                (pt.w * pt.w) * detail::as_eigen(model.mass).cast<cd>() +
                                jw * detail::as_eigen(model.damping).cast<cd>();
                const Eigen::PartialPivLU<Mat9c> elu(Z);
                // The right-hand sides were overwritten by the solve: built again.
                std::fill(spare.begin(), spare.end(), 0.0);
                build_rhs(pr, pts.data(), n, model, speed, spare.data());
                double* const b = rhs.data() + l;
                for (std::size_t c = 0; c < nrhs; ++c)
                    for (int j = 0; j < 9; ++j) {
                        const std::size_t e = split_at(c, j, nrhs);
                        b[e] = spare[e + std::size_t(l)];
                        b[e + nrhs * kLanes] = spare[e + nrhs * kLanes + std::size_t(l)];
                    }
                for (std::size_t c = 0; c < nrhs; ++c) {
                    const Vec9c x = elu.solve(pt.dx(c));
                    for (int j = 0; j < 9; ++j) {
                        b[split_at(c, j, nrhs)] = x(j).real();
                        b[split_at(c, j, nrhs) + nrhs * kLanes] = x(j).imag();
                    }
                }
            }
        }
        for (int l = 0; l < n; ++l) visit(static_cast<const Point&>(pts[std::size_t(l)]));
        std::fill(rhs.begin(), rhs.end(), 0.0);  // the next block's sums start at zero
        n = 0;
    };

    for (std::size_t k = 0; k < f_hz.size(); ++k) {
        const auto kk = Eigen::Index(k);
        if (std::isnan(r.alignment.psd(kk, 0)) || std::isnan(r.crosslevel.psd(kk, 0))) continue;
        Point& pt = pts[std::size_t(n)];
        const double f = f_hz[k];
        const double w = solver.omega_of(f);
        pt.k = k;
        pt.f = f;
        pt.w = w;
        for (int q = 0; q < kQuantities; ++q) {
            pt.qa(q) = r.alignment.transfer(kk, q);
            pt.qc(q) = r.crosslevel.transfer(kk, q);
        }
        pt.Xa = pt.qa.head<9>();
        pt.Xc = pt.qc.head<9>();
        pt.Sa = r.alignment.psd(kk, kTrackInputColumn);
        pt.Sc = r.crosslevel.psd(kk, kTrackInputColumn);
        if (pr.track_terms) {
            pt.dSa = track.alignment ? Dual(pt.Sa, Eigen::VectorXd::Zero(PI))
                                     : alignment_psd_t(pr.td.A, pr.td.oc, pr.td.V, f);
            pt.dSc = track.crosslevel
                         ? Dual(pt.Sc, Eigen::VectorXd::Zero(PI))
                         : crosslevel_psd_t(pr.td.As, pr.td.oc, pr.td.os, pr.td.V, f, pr.cross_factor);
        }
        for (int a = 0; a < 4; ++a) {
            const double ph = sgn * w * model.axle_delay_distance[std::size_t(a)] / speed;
            pt.u4(a) = {std::cos(ph), std::sin(ph)};
        }
        pt.dX = P > 0 ? rhs.data() + n : nullptr;  // no buffer without parameters
        pt.nrhs = nrhs;
        if (++n == B) flush();
    }
    flush();
}

/// The derivatives of the 15 quantities at a point along parameter i (both inputs).
void quantity_derivatives(const Prepared& pr, const Point& pt, std::size_t i,
                          Eigen::Matrix<cd, kQuantities, 1>& dqa,
                          Eigen::Matrix<cd, kQuantities, 1>& dqc) {
    dqa.setZero();
    dqc.setZero();
    const Vec9c dXa = pt.dx(2 * i), dXc = pt.dx(2 * i + 1);
    dqa.head<9>() = dXa;
    dqc.head<9>() = dXc;
    coupled(pr.c0, pt.w, pr.g, pr.cp, TrackInput::alignment, dXa, false, dqa);
    coupled(pr.dc[i], pt.w, pr.g, pr.cp, TrackInput::alignment, pt.Xa, true, dqa);
    coupled(pr.c0, pt.w, pr.g, pr.cp, TrackInput::crosslevel, dXc, false, dqc);
    coupled(pr.dc[i], pt.w, pr.g, pr.cp, TrackInput::crosslevel, pt.Xc, true, dqc);
}

}  // namespace

namespace {

/// coupled(c, dX, with_static = false) for P parameters at once: entry j of parameter i's dX
/// at x?[j P + i], the quantities 9..14 into o?[(q - 9) P + i] (overwritten). The same
/// operations per parameter as coupled_split() on zeros; the loops over the parameters
/// innermost.
void coupled_all(const Coefficients& c0, double w, double g, bool complex_product,
                 std::size_t P, const double* __restrict xr, const double* __restrict xi,
                 double* __restrict orr, double* __restrict oi) {
    const double T64 = -w * w;
    double* const pr_ = orr + (kCenterplatePosition - kDofs) * P;
    double* const pi_ = oi + (kCenterplatePosition - kDofs) * P;
    double* const fr_ = orr + (kCenterplateForce - kDofs) * P;
    double* const fi_ = oi + (kCenterplateForce - kDofs) * P;
    const double* const x6r = xr + 6 * P;
    const double* const x6i = xi + 6 * P;
    const double* const x8r = xr + 8 * P;
    const double* const x8i = xi + 8 * P;
    for (std::size_t i = 0; i < P; ++i) {
        const double body_r = x8r[i] + T64 * x6r[i] / g;
        const double body_i = x8i[i] + T64 * x6i[i] / g;
        pr_[i] = 0.0 + (c0.t65 * T64 * x8r[i] - c0.h2 * body_r);
        pi_[i] = 0.0 + (c0.t65 * T64 * x8i[i] - c0.h2 * body_i);
        fr_[i] = 0.0 + c0.wc * body_r;
        fi_[i] = 0.0 + c0.wc * body_i;
    }
    for (int ax = 0; ax < kAxles; ++ax) {
        const int bb = ax < 2 ? 0 : 3;
        const auto& a = c0.axle[std::size_t(ax)];
        const double b_x = a.bx_per_w * w, b_t = a.bt_per_w * w, b_w = a.bw_per_w * w;
        const double stat = 0.0;
        const double* const x1r = xr + bb * P;
        const double* const x1i = xi + bb * P;
        const double* const x2r = x1r + P;
        const double* const x2i = x1i + P;
        const double* const x3r = x2r + P;
        const double* const x3i = x2i + P;
        double* const outr = orr + (kAxleForce0 - kDofs + ax) * P;
        double* const outi = oi + (kAxleForce0 - kDofs + ax) * P;
        if (complex_product) {
            for (std::size_t i = 0; i < P; ++i) {
                outr[i] = 0.0 + (a.a_x * x1r[i] - b_x * x1i[i] + a.a_t * x2r[i] - b_t * x2i[i] +
                                 a.a_w * x3r[i] - b_w * x3i[i] + stat);
                outi[i] = 0.0 + (a.a_x * x1i[i] + b_x * x1r[i] + a.a_t * x2i[i] + b_t * x2r[i] +
                                 a.a_w * x3i[i] + b_w * x3r[i]);
            }
        } else {  // FR9DOF [D4]
            for (std::size_t i = 0; i < P; ++i) {
                outr[i] = 0.0 + (b_x * x1i[i] + a.a_x * x1r[i] + b_t * x2i[i] + a.a_t * x2r[i] +
                                 b_w * x3i[i] + a.a_w * x3r[i] + stat);
                outi[i] = 0.0 + (b_x * x1r[i] + a.a_x * x1i[i] + b_t * x2r[i] + a.a_t * x2i[i] +
                                 b_w * x3r[i] + a.a_w * x3i[i] + stat);
            }
        }
    }
}

/// One quantity's PSD derivatives for P parameters: alignment c0 = 2 Re(conj(qa) dqa) Sa +
/// |qa|^2 dSa, crosslevel c1 likewise; c2 = c0 + c1 when `no_cross` (the combined input
/// with coherence 0; else the caller adds the cross term).
void psd_rows(std::size_t P, double ar, double ai, double cr, double ci, double na, double nc,
              double Sa, double Sc, const double* __restrict dar, const double* __restrict dai,
              const double* __restrict dcr, const double* __restrict dci,
              const double* __restrict dsa, const double* __restrict dsc, bool no_cross,
              double* __restrict c0, double* __restrict c1, double* __restrict c2) {
    for (std::size_t i = 0; i < P; ++i) {
        const double ra = 2 * (ar * dar[i] + ai * dai[i]);  // 2 Re(conj(qa) dqa)
        const double rc = 2 * (cr * dcr[i] + ci * dci[i]);
        c0[i] = ra * Sa + na * dsa[i];
        c1[i] = rc * Sc + nc * dsc[i];
    }
    if (no_cross)
        for (std::size_t i = 0; i < P; ++i) c2[i] = c0[i] + c1[i];
}

}  // namespace

SpeedSensitivity speed_sensitivity(const VehicleParams& car, const TrackSpectra& track,
                                   double speed, const std::vector<double>& f_hz,
                                   const std::vector<SensitivityParameter>& params,
                                   const SensitivityOptions& options) {
    {
        auto problems = options.problems();
        if (!problems.empty()) throw InvalidParameter(std::move(problems));
    }
    const Prepared pr = prepare(car, track, speed, f_hz, params, options.analysis);
    const SpeedResult& r = pr.r;
    const VehicleModel& model = r.model;
    const std::size_t P = params.size();

    SpeedSensitivity out;
    out.speed = speed;
    out.parameters = params;
    for (const auto& p : params) out.values.push_back(p.value(car, track.constants, speed));
    out.warnings = r.warnings;

    const auto M = detail::as_eigen(model.mass);
    const auto C = detail::as_eigen(model.damping);
    const auto K = detail::as_eigen(model.stiffness);
    const double gamma = options.coherence;
    const bool track_terms = pr.track_terms;

    // Trapezoid sums of the PSD derivatives, [input][column][parameter] (input 2 = combined):
    // at each point every loop below runs over the parameters innermost, so each statement
    // is the same operations on contiguous values (vectorised), the per-element arithmetic
    // that of the quantities' formulas (coupled()).
    using Row = std::array<double, kSpectra>;
    const std::size_t NC = std::size_t(kSpectra) * P;  // one input's values
    std::vector<double> sum(3 * NC, 0.0), prev(3 * NC, 0.0), cur(3 * NC, 0.0);
    auto at = [&](int in, int q) { return std::size_t(in) * NC + std::size_t(q) * P; };
    Row comb_sum{}, comb_prev{}, comb_cur{};
    double f_prev = 0;
    bool have_prev = false;

    // Which parameters move the response coefficients (the others' coupled(dc, X) is zero).
    std::vector<std::size_t> with_dc;
    for (std::size_t i = 0; i < P; ++i)
        if (any_nonzero(pr.dc[i])) with_dc.push_back(i);
    // dq per input: [quantity][parameter], real and imaginary parts; dS per parameter.
    std::vector<double> dq(4 * std::size_t(kQuantities) * P), dS(2 * P, 0.0);
    double* const dar = dq.data();
    double* const dai = dar + kQuantities * P;
    double* const dcr = dai + kQuantities * P;
    double* const dci = dcr + kQuantities * P;
    double* const dsa = dS.data();
    double* const dsc = dsa + P;
    const Coefficients& c0 = pr.c0;
    const double g = pr.g;

    for_each_point(pr, track, speed, f_hz, [&](const Point& pt) {
        const double f = pt.f;
        const double Sa = pt.Sa, Sc = pt.Sc;
        // The PSDs of this point; the quantities split into real and imaginary parts.
        const double sq = std::sqrt(Sa * Sc);
        double ar[kQuantities], ai[kQuantities], cr[kQuantities], ci[kQuantities],
            na[kQuantities], nc[kQuantities], cross[kQuantities];
        for (int q = 0; q < kQuantities; ++q) {
            ar[q] = pt.qa(q).real();
            ai[q] = pt.qa(q).imag();
            cr[q] = pt.qc(q).real();
            ci[q] = pt.qc(q).imag();
            na[q] = ar[q] * ar[q] + ai[q] * ai[q];
            nc[q] = cr[q] * cr[q] + ci[q] * ci[q];
            cross[q] = ar[q] * cr[q] + ai[q] * ci[q];  // Re(conj(qa) qc)
            comb_cur[q] = na[q] * Sa + nc[q] * Sc + 2 * gamma * cross[q] * sq;
        }
        comb_cur[kTrackInputColumn] = 0;
        // dq = dofs(dX) + coupled(c, dX) + coupled(dc, X) + static(dc), both inputs.
        const std::size_t nr = 2 * P, im = nr * kLanes;
        for (int j = 0; j < kDofs; ++j)
            for (std::size_t i = 0; i < P; ++i) {
                const double* const ea = pt.dX + split_at(2 * i, j, nr);
                const double* const ec = ea + kLanes;  // right-hand side 2 i + 1
                dar[std::size_t(j) * P + i] = ea[0];
                dai[std::size_t(j) * P + i] = ea[im];
                dcr[std::size_t(j) * P + i] = ec[0];
                dci[std::size_t(j) * P + i] = ec[im];
            }
        coupled_all(c0, pt.w, g, pr.cp, P, dar, dai, dar + kDofs * P, dai + kDofs * P);
        coupled_all(c0, pt.w, g, pr.cp, P, dcr, dci, dcr + kDofs * P, dci + kDofs * P);
        for (const std::size_t i : with_dc) {
            double tr[kSpectra] = {}, ti[kSpectra] = {};
            coupled_split(pr.dc[i], pt.w, g, pr.cp, TrackInput::alignment, pt.Xa.data(), true, tr, ti);
            for (int q = kDofs; q < kQuantities; ++q) {
                dar[std::size_t(q) * P + i] += tr[q];
                dai[std::size_t(q) * P + i] += ti[q];
            }
            std::fill(tr, tr + kSpectra, 0.0);
            std::fill(ti, ti + kSpectra, 0.0);
            coupled_split(pr.dc[i], pt.w, g, pr.cp, TrackInput::crosslevel, pt.Xc.data(), true, tr, ti);
            for (int q = kDofs; q < kQuantities; ++q) {
                dcr[std::size_t(q) * P + i] += tr[q];
                dci[std::size_t(q) * P + i] += ti[q];
            }
        }
        if (track_terms)
            for (std::size_t i = 0; i < P; ++i) {
                dsa[i] = der(pt.dSa, Eigen::Index(i));
                dsc[i] = der(pt.dSc, Eigen::Index(i));
            }
        for (int q = 0; q < kQuantities; ++q) {
            const std::size_t o = std::size_t(q) * P;
            double* const c0 = cur.data() + at(0, q);
            double* const c1 = cur.data() + at(1, q);
            double* const c2 = cur.data() + at(2, q);
            psd_rows(P, ar[q], ai[q], cr[q], ci[q], na[q], nc[q], Sa, Sc, dar + o, dai + o, dcr + o,
                     dci + o, dsa, dsc, gamma == 0, c0, c1, c2);
            if (gamma != 0) {
                for (std::size_t i = 0; i < P; ++i) {
                    const double dsq = sq > 0 ? (dsa[i] * Sc + Sa * dsc[i]) / (2 * sq) : 0.0;
                    // Re(conj(dqa) qc + conj(qa) dqc)
                    const double dcross = (dar[o + i] * cr[q] + dai[o + i] * ci[q]) +
                                          (ar[q] * dcr[o + i] + ai[q] * dci[o + i]);
                    c2[i] = c0[i] + c1[i] + 2 * gamma * (dcross * sq + cross[q] * dsq);
                }
            }
        }
        for (std::size_t i = 0; i < P; ++i) {
            cur[at(0, kTrackInputColumn) + i] = dsa[i];
            cur[at(1, kTrackInputColumn) + i] = dsc[i];
            cur[at(2, kTrackInputColumn) + i] = 0;
        }
        if (have_prev) {
            const double half_df = (f - f_prev) / 2;
            for (std::size_t e = 0; e < 3 * NC; ++e) sum[e] += half_df * (prev[e] + cur[e]);
            for (int q = 0; q < kSpectra; ++q) comb_sum[q] += half_df * (comb_prev[q] + comb_cur[q]);
        }
        std::swap(prev, cur);
        std::swap(comb_prev, comb_cur);
        f_prev = f;
        have_prev = true;
    });

    // d rms = d var / (2 rms); elasticities.
    RmsSensitivity* outs[3] = {&out.alignment, &out.crosslevel, &out.combined};
    out.alignment.rms = r.alignment.rms;
    out.crosslevel.rms = r.crosslevel.rms;
    for (int q = 0; q < kQuantities; ++q) out.combined.rms[q] = std::sqrt(comb_sum[q]);
    out.combined.rms[kTrackInputColumn] = kNaN;
    for (int in = 0; in < 3; ++in) {
        RmsSensitivity& s = *outs[in];
        s.derivative.assign(P, Row{});
        s.elasticity.assign(P, Row{});
        for (std::size_t i = 0; i < P; ++i)
            for (int q = 0; q < kSpectra; ++q) {
                const double y = s.rms[q];
                double d = 0;
                if (std::isnan(y)) d = kNaN;
                else if (y > 0) d = sum[at(in, q) + i] / (2 * y);
                s.derivative[i][q] = d;
                s.elasticity[i][q] = elasticity_of(out.values[i], y, d);
            }
    }

    // The least damped mode.
    {
        const Vector18c ev = eigenvalues(model);
        double zmin = std::numeric_limits<double>::infinity();
        cd smin{};
        for (int i = 0; i < kStates; ++i) {
            const cd s = ev(i);
            if (s.imag() < 0) continue;
            const double z = std::abs(s) > 0 ? -s.real() / std::abs(s) : 1.0;
            if (z < zmin) {
                zmin = z;
                smin = s;
            }
        }
        const QuadraticEigen qe = quadratic_eigen(M, C, K, smin, false);
        DampingSensitivity& ls = out.least_damping;
        ls.eigenvalue = smin;
        ls.damping_ratio = zmin;
        for (std::size_t i = 0; i < P; ++i) {
            const cd ds = eigenvalue_derivative(qe, M, C, pr.dm[i]);
            const double a = std::abs(qe.s);
            const double da = (std::conj(qe.s) * ds).real() / a;
            ls.eigenvalue_derivative.push_back(ds);
            ls.derivative.push_back(-(ds.real() * a - qe.s.real() * da) / (a * a));
        }
    }
    return out;
}

// -------------------------------------------------------------------------------------------
// The extended responses: every column's rms and expected maximum, Wz, a_w, L/V

namespace {

/// A field of the car as a dual seeded along the parameters (zero gradient when no
/// parameter is that field).
template <class Access>
Dual field_dual(const VehicleParams& car, const Seeds& seeds, Access access) {
    VehicleParams probe = car;
    double* target = &access(probe);
    const auto& fields = parameter_fields();
    for (std::size_t k = 0; k < fields.size(); ++k)
        if (&fields[k].ref(probe) == target) return Dual(*target, seeds.fields[k]);
    return Dual(*target, Eigen::VectorXd::Zero(seeds.speed.size()));
}

/// The coefficients of one suspension element (lib/suspension.cpp, operand for operand) on
/// duals: the DOFs' (9), and per axle the input's (alignment: the sum of the axle's two
/// columns; crosslevel), which multiply U_a.
struct DualElement {
    std::array<Dual, 9> dof;
    std::array<Dual, kAxles> alignment, crosslevel;
    bool vertical = false;
};

std::vector<DualElement> dual_elements(const VehicleParams& car, const Seeds& s,
                                       const ModelOptions& mo) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s.speed.size());
    auto F = [&](auto access) { return field_dual(car, s, access); };
    const Dual H2 = F([](VehicleParams& p) -> double& { return p.cg_height; });
    const Dual Dd = F([](VehicleParams& p) -> double& { return p.semi_sideframe_spacing; });
    const Dual a = F([](VehicleParams& p) -> double& { return p.semi_gauge; });
    const Dual L1 = F([](VehicleParams& p) -> double& { return p.semi_wheelbase; });
    const Dual CLF = F([](VehicleParams& p) -> double& { return p.front_truck_distance; });
    const Dual CLR = F([](VehicleParams& p) -> double& { return p.rear_truck_distance; });
    std::array<Dual, kAxles> G;
    for (std::size_t i = 0; i < kAxles; ++i)
        G[i] = F([i](VehicleParams& p) -> double& { return p.axles[i].roll_coefficient; });
    const bool per_axle = mo.corrections.per_axle_alignment_columns;
    std::vector<DualElement> out;
    for (int t = 0; t < 2; ++t) {
        const int b = 3 * t, axle0 = 2 * t;
        const Dual lever = t == 0 ? CLF : Dual(-CLR);
        auto blank = [&] {
            DualElement e;
            for (auto& d : e.dof) d = Dual(0.0, zero);
            for (auto& d : e.alignment) d = Dual(0.0, zero);
            for (auto& d : e.crosslevel) d = Dual(0.0, zero);
            return e;
        };
        for (int side : {+1, -1}) {  // lateral: x_T - (x_C + l th_C + H2 phi_C)
            (void)side;
            DualElement e = blank();
            e.dof[std::size_t(b)] = Dual(1.0, zero);
            e.dof[6] = Dual(-1.0, zero);
            e.dof[7] = -lever;
            e.dof[8] = -H2;
            out.push_back(e);
        }
        const Dual G0 = G[std::size_t(axle0)], G1 = G[std::size_t(axle0 + 1)];
        for (int side : {+1, -1}) {  // vertical: s D (phi_C - phi_SF)
            DualElement e = blank();
            e.vertical = true;
            e.dof[8] = side * Dd;
            e.dof[std::size_t(b)] = -side * Dd * (G0 + G1) / (2 * a);
            e.dof[std::size_t(b + 1)] = -side * Dd * L1 * (G0 - G1) / (2 * a);
            std::array<Dual, 8> col;
            for (auto& c : col) c = Dual(0.0, zero);
            for (int c = 4 * t; c < 4 * t + 4; ++c) {
                const int ax = per_axle ? c / 2 : c % 4;
                col[std::size_t(c)] = -side * Dd * G[std::size_t(ax)] / (4 * a);
            }
            for (std::size_t i = 0; i < kAxles; ++i) e.alignment[i] = col[2 * i] + col[2 * i + 1];
            for (int i = axle0; i < axle0 + 2; ++i) e.crosslevel[std::size_t(i)] = -side * Dd / 2;
            out.push_back(e);
        }
        {  // centerplate: th_T + th_W - th_C
            DualElement e = blank();
            e.dof[std::size_t(b + 1)] = Dual(1.0, zero);
            e.dof[std::size_t(b + 2)] = Dual(1.0, zero);
            e.dof[7] = Dual(-1.0, zero);
            out.push_back(e);
        }
        {  // warp
            DualElement e = blank();
            e.dof[std::size_t(b + 2)] = Dual(1.0, zero);
            out.push_back(e);
        }
    }
    return out;
}

/// Trapezoid sums of the value's finite points (lib/extended_response.cpp finite_moments)
/// applied to the derivative's ordinates dg: d m0, d m2.
void moment_derivatives(const std::vector<double>& f, const double* g, const double* dg,
                        double& dm0, double& dm2) {
    dm0 = dm2 = 0;
    bool have = false;
    double f0 = 0, d0 = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
        if (std::isnan(g[k])) continue;
        const double f1 = f[k], d1 = dg[k];
        if (have) {
            const double h = 0.5 * (f1 - f0);
            dm0 += h * (d0 + d1);
            dm2 += h * (f0 * f0 * d0 + f1 * f1 * d1);
        }
        have = true;
        f0 = f1;
        d0 = d1;
    }
}

/// weighted_band_integral() (lib/ride.cpp) of the ordinates y (linear in them, the band
/// clipped the same way), over the points where the value PSD g is not NaN.
double band_integral(const std::vector<double>& f, const double* g, const double* y, double lo,
                     double hi, double (*w2)(double)) {
    double sum = 0, fp = 0, gp = 0;
    bool have_prev = false;
    for (std::size_t k = 0; k < f.size(); ++k) {
        if (std::isnan(g[k])) continue;
        const double fk = f[k];
        const double yk = w2(fk) * y[k];
        if (have_prev) {
            const double a = std::max(fp, lo), b = std::min(fk, hi);
            if (b > a) {
                const auto at = [&](double x) { return gp + (yk - gp) * (x - fp) / (fk - fp); };
                sum += 0.5 * (b - a) * (at(a) + at(b));
            }
        }
        have_prev = true;
        fp = fk;
        gp = yk;
    }
    return sum;
}

double sperling_w2(double f) {
    const double b = sperling_lateral_weighting(f);
    return b * b;
}
double iso_w2(double f) {
    const double w = iso2631_wd(f);
    return w * w;
}

ScalarSensitivity scalar_of(double y, const std::vector<double>& dy, const std::vector<double>& p) {
    ScalarSensitivity s;
    s.value = y;
    s.derivative = dy;
    s.elasticity.resize(dy.size());
    for (std::size_t i = 0; i < dy.size(); ++i) {
        if (std::isnan(y)) s.derivative[i] = kNaN;
        s.elasticity[i] = elasticity_of(p[i], y, s.derivative[i]);
    }
    return s;
}

}  // namespace

std::vector<ParameterProblem> ExtendedSensitivityOptions::problems() const {
    std::vector<ParameterProblem> out = analysis.problems();
    for (auto& p : extended.problems()) out.push_back(std::move(p));
    return out;
}

ExtendedSensitivity extended_sensitivity(const VehicleParams& car, const TrackSpectra& track,
                                         double speed, const std::vector<double>& f_hz,
                                         const std::vector<SensitivityParameter>& params,
                                         const ExtendedSensitivityOptions& options) {
    {
        auto problems = options.problems();
        if (!problems.empty()) throw InvalidParameter(std::move(problems));
    }
    const Prepared pr = prepare(car, track, speed, f_hz, params, options.analysis);
    const ExtendedResponses x = extended_responses(pr.r, options.extended);
    const std::size_t P = params.size(), n = f_hz.size(), nq = x.quantities.size();
    const ExtendedOptions& eo = options.extended;

    ExtendedSensitivity out;
    out.speed = speed;
    out.parameters = params;
    for (const auto& p : params) out.values.push_back(p.value(car, track.constants, speed));
    out.quantities = x.quantities;
    out.warnings = pr.r.warnings;
    for (const auto& w : x.warnings) out.warnings.push_back(w);

    // The columns' layout (extended_responses): 15, velocities, accelerations, suspension
    // deflections, 4 per body point.
    std::size_t vel0 = nq, acc0 = nq, sus0 = nq, pt0 = nq;
    for (std::size_t q = nq; q-- > 0;) {
        const std::string& gname = x.quantities[q].group;
        if (gname == "dof_velocity") vel0 = q;
        if (gname == "dof_acceleration") acc0 = q;
        if (gname == "suspension_deflection") sus0 = q;
        if (gname == "body_point") pt0 = q;
    }
    const std::vector<DualElement> elements = dual_elements(car, pr.seeds, options.analysis.model);
    FR9DOF_CHECK(pt0 - sus0 == elements.size(),
                 "extended_sensitivity: the suspension elements do not match extended_responses");
    const std::vector<BodyPoint> points =
        eo.body_points.empty() ? default_body_points(car) : eo.body_points;
    // The points' derivatives: the defaults sit at CLF, 0, -CLR ahead and -HCG above.
    std::vector<std::vector<double>> dp_ahead(points.size(), std::vector<double>(P, 0.0)),
        dz(points.size(), std::vector<double>(P, 0.0));
    if (eo.body_points.empty()) {
        const Dual CLF = field_dual(car, pr.seeds, [](VehicleParams& p) -> double& { return p.front_truck_distance; });
        const Dual CLR = field_dual(car, pr.seeds, [](VehicleParams& p) -> double& { return p.rear_truck_distance; });
        const Dual H2 = field_dual(car, pr.seeds, [](VehicleParams& p) -> double& { return p.cg_height; });
        for (std::size_t i = 0; i < P; ++i) {
            const auto ii = Eigen::Index(i);
            dp_ahead[0][i] = der(CLF, ii);
            dp_ahead[2][i] = -der(CLR, ii);
            for (std::size_t p = 0; p < 3; ++p) dz[p][i] = -der(H2, ii);
        }
    }
    const double g = options.analysis.model.gravity;
    const double gamma = eo.coherence;
    const cd j(0, 1);

    // dG[((in * P + i) * nq + q) * n + k], NaN where the analysis found the point singular.
    std::vector<double> dG(3 * P * nq * n, kNaN);
    auto at = [&](int in, std::size_t i, std::size_t q) { return dG.data() + ((std::size_t(in) * P + i) * nq + q) * n; };
    std::vector<cd> dT[2];
    dT[0].resize(nq);
    dT[1].resize(nq);
    for_each_point(pr, track, speed, f_hz, [&](const Point& pt) {
        const std::size_t k = pt.k;
        if (std::isnan(x.inputs[0].psd[k])) return;  // extended_responses' singular row
        const double w = pt.w;
        const double Sa = pt.Sa, Sc = pt.Sc, sq = std::sqrt(Sa * Sc);
        Eigen::Matrix<cd, kQuantities, 1> dqa, dqc;
        for (std::size_t i = 0; i < P; ++i) {
            const auto ii = Eigen::Index(i);
            quantity_derivatives(pr, pt, i, dqa, dqc);
            // dU_a = U_a j sgn w (dl_a V - l_a dV) / V^2 (the vertical deflections' input).
            Eigen::Matrix<cd, 4, 1> du4;
            for (int a = 0; a < 4; ++a) {
                const double l = pr.r.model.axle_delay_distance[std::size_t(a)];
                const double dph = pr.sgn * w * (pr.dm[i].l[std::size_t(a)] * speed - l * pr.dV[i]) /
                                   (speed * speed);
                du4(a) = pt.u4(a) * cd(0.0, dph);
            }
            for (int in = 0; in < 2; ++in) {
                const Vec9c X = in == 0 ? pt.Xa : pt.Xc;
                const Vec9c dX = pt.dx(2 * i + std::size_t(in));
                auto& d = dT[in];
                for (int q = 0; q < kQuantities; ++q) d[std::size_t(q)] = in == 0 ? dqa(q) : dqc(q);
                for (int q = 0; q < kDofs; ++q) {
                    d[vel0 + std::size_t(q)] = j * w * dX(q);
                    d[acc0 + std::size_t(q)] = -w * w * dX(q);
                }
                for (std::size_t e = 0; e < elements.size(); ++e) {
                    const DualElement& el = elements[e];
                    cd s = 0;
                    for (int q = 0; q < kDofs; ++q)
                        s += el.dof[std::size_t(q)].value() * dX(q) + der(el.dof[std::size_t(q)], ii) * X(q);
                    if (el.vertical)
                        for (int a = 0; a < kAxles; ++a) {
                            const Dual& c = in == 0 ? el.alignment[std::size_t(a)] : el.crosslevel[std::size_t(a)];
                            s += der(c, ii) * pt.u4(a) + c.value() * du4(a);
                        }
                    d[sus0 + e] = s;
                }
                for (std::size_t p = 0; p < points.size(); ++p) {
                    const cd dy = dX(6) + points[p].distance_ahead * dX(7) -
                                  points[p].height_above_cg * dX(8) + dp_ahead[p][i] * X(7) -
                                  dz[p][i] * X(8);
                    const std::size_t c = pt0 + 4 * p;
                    d[c] = dy;
                    d[c + 1] = j * w * dy;
                    d[c + 2] = -w * w * dy;
                    d[c + 3] = -w * w * dy + g * dX(8);
                }
            }
            const double dsa = pr.track_terms ? der(pt.dSa, ii) : 0.0;
            const double dsc = pr.track_terms ? der(pt.dSc, ii) : 0.0;
            const double dsq = sq > 0 ? (dsa * Sc + Sa * dsc) / (2 * sq) : 0.0;
            for (std::size_t q = 0; q < nq; ++q) {
                const cd ha = x.inputs[0].transfer[q * n + k], hc = x.inputs[1].transfer[q * n + k];
                const double ga = 2 * (std::conj(ha) * dT[0][q]).real() * Sa + std::norm(ha) * dsa;
                const double gc = 2 * (std::conj(hc) * dT[1][q]).real() * Sc + std::norm(hc) * dsc;
                const double cross = (std::conj(ha) * hc).real();
                const double dcross = (std::conj(dT[0][q]) * hc + std::conj(ha) * dT[1][q]).real();
                at(0, i, q)[k] = ga;
                at(1, i, q)[k] = gc;
                at(2, i, q)[k] = ga + gc + 2 * gamma * (dcross * sq + cross * dsq);
            }
        }
    });

    // The peak duration T = D / V when a distance is given.
    std::vector<double> dTdur(P, 0.0);
    if (eo.peak_distance > 0)
        for (std::size_t i = 0; i < P; ++i) dTdur[i] = -eo.peak_distance / (speed * speed) * pr.dV[i];
    constexpr double kEulerGamma = 0.5772156649015329;
    for (int in = 0; in < kExtendedInputs; ++in) {
        const ExtendedInputResult& xr = x.inputs[std::size_t(in)];
        auto& cols = out.columns[std::size_t(in)];
        cols.resize(nq);
        for (std::size_t q = 0; q < nq; ++q) {
            const double* gq = xr.psd.data() + q * n;
            const double sigma = xr.rms[q];
            const PeakStatistics& pk = xr.peaks[q];
            std::vector<double> drms(P, 0.0), dmax(P, 0.0);
            for (std::size_t i = 0; i < P; ++i) {
                double dm0 = 0, dm2 = 0;
                moment_derivatives(f_hz, gq, at(in, i, q), dm0, dm2);
                if (!(sigma > 0)) continue;  // a minimum: 0
                const double ds = dm0 / (2 * sigma);
                drms[i] = ds;
                double dk = 0;
                if (pk.valid) {
                    const double m0 = sigma * sigma;
                    const double nu0 = pk.zero_upcrossing_rate_hz, m2 = nu0 * nu0 * m0;
                    const double dnu = m2 > 0 ? 0.5 * nu0 * (dm2 / m2 - dm0 / m0) : 0.0;
                    const double c = nu0 * x.peak_duration_s;
                    const double dc = dnu * x.peak_duration_s + nu0 * dTdur[i];
                    const double r = std::sqrt(2.0 * std::log(c));
                    dk = (1 - kEulerGamma / (r * r)) * dc / (c * r);
                }
                dmax[i] = dk * sigma + pk.peak_factor * ds;
            }
            cols[q].rms = scalar_of(sigma, drms, out.values);
            cols[q].expected_maximum = scalar_of(pk.expected_maximum, dmax, out.values);
        }
        // L/V = E / W_N, W_N = static_axle_load / 2 (operand for operand).
        auto F = [&](auto access) { return field_dual(car, pr.seeds, access); };
        const Dual MW = F([](VehicleParams& p) -> double& { return p.wheelset_mass; });
        const Dual MSF = F([](VehicleParams& p) -> double& { return p.sideframe_mass; });
        const Dual MC = F([](VehicleParams& p) -> double& { return p.car_body_mass; });
        const Dual MB = F([](VehicleParams& p) -> double& { return p.bolster_mass; });
        const Dual WN = (4 * MW + 4 * MSF + MC + 2 * MB) / 4 * g / 2;
        for (int a = 0; a < kAxles; ++a) {
            const ScalarSensitivity& E = cols[std::size_t(kAxleForce0 + a)].expected_maximum;
            const double lv = x.lateral_to_vertical[std::size_t(in)][std::size_t(a)];
            std::vector<double> d(P, 0.0);
            for (std::size_t i = 0; i < P; ++i)
                d[i] = (E.derivative[i] - lv * der(WN, Eigen::Index(i))) / x.static_wheel_load;
            out.lateral_to_vertical[std::size_t(in)][std::size_t(a)] = scalar_of(lv, d, out.values);
        }
    }

    // Ride at the body points: I = integral W^2 G over the band; Wz = (2e4 I)^0.15, a_w = sqrt(I).
    for (std::size_t p = 0; p < x.body_points.size(); ++p) {
        const BodyPointRide& b = x.body_points[p];
        BodyPointSensitivity s;
        s.point = b.point;
        const auto c = std::size_t(b.acceleration_column);
        for (int in = 0; in < kExtendedInputs; ++in) {
            const double* gq = x.inputs[std::size_t(in)].psd.data() + c * n;
            const RideIndex& wz = b.sperling_wz[std::size_t(in)];
            const RideIndex& aw = b.iso2631_wd_rms[std::size_t(in)];
            const double iw = band_integral(f_hz, gq, gq, kSperlingLowHz, kSperlingHighHz, sperling_w2);
            const double ia = band_integral(f_hz, gq, gq, kIsoLowHz, kIsoHighHz, iso_w2);
            std::vector<double> dwz(P, 0.0), daw(P, 0.0);
            for (std::size_t i = 0; i < P; ++i) {
                const double* dg = at(in, i, c);
                if (wz.valid && iw > 0)
                    dwz[i] = 0.15 * wz.value *
                             band_integral(f_hz, gq, dg, kSperlingLowHz, kSperlingHighHz, sperling_w2) / iw;
                if (aw.valid && ia > 0)
                    daw[i] = band_integral(f_hz, gq, dg, kIsoLowHz, kIsoHighHz, iso_w2) / (2 * aw.value);
            }
            s.sperling_wz[std::size_t(in)] = scalar_of(wz.valid ? wz.value : kNaN, dwz, out.values);
            s.iso2631_wd_rms[std::size_t(in)] = scalar_of(aw.valid ? aw.value : kNaN, daw, out.values);
        }
        out.body_points.push_back(std::move(s));
    }
    return out;
}

// -------------------------------------------------------------------------------------------
// The critical speed

CriticalSpeedSensitivity critical_speed_sensitivity(const VehicleParams& car, double v_from,
                                                    double v_to,
                                                    const std::vector<SensitivityParameter>& params,
                                                    const CriticalSpeedOptions& options) {
    CriticalSpeedSensitivity out;
    out.search = critical_speed(car, v_from, v_to, options);
    const std::size_t P = params.size();
    out.derivative.assign(P, kNaN);
    out.elasticity.assign(P, kNaN);
    if (out.search.status != CriticalSpeedStatus::found || !out.search.mode) return out;

    // Newton's method on Re s(V) = 0, following the critical mode by its eigenvalue; the
    // last direction of the seeds is the speed.
    const Seeds seeds = make_seeds(car, params, 1);
    Eigen::VectorXd vseed = Eigen::VectorXd::Zero(Eigen::Index(P) + 1);
    vseed(Eigen::Index(P)) = 1;
    double V = *out.search.critical_speed;
    cd s = out.search.mode->eigenvalue;
    const double lo = out.search.bracket_low, hi = out.search.bracket_high;
    const double span = hi - lo;
    bool converged = false;
    QuadraticEigen qe;
    detail::ModelMatrices<Dual> dmodel;
    cd dsdv;
    for (int it = 0; it < 40; ++it) {
        const VehicleModel m = build_model(car, V, options.model);
        const Vector18c ev = eigenvalues(m);
        int best = 0;
        for (int i = 1; i < kStates; ++i)
            if (std::abs(ev(i) - s) < std::abs(ev(best) - s)) best = i;
        s = ev(best);
        const auto M = detail::as_eigen(m.mass);
        const auto C = detail::as_eigen(m.damping);
        const auto K = detail::as_eigen(m.stiffness);
        qe = quadratic_eigen(M, C, K, s);
        s = qe.s;
        dmodel = detail::build_model_dual(car, Dual(V, vseed), options.model, seeds.fields);
        dsdv = eigenvalue_derivative(qe, M, C, derivative_parts(dmodel, Eigen::Index(P)));
        if (!(dsdv.real() != 0)) break;
        const double step = -s.real() / dsdv.real();
        if (converged) break;  // one more evaluation at the converged V
        V += step;
        if (!(V >= lo - span && V <= hi + span)) break;  // left the bracket: not this mode
        if (std::abs(step) <= 1e-13 * V) converged = true;
    }
    if (!converged) return out;
    out.found = true;
    out.critical_speed = V;
    out.eigenvalue = s;
    out.real_part_speed_derivative = dsdv.real();
    const VehicleModel m = build_model(car, V, options.model);
    const auto M = detail::as_eigen(m.mass);
    const auto C = detail::as_eigen(m.damping);
    for (std::size_t i = 0; i < P; ++i) {
        if (params[i].kind == SensitivityKind::speed) continue;  // NaN: Vc is not a function of V
        if (params[i].kind == SensitivityKind::track) {
            out.derivative[i] = 0;
            out.elasticity[i] = 0;
            continue;
        }
        const cd ds = eigenvalue_derivative(qe, M, C, derivative_parts(dmodel, Eigen::Index(i)));
        out.derivative[i] = -ds.real() / dsdv.real();
        out.elasticity[i] = params[i].value(car, TrackPsdParams{}, V) / V * out.derivative[i];
    }
    return out;
}

}  // namespace fr9dof
