// Response quantities from the DOF transfer functions (main program, listing 00440000-00490000).
#include "fr9dof/response.hpp"

#include <stdexcept>

#include "detail/fused_lanes.hpp"
#include "detail/model_builder.hpp"
#include "fr9dof/analysis.hpp"

namespace fr9dof {

const std::array<std::string_view, kQuantities>& quantity_names() noexcept {
    static const std::array<std::string_view, kQuantities> n = {
        "front_truck_lateral",
        "front_truck_yaw",
        "front_truck_warp",
        "rear_truck_lateral",
        "rear_truck_yaw",
        "rear_truck_warp",
        "car_body_lateral",
        "car_body_yaw",
        "car_body_roll",
        "axle_1_lateral_force",
        "axle_2_lateral_force",
        "axle_3_lateral_force",
        "axle_4_lateral_force",
        "centerplate_force_lateral_position",
        "centerplate_lateral_force"};
    return n;
}

std::optional<Quantity> quantity_from_name(std::string_view name) noexcept {
    const auto& n = quantity_names();
    for (int q = 0; q < kQuantities; ++q)
        if (n[q] == name) return static_cast<Quantity>(q);
    if (name == "track_input") return Quantity::track_input;
    return std::nullopt;
}

std::string_view quantity_name(Quantity q) noexcept {
    return q == Quantity::track_input ? std::string_view("track_input")
                                      : quantity_names()[column(q)];
}

Dimension quantity_dimension(int q) noexcept {
    if (q < kDofs) return dof_dimension(q);
    if (q == kCenterplatePosition) return Dimension::length;
    return Dimension::force;
}

Vector9c accelerations(double omega, const Vector9c& x) {
    Vector9c a;
    for (int i = 0; i < kDofs; ++i) a(i) = -omega * omega * x(i);
    return a;
}

namespace {

/// The frequency-independent coefficients of the response quantities on a scalar T (the
/// ResponseEvaluator's, and their derivatives for lib/sensitivity.cpp); lift(field) is the
/// field of p on T (its value for double, with its seed for a dual).
template <class T, class Lift>
void response_coefficients(const VehicleParams& p, const T& V, double g, const Corrections& cor,
                           const Lift& lift, detail::ResponseCoefficients<T>& out) {
    // Centerplate (listing 00440000-00459000): TERM64 = -W^2, TERM65 = ICZ/WC.
    out.wc = lift(p.car_body_mass) * g;
    out.t65 = lift(p.car_body_roll_inertia) / out.wc;
    out.h2 = lift(p.cg_height);

    // Lateral contact force, per wheel, axle i (FR(3)..FR(6)), docs/model.md sec. 6.
    const T F11 = lift(p.creep.lateral), F12 = lift(p.creep.lateral_spin),
            R0 = lift(p.wheel_radius), X = lift(p.semi_gauge), L1 = lift(p.semi_wheelbase);
    const T WF = (4 * lift(p.wheelset_mass) + 4 * lift(p.sideframe_mass) +
                  lift(p.car_body_mass) + 2 * lift(p.bolster_mass)) /
                 4 * g;
    const T WN = WF / 2;  // wheel load
    const T T61 = F12 / R0;
    const T T60 = F12 / V;  // [R13] spin creep from wheelset yaw rate
    for (int ax = 0; ax < kAxles; ++ax) {
        const T lev = (ax % 2 == 0) ? L1 : T(-L1);
        const AxleContact& c = p.axles[std::size_t(ax)];
        const T G = lift(c.roll_coefficient), Dl = lift(c.contact_angle_coefficient);
        auto& a = out.axle[std::size_t(ax)];
        // a: in phase with displacement, b: with velocity (per unit w).
        a.a_x = -((G + Dl) * WN - T61 * Dl) / X;             // TERM41
        a.bx_per_w = -F11 / V * (1 + R0 * G / X);            // TERM40 [R13]
        a.a_t = F11 + lev / X * (T61 * Dl - (G + Dl) * WN);  // TERM43
        a.bt_per_w = a.bx_per_w * lev - T60;                 // TERM42
        a.a_w = F11;                                         // F11 * X(3)
        a.bw_per_w = cor.warp_rate_spin_force ? T(-T60) : T(0.0);  // TERM38 [D6]
        const T stat = cor.no_static_force_in_transfer
                           ? T(0.0)
                           : T(lift(c.initial_contact_angle) * (WN - T61));  // TERM44 [D5]
        a.static_alignment = stat / us::foot_m;
        a.static_crosslevel = stat;
    }
}

}  // namespace

namespace detail {

ResponseCoefficients<Dual> response_coefficients_dual(
    const VehicleParams& p, const Dual& speed, const ModelOptions& options,
    const std::vector<Eigen::VectorXd>& field_seeds) {
    const auto& fields = parameter_fields();
    const auto lift = [&](const double& x) {
        for (std::size_t i = 0; i < fields.size(); ++i)
            if (&fields[i].ref(const_cast<VehicleParams&>(p)) == &x) return Dual(x, field_seeds.at(i));
        throw std::logic_error("fr9dof::detail::response_coefficients_dual: a field without a seed");
    };
    ResponseCoefficients<Dual> out;
    response_coefficients(p, speed, options.gravity, options.corrections, lift, out);
    return out;
}

}  // namespace detail

ResponseEvaluator::ResponseEvaluator(const VehicleModel& m) {
    g_ = m.options.gravity;
    complex_product_ = m.options.corrections.complex_force_product;
    detail::ResponseCoefficients<double> c;
    response_coefficients(m.params, m.speed, g_, m.options.corrections,
                          [](const double& x) { return x; }, c);
    wc_ = c.wc;
    t65_ = c.t65;
    h2_ = c.h2;
    for (std::size_t ax = 0; ax < axle_.size(); ++ax) {
        const auto& a = c.axle[ax];
        axle_[ax] = {a.a_x, a.bx_per_w, a.a_t, a.bt_per_w, a.a_w, a.bw_per_w,
                     a.static_alignment, a.static_crosslevel};
    }
}

QuantityVector ResponseEvaluator::operator()(double w, const Vector9c& x, TrackInput input) const {
    QuantityVector out;
    evaluate(w, x, input, out);
    return out;
}

void ResponseEvaluator::evaluate(double w, const Vector9c& x, TrackInput input,
                                 QuantityVector& out) const {
    // Written in real arithmetic: std::complex products carry C99 Annex G's NaN recovery
    // (a test and a possible call per product), which costs more than the products here.
    using cd = std::complex<double>;
    for (int i = 0; i < kDofs; ++i) out(i) = x(i);
    const double T64 = -w * w;
    // phi_C - w^2 x_C / g
    const double body_r = x(8).real() + T64 * x(6).real() / g_;
    const double body_i = x(8).imag() + T64 * x(6).imag() / g_;
    out(kCenterplatePosition) = cd(t65_ * T64 * x(8).real() - h2_ * body_r,  // FR(1)
                                   t65_ * T64 * x(8).imag() - h2_ * body_i);
    out(kCenterplateForce) = cd(wc_ * body_r, wc_ * body_i);  // FR(2)
    for (int ax = 0; ax < kAxles; ++ax) {
        const int b = ax < 2 ? 0 : 3;
        const Axle& a = axle_[std::size_t(ax)];
        const double b_x = a.bx_per_w * w, b_t = a.bt_per_w * w, b_w = a.bw_per_w * w;
        const double stat =
            input == TrackInput::alignment ? a.static_alignment : a.static_crosslevel;
        const double x1r = x(b).real(), x1i = x(b).imag(), x2r = x(b + 1).real(),
                     x2i = x(b + 1).imag(), x3r = x(b + 2).real(), x3i = x(b + 2).imag();
        double fr, fi;
        if (complex_product_) {
            // (a_x + j b_x) X1 + (a_t + j b_t) X2 + (a_w + j b_w) X3 + stat
            fr = a.a_x * x1r - b_x * x1i + a.a_t * x2r - b_t * x2i + a.a_w * x3r - b_w * x3i + stat;
            fi = a.a_x * x1i + b_x * x1r + a.a_t * x2i + b_t * x2r + a.a_w * x3i + b_w * x3r;
        } else {
            // FR9DOF [D4]: FR = b.XI + a.XR + TERM44, FI = b.XR + a.XI + TERM44.
            fr = b_x * x1i + a.a_x * x1r + b_t * x2i + a.a_t * x2r + b_w * x3i + a.a_w * x3r + stat;
            fi = b_x * x1r + a.a_x * x1i + b_t * x2r + a.a_t * x2i + b_w * x3r + a.a_w * x3i + stat;
        }
        out(kAxleForce0 + ax) = cd(fr, fi);
    }
}

QuantityVector response_quantities(const VehicleModel& m, double w, const Vector9c& x,
                                   TrackInput input) {
    return ResponseEvaluator(m)(w, x, input);
}

namespace detail {

ResponseLanes response_lanes(const VehicleModel& m) {  // as the ResponseEvaluator constructor
    ResponseCoefficients<double> c;
    response_coefficients(m.params, m.speed, m.options.gravity, m.options.corrections,
                          [](const double& x) { return x; }, c);
    ResponseLanes r;
    r.g = m.options.gravity;
    r.complex_product = m.options.corrections.complex_force_product;
    r.wc = c.wc;
    r.t65 = c.t65;
    r.h2 = c.h2;
    for (std::size_t ax = 0; ax < r.axle.size(); ++ax) {
        const auto& a = c.axle[ax];
        r.axle[ax] = {a.a_x, a.bx_per_w, a.a_t, a.bt_per_w, a.a_w, a.bw_per_w,
                      a.static_alignment, a.static_crosslevel};
    }
    return r;
}

}  // namespace detail

}  // namespace fr9dof
